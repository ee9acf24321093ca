// What the demo's loop (demo_app.h) needs of its window, whichever API presents the frames:
// OpenGL (demo_window.h) or Vulkan (vulkan_demo_window.h). Both are GLFW windows with Dear ImGui
// (its GLFW backend for the input, the API's backend for the drawing).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace shclip::host {

// Mouse state that replaces the real one for a frame (scripted input in tests): the cursor in
// window pixels, the left button, wheel steps (added to the real ones).
struct ScriptedMouse {
  float x = 0, y = 0;
  bool left_button_down = false;
  float wheel_steps = 0;
};

class PresentingWindow {
 public:
  virtual ~PresentingWindow() = default;
  // Processes events and starts an ImGui frame; with `mouse`, ImGui sees that mouse state instead
  // of the real one (before it decides what the mouse is over).
  virtual void begin_frame(const ScriptedMouse* mouse = nullptr) = 0;
  // The image of this frame, behind the panel: width x height RGB8 (already tone-mapped, sRGB
  // encoded), row 0 at the top, shown pixel for pixel from the window's top-left corner.
  virtual void show_image(const std::vector<std::uint8_t>& rgb, int width, int height) = 0;
  // Draws the image and ImGui's frame into the frame to be presented; then that frame may be read
  // (read_back_buffer) before present() shows it.
  virtual void render_imgui() = 0;
  virtual void present() = 0;
  virtual bool should_close() const = 0;
  virtual void request_close() = 0;
  // The frame to be presented, RGB8, row 0 at the top, framebuffer_width x framebuffer_height.
  virtual std::vector<std::uint8_t> read_back_buffer() = 0;
  virtual int framebuffer_width() const = 0;
  virtual int framebuffer_height() const = 0;
  // The presenting API and device, e.g. "OpenGL 4.5 (Core Profile) Mesa 22.3.6 on llvmpipe ...".
  virtual const std::string& description() const = 0;
};

}  // namespace shclip::host
