// Ray-triangle intersection, Moller & Trumbore 1997 ("Fast, Minimum Storage Ray/Triangle
// Intersection"), in double. A hit is t in (ray.t_min, ray.t_max] with barycentrics u, v >= 0,
// u + v <= 1 (edges and vertices included); the point is (1 - u - v) v0 + u v1 + v v2.
// front_face: the ray meets the side from which v0, v1, v2 run counter-clockwise.
// Not watertight: a ray through a shared edge may, in rare rounding cases, hit both triangles
// (the BVH then keeps the lower triangle index) or neither.
#pragma once

#include <optional>

#include <glm/vec3.hpp>

#include "ray.h"

namespace shclip::host {

struct TriangleHit {
  double t = 0.0;
  double u = 0.0;
  double v = 0.0;
  bool front_face = true;
};

// cull_back_face: ignore hits on the back side (what a rasteriser with back-face culling does).
std::optional<TriangleHit> intersect_ray_triangle(const Ray& ray, const glm::dvec3& v0, const glm::dvec3& v1,
                                                  const glm::dvec3& v2, bool cull_back_face);

}  // namespace shclip::host
