#include "scene_features.h"

#include <string>

#include <gtest/gtest.h>

#include "feature_test_scenes.h"
#include "gltf_scene_loader.h"

namespace shclip::host {
namespace {

using namespace shclip::host::testing;

const std::string kScenes = SHCLIP_SCENES_DIRECTORY;

std::string features_of(const std::string& name) {
  return scene_feature_lines(derive_scene_features(load_gltf_scene(kScenes + "/" + name).scene));
}

TEST(SceneFeatures, NamesRoundTripInTheDocumentedOrder) {
  std::string all;
  for (SceneFeature feature : kAllSceneFeatures) {
    EXPECT_EQ(parse_scene_feature(scene_feature_name(feature)), feature);
    all += std::string(scene_feature_name(feature)) + " ";
  }
  EXPECT_EQ(all, "polygon-lights emitters portals medium shadows diffuse glossy ");
  EXPECT_FALSE(parse_scene_feature("fog").has_value());
  EXPECT_EQ(scene_feature_lines(SceneFeatureSet{}), "");
  EXPECT_EQ(scene_feature_lines(SceneFeatureSet{SceneFeature::glossy, SceneFeature::medium}), "medium\nglossy\n");
}

// The expected feature set of every asset scene (assets/scenes, host/scene/README.md).
TEST(SceneFeatures, AssetScenes) {
  // Five spheres over a floor under one light: they shadow the floor.
  EXPECT_EQ(features_of("room_spheres.gltf"), "polygon-lights\nshadows\ndiffuse\nglossy\n");
  EXPECT_EQ(features_of("polygon_lights.gltf"), "polygon-lights\nshadows\ndiffuse\nglossy\n");
  // One metallic plane (no Lambert albedo), nothing above it but the light.
  EXPECT_EQ(features_of("glossy_plane.gltf"), "polygon-lights\nglossy\n");
  EXPECT_EQ(features_of("diffuse_quad.gltf"), "polygon-lights\ndiffuse\n");
  // diffuse_quad in Henyey-Greenstein fog (SHCLIP_medium).
  EXPECT_EQ(features_of("fog_quad.gltf"), "polygon-lights\nmedium\ndiffuse\n");
  // diffuse_quad's floor under a skylight portal onto the sky (SHCLIP_portal), no light.
  EXPECT_EQ(features_of("portal_window.gltf"), "portals\ndiffuse\n");
  // diffuse_quad's light with a band-limited emission profile (SHCLIP_polygon_light.emission).
  EXPECT_EQ(features_of("emitter_panel.gltf"), "emitters\ndiffuse\n");
  // diffuse_quad with a board between the light and the floor.
  EXPECT_EQ(features_of("shadow_board.gltf"), "polygon-lights\nshadows\ndiffuse\n");
  // The effects combined: a quad light and a skylight portal over a matte floor in fog, a sphere
  // (roughness 0.5) under the skylight that shadows the floor.
  EXPECT_EQ(features_of("portal_fog_room.gltf"), "polygon-lights\nportals\nmedium\nshadows\ndiffuse\nglossy\n");
}

TEST(SceneFeatures, EffectsMarkedInTheScene) {
  Scene scene = empty_test_scene();
  add_horizontal_square(scene, 0.0f, 4.0f, true);
  EXPECT_EQ(scene_feature_lines(derive_scene_features(scene)), "diffuse\n");  // no light at all
  add_ceiling_light(scene, 2.0);
  scene.lights.back().emission_profile = {1.0, 0.5};
  EXPECT_EQ(scene_feature_lines(derive_scene_features(scene)), "emitters\ndiffuse\n");
  add_ceiling_light(scene, 2.5);
  scene.portals.push_back(PolygonPortal{"window", scene.lights[0].vertices, scene.lights[0].front_normal, "sky.exr"});
  scene.medium = make_homogeneous_medium(0.1, glm::dvec3(0.5), PhaseFunctionKind::isotropic, 0.0);
  EXPECT_EQ(scene_feature_lines(derive_scene_features(scene)), "polygon-lights\nemitters\nportals\nmedium\ndiffuse\n");
}

TEST(SceneFeatures, MaterialsCountOnlyWhenDrawn) {
  Scene scene = empty_test_scene();
  scene.materials.push_back(make_metallic_roughness_material("chrome", glm::vec3(0.9f), 1.0f, 0.2f, false));
  add_horizontal_square(scene, 0.0f, 4.0f, true);  // matte (material 0)
  EXPECT_EQ(scene_feature_lines(derive_scene_features(scene)), "diffuse\n");
  for (TriangleMesh& mesh : scene.meshes) mesh.material_index = 1;
  EXPECT_EQ(scene_feature_lines(derive_scene_features(scene)), "glossy\n");
}

}  // namespace
}  // namespace shclip::host
