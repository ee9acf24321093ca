#include "ray_triangle_intersection.h"

#include <glm/geometric.hpp>

namespace shclip::host {

std::optional<TriangleHit> intersect_ray_triangle(const Ray& ray, const glm::dvec3& v0, const glm::dvec3& v1,
                                                  const glm::dvec3& v2, bool cull_back_face) {
  // Cramer's rule on o + t d = v0 + u e1 + v e2 (Moller & Trumbore 1997, Sec. 2).
  const glm::dvec3 edge1 = v1 - v0;
  const glm::dvec3 edge2 = v2 - v0;
  const glm::dvec3 p = glm::cross(ray.direction, edge2);
  // determinant = e1 . (d x e2) = -d . (e1 x e2): positive when d meets the counter-clockwise side.
  const double determinant = glm::dot(edge1, p);
  if (determinant == 0.0) return std::nullopt;  // parallel to the plane (or a degenerate triangle)
  const bool front_face = determinant > 0.0;
  if (cull_back_face && !front_face) return std::nullopt;
  const double inverse_determinant = 1.0 / determinant;
  const glm::dvec3 s = ray.origin - v0;
  const double u = glm::dot(s, p) * inverse_determinant;
  if (!(u >= 0.0 && u <= 1.0)) return std::nullopt;
  const glm::dvec3 q = glm::cross(s, edge1);
  const double v = glm::dot(ray.direction, q) * inverse_determinant;
  if (!(v >= 0.0 && u + v <= 1.0)) return std::nullopt;
  const double t = glm::dot(edge2, q) * inverse_determinant;
  if (!(t > ray.t_min && t <= ray.t_max)) return std::nullopt;
  return TriangleHit{t, u, v, front_face};
}

}  // namespace shclip::host
