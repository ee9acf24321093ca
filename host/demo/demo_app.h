// The demo's application loop: the window (demo_window.h, or vulkan_demo_window.h with
// --backend vulkan), the deferred renderer of host/render (OpenGL in its own headless context, or
// Vulkan; demo_renderer.h) drawing offscreen, the image shown behind the panel (demo_panel.h), the orbit camera (orbit_camera_controller.h)
// driven by the mouse and the keys, and the CPU reference in the background
// (background_reference.h). See host/demo/README.md for why the renderer stays offscreen.
//
// Each frame: events and ImGui's new frame; mouse and keys (unless ImGui wants them) move the
// camera or change the settings; the renderer draws one frame of the scene (mc: one more frame of
// its running mean, restarted whenever the image would change); the image is tone-mapped and
// uploaded; the panel shows this frame's GPU times and the RMSE against the reference when a
// current one exists; ImGui draws; the panel's edits take effect from the next frame.
#pragma once

#include <deque>
#include <memory>
#include <optional>

#include "background_reference.h"
#include "demo_options.h"
#include "demo_panel.h"
#include "demo_renderer.h"
#include "orbit_camera_controller.h"
#include "presenting_window.h"
#include "rgb_image.h"
#include "scene.h"

namespace shclip::host {

class DemoApp {
 public:
  // Opens the window and makes the renderer; throws std::runtime_error (no display, no context)
  // or the renderer's errors.
  DemoApp(const DemoOptions& options, Scene scene);
  ~DemoApp();
  DemoApp(const DemoApp&) = delete;
  DemoApp& operator=(const DemoApp&) = delete;

  // Runs until the window closes (interactive) or options.frames frames have been drawn (then the
  // screenshot is written and a summary printed). Returns the exit code.
  int run();

 private:
  void handle_input();
  void apply(const DemoPanelActions& actions);
  void camera_moved();
  void image_inputs_changed();  // restarts mc's running mean
  void request_reference();
  void render_scene();
  void update_readout();
  void print_summary(int frames) const;
  ReferenceBrdf reference_brdf() const;
  // The scripted mouse of frame `frame` (options' --drag, --wheel), or nothing.
  std::optional<ScriptedMouse> scripted_mouse(int frame) const;

  DemoOptions options_;
  Scene scene_;  // what the renderer draws (it keeps a reference): edited in place
  DemoSettings settings_;
  bool show_panel_ = true;
  std::unique_ptr<PresentingWindow> window_;  // demo_window.h (gl) or vulkan_demo_window.h
  std::unique_ptr<DemoRenderer> renderer_;
  std::optional<OrbitCameraController> controller_;
  BackgroundReference reference_;

  RgbImage image_;                    // the linear image shown (mc: the running mean)
  std::vector<double> monte_carlo_sum_;  // mc: the sum of the frames of the running mean
  int monte_carlo_frames_ = 0;
  GlFrameTimes last_times_;
  std::deque<double> recent_frame_milliseconds_;
  double last_compile_seconds_ = 0;
  DemoReadout readout_;
};

}  // namespace shclip::host
