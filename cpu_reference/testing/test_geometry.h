// Geometry helpers shared by the test suites (stability cases, baseline cases, the Arvo tests):
// a frame about a direction, regular polygons about it, float-exact rounding. Not part of the
// installed library.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "shclip/solid_angle.h"
#include "shclip/spherical_polygon.h"
#include "shclip/vector3.h"

namespace shclip::testing {

// A vector rounded to float and back: a float integrator then sees exactly the polygon a double
// reference integrates.
inline Vector3<double> float_exact(const Vector3<double>& v) { return Vector3<double>(Vector3<float>(v)); }

// A right-handed frame (e1, e2, centre) around a direction.
struct DirectionFrame {
  Vector3<double> centre, e1, e2;
  explicit DirectionFrame(const Vector3<double>& c) : centre(normalize(c)) {
    const Vector3<double> helper = std::fabs(centre.x) < 0.6 ? Vector3<double>(1, 0, 0) : Vector3<double>(0, 1, 0);
    e1 = normalize(cross(helper, centre));
    e2 = cross(centre, e1);
  }
  // The direction at angle `polar` from the centre, at `azimuth` in the (e1, e2) plane.
  Vector3<double> at(double polar, double azimuth) const {
    return std::cos(polar) * centre + std::sin(polar) * (std::cos(azimuth) * e1 + std::sin(azimuth) * e2);
  }
};

// A regular polygon of `count` vertices at angular radius `polar` around the frame's centre,
// counter-clockwise seen from the centre of the sphere (decreasing azimuth), the first vertex at
// azimuth `start`. Not rounded.
inline std::vector<Vector3<double>> regular_polygon(const DirectionFrame& frame, double polar, int count,
                                                    double start = 0.3) {
  std::vector<Vector3<double>> vertices;
  for (int i = 0; i < count; ++i)
    vertices.push_back(frame.at(polar, start - 2 * std::numbers::pi * i / count));
  return vertices;
}

inline double signed_solid_angle(const std::vector<Vector3<double>>& vertices) {
  return polygon_solid_angle(make_spherical_polygon<double>(vertices));
}

// Reverses a polygon that lies in an open hemisphere if it is clockwise seen from the centre.
inline std::vector<Vector3<double>> counter_clockwise(std::vector<Vector3<double>> vertices) {
  if (signed_solid_angle(vertices) < 0) std::reverse(vertices.begin(), vertices.end());
  return vertices;
}

inline Vector3<double> centroid_direction(const std::vector<Vector3<double>>& vertices) {
  Vector3<double> sum;
  for (const Vector3<double>& v : vertices) sum += normalize(v);
  return normalize(sum);
}

}  // namespace shclip::testing
