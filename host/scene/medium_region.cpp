#include "medium_region.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shclip::host {

AxisAlignedBox medium_region(const Scene& scene) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  AxisAlignedBox box{glm::dvec3(kInfinity), glm::dvec3(-kInfinity)};
  const auto include = [&](const glm::dvec3& point) {
    box.lower = glm::min(box.lower, point);
    box.upper = glm::max(box.upper, point);
  };
  for (const TriangleMesh& mesh : scene.meshes)
    for (const glm::vec3& position : mesh.positions) include(glm::dvec3(position));
  for (const PolygonLight& light : scene.lights)
    for (const glm::dvec3& vertex : light.vertices) include(vertex);
  for (const PolygonPortal& portal : scene.portals)
    for (const glm::dvec3& vertex : portal.vertices) include(vertex);
  if (box.lower.x > box.upper.x) return {};
  return box;
}

std::optional<RaySegment> ray_segment_in_box(const AxisAlignedBox& box, const glm::dvec3& origin,
                                             const glm::dvec3& direction, double max_distance) {
  double enter = 0.0, exit = max_distance;
  for (int axis = 0; axis < 3; ++axis) {
    if (direction[axis] == 0.0) {
      if (origin[axis] < box.lower[axis] || origin[axis] > box.upper[axis]) return std::nullopt;
      continue;
    }
    double near = (box.lower[axis] - origin[axis]) / direction[axis];
    double far = (box.upper[axis] - origin[axis]) / direction[axis];
    if (near > far) std::swap(near, far);
    enter = std::max(enter, near);
    exit = std::min(exit, far);
  }
  if (!(exit > enter)) return std::nullopt;
  return RaySegment{enter, exit};
}

LobeShape<double> phase_lobe_shape(const HomogeneousMedium& medium) {
  switch (medium.phase) {
    case PhaseFunctionKind::isotropic: return {LobeKind::henyey_greenstein, 1.0, 0.0};
    case PhaseFunctionKind::henyey_greenstein: return {LobeKind::henyey_greenstein, 1.0, medium.phase_parameter};
    case PhaseFunctionKind::schlick: return {LobeKind::schlick, 1.0, medium.phase_parameter};
  }
  return {LobeKind::henyey_greenstein, 1.0, 0.0};
}

double phase_function(const HomogeneousMedium& medium, double cos_angle) {
  return evaluate_lobe_profile(phase_lobe_shape(medium), cos_angle);
}

}  // namespace shclip::host
