// glsl/shclip/arvo_phong.glsl compiled as C++ (arvo_glsl_shim.cpp) against the C++ Arvo baseline
// (cpu_reference/arvo_phong.h): the shader is a port of the float path, so it must take the same
// route as the float reference, agree with it to rounding, and be as accurate as it against the
// double reference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

#include "arvo_glsl_shim.h"
#include "shclip/arvo_phong.h"
#include "shclip/horizon_clipping.h"
#include "testing/random_polygons.h"

namespace {

using shclip::AxialMomentMethod;
using shclip::Vector3;
using V = Vector3<double>;
constexpr double kPi = std::numbers::pi;
constexpr int kExponents[] = {0, 1, 2, 5, 10, 100, 1000, 10000};

// Directions about a pole: the point at (polar, azimuth) in spherical coordinates about z, turned
// onto the pole by the rotation about z x pole (Rodrigues), rounded to float.
struct Pole {
  V pole;
  V at(double polar, double azimuth) const {
    const V z(0, 0, 1), u(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), std::cos(polar));
    const V axis = cross(z, pole);
    const double sine = length(axis), cosine = pole.z;
    if (!(sine > 0)) return V(Vector3<float>(cosine > 0 ? u : -u));
    const V k = axis / sine;
    return V(Vector3<float>(u * cosine + cross(k, u) * sine + k * (dot(k, u) * (1 - cosine))));
  }
};

// A polygon as the shim takes it (float xyz) and as the C++ reference takes it (float and double).
struct Light {
  std::vector<float> xyz;
  std::vector<Vector3<float>> vertices;
  std::vector<V> vertices_double;
};
Light make_light(const std::vector<V>& directions) {
  Light light;
  for (const V& d : directions) {
    const Vector3<float> v(d);
    light.xyz.insert(light.xyz.end(), {v.x, v.y, v.z});
    light.vertices.push_back(v);
    light.vertices_double.push_back(V(v));
  }
  return light;
}
Light regular_light(const Pole& frame, int k, double radius) {
  std::vector<V> directions;
  for (int i = 0; i < k; ++i) directions.push_back(frame.at(radius, 0.3 - 2 * kPi * i / k));
  return make_light(directions);
}

int method_index(AxialMomentMethod method) { return static_cast<int>(method); }

// |value - exact| / |exact|, or over `smallest` where |exact| is below it.
double relative(double value, double exact, double smallest) {
  return std::fabs(value - exact) / std::fmax(std::fabs(exact), smallest);
}

struct Comparison {
  double glsl_vs_float = 0, glsl_vs_double = 0, float_vs_double = 0;
  int cases = 0, method_mismatches = 0;
};

// One light, normal, lobe axis and n, every way: the GLSL and the C++ float result against the C++
// double one (relative, or absolute below 1e-30 where float underflows).
void compare(const Light& light, const V& normal, const V& axis, int n, bool two_sided, AxialMomentMethod method,
             Comparison& comparison) {
  const float normal_float[3] = {float(normal.x), float(normal.y), float(normal.z)};
  const float axis_float[3] = {float(axis.x), float(axis.y), float(axis.z)};
  const auto sidedness = two_sided ? shclip::LightSidedness::two_sided : shclip::LightSidedness::one_sided;
  const auto glsl = glsl_arvo::integrate_phong_over_polygon_light(light.xyz.data(), int(light.vertices.size()),
                                                                  normal_float, axis_float, n, two_sided,
                                                                  method_index(method));
  const auto reference = shclip::integrate_phong_over_polygon_light(
      shclip::make_spherical_polygon<float>(light.vertices), Vector3<float>(normal), Vector3<float>(axis), n,
      sidedness, method);
  const auto exact = shclip::integrate_phong_over_polygon_light(
      shclip::make_spherical_polygon<double>(light.vertices_double), V(Vector3<float>(normal)),
      V(Vector3<float>(axis)), n, sidedness, AxialMomentMethod::automatic);
  ASSERT_TRUE(std::isfinite(glsl.brdf_times_cosine) && std::isfinite(glsl.cosine_power));
  for (int which = 0; which < 2; ++which) {
    const double g = which == 0 ? glsl.brdf_times_cosine : glsl.cosine_power;
    const double f = which == 0 ? reference.brdf_times_cosine : reference.cosine_power;
    const double d = which == 0 ? exact.brdf_times_cosine : exact.cosine_power;
    comparison.glsl_vs_float = std::fmax(comparison.glsl_vs_float, relative(g, f, 1e-30));
    comparison.glsl_vs_double = std::fmax(comparison.glsl_vs_double, relative(g, d, 1e-30));
    comparison.float_vs_double = std::fmax(comparison.float_vs_double, relative(f, d, 1e-30));
  }
  comparison.method_mismatches += glsl.method_used != method_index(reference.method_used);
  ++comparison.cases;
}

// The sweep of arvo_phong_test's ArvoPhong.MatchesTheGroundTruth: triangles and 8-gons, the lobe
// toward, just outside, sideways, away and behind, the light above and across the horizon.
TEST(ArvoGlslAsCpp, MatchesTheFloatAndDoubleReference) {
  const Pole frame{normalize(V(0.2, 0.3, 1))};
  const double radius = 0.4;
  for (int n : kExponents) {
    Comparison comparison;
    for (int k : {3, 8}) {
      const Light light = regular_light(frame, k, radius);
      for (const V& normal : {frame.at(0.3, 2.0), frame.at(kPi / 2 - 0.5 * radius, 1.0)})
        for (double polar : {0.0, radius + 1.5 / std::sqrt(n + 1.0), kPi / 2, kPi / 2 + 0.6 * radius,
                             kPi / 2 + radius + 0.05})
          compare(light, normal, frame.at(polar, 0.3), n, false, AxialMomentMethod::automatic,
                  comparison);
    }
    std::printf("n=%-5d |glsl - float| %.1e  |glsl - double| %.1e  (float ref: %.1e)  method mismatches %d/%d\n", n,
                comparison.glsl_vs_float, comparison.glsl_vs_double, comparison.float_vs_double,
                comparison.method_mismatches, comparison.cases);
    EXPECT_EQ(comparison.method_mismatches, 0) << "n=" << n;
    // To rounding of the float reference (whose own error grows like n eps: arvo_phong.h) ...
    EXPECT_LE(comparison.glsl_vs_float, 1e-5 + 2.4e-7 * n) << "n=" << n;
    // ... and as accurate as it against double.
    EXPECT_LE(comparison.glsl_vs_double, std::fmax(2 * comparison.float_vs_double, 1e-5 + 2.4e-7 * n)) << "n=" << n;
  }
}

// Random convex and concave lights (random_polygons.h), random lobes and normals.
TEST(ArvoGlslAsCpp, RandomLightsMatchTheReference) {
  shclip::testing::SplitMix64 random(31);
  const auto polygons = shclip::testing::random_test_polygons(120, 77, true);
  Comparison comparison[2];
  for (const auto& polygon : polygons) {
    if (polygon.kind == "crown") continue;  // lights are planar: they lie in an open hemisphere
    const Light light = make_light(polygon.vertices);
    const V centre = normalize(polygon.fan_apex);
    const V normal = V(Vector3<float>(normalize(centre + 0.8 * shclip::testing::random_unit_vector(random))));
    const Pole frame{centre};
    const V axis = frame.at(random.uniform(0, 1.6), random.uniform(0, 2 * kPi));
    for (int n : {3, 300}) compare(light, normal, axis, n, true, AxialMomentMethod::automatic, comparison[n == 300]);
  }
  for (int i = 0; i < 2; ++i) {
    std::printf("random, n=%d: |glsl - float| %.1e  |glsl - double| %.1e  (float ref: %.1e)  method mismatches %d/%d\n",
                i ? 300 : 3, comparison[i].glsl_vs_float, comparison[i].glsl_vs_double, comparison[i].float_vs_double,
                comparison[i].method_mismatches, comparison[i].cases);
    const int n = i ? 300 : 3;
    EXPECT_EQ(comparison[i].method_mismatches, 0);
    EXPECT_LE(comparison[i].glsl_vs_float, 1e-5 + 2.4e-7 * n);
    EXPECT_LE(comparison[i].glsl_vs_double, std::fmax(2 * comparison[i].float_vs_double, 1e-5 + 2.4e-7 * n));
  }
}

// Every forced method agrees with the C++ float reference's same method (the cubature on a small
// light, where it is accurate).
TEST(ArvoGlslAsCpp, ForcedMethodsMatchTheReference) {
  const Pole frame{normalize(V(0.2, 0.3, 1))};
  const V normal = frame.at(0.2, 2.0);
  for (AxialMomentMethod method : {AxialMomentMethod::forward_recurrence, AxialMomentMethod::tail_series,
                                   AxialMomentMethod::small_polygon_cubature}) {
    const double radius = method == AxialMomentMethod::small_polygon_cubature ? 0.02 : 0.4;
    const Light light = regular_light(frame, 6, radius);
    Comparison comparison;
    for (int n : {1, 2, 5, 20, 100})
      compare(light, normal, frame.at(radius + 0.5, 0.3), n, false, method, comparison);
    std::printf("%-22s |glsl - float| %.1e (method mismatches %d/%d)\n", shclip::axial_moment_method_name(method),
                comparison.glsl_vs_float, comparison.method_mismatches, comparison.cases);
    EXPECT_EQ(comparison.method_mismatches, 0);
    EXPECT_LE(comparison.glsl_vs_float, 1e-5);
  }
}

TEST(ArvoGlslAsCpp, AxialMomentsMatchTheReference) {
  const Pole frame{normalize(V(0.2, 0.3, 1))};
  const Light light = regular_light(frame, 5, 0.5);
  const V second = frame.at(0.7, 1.0);
  const float second_float[3] = {float(second.x), float(second.y), float(second.z)};
  for (int n : kExponents)
    for (double polar : {0.1, 0.9, 1.4}) {
      const V axis = frame.at(polar, 0.3);
      const float axis_float[3] = {float(axis.x), float(axis.y), float(axis.z)};
      const auto glsl = glsl_arvo::clamped_axial_moments(light.xyz.data(), 5, axis_float, n, second_float, 0);
      const auto reference = shclip::clamped_axial_moments(shclip::make_spherical_polygon<float>(light.vertices),
                                                           Vector3<float>(axis), n, Vector3<float>(second));
      EXPECT_EQ(glsl.method_used, method_index(reference.method_used)) << n << " " << polar;
      EXPECT_LE(relative(glsl.cosine_power, reference.cosine_power, 1e-30), 1e-5 + 2.4e-7 * n) << n << " " << polar;
      EXPECT_LE(relative(glsl.cosine_power_times_cosine, reference.cosine_power_times_cosine, 1e-30),
                1e-5 + 2.4e-7 * n) << n << " " << polar;
      // The C++ reference reports infinity for a zero sum of non-zero terms, the shader 3.4e38.
      if (std::isfinite(reference.cancellation))
        EXPECT_LE(relative(glsl.cancellation, reference.cancellation, 1e-30), 1e-3) << n << " " << polar;
      else
        EXPECT_GE(glsl.cancellation, 1e38f) << n << " " << polar;
    }
}

TEST(ArvoGlslAsCpp, BrdfMatchesTheReference) {
  for (int n : kExponents)
    for (float c : {-0.3f, 0.0f, 0.2f, 0.9f, 0.9999f, 1.0f})
      EXPECT_NEAR(glsl_arvo::normalized_phong_brdf(n, c), shclip::normalized_phong_brdf(n, c),
                  2e-6f * shclip::normalized_phong_brdf(n, 1.0f) + 1e-30f) << n << " " << c;
  EXPECT_EQ(glsl_arvo::normalized_phong_brdf(-1, 0.5f), 0.0f);
  EXPECT_EQ(glsl_arvo::normalized_phong_brdf(shclip::kMaxPhongExponent + 1, 0.5f), 0.0f);
}

TEST(ArvoGlslAsCpp, BadInputGivesZeroNeverNaN) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const std::vector<float> triangle = {0.1f, 0, 1, 0, 0.1f, 1, 0, 0, 1};
  const float normal[3] = {0, 0, 1}, axis[3] = {0.02f, 0.03f, 1};
  const float zero[3] = {0, 0, 0}, nan_direction[3] = {nan, 0, 1}, inf_direction[3] = {0, inf, 1};
  const auto phong = [&](const std::vector<float>& xyz, const float* nrm, const float* r, int n, int method) {
    return glsl_arvo::integrate_phong_over_polygon_light(xyz.data(), int(xyz.size() / 3), nrm, r, n, true, method);
  };
  EXPECT_GT(phong(triangle, normal, axis, 10, 0).brdf_times_cosine, 0.0f);  // the valid case is not 0
  const auto expect_zero = [](const glsl_arvo::PhongPolygonLightIntegrals& p) {
    EXPECT_EQ(p.brdf_times_cosine, 0.0f);
    EXPECT_EQ(p.cosine_power, 0.0f);
  };
  expect_zero(phong(triangle, normal, axis, -1, 0));
  expect_zero(phong(triangle, normal, axis, shclip::kMaxPhongExponent + 1, 0));
  expect_zero(phong(triangle, normal, axis, 10, 4));   // unknown method
  expect_zero(phong(triangle, normal, axis, 10, -1));
  for (const float* bad : {zero, nan_direction, inf_direction}) {
    expect_zero(phong(triangle, bad, axis, 10, 0));
    expect_zero(phong(triangle, normal, bad, 10, 0));
    const auto m = glsl_arvo::clamped_axial_moments(triangle.data(), 3, axis, 10, bad, 0);
    EXPECT_EQ(m.cosine_power, 0.0f);
    EXPECT_EQ(m.cosine_power_times_cosine, 0.0f);
  }
  const std::vector<std::vector<float>> bad_polygons = {
      {1, 0, 0, 0, 1, 0, nan, 0, 1}, {1, 0, 0, 0, inf, 0, 0, 0, 1}, {1, 0, 0, 0, 0, 0, 0, 0, 1},
      {1, 0, 0, -1, 0, 0, 0, 0, 1},  {1, 0, 0, 0, 1, 0}};
  for (const auto& xyz : bad_polygons)
    for (int method = 0; method < 4; ++method) expect_zero(phong(xyz, normal, axis, 10, method));
  // Huge exponents and lobes pointing anywhere stay finite.
  shclip::testing::SplitMix64 random(5);
  for (int i = 0; i < 200; ++i) {
    const V r = shclip::testing::random_unit_vector(random);
    const float reflected[3] = {float(r.x), float(r.y), float(r.z)};
    for (int n : {0, 1, 7, 3000, shclip::kMaxPhongExponent}) {
      const auto p = phong(triangle, normal, reflected, n, 0);
      ASSERT_TRUE(std::isfinite(p.brdf_times_cosine) && std::isfinite(p.cosine_power)) << n;
      EXPECT_GE(p.brdf_times_cosine, -1e-6f);
    }
  }
}

}  // namespace
