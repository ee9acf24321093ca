// The feature set of a scene: which effects it calls for, so that a renderer compiles and runs
// only those (issue 7; host/features/README.md). The names, in the order `shclip-render
// --features` prints them:
//   polygon-lights  a polygon light with uniform (diffuse) emission
//   emitters        a polygon light with a band-limited emission profile (scene_effects.h)
//   portals         a portal polygon onto an environment map
//   medium          a homogeneous participating medium
//   shadows         some triangle can shadow a lit receiver (occluder_shadowing.h, conservative)
//   diffuse         a drawn material with a non-zero Lambert albedo
//   glossy          a drawn material whose GGX lobe is narrower than the widest (roughness < 1)
// Materials count only when a mesh uses them.
#pragma once

#include <array>
#include <bitset>
#include <optional>
#include <string>
#include <vector>

#include "scene.h"

namespace shclip::host {

enum class SceneFeature { polygon_lights, emitters, portals, medium, shadows, diffuse, glossy };

inline constexpr std::array<SceneFeature, 7> kAllSceneFeatures = {
    SceneFeature::polygon_lights, SceneFeature::emitters, SceneFeature::portals, SceneFeature::medium,
    SceneFeature::shadows,        SceneFeature::diffuse,  SceneFeature::glossy};

// "polygon-lights", "emitters", "portals", "medium", "shadows", "diffuse", "glossy".
const char* scene_feature_name(SceneFeature feature);
std::optional<SceneFeature> parse_scene_feature(const std::string& name);

class SceneFeatureSet {
 public:
  SceneFeatureSet() = default;
  SceneFeatureSet(std::initializer_list<SceneFeature> features);
  bool has(SceneFeature feature) const { return bits_.test(static_cast<std::size_t>(feature)); }
  void add(SceneFeature feature) { bits_.set(static_cast<std::size_t>(feature)); }
  void remove(SceneFeature feature) { bits_.reset(static_cast<std::size_t>(feature)); }
  // The present features in kAllSceneFeatures order.
  std::vector<SceneFeature> present() const;
  bool operator==(const SceneFeatureSet&) const = default;

 private:
  std::bitset<kAllSceneFeatures.size()> bits_;
};

// The names of the present features, one per line ("" when none).
std::string scene_feature_lines(const SceneFeatureSet& features);

SceneFeatureSet derive_scene_features(const Scene& scene);

}  // namespace shclip::host
