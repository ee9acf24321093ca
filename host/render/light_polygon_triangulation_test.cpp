#include "light_polygon_triangulation.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace shclip::host {
namespace {

// The triangles' vector areas sum to the polygon's (Newell) vector area, each facing the front.
void expect_exact_cover(const PolygonLight& light) {
  const auto triangles = triangulate_polygon_light(light);
  ASSERT_EQ(triangles.size(), light.vertices.size() - 2);
  double area = 0;
  for (const auto& t : triangles) {
    const glm::dvec3 a = light.vertices[t[0]], b = light.vertices[t[1]], c = light.vertices[t[2]];
    const glm::dvec3 vector_area = 0.5 * glm::cross(b - a, c - a);
    EXPECT_GT(glm::dot(vector_area, light.front_normal), 0.0) << "a triangle faces the back";
    area += glm::dot(vector_area, light.front_normal);
  }
  EXPECT_NEAR(area, light.area, 1e-12 * light.area);
}

TEST(TriangulatePolygonLight, ConvexQuadGivesTwoFrontFacingTriangles) {
  expect_exact_cover(make_polygon_light("quad", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {1, 1, 1}, false));
}

TEST(TriangulatePolygonLight, ConcaveLShapeIsCoveredExactly) {
  // Counter-clockwise seen from +z; the corner at (1, 1) is reflex, so a fan from vertex 0 would
  // cover area outside the L.
  expect_exact_cover(make_polygon_light(
      "l", {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}}, {1, 1, 1}, false));
}

TEST(TriangulatePolygonLight, ConcaveStarWithEightVerticesInATiltedPlane) {
  std::vector<glm::dvec3> vertices;
  const glm::dvec3 u = glm::normalize(glm::dvec3(1, 0, 1)), v(0, 1, 0);
  for (int k = 0; k < 8; ++k) {
    const double angle = 2.0 * M_PI * k / 8.0, radius = k % 2 ? 0.4 : 1.0;
    vertices.push_back(glm::dvec3(3, 1, 2) + radius * (std::cos(angle) * u + std::sin(angle) * v));
  }
  expect_exact_cover(make_polygon_light("star", vertices, {1, 1, 1}, true));
}

}  // namespace
}  // namespace shclip::host
