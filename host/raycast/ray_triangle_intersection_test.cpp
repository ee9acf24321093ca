#include "ray_triangle_intersection.h"

#include <gtest/gtest.h>

namespace shclip::host {
namespace {

using glm::dvec3;

// Counter-clockwise seen from +z.
const dvec3 kV0(0, 0, 0), kV1(1, 0, 0), kV2(0, 1, 0);

Ray ray_from(dvec3 origin, dvec3 direction) {
  Ray ray;
  ray.origin = origin;
  ray.direction = direction;
  return ray;
}

TEST(RayTriangleIntersection, HitsInsideWithTheRightParameters) {
  const auto hit = intersect_ray_triangle(ray_from({0.25, 0.5, 2}, {0, 0, -1}), kV0, kV1, kV2, false);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->t, 2.0);
  EXPECT_DOUBLE_EQ(hit->u, 0.25);  // weight of v1
  EXPECT_DOUBLE_EQ(hit->v, 0.5);   // weight of v2
  EXPECT_TRUE(hit->front_face);    // the ray comes from +z, the counter-clockwise side
}

TEST(RayTriangleIntersection, MissesOutsideAndCountsEdgesAsInside) {
  EXPECT_FALSE(intersect_ray_triangle(ray_from({0.6, 0.6, 1}, {0, 0, -1}), kV0, kV1, kV2, false));
  EXPECT_FALSE(intersect_ray_triangle(ray_from({-0.01, 0.5, 1}, {0, 0, -1}), kV0, kV1, kV2, false));
  EXPECT_TRUE(intersect_ray_triangle(ray_from({0.5, 0.5, 1}, {0, 0, -1}), kV0, kV1, kV2, false));  // on the hypotenuse
  EXPECT_TRUE(intersect_ray_triangle(ray_from({0, 0, 1}, {0, 0, -1}), kV0, kV1, kV2, false));      // on a vertex
  EXPECT_FALSE(intersect_ray_triangle(ray_from({0.2, 0.2, 1}, {1, 0, 0}), kV0, kV1, kV2, false));  // parallel
}

TEST(RayTriangleIntersection, BackFacesAreCulledOnlyWhenAsked) {
  const Ray from_below = ray_from({0.2, 0.2, -1}, {0, 0, 1});
  const auto hit = intersect_ray_triangle(from_below, kV0, kV1, kV2, false);
  ASSERT_TRUE(hit);
  EXPECT_FALSE(hit->front_face);
  EXPECT_FALSE(intersect_ray_triangle(from_below, kV0, kV1, kV2, true));
  EXPECT_TRUE(intersect_ray_triangle(ray_from({0.2, 0.2, 1}, {0, 0, -1}), kV0, kV1, kV2, true));
}

TEST(RayTriangleIntersection, RespectsTheParameterRange) {
  Ray ray = ray_from({0.2, 0.2, 2}, {0, 0, -2});  // t = 1 at the triangle
  ray.t_max = 1.0;
  EXPECT_TRUE(intersect_ray_triangle(ray, kV0, kV1, kV2, false));  // t_max is inclusive
  ray.t_max = 0.999;
  EXPECT_FALSE(intersect_ray_triangle(ray, kV0, kV1, kV2, false));
  ray.t_max = 2.0;
  ray.t_min = 1.0;
  EXPECT_FALSE(intersect_ray_triangle(ray, kV0, kV1, kV2, false));  // t_min is exclusive
  EXPECT_FALSE(intersect_ray_triangle(ray_from({0.2, 0.2, -2}, {0, 0, -1}), kV0, kV1, kV2, false));  // behind
}

}  // namespace
}  // namespace shclip::host
