// The command line of shclip-demo (demo_main.cpp prints kDemoUsage and kDemoHelp).
#pragma once

#include <optional>
#include <string>

#include "shading_method.h"

namespace shclip::host {

extern const char* const kDemoUsage;
extern const char* const kDemoHelp;

// The frame at which a scripted drag presses the button: the panel is drawn from frame 1 (an
// auto-sized ImGui window is hidden in its first frame) and hovered from frame 2.
inline constexpr int kScriptedPressFrame = 2;

// The renderer and the window's API: OpenGL 4.5 (demo_window.h) or Vulkan (vulkan_demo_window.h).
enum class DemoBackend { gl, vulkan };

struct DemoOptions {
  std::string scene;
  DemoBackend backend = DemoBackend::gl;
  int width = 640, height = 360;
  ShadingMethod method = ShadingMethod::sh;
  int order = 8;
  float exposure_stops = 0.0f;
  // Non-interactive mode (tests, documentation): render `frames` frames, write the window's
  // framebuffer (panel included) to `screenshot` after the last one, exit. 0: interactive.
  int frames = 0;
  std::string screenshot;
  // Scripted input, applied before the first frame: an orbit (degrees of yaw and pitch) and a zoom.
  double orbit_yaw_degrees = 0.0, orbit_pitch_degrees = 0.0, zoom = 1.0;
  // Scripted mouse (through the same input handling as a real mouse): a left-button drag from
  // (x0, y0) to (x1, y1) in window pixels over the frames (the cursor at the start from frame 0,
  // pressed from frame kScriptedPressFrame, moved in equal steps to the end at the last frame;
  // ImGui floors the positions to whole pixels), and wheel steps at frame kScriptedPressFrame.
  bool scripted_drag = false;
  float drag_from_x = 0, drag_from_y = 0, drag_to_x = 0, drag_to_y = 0;
  float wheel_steps = 0;
  bool show_panel = true;
  // Render the reference for the first frame's view before the frames and wait for it.
  bool wait_for_reference = false;
  // Scripted input after that reference is done (needs wait_for_reference): an orbit, so that the
  // reference is stale in the frames (degrees of yaw and pitch; both 0: none).
  double orbit_after_reference_yaw_degrees = 0.0, orbit_after_reference_pitch_degrees = 0.0;
  int reference_threads = 1;  // CPU threads of the background reference
};

// Parses argv (not --help, which the caller handles first). Returns the options, or nothing with
// `error` naming the problem: an unknown option, a missing or malformed value, a value out of
// range, no scene or two scenes, --screenshot without --frames or not ending in .png,
// --orbit-after-reference without --wait-for-reference, --drag without at least kScriptedPressFrame + 2 --frames.
std::optional<DemoOptions> parse_demo_options(int argc, const char* const* argv, std::string& error);

}  // namespace shclip::host
