#include "shclip/solid_angle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace shclip {
namespace {

using V = Vector3<double>;
constexpr double kPi = std::numbers::pi;

// Independent of the Van Oosterom-Strackee fan: Gauss-Bonnet for the region on the left of the
// boundary as seen from the centre, area = 2 pi - sum of turning angles.
double gauss_bonnet_area(const std::vector<V>& input) {
  std::vector<V> v;
  for (const V& x : input) v.push_back(normalize(x));
  const int n = static_cast<int>(v.size());
  double turning = 0;
  for (int i = 0; i < n; ++i) {
    const V& p = v[(i + n - 1) % n];
    const V& c = v[i];
    const V& q = v[(i + 1) % n];
    const V incoming = normalize(c * dot(p, c) - p);
    const V outgoing = normalize(q - c * dot(q, c));
    turning += std::atan2(dot(cross(incoming, outgoing), -c), dot(incoming, outgoing));
  }
  return 2 * kPi - turning;
}

V from_polar(double polar, double azimuth) {
  return {std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), std::cos(polar)};
}

TEST(SolidAngle, OctantIsAQuarterHemisphereAndSignFollowsWinding) {
  const std::vector<V> ccw = {{1, 0, 0}, {0, 0, 1}, {0, 1, 0}};  // det < 0: counter-clockwise from the centre
  EXPECT_NEAR(polygon_solid_angle(make_spherical_polygon<double>(ccw)), kPi / 2, 1e-15);
  EXPECT_NEAR(polygon_solid_angle(reversed(make_spherical_polygon<double>(ccw))), -kPi / 2, 1e-15);
}

TEST(SolidAngle, MatchesGaussBonnetForConvexAndConcavePolygons) {
  for (int n = 3; n <= 12; ++n)
    for (double radius : {0.1, 0.7, 1.4}) {
      std::vector<V> v;
      for (int i = 0; i < n; ++i)  // decreasing azimuth: counter-clockwise seen from the centre
        v.push_back(from_polar(radius * (i % 2 == 1 && n > 4 ? 0.5 : 1.0), -2 * kPi * i / n));
      EXPECT_NEAR(polygon_solid_angle(make_spherical_polygon<double>(v)), gauss_bonnet_area(v), 1e-13)
          << n << " " << radius;
    }
}

TEST(SolidAngle, TinyPolygonsKeepRelativePrecision) {
  for (double size : {1e-3, 1e-5, 1e-7}) {
    // A right triangle at distance 1 on the plane z = 1: solid angle = area (1 - O(size^2)).
    const std::vector<V> v = {{0, 0, 1}, {0, size, 1}, {size, 0, 1}};
    const double area = size * size / 2;
    const double omega = polygon_solid_angle(make_spherical_polygon<double>(v));
    // Exact for this triangle: the planar area times the mean of 1/r^3 over it, 1 - O(size^2).
    EXPECT_NEAR(omega / area, 1.0, 2 * size * size + 1e-14) << size;
    const float omega_float = polygon_solid_angle(make_spherical_polygon<float>(std::vector<Vector3<float>>{
        Vector3<float>(v[0]), Vector3<float>(v[1]), Vector3<float>(v[2])}));
    EXPECT_NEAR(omega_float / area, 1.0, 2 * size * size + 1e-6) << size;
  }
}

TEST(SolidAngle, AboveTwoPiForAPolygonInNoHemisphere) {
  // An alternating crown around the z axis: its counter-clockwise region contains the north pole
  // and is larger than a hemisphere.
  std::vector<V> crown;
  for (int i = 0; i < 8; ++i) crown.push_back(from_polar(i % 2 == 0 ? 1.2 : 2.5, -2 * kPi * i / 8));
  const double expected = gauss_bonnet_area(crown);
  ASSERT_GT(expected, 2 * kPi);
  EXPECT_NEAR(polygon_solid_angle(make_spherical_polygon<double>(crown)), expected, 1e-13);
}

TEST(SolidAngle, ExactHemisphereWithEveryVertexOnOneGreatCircle) {
  // The upper hemisphere bounded by vertices on z = 0, which lie in no open hemisphere: a fan from
  // v0 would consist of degenerate triangles. Decreasing azimuth is counter-clockwise seen from
  // the centre, so the region is the upper hemisphere, 2 pi; reversed, it is the lower one, also
  // 2 pi (for a polygon in no open hemisphere the convention is the region enclosed
  // counter-clockwise, with an area in (0, 4 pi)).
  for (int n : {4, 5, 8}) {
    std::vector<V> v;
    for (int i = 0; i < n; ++i) v.push_back({std::cos(-2 * kPi * i / n), std::sin(-2 * kPi * i / n), 0.0});
    if (n == 4) v = {{1, 0, 0}, {0, -1, 0}, {-1, 0, 0}, {0, 1, 0}};  // exact coordinates
    const auto polygon = make_spherical_polygon<double>(v);
    EXPECT_NEAR(polygon_solid_angle(polygon), 2 * kPi, 1e-13) << n;
    EXPECT_NEAR(polygon_solid_angle(reversed(polygon)), 2 * kPi, 1e-13) << n;
    std::vector<Vector3<float>> vf;
    for (const V& x : v) vf.push_back(Vector3<float>(x));
    EXPECT_NEAR(polygon_solid_angle(make_spherical_polygon<float>(vf)), 2 * kPi, 4e-6) << n;
  }
}

TEST(SolidAngle, TriangleWithAnEdgeOfNearlyPiKeepsItsDigitsInFloat) {
  // a and b 1e-5 (1e-3, 1e-4) rad short of antipodal, not of unit length, exactly representable in
  // float: Van Oosterom-Strackee's denominator cancels to ~gap there (float lost 4e-3 sr at 1e-5);
  // the Girard form with wide cross products keeps ~1e-7.
  for (double gap : {1e-3, 1e-4, 1e-5}) {
    const float t = static_cast<float>(std::tan(gap / 2));
    const std::vector<Vector3<float>> vf = {{0.0f, 0.5f, 0.85f}, {-0.5f, 0.5f * t, 0.0f}, {0.5f, 0.5f * t, 0.0f}};
    std::vector<V> v;
    for (const auto& x : vf) v.push_back(V(x));
    const double expected = gauss_bonnet_area(v);
    EXPECT_NEAR(polygon_solid_angle(make_spherical_polygon<double>(v)), expected, 1e-13) << gap;
    EXPECT_NEAR(polygon_solid_angle(make_spherical_polygon<float>(vf)), expected, 1e-6) << gap;
    // Every starting vertex (the fan's apex) and the reversed orientation.
    for (int start = 1; start < 3; ++start) {
      const std::vector<Vector3<float>> rotated = {vf[start], vf[(start + 1) % 3], vf[(start + 2) % 3]};
      EXPECT_NEAR(polygon_solid_angle(make_spherical_polygon<float>(rotated)), expected, 1e-6) << gap << " " << start;
    }
    EXPECT_NEAR(polygon_solid_angle(reversed(make_spherical_polygon<float>(vf))), -expected, 1e-6) << gap;
  }
}

TEST(SolidAngle, AbovePiInOneHemisphere) {
  std::vector<V> square;
  for (int i = 0; i < 4; ++i) square.push_back(from_polar(1.5, -2 * kPi * i / 4));
  const double omega = polygon_solid_angle(make_spherical_polygon<double>(square));
  EXPECT_GT(omega, kPi);
  EXPECT_NEAR(omega, gauss_bonnet_area(square), 1e-13);
}

TEST(SolidAngle, ScalingVerticesChangesNothing) {
  const std::vector<V> v = {{1, 0.1, 0.2}, {0.1, 0.3, 1}, {0.2, 1, 0.1}};
  const std::vector<V> scaled = {v[0] * 1e-3, v[1] * 1e3, v[2] * 7.5};
  EXPECT_NEAR(polygon_solid_angle(make_spherical_polygon<double>(v)),
              polygon_solid_angle(make_spherical_polygon<double>(scaled)), 1e-15);
}

TEST(SolidAngle, DuplicateVerticesChangeNothing) {
  const std::vector<V> v = {{1, 0, 0}, {0, 0, 1}, {0, 1, 0}};
  const std::vector<V> duplicated = {{1, 0, 0}, {1, 0, 0}, {0, 0, 1}, {0, 1, 0}, {0, 1, 0}};
  EXPECT_NEAR(polygon_solid_angle(make_spherical_polygon<double>(duplicated)), kPi / 2, 1e-15);
  EXPECT_EQ(polygon_solid_angle(SphericalPolygon<double>{}), 0.0);
  (void)v;
}

}  // namespace
}  // namespace shclip
