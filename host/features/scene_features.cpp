#include "scene_features.h"

#include <algorithm>

#include "occluder_shadowing.h"

namespace shclip::host {

const char* scene_feature_name(SceneFeature feature) {
  switch (feature) {
    case SceneFeature::polygon_lights: return "polygon-lights";
    case SceneFeature::emitters: return "emitters";
    case SceneFeature::portals: return "portals";
    case SceneFeature::medium: return "medium";
    case SceneFeature::shadows: return "shadows";
    case SceneFeature::diffuse: return "diffuse";
    case SceneFeature::glossy: return "glossy";
  }
  return "?";
}

std::optional<SceneFeature> parse_scene_feature(const std::string& name) {
  for (SceneFeature feature : kAllSceneFeatures)
    if (name == scene_feature_name(feature)) return feature;
  return std::nullopt;
}

SceneFeatureSet::SceneFeatureSet(std::initializer_list<SceneFeature> features) {
  for (SceneFeature feature : features) add(feature);
}

std::vector<SceneFeature> SceneFeatureSet::present() const {
  std::vector<SceneFeature> result;
  for (SceneFeature feature : kAllSceneFeatures)
    if (has(feature)) result.push_back(feature);
  return result;
}

std::string scene_feature_lines(const SceneFeatureSet& features) {
  std::string text;
  for (SceneFeature feature : features.present()) text += std::string(scene_feature_name(feature)) + "\n";
  return text;
}

SceneFeatureSet derive_scene_features(const Scene& scene) {
  SceneFeatureSet features;
  for (const PolygonLight& light : scene.lights)
    features.add(light.emission_profile.empty() ? SceneFeature::polygon_lights : SceneFeature::emitters);
  if (!scene.portals.empty()) features.add(SceneFeature::portals);
  if (scene.medium) features.add(SceneFeature::medium);
  for (const TriangleMesh& mesh : scene.meshes) {
    if (mesh.triangles.empty()) continue;
    const Material& material = scene.materials.at(static_cast<std::size_t>(mesh.material_index));
    const glm::vec3& albedo = material.diffuse_color;
    if (albedo.x > 0.0f || albedo.y > 0.0f || albedo.z > 0.0f) features.add(SceneFeature::diffuse);
    if (material.roughness < 1.0f) features.add(SceneFeature::glossy);
  }
  if (scene_has_possible_shadows(scene)) features.add(SceneFeature::shadows);
  return features;
}

}  // namespace shclip::host
