#include "occluder_shadowing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>

namespace shclip::host {
namespace {

using glm::dvec3;

struct Box {
  dvec3 lower{std::numeric_limits<double>::infinity()};
  dvec3 upper{-std::numeric_limits<double>::infinity()};
  void add(const dvec3& point) {
    lower = glm::min(lower, point);
    upper = glm::max(upper, point);
  }
  void add(const Box& box) {
    lower = glm::min(lower, box.lower);
    upper = glm::max(upper, box.upper);
  }
  bool overlaps(const Box& other) const {
    return lower.x <= other.upper.x && other.lower.x <= upper.x && lower.y <= other.upper.y &&
           other.lower.y <= upper.y && lower.z <= other.upper.z && other.lower.z <= upper.z;
  }
};

struct Triangle {
  std::array<dvec3, 3> corners;
  dvec3 normal{0.0};  // unit, towards the front (counter-clockwise side); zero when degenerate
  bool double_sided = false;
  Box box;
};

// Signed distance of a point from the plane through `origin` with unit normal `normal`.
double plane_distance(const dvec3& point, const dvec3& origin, const dvec3& normal) {
  return glm::dot(point - origin, normal);
}

// Whether some point lies strictly (by more than `margin`) on the side `sign` of the plane.
template <typename Points>
bool some_point_beyond(const Points& points, const dvec3& origin, const dvec3& normal, double sign, double margin) {
  return std::any_of(points.begin(), points.end(),
                     [&](const dvec3& point) { return sign * plane_distance(point, origin, normal) > margin; });
}

// The part of a convex polygon where sign * plane_distance > margin (Sutherland-Hodgman against
// one plane); empty when none.
std::vector<dvec3> clip_to_half_space(const std::vector<dvec3>& polygon, const dvec3& origin, const dvec3& normal,
                                      double sign, double margin) {
  std::vector<dvec3> result;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const dvec3& a = polygon[i];
    const dvec3& b = polygon[(i + 1) % polygon.size()];
    const double da = sign * plane_distance(a, origin, normal) - margin;
    const double db = sign * plane_distance(b, origin, normal) - margin;
    if (da > 0.0) result.push_back(a);
    if ((da > 0.0) != (db > 0.0)) result.push_back(a + (b - a) * (da / (da - db)));
  }
  return result;
}

// A polygon light leaves through: a light or a portal.
struct LightingPolygon {
  std::vector<dvec3> vertices;
  dvec3 centroid{0.0};
  dvec3 front_normal{0.0};
  bool two_sided = false;
};

}  // namespace

bool scene_has_possible_shadows(const Scene& scene) {
  std::vector<Triangle> triangles;
  Box scene_box;
  for (const TriangleMesh& mesh : scene.meshes) {
    const bool double_sided = scene.materials.at(static_cast<std::size_t>(mesh.material_index)).double_sided;
    for (const glm::uvec3& indices : mesh.triangles) {
      Triangle triangle;
      for (int k = 0; k < 3; ++k) {
        triangle.corners[static_cast<std::size_t>(k)] = dvec3(mesh.positions[indices[k]]);
        triangle.box.add(triangle.corners[static_cast<std::size_t>(k)]);
      }
      const dvec3 cross = glm::cross(triangle.corners[1] - triangle.corners[0], triangle.corners[2] - triangle.corners[0]);
      const double length = glm::length(cross);
      if (length > 0.0) triangle.normal = cross / length;
      triangle.double_sided = double_sided;
      scene_box.add(triangle.box);
      triangles.push_back(triangle);
    }
  }
  std::vector<LightingPolygon> lights;
  for (const PolygonLight& light : scene.lights)
    lights.push_back({light.vertices, light.centroid, light.front_normal, light.two_sided});
  for (const PolygonPortal& portal : scene.portals) {
    dvec3 centroid(0.0);
    for (const dvec3& vertex : portal.vertices) centroid += vertex / static_cast<double>(portal.vertices.size());
    lights.push_back({portal.vertices, centroid, portal.front_normal, false});
  }
  for (const LightingPolygon& light : lights)
    for (const dvec3& vertex : light.vertices) scene_box.add(vertex);
  if (triangles.size() < 2 || lights.empty()) return false;
  const double margin = kShadowingPlaneTolerance * glm::length(scene_box.upper - scene_box.lower);

  for (const LightingPolygon& light : lights) {
    Box light_box;
    for (const dvec3& vertex : light.vertices) light_box.add(vertex);
    for (const double light_side : {1.0, -1.0}) {
      if (light_side < 0.0 && !light.two_sided) continue;
      for (const Triangle& receiver : triangles) {
        if (receiver.normal == dvec3(0.0)) continue;  // a degenerate triangle receives nothing
        if (!some_point_beyond(receiver.corners, light.centroid, light.front_normal, light_side, margin)) continue;
        Box hull_box = light_box;
        hull_box.add(receiver.box);
        for (const double receiver_side : {1.0, -1.0}) {
          if (receiver_side < 0.0 && !receiver.double_sided) continue;
          if (!some_point_beyond(light.vertices, receiver.corners[0], receiver.normal, receiver_side, margin)) continue;
          for (const Triangle& occluder : triangles) {
            if (&occluder == &receiver || !occluder.box.overlaps(hull_box)) continue;
            // Quick rejections (a linear function exceeds the margin somewhere on a triangle only
            // at a vertex), then the part of T strictly inside both half-spaces and its box.
            if (!some_point_beyond(occluder.corners, light.centroid, light.front_normal, light_side, margin) ||
                !some_point_beyond(occluder.corners, receiver.corners[0], receiver.normal, receiver_side, margin))
              continue;
            std::vector<dvec3> part(occluder.corners.begin(), occluder.corners.end());
            part = clip_to_half_space(part, light.centroid, light.front_normal, light_side, margin);
            part = clip_to_half_space(part, receiver.corners[0], receiver.normal, receiver_side, margin);
            if (part.empty()) continue;
            Box part_box;
            for (const dvec3& point : part) part_box.add(point);
            if (part_box.overlaps(hull_box)) return true;
          }
        }
      }
    }
  }
  return false;
}

}  // namespace shclip::host
