// From a scene's feature set (scene_features.h) to what a renderer compiles and runs: the
// lighting shader's feature #defines and the pass list (host/features/README.md).
//
//   feature         #define (lighting shader)        pass
//   polygon-lights  SHCLIP_FEATURE_POLYGON_LIGHTS     (lighting)
//   emitters        SHCLIP_FEATURE_EMITTERS           (lighting)
//   portals         SHCLIP_FEATURE_PORTALS            environment-projection (before lighting)
//   medium          SHCLIP_FEATURE_MEDIUM             ray-march (after lighting)
//   shadows         SHCLIP_FEATURE_SHADOWS            visibility (after lighting)
//   diffuse, glossy (none: every variant shades the shared Lambert + GGX BRDF)
// gbuffer and lighting are always there; a pass is listed only when its feature is present.
//
// The deferred renderers (OpenGL, Vulkan) draw polygon-lights, diffuse and glossy today, the CPU
// reference and OpenGL's sh methods emitters, medium and portals too. make_renderer_plan rejects a scene that marks an effect the renderer
// cannot draw yet with NotImplementedYet, and drops `shadows` from the plan it returns: those
// renderers are unshadowed by definition (host/render/README.md), which shclip-render says in a
// warning for such a scene.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "scene_features.h"
#include "shclip/errors.h"

namespace shclip::host {

enum class RenderPass { gbuffer, environment_projection, lighting, ray_march, visibility };

// "gbuffer", "environment-projection", "lighting", "ray-march", "visibility".
const char* render_pass_name(RenderPass pass);

// A scene effect a renderer cannot draw yet (an InvalidInput: the scene is the problem).
class NotImplementedYet : public InvalidInput {
 public:
  using InvalidInput::InvalidInput;
};

struct RenderPlan {
  SceneFeatureSet features;                  // the features the plan draws
  std::vector<RenderPass> passes;            // in execution order
  std::vector<std::string> shader_defines;   // macro names, in kAllSceneFeatures order
  bool has_pass(RenderPass pass) const;
  // "#define NAME\n" per define: the text inserted after the lighting shader's #version line.
  std::string shader_define_block() const;
};

// The feature's #define, or "" for a feature without one (diffuse, glossy).
const char* scene_feature_define(SceneFeature feature);

RenderPlan make_render_plan(const SceneFeatureSet& features);

// The features the deferred renderers draw today (polygon-lights, diffuse, glossy) and those of
// the CPU reference (the same and emitters, medium, portals, portals in a medium too).
SceneFeatureSet deferred_renderer_features();
SceneFeatureSet reference_renderer_features();

// The plan of a renderer that draws `drawn` for the scene's features (see above): throws
// NotImplementedYet naming every marked effect outside `drawn` (shadows excepted: dropped);
// `renderer` names the renderer in the message, e.g. "the OpenGL deferred renderer".
RenderPlan make_renderer_plan(const SceneFeatureSet& features, const SceneFeatureSet& drawn,
                              const std::string& renderer);
// make_renderer_plan with deferred_renderer_features().
RenderPlan make_deferred_renderer_plan(const SceneFeatureSet& features, const std::string& renderer);

}  // namespace shclip::host
