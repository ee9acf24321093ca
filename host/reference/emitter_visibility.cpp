#include "emitter_visibility.h"

#include <cmath>
#include <cstddef>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace shclip::host {
namespace {

// Whether the point p of the light's plane lies inside its polygon: the even-odd crossing test of
// a ray along +u in the plane's (u, w) coordinates (Shimrat 1962, "Algorithm 112: Position of
// point relative to polygon"), with half-open edge rules so a vertex on the test ray counts once.
bool polygon_contains(const PolygonLight& light, const glm::dvec3& p) {
  const glm::dvec3 normal = light.front_normal;
  const glm::dvec3 helper = std::abs(normal.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 u_axis = glm::normalize(glm::cross(normal, helper));
  const glm::dvec3 w_axis = glm::cross(normal, u_axis);
  const auto planar = [&](const glm::dvec3& q) {
    const glm::dvec3 offset = q - p;
    return glm::dvec2(glm::dot(offset, u_axis), glm::dot(offset, w_axis));
  };
  bool inside = false;
  const std::size_t count = light.vertices.size();
  for (std::size_t i = 0, j = count - 1; i < count; j = i++) {
    const glm::dvec2 a = planar(light.vertices[i]), b = planar(light.vertices[j]);
    if ((a.y > 0.0) != (b.y > 0.0)) {
      const double crossing = a.x + (0.0 - a.y) * (b.x - a.x) / (b.y - a.y);
      if (crossing >= 0.0) inside = !inside;
    }
  }
  return inside;
}

}  // namespace

std::optional<double> intersect_polygon_light(const PolygonLight& light, const Ray& ray) {
  const double facing = glm::dot(ray.direction, light.front_normal);
  if (facing == 0.0) return std::nullopt;
  const double t = glm::dot(light.centroid - ray.origin, light.front_normal) / facing;
  if (!(t > 0.0) || !polygon_contains(light, ray.origin + ray.direction * t)) return std::nullopt;
  return t;
}

std::optional<EmitterHit> nearest_visible_emitter(const std::vector<PolygonLight>& lights, const Ray& ray,
                                                  double nearer_than) {
  std::optional<EmitterHit> nearest;
  double limit = std::fmin(ray.t_max, nearer_than);
  for (std::size_t index = 0; index < lights.size(); ++index) {
    const PolygonLight& light = lights[index];
    const double facing = glm::dot(ray.direction, light.front_normal);  // < 0: the ray meets the front
    if (facing > 0.0 && !light.two_sided) continue;
    const std::optional<double> t = intersect_polygon_light(light, ray);
    if (!t || !(*t > ray.t_min && *t < limit)) continue;
    nearest = EmitterHit{static_cast<int>(index), *t};
    limit = *t;
  }
  return nearest;
}

}  // namespace shclip::host
