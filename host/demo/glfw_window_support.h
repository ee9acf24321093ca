// GLFW start-up shared by the demo's OpenGL and Vulkan windows.
#pragma once

#include <string>

#include "presenting_window.h"

namespace shclip::host {

// The last GLFW error's description (glfwGetError), or "no GLFW error reported".
std::string last_glfw_error();

// glfwInit; throws std::runtime_error naming GLFW's error (and DISPLAY when it is not set).
void initialise_glfw();

// Between the ImGui GLFW backend's NewFrame (which reads the real mouse into ImGui's IO) and
// ImGui::NewFrame: replaces the mouse position and left button with the script's, adds its wheel
// steps (nothing without a script).
void override_imgui_mouse(const ScriptedMouse* mouse);

}  // namespace shclip::host
