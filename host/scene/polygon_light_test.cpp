#include "polygon_light.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "shclip/errors.h"

namespace shclip::host {
namespace {

using glm::dvec3;

const dvec3 kRadiance(1.0, 2.0, 3.0);

// The message of the InvalidInput that make_polygon_light throws ("" if it does not throw).
std::string rejection(const std::vector<dvec3>& vertices, dvec3 radiance = kRadiance) {
  try {
    make_polygon_light("test", vertices, radiance, false);
  } catch (const InvalidInput& error) {
    return error.what();
  }
  return "";
}

std::vector<dvec3> unit_square_counter_clockwise_from_above() {
  return {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
}

TEST(PolygonLight, FrontNormalPointsToTheSideThatSeesTheVerticesCounterClockwise) {
  const PolygonLight light = make_polygon_light("square", unit_square_counter_clockwise_from_above(), kRadiance, true);
  EXPECT_NEAR(light.front_normal.z, 1.0, 1e-15);
  EXPECT_NEAR(light.area, 1.0, 1e-15);
  EXPECT_NEAR(light.centroid.x, 0.5, 1e-15);
  EXPECT_TRUE(light.two_sided);
  // Seen from above (the front), the vertices turn counter-clockwise: shclip's positive
  // orientation, det[v0, v1, v2] < 0 for vertices relative to a point in front.
  const dvec3 eye(0.3, 0.4, 2.0);
  const dvec3 a = light.vertices[0] - eye, b = light.vertices[1] - eye, c = light.vertices[2] - eye;
  EXPECT_LT(glm::dot(a, glm::cross(b, c)), 0.0);

  std::vector<dvec3> reversed = unit_square_counter_clockwise_from_above();
  std::reverse(reversed.begin(), reversed.end());
  EXPECT_NEAR(make_polygon_light("back", reversed, kRadiance, false).front_normal.z, -1.0, 1e-15);
}

TEST(PolygonLight, ConcavePolygonsHaveTheirTrueArea) {
  // An L: a 1.2 x 0.4 bar plus a 0.4 x 0.8 bar.
  const std::vector<dvec3> l_shape = {{0, 0, 0}, {1.2, 0, 0}, {1.2, 0.4, 0}, {0.4, 0.4, 0}, {0.4, 1.2, 0}, {0, 1.2, 0}};
  EXPECT_NEAR(make_polygon_light("l", l_shape, kRadiance, false).area, 1.2 * 0.4 + 0.4 * 0.8, 1e-14);
  // A concave 4-point star, 8 vertices (the most a light may have).
  std::vector<dvec3> star;
  for (int i = 0; i < 8; ++i) {
    const double radius = i % 2 == 0 ? 1.0 : 0.3, angle = std::numbers::pi * i / 4;
    star.push_back({radius * std::cos(angle), radius * std::sin(angle), 5.0});
  }
  // Eight triangles (centre, outer tip, inner vertex) of area 0.5 * 1 * 0.3 * sin(pi / 4).
  EXPECT_NEAR(make_polygon_light("star", star, kRadiance, false).area, 8 * 0.5 * 0.3 * std::sin(std::numbers::pi / 4), 1e-14);
}

TEST(PolygonLight, RejectsTooFewOrTooManyVertices) {
  EXPECT_NE(rejection({{0, 0, 0}, {1, 0, 0}}).find("2 vertices"), std::string::npos);
  std::vector<dvec3> nine;
  for (int i = 0; i < 9; ++i) nine.push_back({std::cos(i * 0.6), std::sin(i * 0.6), 0});
  EXPECT_NE(rejection(nine).find("9 vertices"), std::string::npos);
}

TEST(PolygonLight, RejectsNonFiniteVerticesAndBadRadiance) {
  std::vector<dvec3> square = unit_square_counter_clockwise_from_above();
  square[2].y = std::numeric_limits<double>::infinity();
  EXPECT_NE(rejection(square).find("vertex 2 is not finite"), std::string::npos);
  square[2].y = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(rejection(square).find("vertex 2 is not finite"), std::string::npos);
  EXPECT_NE(rejection(unit_square_counter_clockwise_from_above(), {1, -0.5, 1}).find("radiance"), std::string::npos);
  EXPECT_NE(rejection(unit_square_counter_clockwise_from_above(), {1, NAN, 1}).find("radiance"), std::string::npos);
  EXPECT_EQ(rejection(unit_square_counter_clockwise_from_above(), {0, 0, 0}), "");  // black is allowed
}

TEST(PolygonLight, PlanarityToleranceIsRelativeToTheDiameter) {
  std::vector<dvec3> square = unit_square_counter_clockwise_from_above();
  square[2].z = 1e-7;  // 7e-8 of the diameter sqrt(2): inside the tolerance
  EXPECT_EQ(rejection(square), "");
  square[2].z = 1e-3;
  EXPECT_NE(rejection(square).find("not planar: vertex"), std::string::npos);
  for (dvec3& v : square) v *= 1e-6;  // the same shape, a micrometre across: still rejected
  EXPECT_NE(rejection(square).find("not planar"), std::string::npos);
}

TEST(PolygonLight, RejectsSelfIntersectingPolygons) {
  // A pentagram: every edge crosses two others.
  std::vector<dvec3> pentagram;
  for (int i = 0; i < 5; ++i) {
    const double angle = 2 * std::numbers::pi * (2 * i) / 5;
    pentagram.push_back({std::cos(angle), std::sin(angle), 0});
  }
  EXPECT_NE(rejection(pentagram).find("self-intersecting"), std::string::npos);
  // A lopsided bow tie (non-zero net area): edges 1 and 3 cross.
  EXPECT_NE(rejection({{0, 0, 0}, {3, 0, 0}, {0, 1, 0}, {1, 1, 0}}).find("self-intersecting: edge"), std::string::npos);
  // A vertex touching a non-adjacent edge.
  EXPECT_NE(rejection({{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {1, 0, 0}, {0, 2, 0}}).find("self-intersecting"),
            std::string::npos);
  // An edge doubling back along the previous one (with area from the rest).
  EXPECT_NE(rejection({{0, 0, 0}, {2, 0, 0}, {1, 0, 0}, {1, 1, 0}}).find("self-intersecting"), std::string::npos);
}

TEST(PolygonLight, RejectsZeroAreaAndCoincidentVertices) {
  EXPECT_NE(rejection({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}).find("zero area"), std::string::npos);
  EXPECT_NE(rejection({{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}}).find("coincide"), std::string::npos);
  EXPECT_NE(rejection({{1, 1, 1}, {1, 1, 1}, {1, 1, 1}}).find("coincide"), std::string::npos);
  // Collinear consecutive vertices are fine when the polygon has area.
  EXPECT_EQ(rejection({{0, 0, 0}, {0.5, 0, 0}, {1, 0, 0}, {1, 1, 0}}), "");
}

}  // namespace
}  // namespace shclip::host
