#include "demo_app.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "demo_window.h"
#include "image_comparison.h"
#include "image_files.h"
#include "tone_mapping.h"
#include "vulkan_demo_window.h"

namespace shclip::host {
namespace {

constexpr double kOrbitDegreesPerPixel = 0.4;
constexpr double kOrbitDegreesPerKey = 5.0;
constexpr double kZoomPerWheelStep = 0.9;
constexpr std::size_t kRecentFrames = 32;  // the median's window

constexpr ShadingMethod kMethodCycle[] = {ShadingMethod::sh, ShadingMethod::sh_legendre, ShadingMethod::ltc,
                                          ShadingMethod::arvo, ShadingMethod::mc};

ShadingMethod next_method(ShadingMethod method, int step) {
  constexpr int count = static_cast<int>(std::size(kMethodCycle));
  int index = 0;
  while (kMethodCycle[index] != method) ++index;
  return kMethodCycle[((index + step) % count + count) % count];
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  return values.size() % 2 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

}  // namespace

DemoApp::DemoApp(const DemoOptions& options, Scene scene)
    : options_(options), scene_(std::move(scene)), show_panel_(options.show_panel) {
  settings_.method = options.method;
  settings_.order = options.order;
  settings_.exposure_stops = options.exposure_stops;
  const std::string title = "shclip-demo: " + options.scene;
  if (options.backend == DemoBackend::vulkan)
    window_ = std::make_unique<VulkanDemoWindow>(title, options.width, options.height);
  else
    window_ = std::make_unique<DemoWindow>(title, options.width, options.height);
  renderer_ = make_demo_renderer(options.backend, scene_, options.width, options.height);
  controller_.emplace(scene_.camera, scene_);
  if (options.orbit_yaw_degrees != 0.0 || options.orbit_pitch_degrees != 0.0)
    controller_->orbit(options.orbit_yaw_degrees, options.orbit_pitch_degrees);
  if (options.zoom != 1.0) controller_->zoom(options.zoom);
  scene_.camera = controller_->camera();
  readout_.device = renderer_->device_description() + " (offscreen); window: " + window_->description();
  readout_.width = options.width;
  readout_.height = options.height;
}

DemoApp::~DemoApp() {
  reference_.cancel();
  renderer_.reset();  // before the window (the GL window's texture goes with its context)
}

ReferenceBrdf DemoApp::reference_brdf() const {
  // arvo shades with a Phong lobe: compare it with the Phong reference (as shclip-render's tests).
  return settings_.method == ShadingMethod::arvo ? ReferenceBrdf::phong : ReferenceBrdf::ggx;
}

void DemoApp::image_inputs_changed() {
  monte_carlo_frames_ = 0;
  monte_carlo_sum_.clear();
}

void DemoApp::camera_moved() {
  scene_.camera = controller_->camera();
  image_inputs_changed();
}

void DemoApp::request_reference() {
  reference_.request(scene_, options_.width, options_.height, reference_brdf(), options_.reference_threads);
}

std::optional<ScriptedMouse> DemoApp::scripted_mouse(int frame) const {
  if (!options_.scripted_drag && options_.wheel_steps == 0.0f) return std::nullopt;
  ScriptedMouse mouse;
  if (options_.scripted_drag) {
    // At the start, released, until kScriptedPressFrame (ImGui shows an auto-sized window from
    // its second frame, and decides what a click is over from the previous frame's windows);
    // then pressed, moving in equal steps from the start to the end at the last frame.
    const int moves = options_.frames - 1 - kScriptedPressFrame;
    const float t = frame <= kScriptedPressFrame ? 0.0f
                                                 : static_cast<float>(frame - kScriptedPressFrame) / static_cast<float>(moves);
    mouse.x = options_.drag_from_x + t * (options_.drag_to_x - options_.drag_from_x);
    mouse.y = options_.drag_from_y + t * (options_.drag_to_y - options_.drag_from_y);
    mouse.left_button_down = frame >= kScriptedPressFrame;
  } else {
    mouse.x = mouse.y = -1.0f;  // outside the window
  }
  if (frame == kScriptedPressFrame) mouse.wheel_steps = options_.wheel_steps;
  return mouse;
}

void DemoApp::handle_input() {
  const ImGuiIO& io = ImGui::GetIO();
  if (!io.WantCaptureMouse) {
    if (ImGui::IsMouseDown(ImGuiMouseButton_Left) && (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
      // Dragging right turns the scene right (the camera left); dragging down lifts the camera.
      controller_->orbit(-kOrbitDegreesPerPixel * io.MouseDelta.x, kOrbitDegreesPerPixel * io.MouseDelta.y);
      camera_moved();
    }
    if (io.MouseWheel != 0.0f) {
      controller_->zoom(std::pow(kZoomPerWheelStep, static_cast<double>(io.MouseWheel)));
      camera_moved();
    }
  }
  if (io.WantCaptureKeyboard) return;
  const auto pressed = [](int key) { return ImGui::IsKeyPressed(key, true); };
  const auto orbit_key = [&](int key, double yaw, double pitch) {
    if (!pressed(key)) return;
    controller_->orbit(yaw, pitch);
    camera_moved();
  };
  orbit_key(GLFW_KEY_LEFT, -kOrbitDegreesPerKey, 0.0);
  orbit_key(GLFW_KEY_RIGHT, kOrbitDegreesPerKey, 0.0);
  orbit_key(GLFW_KEY_UP, 0.0, kOrbitDegreesPerKey);
  orbit_key(GLFW_KEY_DOWN, 0.0, -kOrbitDegreesPerKey);
  if (pressed(GLFW_KEY_PAGE_UP) || pressed(GLFW_KEY_PAGE_DOWN)) {
    controller_->zoom(pressed(GLFW_KEY_PAGE_UP) ? kZoomPerWheelStep : 1.0 / kZoomPerWheelStep);
    camera_moved();
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_R, false)) {
    controller_->reset();
    camera_moved();
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_M, false)) {
    settings_.method = next_method(settings_.method, io.KeyShift ? -1 : 1);
    image_inputs_changed();
  }
  const bool more = pressed(GLFW_KEY_EQUAL) || pressed(GLFW_KEY_KP_ADD);
  const bool fewer = pressed(GLFW_KEY_MINUS) || pressed(GLFW_KEY_KP_SUBTRACT);
  if (more || fewer) {
    settings_.order = std::clamp(settings_.order + (more ? 1 : -1), kMinimumShOrder, kMaximumShOrder);
    image_inputs_changed();
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_F, false)) request_reference();
  if (ImGui::IsKeyPressed(GLFW_KEY_H, false)) show_panel_ = !show_panel_;
  if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) window_->request_close();
}

void DemoApp::apply(const DemoPanelActions& actions) {
  if (actions.settings_changed) image_inputs_changed();
  if (actions.lights_changed) {
    renderer_->update_lights();
    image_inputs_changed();
  }
  if (actions.materials_changed) image_inputs_changed();  // the renderer reads them every frame
  if (actions.reset_camera) {
    controller_->reset();
    camera_moved();
  }
  if (actions.request_reference) request_reference();
}

void DemoApp::render_scene() {
  GlRenderResult result;
  if (settings_.method == ShadingMethod::mc) {
    // One more independent frame (its own random numbers) of the running mean.
    renderer_->set_monte_carlo_first_frame(monte_carlo_frames_);
    result = renderer_->render(ShadingMethod::mc, settings_.order);
    if (monte_carlo_sum_.empty()) monte_carlo_sum_.assign(result.radiance.values.size(), 0.0);
    ++monte_carlo_frames_;
    for (std::size_t i = 0; i < monte_carlo_sum_.size(); ++i) {
      monte_carlo_sum_[i] += result.radiance.values[i];
      result.radiance.values[i] = static_cast<float>(monte_carlo_sum_[i] / monte_carlo_frames_);
    }
  } else {
    result = renderer_->render(settings_.method, settings_.order);
  }
  image_ = std::move(result.radiance);
  last_times_ = result.frames.back();
  if (result.compile_seconds > 0) last_compile_seconds_ = result.compile_seconds;
  recent_frame_milliseconds_.push_back(last_times_.frame_milliseconds);
  if (recent_frame_milliseconds_.size() > kRecentFrames) recent_frame_milliseconds_.pop_front();
}

void DemoApp::update_readout() {
  readout_.frame_milliseconds = last_times_.frame_milliseconds;
  readout_.lighting_milliseconds = last_times_.lighting_milliseconds;
  readout_.wall_milliseconds = last_times_.wall_milliseconds;
  readout_.median_frame_milliseconds =
      median(std::vector<double>(recent_frame_milliseconds_.begin(), recent_frame_milliseconds_.end()));
  readout_.median_frame_count = static_cast<int>(recent_frame_milliseconds_.size());
  readout_.compile_seconds = last_compile_seconds_;
  readout_.monte_carlo_frames = settings_.method == ShadingMethod::mc ? monte_carlo_frames_ : 0;
  readout_.yaw_degrees = controller_->yaw_degrees();
  readout_.pitch_degrees = controller_->pitch_degrees();
  readout_.zoom = controller_->zoom_factor();
  readout_.difference.reset();
  readout_.reference_rendering = false;
  const ReferenceBrdf brdf = reference_brdf();
  const bool same_inputs = reference_.was_requested_for(scene_, options_.width, options_.height, brdf);
  const char* brdf_name = brdf == ReferenceBrdf::phong ? "Phong (arvo's)" : "GGX";
  switch (reference_.state()) {
    case BackgroundReferenceState::none:
      readout_.reference_status = "No reference: F renders the exact CPU reference of this view in the background.";
      break;
    case BackgroundReferenceState::rendering:
      readout_.reference_rendering = true;
      readout_.reference_progress = reference_.progress();
      readout_.reference_status = same_inputs ? std::string("Rendering the reference (") + brdf_name + ")..."
                                              : "Rendering a reference that is already stale (the view or a "
                                                "parameter changed since it was requested).";
      break;
    case BackgroundReferenceState::failed:
      readout_.reference_status = "The reference failed: " + reference_.error();
      break;
    case BackgroundReferenceState::finished:
      if (!same_inputs) {
        readout_.reference_status =
            "Reference stale: the camera, a light, a material or the BRDF changed since it was requested (F: a new "
            "one).";
        break;
      }
      try {
        readout_.difference = compare_images(image_, *reference_.image());
        char line[160];
        std::snprintf(line, sizeof line, "Reference current (%s, %.1f s on the CPU).", brdf_name, reference_.seconds());
        readout_.reference_status = line;
      } catch (const std::exception& failure) {
        readout_.reference_status = std::string("Cannot compare with the reference: ") + failure.what();
      }
      break;
  }
}

void DemoApp::print_summary(int frames) const {
  const std::string order =
      shading_method_uses_order(settings_.method) ? ", order " + std::to_string(settings_.order) : std::string();
  std::printf("shclip-demo: %s %d x %d, method %s%s, %d frame(s): GPU frame %.2f ms (lighting pass %.2f ms; median "
              "%.2f ms, %s)\n",
              options_.scene.c_str(), options_.width, options_.height, shading_method_name(settings_.method),
              order.c_str(), frames, readout_.frame_milliseconds, readout_.lighting_milliseconds,
              readout_.median_frame_milliseconds, renderer_->timer_source());
  std::printf("device: %s\n", readout_.device.c_str());
  std::printf("reference: %s\n", readout_.reference_status.c_str());
  const glm::dvec3 position = scene_.camera.position();
  std::printf("frame_ms=%.4f median_frame_ms=%.4f camera=%.6f,%.6f,%.6f yaw=%.4f pitch=%.4f zoom=%.4f exposure=%.2f",
              readout_.frame_milliseconds, readout_.median_frame_milliseconds, position.x, position.y, position.z,
              controller_->yaw_degrees(), controller_->pitch_degrees(), controller_->zoom_factor(),
              settings_.exposure_stops);
  if (readout_.difference)
    std::printf(" rmse=%.6g relative_rmse=%.6g max_error=%.6g", readout_.difference->rmse,
                readout_.difference->relative_rmse, readout_.difference->max_abs_error);
  std::printf("\n");
  std::fflush(stdout);
}

int DemoApp::run() {
  if (options_.wait_for_reference) {
    request_reference();
    reference_.wait();
    if (reference_.state() == BackgroundReferenceState::failed) {
      std::fprintf(stderr, "shclip-demo: error: the reference failed: %s\n", reference_.error().c_str());
      return 1;
    }
    if (options_.orbit_after_reference_yaw_degrees != 0.0 || options_.orbit_after_reference_pitch_degrees != 0.0) {
      controller_->orbit(options_.orbit_after_reference_yaw_degrees, options_.orbit_after_reference_pitch_degrees);
      camera_moved();
    }
  }
  int frame = 0;
  while (!window_->should_close()) {
    const std::optional<ScriptedMouse> mouse = scripted_mouse(frame);
    window_->begin_frame(mouse ? &*mouse : nullptr);
    handle_input();
    render_scene();
    update_readout();
    window_->show_image(tone_map_image(image_, ToneMapping{settings_.exposure_stops, ToneCurve::aces_fitted}),
                        image_.width, image_.height);
    DemoPanelActions actions;
    if (show_panel_) actions = draw_demo_panel(settings_, scene_, readout_);
    window_->render_imgui();
    ++frame;
    if (options_.frames > 0 && frame >= options_.frames) {
      if (!options_.screenshot.empty()) {
        write_rgb8_png_image(options_.screenshot, window_->framebuffer_width(), window_->framebuffer_height(),
                             window_->read_back_buffer());
        std::printf("wrote %s\n", options_.screenshot.c_str());
      }
      print_summary(frame);
      return 0;
    }
    window_->present();
    if (frame == 1) {
      // The first frame includes the shader compilation (seconds on a CPU driver): say when the
      // window starts answering.
      std::printf("shclip-demo: window ready\n");
      std::fflush(stdout);
    }
    apply(actions);
  }
  // Closed by the user (Escape or the window's close button): the same summary as after --frames.
  print_summary(frame);
  return 0;
}

}  // namespace shclip::host
