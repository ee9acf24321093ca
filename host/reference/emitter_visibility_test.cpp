// Tests of which light a camera ray sees: sidedness, concave polygons, depth and edge-on lights.
#include "emitter_visibility.h"

#include <limits>
#include <vector>

#include <gtest/gtest.h>

namespace shclip::host {
namespace {

using glm::dvec3;

constexpr double kNoSurface = std::numeric_limits<double>::infinity();

// An L-shaped light in the plane z = depth (the 1.2 x 1.2 square without its upper-right
// 0.8 x 0.8 corner), counter-clockwise seen from +z, so its front faces +z.
PolygonLight l_shaped_light(double depth, bool two_sided) {
  return make_polygon_light("l",
                            {{0, 0, depth}, {1.2, 0, depth}, {1.2, 0.4, depth}, {0.4, 0.4, depth}, {0.4, 1.2, depth},
                             {0, 1.2, depth}},
                            dvec3(1.0, 2.0, 3.0), two_sided);
}

Ray ray_from(const dvec3& origin, const dvec3& direction) {
  Ray ray;
  ray.origin = origin;
  ray.direction = direction;
  ray.t_min = 0.01;
  return ray;
}

TEST(EmitterVisibility, SeesTheFrontOfAOneSidedLightAndNotItsBack) {
  const std::vector<PolygonLight> lights = {l_shaped_light(0.0, false)};
  const auto front = nearest_visible_emitter(lights, ray_from({0.2, 0.2, 5.0}, {0, 0, -1}), kNoSurface);
  ASSERT_TRUE(front.has_value());
  EXPECT_EQ(front->light_index, 0);
  EXPECT_DOUBLE_EQ(front->t, 5.0);
  EXPECT_FALSE(nearest_visible_emitter(lights, ray_from({0.2, 0.2, -5.0}, {0, 0, 1}), kNoSurface).has_value());
  const std::vector<PolygonLight> two_sided = {l_shaped_light(0.0, true)};
  EXPECT_TRUE(nearest_visible_emitter(two_sided, ray_from({0.2, 0.2, -5.0}, {0, 0, 1}), kNoSurface).has_value());
}

TEST(EmitterVisibility, FollowsTheOutlineOfAConcaveLight) {
  const std::vector<PolygonLight> lights = {l_shaped_light(0.0, false)};
  const auto sees = [&](double x, double y) {
    return nearest_visible_emitter(lights, ray_from({x, y, 3.0}, {0, 0, -1}), kNoSurface).has_value();
  };
  EXPECT_TRUE(sees(1.0, 0.2));   // the lower bar
  EXPECT_TRUE(sees(0.2, 1.0));   // the left bar
  EXPECT_FALSE(sees(0.8, 0.8));  // the missing corner
  EXPECT_FALSE(sees(1.3, 0.2));  // outside
  EXPECT_FALSE(sees(0.2, -0.1));
}

TEST(EmitterVisibility, ASurfaceInFrontHidesTheLightAndTheNearestLightWins) {
  const std::vector<PolygonLight> lights = {l_shaped_light(0.0, false), l_shaped_light(1.0, false)};
  const Ray ray = ray_from({0.2, 0.2, 5.0}, {0, 0, -1});
  const auto nearest = nearest_visible_emitter(lights, ray, kNoSurface);
  ASSERT_TRUE(nearest.has_value());
  EXPECT_EQ(nearest->light_index, 1);
  EXPECT_DOUBLE_EQ(nearest->t, 4.0);
  EXPECT_EQ(nearest_visible_emitter(lights, ray, 4.5)->light_index, 1);
  EXPECT_FALSE(nearest_visible_emitter(lights, ray, 3.5).has_value());
  // Behind the ray's start, or before its near plane, nothing is seen.
  Ray late = ray;
  late.t_min = 4.5;
  EXPECT_EQ(nearest_visible_emitter(lights, late, kNoSurface)->light_index, 0);
  late.t_max = 4.9;
  EXPECT_FALSE(nearest_visible_emitter(lights, late, kNoSurface).has_value());
}

TEST(EmitterVisibility, ALightSeenEdgeOnIsMissed) {
  const std::vector<PolygonLight> lights = {l_shaped_light(0.0, true)};
  EXPECT_FALSE(nearest_visible_emitter(lights, ray_from({-1.0, 0.2, 0.0}, {1, 0, 0}), kNoSurface).has_value());
}

}  // namespace
}  // namespace shclip::host
