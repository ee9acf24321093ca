#include "glfw_window_support.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cstdlib>
#include <stdexcept>

namespace shclip::host {

std::string last_glfw_error() {
  const char* description = nullptr;
  const int code = glfwGetError(&description);
  if (code == GLFW_NO_ERROR) return "no GLFW error reported";
  return description ? description : "GLFW error " + std::to_string(code);
}

void initialise_glfw() {
  if (glfwInit()) return;
  const char* display = std::getenv("DISPLAY");
  throw std::runtime_error("cannot initialise GLFW (" + last_glfw_error() + ")" +
                           (display && *display ? std::string()
                                                : "; DISPLAY is not set: run it on a desktop or under xvfb-run"));
}

void override_imgui_mouse(const ScriptedMouse* mouse) {
  if (!mouse) return;
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = ImVec2(mouse->x, mouse->y);
  io.MouseDown[ImGuiMouseButton_Left] = mouse->left_button_down;
  io.MouseWheel += mouse->wheel_steps;
}

}  // namespace shclip::host
