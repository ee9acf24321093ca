#include "occluder_shadowing.h"

#include <gtest/gtest.h>

#include "feature_test_scenes.h"

namespace shclip::host {
namespace {

using namespace shclip::host::testing;

TEST(OccluderShadowing, AFloorUnderALightHasNoShadow) {
  Scene scene = empty_test_scene();
  add_horizontal_square(scene, 0.0f, 4.0f, true);
  add_ceiling_light(scene, 2.0);
  EXPECT_FALSE(scene_has_possible_shadows(scene));
}

TEST(OccluderShadowing, ABoardBetweenLightAndFloorShadowsIt) {
  Scene scene = empty_test_scene();
  add_horizontal_square(scene, 0.0f, 4.0f, true);
  add_horizontal_square(scene, 1.0f, 0.3f, false);
  add_ceiling_light(scene, 2.0);
  EXPECT_TRUE(scene_has_possible_shadows(scene));
}

TEST(OccluderShadowing, NoLightNoShadow) {
  Scene scene = empty_test_scene();
  add_horizontal_square(scene, 0.0f, 4.0f, true);
  add_horizontal_square(scene, 1.0f, 0.3f, false);
  EXPECT_FALSE(scene_has_possible_shadows(scene));
}

TEST(OccluderShadowing, GeometryAboveTheLightOrBelowTheFloorCastsNothing) {
  Scene above = empty_test_scene();
  add_horizontal_square(above, 0.0f, 4.0f, true);
  add_horizontal_square(above, 3.0f, 4.0f, false);  // a ceiling behind the one-sided light
  add_ceiling_light(above, 2.0);
  // The ceiling faces down at the light's back: the light does not reach it, and it cannot
  // block light travelling from the light's front to the floor.
  EXPECT_FALSE(scene_has_possible_shadows(above));

  Scene below = empty_test_scene();
  add_horizontal_square(below, 0.0f, 4.0f, true);
  add_horizontal_square(below, -1.0f, 0.5f, false);  // under the single-sided floor
  add_ceiling_light(below, 2.0);
  EXPECT_FALSE(scene_has_possible_shadows(below));
}

TEST(OccluderShadowing, AnOccluderFarOutsideTheLightToReceiverHullCastsNothing) {
  Scene scene = empty_test_scene();
  add_horizontal_square(scene, 0.0f, 1.0f, true);  // a 2 m floor under the 1 m light
  // A small upright triangle 10 m away, between the light's and floor's planes.
  add_triangle(scene, {10.0f, 0.5f, 0.0f}, {10.5f, 0.5f, 0.0f}, {10.0f, 1.0f, 0.0f});
  add_ceiling_light(scene, 2.0);
  EXPECT_FALSE(scene_has_possible_shadows(scene));
}

TEST(OccluderShadowing, ALongTriangleCrossingTheHullWithNoVertexInsideIsFound) {
  // The occluder's vertices lie above the light's plane or below the floor's, but its middle
  // crosses the slab between them right under the light: it does shadow the floor.
  Scene scene = empty_test_scene();
  add_horizontal_square(scene, 0.0f, 4.0f, true);
  add_triangle(scene, {-3.0f, 3.0f, 0.0f}, {3.0f, -1.0f, 0.0f}, {3.0f, -1.0f, 0.1f});
  add_ceiling_light(scene, 2.0);
  EXPECT_TRUE(scene_has_possible_shadows(scene));
}

TEST(OccluderShadowing, AConvexBoxAloneHasNoShadowButAFloorUnderItHas) {
  // A closed octahedron (convex, outward faces) under the light: no face is in front of another.
  Scene scene = empty_test_scene();
  const glm::vec3 top(0, 1.5f, 0), bottom(0, 0.5f, 0);
  const glm::vec3 ring[4] = {{0.5f, 1, 0}, {0, 1, -0.5f}, {-0.5f, 1, 0}, {0, 1, 0.5f}};
  for (int i = 0; i < 4; ++i) {
    add_triangle(scene, ring[i], ring[(i + 1) % 4], top);
    add_triangle(scene, ring[(i + 1) % 4], ring[i], bottom);
  }
  add_ceiling_light(scene, 2.0);
  EXPECT_FALSE(scene_has_possible_shadows(scene));
  add_horizontal_square(scene, 0.0f, 4.0f, true);
  EXPECT_TRUE(scene_has_possible_shadows(scene));
}

TEST(OccluderShadowing, ADoubleSidedReceiverIsLitFromBehind) {
  // A floor facing down (its front away from the light) shadowed by a board: only a double-sided
  // material lets the light reach its back.
  Scene scene = empty_test_scene();
  add_horizontal_square(scene, 0.0f, 4.0f, false);
  add_horizontal_square(scene, 1.0f, 0.3f, true);  // facing up: the board's back faces the floor
  add_ceiling_light(scene, 2.0);
  // The board's front is lit; the floor's front faces away and nothing lies in front of the board.
  EXPECT_FALSE(scene_has_possible_shadows(scene));
  scene.materials[0].double_sided = true;
  EXPECT_TRUE(scene_has_possible_shadows(scene));
}

}  // namespace
}  // namespace shclip::host
