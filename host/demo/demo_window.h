// The demo's window: GLFW (3.3) with an OpenGL 4.5 core context created through EGL, and Dear
// ImGui (1.86, Debian's libimgui-dev, its GLFW and OpenGL 3 backends) drawing into it.
//
// The context is an EGL one (GLFW_EGL_CONTEXT_API) because the renderer's own context
// (host/gpu_compute/gl_context.h) is an EGL one too: with a GLX window context current (GLFW's
// default on X11), the renderer's eglMakeCurrent fails with EGL_BAD_ACCESS (0x3002; tried under
// Xvfb, libglvnd + Mesa 22.3), while switching between two EGL contexts (of different EGL
// displays) is ordinary eglMakeCurrent.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "image_texture.h"
#include "presenting_window.h"

struct GLFWwindow;

namespace shclip::host {

class DemoWindow final : public PresentingWindow {
 public:
  // A width x height window (not resizable: the renderer draws at that size) with ImGui set up.
  // Throws std::runtime_error naming the problem (no display, no OpenGL 4.5 context, ...).
  DemoWindow(const std::string& title, int width, int height);
  ~DemoWindow() override;
  DemoWindow(const DemoWindow&) = delete;
  DemoWindow& operator=(const DemoWindow&) = delete;

  // Makes the window's context current on this thread (the renderer makes its own current).
  void make_current();
  // Processes events and starts an ImGui frame (makes the context current first); with `mouse`,
  // ImGui sees that mouse state instead of the real one (before it decides what the mouse is over).
  void begin_frame(const ScriptedMouse* mouse = nullptr) override;
  // Uploads the image to a texture of the window's context (image_texture.h; makes the context
  // current) and has ImGui draw it as the background (GetBackgroundDrawList()->AddImage).
  void show_image(const std::vector<std::uint8_t>& rgb, int width, int height) override;
  // Draws ImGui's frame into the back buffer (the context must be current); then the back buffer
  // may be read (read_back_buffer) before present() shows it.
  void render_imgui() override;
  void present() override;
  bool should_close() const override;
  void request_close() override;

  // The back buffer's pixels, RGB8, row 0 at the top, framebuffer_width x framebuffer_height.
  std::vector<std::uint8_t> read_back_buffer() override;
  int framebuffer_width() const override { return framebuffer_width_; }
  int framebuffer_height() const override { return framebuffer_height_; }
  // "OpenGL <version> on <renderer>" of the window's context.
  const std::string& description() const override { return description_; }

 private:
  void shut_down();  // ImGui's backends and context, the window, GLFW (what was made)
  GLFWwindow* window_ = nullptr;
  std::unique_ptr<ImageTexture> texture_;  // made with the context, destroyed with it current
  bool imgui_context_ = false, imgui_glfw_ = false, imgui_opengl_ = false;
  int framebuffer_width_ = 0, framebuffer_height_ = 0;
  std::string description_;
};

}  // namespace shclip::host
