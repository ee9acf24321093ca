// The demo's Dear ImGui panel: the method, the SH order and the exposure; the camera (orbit
// angles, reset); the frame times from the renderer's GL timer queries; the reference (a button
// that requests it, its progress, whether it is current or stale, the RMSE against it); and the
// scene's parameters: each light's radiance and each material's glTF factors (base colour,
// metallic, roughness), edited in place in the Scene.
#pragma once

#include <optional>
#include <string>

#include "image_comparison.h"
#include "scene.h"
#include "shading_method.h"

namespace shclip::host {

// The lowest roughness the panel offers: the BRDF SH table's and the LTC table's smallest
// (assets/brdf_sh), and above the reference's limit (roughness 0 is rejected).
inline constexpr float kPanelMinimumRoughness = 0.05f;
inline constexpr float kPanelMaximumRadiance = 1000.0f;

struct DemoSettings {
  ShadingMethod method = ShadingMethod::sh;
  int order = 8;
  float exposure_stops = 0.0f;
};

// What the panel shows (the app fills it each frame).
struct DemoReadout {
  std::string device;
  int width = 0, height = 0;
  double frame_milliseconds = 0, lighting_milliseconds = 0, wall_milliseconds = 0;  // last frame
  double median_frame_milliseconds = 0;  // over the recent frames (GPU timer) ...
  int median_frame_count = 0;            // ... this many (at most 32)
  double compile_seconds = 0;            // the last shader compilation
  int monte_carlo_frames = 0;            // mc: frames in the running mean
  double yaw_degrees = 0, pitch_degrees = 0, zoom = 1;
  std::string reference_status;  // one line: none, rendering, current, stale, failed
  bool reference_rendering = false;
  double reference_progress = 0;             // rows done / rows, while rendering
  std::optional<ImageDifference> difference;  // against the current reference
};

struct DemoPanelActions {
  bool settings_changed = false;   // method, order or exposure
  bool lights_changed = false;     // a light's radiance (renderer.update_lights)
  bool materials_changed = false;  // a material's factors (its derived BRDF parameters redone)
  bool reset_camera = false;
  bool request_reference = false;
};

// Draws the panel into the current ImGui frame.
DemoPanelActions draw_demo_panel(DemoSettings& settings, Scene& scene, const DemoReadout& readout);

}  // namespace shclip::host
