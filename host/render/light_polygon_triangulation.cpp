#include "light_polygon_triangulation.h"

#include <cmath>
#include <string>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "shclip/errors.h"

namespace shclip::host {
namespace {

// Twice the signed area of the 2-D triangle (a, b, c): positive when it turns counter-clockwise.
double signed_double_area(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Whether p lies inside or on the counter-clockwise triangle (a, b, c).
bool triangle_contains(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& p) {
  return signed_double_area(a, b, p) >= 0.0 && signed_double_area(b, c, p) >= 0.0 && signed_double_area(c, a, p) >= 0.0;
}

}  // namespace

std::vector<std::array<int, 3>> triangulate_polygon_light(const PolygonLight& light) {
  // In-plane axes (u, v) with u x v = front_normal, so counter-clockwise seen from the front is
  // counter-clockwise in (u, v).
  const glm::dvec3 normal = light.front_normal;
  const glm::dvec3 helper = std::abs(normal.x) < 0.9 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0);
  const glm::dvec3 u = glm::normalize(glm::cross(helper, normal));
  const glm::dvec3 v = glm::cross(normal, u);
  std::vector<glm::dvec2> points;
  for (const glm::dvec3& vertex : light.vertices)
    points.emplace_back(glm::dot(vertex - light.centroid, u), glm::dot(vertex - light.centroid, v));

  std::vector<int> remaining;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) remaining.push_back(i);
  std::vector<std::array<int, 3>> triangles;
  while (remaining.size() > 3) {
    const int n = static_cast<int>(remaining.size());
    int ear = -1;
    for (int k = 0; k < n && ear < 0; ++k) {
      const int previous = remaining[(k + n - 1) % n], current = remaining[k], next = remaining[(k + 1) % n];
      const glm::dvec2 &a = points[previous], &b = points[current], &c = points[next];
      if (signed_double_area(a, b, c) <= 0.0) continue;  // a reflex (or straight) corner
      bool empty = true;
      for (int other : remaining)
        if (other != previous && other != current && other != next && triangle_contains(a, b, c, points[other]))
          empty = false;
      if (empty) ear = k;
    }
    if (ear < 0) throw InvalidInput("light '" + light.name + "': its polygon cannot be triangulated (not simple)");
    triangles.push_back({remaining[(ear + n - 1) % n], remaining[ear], remaining[(ear + 1) % n]});
    remaining.erase(remaining.begin() + ear);
  }
  triangles.push_back({remaining[0], remaining[1], remaining[2]});
  return triangles;
}

}  // namespace shclip::host
