#include "demo_panel.h"

#include <imgui.h>

#include <glm/common.hpp>

#include <algorithm>
#include <cstdio>
#include <string>

#include "gl_deferred_renderer.h"  // kMinimumShOrder, kMaximumShOrder
#include "material_edit.h"

namespace shclip::host {

namespace {

constexpr ShadingMethod kMethods[] = {ShadingMethod::sh, ShadingMethod::sh_legendre, ShadingMethod::ltc,
                                      ShadingMethod::arvo, ShadingMethod::mc};

bool method_combo(ShadingMethod& method) {
  bool changed = false;
  if (ImGui::BeginCombo("method", shading_method_name(method))) {
    for (const ShadingMethod candidate : kMethods) {
      if (ImGui::Selectable(shading_method_name(candidate), candidate == method) && candidate != method) {
        method = candidate;
        changed = true;
      }
    }
    ImGui::EndCombo();
  }
  return changed;
}

void timing_section(const DemoReadout& readout) {
  // GL timer queries: the frame (G-buffer + lighting) and the lighting pass alone.
  ImGui::Text("GPU frame %.1f ms", readout.frame_milliseconds);
  ImGui::Text("  lighting pass %.1f ms", readout.lighting_milliseconds);
  ImGui::Text("  median of %d: %.1f ms", readout.median_frame_count, readout.median_frame_milliseconds);
  ImGui::Text("CPU clock %.1f ms", readout.wall_milliseconds);
  if (readout.compile_seconds > 0) ImGui::Text("last shader compile %.2f s", readout.compile_seconds);
  if (readout.monte_carlo_frames > 0) ImGui::Text("mc: mean of %d frame(s)", readout.monte_carlo_frames);
}

void reference_section(const DemoReadout& readout, DemoPanelActions& actions) {
  if (ImGui::Button("Render reference (F)")) actions.request_reference = true;
  if (readout.reference_rendering) {
    ImGui::SameLine();
    ImGui::ProgressBar(static_cast<float>(readout.reference_progress), ImVec2(-1.0f, 0.0f));
  }
  ImGui::TextWrapped("%s", readout.reference_status.c_str());
  if (readout.difference)
    ImGui::Text("RMSE %.4g (%.3g%%), max %.3g", readout.difference->rmse, 100.0 * readout.difference->relative_rmse,
                readout.difference->max_abs_error);
}

bool lights_section(Scene& scene) {
  bool changed = false;
  for (std::size_t l = 0; l < scene.lights.size(); ++l) {
    PolygonLight& light = scene.lights[l];
    float radiance[3] = {static_cast<float>(light.radiance.x), static_cast<float>(light.radiance.y),
                         static_cast<float>(light.radiance.z)};
    const std::string label = std::to_string(l) + ": " + light.name;
    if (ImGui::DragFloat3(label.c_str(), radiance, 0.05f, 0.0f, kPanelMaximumRadiance, "%.2f")) {
      for (int c = 0; c < 3; ++c) radiance[c] = std::max(0.0f, radiance[c]);
      light.radiance = glm::dvec3(radiance[0], radiance[1], radiance[2]);
      changed = true;
    }
  }
  return changed;
}

bool materials_section(Scene& scene) {
  bool changed = false;
  for (std::size_t m = 0; m < scene.materials.size(); ++m) {
    Material& material = scene.materials[m];
    ImGui::PushID(static_cast<int>(m));
    ImGui::Text("%zu: %s", m, material.name.c_str());
    glm::vec3 base_color = material.base_color;
    float metallic = material.metallic, roughness = material.roughness;
    bool edited = ImGui::ColorEdit3("base colour", &base_color.x);
    edited |= ImGui::SliderFloat("metallic", &metallic, 0.0f, 1.0f);
    edited |= ImGui::SliderFloat("roughness", &roughness, kPanelMinimumRoughness, 1.0f);
    if (edited) {
      material = with_metallic_roughness(material, glm::clamp(base_color, 0.0f, 1.0f), std::clamp(metallic, 0.0f, 1.0f),
                                         std::clamp(roughness, 0.0f, 1.0f));
      changed = true;
    }
    ImGui::PopID();
  }
  return changed;
}

}  // namespace

DemoPanelActions draw_demo_panel(DemoSettings& settings, Scene& scene, const DemoReadout& readout) {
  DemoPanelActions actions;
  ImGui::SetNextWindowPos(ImVec2(4.0f, 4.0f), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(250.0f, 0.0f), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.75f);
  if (!ImGui::Begin("shclip-demo (H hides)")) {
    ImGui::End();
    return actions;
  }
  ImGui::PushItemWidth(-80.0f);
  actions.settings_changed |= method_combo(settings.method);
  ImGui::BeginDisabled(!shading_method_uses_order(settings.method));
  actions.settings_changed |= ImGui::SliderInt("SH order", &settings.order, kMinimumShOrder, kMaximumShOrder);
  ImGui::EndDisabled();
  actions.settings_changed |= ImGui::SliderFloat("exposure", &settings.exposure_stops, -8.0f, 8.0f, "%.1f stops");
  timing_section(readout);
  ImGui::Separator();
  reference_section(readout, actions);
  if (ImGui::CollapsingHeader("Camera")) {
    ImGui::Text("yaw %.1f, pitch %.1f deg, zoom %.2f", readout.yaw_degrees, readout.pitch_degrees, readout.zoom);
    if (ImGui::Button("Reset to the scene's camera (R)")) actions.reset_camera = true;
  }
  if (ImGui::CollapsingHeader("Lights (radiance)")) actions.lights_changed = lights_section(scene);
  if (ImGui::CollapsingHeader("Materials")) actions.materials_changed = materials_section(scene);
  if (ImGui::CollapsingHeader("Device")) {
    ImGui::TextWrapped("%s", readout.device.c_str());
    ImGui::Text("%d x %d", readout.width, readout.height);
  }
  ImGui::PopItemWidth();
  ImGui::End();
  return actions;
}

}  // namespace shclip::host
