// The command line of shclip-demo (demo_main.cpp prints kDemoUsage and kDemoHelp).
#pragma once

#include <optional>
#include <string>

#include "shading_method.h"

namespace shclip::host {

extern const char* const kDemoUsage;
extern const char* const kDemoHelp;

struct DemoOptions {
  std::string scene;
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
  bool show_panel = true;
  // Render the reference for the first frame's view before the frames and wait for it.
  bool wait_for_reference = false;
  int reference_threads = 1;  // CPU threads of the background reference
};

// Parses argv (not --help, which the caller handles first). Returns the options, or nothing with
// `error` naming the problem: an unknown option, a missing or malformed value, a value out of
// range, no scene or two scenes, --screenshot without --frames or not ending in .png.
std::optional<DemoOptions> parse_demo_options(int argc, const char* const* argv, std::string& error);

}  // namespace shclip::host
