// Closed forms and fixtures the reference's tests share (test-only, header-only).
#pragma once

#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "material.h"
#include "polygon_light.h"

namespace shclip::host::testing {

// The reference's stated accuracy (README.md): its error is at most kStatedRelativeAccuracy of the
// value's largest channel, and its own error estimates at most kLargestRelativeErrorEstimate of it
// (they overstate the error of most pixels by orders of magnitude).
inline constexpr double kStatedRelativeAccuracy = 1e-6;
inline constexpr double kLargestRelativeErrorEstimate = 1e-5;

// The planar polygon's part on the side dot(normal, x - point) >= 0, by clipping the polygon in
// its own plane (Sutherland & Hodgman 1974, in 3D): a check independent of the library's clipper,
// which works on directions.
inline std::vector<glm::dvec3> clip_planar_polygon(const std::vector<glm::dvec3>& polygon, const glm::dvec3& point,
                                                   const glm::dvec3& normal) {
  std::vector<glm::dvec3> kept;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const glm::dvec3& a = polygon[i];
    const glm::dvec3& b = polygon[(i + 1) % polygon.size()];
    const double height_a = glm::dot(normal, a - point), height_b = glm::dot(normal, b - point);
    if (height_a >= 0) kept.push_back(a);
    if ((height_a >= 0) != (height_b >= 0)) kept.push_back(a + (b - a) * (height_a / (height_a - height_b)));
  }
  return kept;
}

// The integral of cos(theta) over the solid angle of a planar polygon seen from `point` with unit
// `normal` (the polygon entirely on the side the normal points to, its vertices counter-clockwise
// seen from the point): Lambert's formula (Lambert 1760; Arvo 1995, "Applications of Irradiance
// Tensors...", eq. 11), sum over edges of theta_e (n . Gamma_e) / 2 with Gamma_e the unit normal
// of the plane through the point and the edge. With shclip's orientation (counter-clockwise seen
// from the point is positive, v_i x v_(i+1) then points away from the polygon's side) the sum is
// negated, so a front-facing light gives a positive value.
inline double projected_solid_angle(const std::vector<glm::dvec3>& polygon, const glm::dvec3& point,
                                    const glm::dvec3& normal) {
  double sum = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const glm::dvec3 a = polygon[i] - point, b = polygon[(i + 1) % polygon.size()] - point;
    const glm::dvec3 edge_normal = glm::cross(a, b);
    const double length = glm::length(edge_normal);
    if (length == 0) continue;
    const double angle = std::atan2(length, glm::dot(a, b));
    sum += angle * glm::dot(normal, edge_normal / length);
  }
  return -sum / 2;
}

// A rough dielectric (diffuse albedo = base colour) and the same material with a black base
// colour: the shared BRDF of both has the same specular lobe (F0 = 0.04), so their difference is
// exactly the Lambert term base_colour / pi.
inline Material grey_dielectric(float base_color, float roughness) {
  return make_metallic_roughness_material("grey", glm::vec3(base_color), 0.0f, roughness, false);
}

}  // namespace shclip::host::testing
