#include "render_plan.h"

#include <algorithm>

namespace shclip::host {

const char* render_pass_name(RenderPass pass) {
  switch (pass) {
    case RenderPass::gbuffer: return "gbuffer";
    case RenderPass::environment_projection: return "environment-projection";
    case RenderPass::lighting: return "lighting";
    case RenderPass::ray_march: return "ray-march";
    case RenderPass::visibility: return "visibility";
  }
  return "?";
}

const char* scene_feature_define(SceneFeature feature) {
  switch (feature) {
    case SceneFeature::polygon_lights: return "SHCLIP_FEATURE_POLYGON_LIGHTS";
    case SceneFeature::emitters: return "SHCLIP_FEATURE_EMITTERS";
    case SceneFeature::portals: return "SHCLIP_FEATURE_PORTALS";
    case SceneFeature::medium: return "SHCLIP_FEATURE_MEDIUM";
    case SceneFeature::shadows: return "SHCLIP_FEATURE_SHADOWS";
    case SceneFeature::diffuse:
    case SceneFeature::glossy: return "";
  }
  return "";
}

bool RenderPlan::has_pass(RenderPass pass) const {
  return std::find(passes.begin(), passes.end(), pass) != passes.end();
}

std::string RenderPlan::shader_define_block() const {
  std::string text;
  for (const std::string& name : shader_defines) text += "#define " + name + "\n";
  return text;
}

RenderPlan make_render_plan(const SceneFeatureSet& features) {
  RenderPlan plan;
  plan.features = features;
  plan.passes.push_back(RenderPass::gbuffer);
  if (features.has(SceneFeature::portals)) plan.passes.push_back(RenderPass::environment_projection);
  plan.passes.push_back(RenderPass::lighting);
  if (features.has(SceneFeature::shadows)) plan.passes.push_back(RenderPass::visibility);
  if (features.has(SceneFeature::medium)) plan.passes.push_back(RenderPass::ray_march);
  for (SceneFeature feature : features.present())
    if (const std::string define = scene_feature_define(feature); !define.empty()) plan.shader_defines.push_back(define);
  return plan;
}

SceneFeatureSet deferred_renderer_features() {
  return {SceneFeature::polygon_lights, SceneFeature::diffuse, SceneFeature::glossy};
}

SceneFeatureSet reference_renderer_features() {
  SceneFeatureSet features = deferred_renderer_features();
  features.add(SceneFeature::emitters);
  features.add(SceneFeature::medium);
  features.add(SceneFeature::portals);  // host/reference/portal_integral.h
  return features;
}

RenderPlan make_renderer_plan(const SceneFeatureSet& features, const SceneFeatureSet& drawn,
                              const std::string& renderer) {
  SceneFeatureSet planned = features;
  std::string missing;
  for (SceneFeature feature : features.present()) {
    if (drawn.has(feature)) continue;
    planned.remove(feature);
    if (feature == SceneFeature::shadows) continue;  // unshadowed by definition (see render_plan.h)
    missing += std::string(missing.empty() ? "" : ", ") + scene_feature_name(feature);
  }
  if (!missing.empty()) {
    std::string draws;
    for (SceneFeature feature : drawn.present()) draws += std::string(draws.empty() ? "" : ", ") + scene_feature_name(feature);
    throw NotImplementedYet("the scene calls for " + missing + ": not implemented yet in " + renderer + " (it draws " +
                            draws + ", unshadowed)");
  }
  return make_render_plan(planned);
}

RenderPlan make_deferred_renderer_plan(const SceneFeatureSet& features, const std::string& renderer) {
  return make_renderer_plan(features, deferred_renderer_features(), renderer);
}

}  // namespace shclip::host
