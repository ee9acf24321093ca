#include "render_plan.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gltf_scene_loader.h"

namespace shclip::host {
namespace {

const std::string kScenes = SHCLIP_SCENES_DIRECTORY;

std::vector<std::string> pass_names(const RenderPlan& plan) {
  std::vector<std::string> names;
  for (RenderPass pass : plan.passes) names.emplace_back(render_pass_name(pass));
  return names;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(RenderPlan, TheDiffuseQuadSceneGetsOnlyTheGbufferAndLightingPassesAndThePolygonLightDefine) {
  const RenderPlan plan = make_render_plan(derive_scene_features(load_gltf_scene(kScenes + "/diffuse_quad.gltf").scene));
  EXPECT_EQ(pass_names(plan), (std::vector<std::string>{"gbuffer", "lighting"}));
  EXPECT_EQ(plan.shader_defines, (std::vector<std::string>{"SHCLIP_FEATURE_POLYGON_LIGHTS"}));
  EXPECT_EQ(plan.shader_define_block(), "#define SHCLIP_FEATURE_POLYGON_LIGHTS\n");
  EXPECT_FALSE(plan.has_pass(RenderPass::environment_projection));
  EXPECT_FALSE(plan.has_pass(RenderPass::ray_march));
  EXPECT_FALSE(plan.has_pass(RenderPass::visibility));
}

TEST(RenderPlan, EachEffectAddsItsDefineAndPass) {
  SceneFeatureSet features;
  for (SceneFeature feature : kAllSceneFeatures) features.add(feature);
  const RenderPlan plan = make_render_plan(features);
  EXPECT_EQ(pass_names(plan),
            (std::vector<std::string>{"gbuffer", "environment-projection", "lighting", "visibility", "ray-march"}));
  EXPECT_EQ(plan.shader_defines,
            (std::vector<std::string>{"SHCLIP_FEATURE_POLYGON_LIGHTS", "SHCLIP_FEATURE_EMITTERS", "SHCLIP_FEATURE_PORTALS",
                                      "SHCLIP_FEATURE_MEDIUM", "SHCLIP_FEATURE_SHADOWS"}));
  EXPECT_EQ(pass_names(make_render_plan(SceneFeatureSet{SceneFeature::medium})),
            (std::vector<std::string>{"gbuffer", "lighting", "ray-march"}));
  EXPECT_EQ(pass_names(make_render_plan(SceneFeatureSet{SceneFeature::shadows})),
            (std::vector<std::string>{"gbuffer", "lighting", "visibility"}));
  EXPECT_EQ(pass_names(make_render_plan(SceneFeatureSet{SceneFeature::portals})),
            (std::vector<std::string>{"gbuffer", "environment-projection", "lighting"}));
  EXPECT_TRUE(make_render_plan(SceneFeatureSet{SceneFeature::diffuse, SceneFeature::glossy}).shader_defines.empty());
}

TEST(RenderPlan, TheDeferredRenderersRejectEffectsTheyCannotDrawYet) {
  for (SceneFeature feature : {SceneFeature::emitters, SceneFeature::portals, SceneFeature::medium}) {
    try {
      make_deferred_renderer_plan(SceneFeatureSet{SceneFeature::polygon_lights, feature}, "the test renderer");
      ADD_FAILURE() << scene_feature_name(feature) << " accepted";
    } catch (const NotImplementedYet& error) {
      const std::string message = error.what();
      EXPECT_TRUE(contains(message, scene_feature_name(feature))) << message;
      EXPECT_TRUE(contains(message, "not implemented yet in the test renderer")) << message;
    }
  }
}

TEST(RenderPlan, TheReferenceDrawsEmittersMediaAndPortals) {
  const RenderPlan plan = make_renderer_plan(SceneFeatureSet{SceneFeature::emitters, SceneFeature::diffuse},
                                             reference_renderer_features(), "the reference");
  EXPECT_EQ(plan.shader_defines, (std::vector<std::string>{"SHCLIP_FEATURE_EMITTERS"}));
  const RenderPlan medium = make_renderer_plan(SceneFeatureSet{SceneFeature::polygon_lights, SceneFeature::medium},
                                               reference_renderer_features(), "the reference");
  EXPECT_TRUE(medium.has_pass(RenderPass::ray_march));
  const RenderPlan portals = make_renderer_plan(SceneFeatureSet{SceneFeature::emitters, SceneFeature::portals},
                                                reference_renderer_features(), "the reference");
  EXPECT_TRUE(portals.has_pass(RenderPass::environment_projection));
  EXPECT_THROW(make_deferred_renderer_plan(SceneFeatureSet{SceneFeature::polygon_lights, SceneFeature::portals}, "the test"),
               NotImplementedYet);
  EXPECT_FALSE(deferred_renderer_features().has(SceneFeature::emitters));
}

TEST(RenderPlan, TheDeferredRenderersDrawShadowingScenesUnshadowed) {
  const SceneFeatureSet features{SceneFeature::polygon_lights, SceneFeature::shadows, SceneFeature::glossy};
  const RenderPlan plan = make_deferred_renderer_plan(features, "the test renderer");
  EXPECT_FALSE(plan.features.has(SceneFeature::shadows));
  EXPECT_TRUE(plan.features.has(SceneFeature::glossy));
  EXPECT_EQ(pass_names(plan), (std::vector<std::string>{"gbuffer", "lighting"}));
  EXPECT_EQ(plan.shader_defines, (std::vector<std::string>{"SHCLIP_FEATURE_POLYGON_LIGHTS"}));
}

}  // namespace
}  // namespace shclip::host
