#include "shclip/arvo_phong.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "shclip/errors.h"
#include "testing/baseline_references.h"
#include "testing/test_geometry.h"
#include "shclip/horizon_clipping.h"
#include "shclip/solid_angle.h"

namespace shclip {
namespace {

using V = Vector3<double>;
constexpr double kPi = std::numbers::pi;
constexpr int kExponents[] = {0, 1, 2, 5, 10, 100, 1000, 10000};

using testing::DirectionFrame;
using testing::float_exact;

// A regular k-gon of angular radius `radius` about the frame's centre, counter-clockwise seen from
// the centre, with float-exact vertices.
std::vector<V> regular_polygon(const DirectionFrame& frame, int k, double radius) {
  std::vector<V> vertices;
  for (const V& v : testing::regular_polygon(frame, radius, k)) vertices.push_back(float_exact(v));
  return vertices;
}

using Reference = testing::PhongLobeReference;

// |value - exact| / |exact|, or over `smallest` (what the precision can represent) where |exact| is
// below it.
double relative_error(long double value, long double exact, long double smallest) {
  return static_cast<double>(std::fabs(value - exact) / std::fmax(std::fabs(exact), smallest));
}

template <typename Real>
SphericalPolygon<Real> make(const std::vector<V>& vertices) {
  std::vector<Vector3<Real>> converted;
  for (const V& v : vertices) converted.push_back(Vector3<Real>(v));
  return make_spherical_polygon<Real>(converted);
}

// The Lambert (1760) form-factor formula, written independently of the library's edge code:
// integral over a polygon of N . u = -(1/2) sum_e angle(v_i, v_i+1) (N . normalize(v_i x v_i+1)),
// for a polygon counter-clockwise seen from the centre.
double lambert_formula(const SphericalPolygon<double>& polygon, const V& normal) {
  double sum = 0;
  for (int i = 0; i < polygon.size; ++i) {
    const V a = normalize(polygon[i]), b = normalize(polygon.next(i));
    const V g = cross(a, b);
    if (!(length(g) > 0)) continue;
    sum += std::atan2(length(g), dot(a, b)) * dot(normalize(normal), g / length(g));
  }
  return -sum / 2;
}

// The lobe configurations: the lobe axis at a polar angle from the polygon's centre.
struct LobeConfiguration {
  const char* name;
  double polar(double radius, int n) const;
};
double LobeConfiguration::polar(double radius, int n) const {
  const std::string kind = name;
  if (kind == "toward") return 0;                                          // axis inside
  if (kind == "just outside") return radius + 1.5 / std::sqrt(n + 1.0);  // a lobe width or two out
  if (kind == "sideways") return kPi / 2;                                 // lobe horizon through the centre
  if (kind == "away") return kPi / 2 + 0.6 * radius;                      // a sliver in the lobe's hemisphere
  return kPi / 2 + radius + 0.05;                                          // "behind": nothing (exactly 0)
}
constexpr LobeConfiguration kLobes[] = {{"toward"}, {"just outside"}, {"sideways"}, {"away"}, {"behind"}};

// What the automatic method meets against the ground truth (relative error; arvo_phong.h), from
// this test's measured errors with a margin of 2-5.
testing::ArvoErrorBound automatic_bound(int n) { return testing::arvo_automatic_error_bound(n); }

TEST(ArvoPhong, MatchesTheGroundTruth) {
  const DirectionFrame frame(V(0.2, 0.3, 1));
  const double radius = 0.4;
  int cases = 0;
  for (int k : {3, 8}) {
    const std::vector<V> vertices = regular_polygon(frame, k, radius);
    // Above the horizon, and crossing it (the horizon through the polygon).
    for (const V& normal : {float_exact(frame.at(0.3, 2.0)), float_exact(frame.at(kPi / 2 - 0.5 * radius, 1.0))}) {
      for (const LobeConfiguration& lobe : kLobes) {
        for (int n : kExponents) {
          const V axis = float_exact(frame.at(lobe.polar(radius, n), 0.3));  // towards vertex 0
          // For "toward" (axis at the centre): the distance to the polygon's sides (spherical
          // inradius) and to the horizon.
          const double inradius = std::atan(std::tan(radius) * std::cos(kPi / k));
          const double distance = std::fmin(inradius, std::asin(std::fabs(dot(normalize(axis), normalize(normal)))));
          const Reference reference = std::string(lobe.name) == "toward" && testing::lobe_inside_region(distance, n)
                                          ? testing::whole_lobe_phong_reference(normal, axis, n)
                                          : testing::phong_lobe_reference(vertices, normal, axis, n, lobe.polar(radius, n) > radius);
          const long double normalization = (n + 2) / (2 * std::numbers::pi_v<long double>);
          const long double exact = normalization * reference.times_cosine;
          // The quadrature's own error (its estimate is noise-limited at ~n * 1e-19 of the lobe's
          // peak for large n) is added to the bounds below.
          const double reference_error = static_cast<double>(
              reference.error / std::fmax(std::fabs(reference.times_cosine), 1e-300L));
          ASSERT_LE(reference_error, 1e-10);
          const auto in_double = integrate_phong_over_polygon_light(make<double>(vertices), normal, axis, n,
                                                                    LightSidedness::one_sided);
          const auto in_float = integrate_phong_over_polygon_light(
              make<float>(vertices), Vector3<float>(normal), Vector3<float>(axis), n, LightSidedness::one_sided);
          const double double_error = relative_error(in_double.brdf_times_cosine, exact, 1e-300L);
          const double float_error = relative_error(in_float.brdf_times_cosine, exact, 1e-30L);
          const double double_power_error = relative_error(in_double.cosine_power, reference.cosine_power, 1e-300L);
          const double float_power_error = relative_error(in_float.cosine_power, reference.cosine_power, 1e-30L);
          const testing::ArvoErrorBound bound = automatic_bound(n);
          std::printf("%d-gon %-12s n=%-5d exact %10.3Le (+-%.0e)  double %.1e/%.1e (%s)  float %.1e/%.1e (%s)\n",
                      k, lobe.name, n, exact, reference_error, double_error, double_power_error,
                      axial_moment_method_name(in_double.method_used), float_error, float_power_error,
                      axial_moment_method_name(in_float.method_used));
          const double allowed_double = bound.double_error + 10 * reference_error;
          const double allowed_float = bound.float_error + 10 * reference_error;
          EXPECT_LE(double_error, allowed_double) << k << "-gon " << lobe.name << " n=" << n;
          EXPECT_LE(double_power_error, allowed_double) << k << "-gon " << lobe.name << " n=" << n;
          EXPECT_LE(float_error, allowed_float) << k << "-gon " << lobe.name << " n=" << n;
          EXPECT_LE(float_power_error, allowed_float) << k << "-gon " << lobe.name << " n=" << n;
          if (std::string(lobe.name) == "behind" && n > 0) {
            EXPECT_EQ(in_double.brdf_times_cosine, 0.0);
            EXPECT_EQ(in_float.brdf_times_cosine, 0.0f);
          }
          ++cases;
        }
      }
    }
  }
  EXPECT_EQ(cases, 2 * 2 * 5 * 8);
}

// n = 0: the single-axis moment is the solid angle and the double-axis one the form factor times
// pi (Lambert's formula); n = 1: the single-axis moment is Lambert's formula with the lobe axis as
// the normal, over the polygon clipped to both hemispheres.
TEST(ArvoPhong, ExponentsZeroAndOneAreTheSolidAngleAndTheFormFactor) {
  const DirectionFrame frame(V(0.2, 0.3, 1));
  for (int k : {3, 8})
    for (double polar : {0.0, 0.5, 1.3, kPi / 2 - 0.2}) {  // the last normal puts the horizon across the polygon
      const auto light = make<double>(regular_polygon(frame, k, 0.4));
      const V normal = frame.at(polar, 2.0), axis = frame.at(0.6, 0.7);
      const auto above = clip_polygon_to_hemisphere(light, normal);
      const double solid_angle = polygon_solid_angle(above), irradiance = lambert_formula(above, normal);
      const auto zero = clamped_axial_moments(above, axis, 0, normal);
      EXPECT_NEAR(zero.cosine_power, solid_angle, 1e-15);
      EXPECT_NEAR(zero.cosine_power_times_cosine, irradiance, 1e-15);
      const auto phong_zero = integrate_phong_over_polygon_light(light, normal, axis, 0, LightSidedness::one_sided);
      EXPECT_NEAR(phong_zero.brdf_times_cosine, irradiance / kPi, 1e-15);  // f = 1/pi: Lambertian
      EXPECT_NEAR(phong_zero.cosine_power, solid_angle, 1e-15);
      const auto one = clamped_axial_moments(above, axis, 1, normal);
      EXPECT_NEAR(one.cosine_power, lambert_formula(clip_polygon_to_hemisphere(above, axis), axis), 1e-15);
      // The float path agrees with the double one to float rounding.
      const auto zero_float = clamped_axial_moments(make<float>(regular_polygon(frame, k, 0.4)),
                                                    Vector3<float>(axis), 0, Vector3<float>(normal));
      EXPECT_NEAR(zero_float.cosine_power, polygon_solid_angle(light), 1e-6);
    }
}

TEST(ArvoPhong, NormalisedBrdfIntegratesToOneOverTheHemisphere) {
  // The four octants above z = 0 tile the upper hemisphere; with r = N the physically normalised
  // Phong lobe times the cosine integrates to (n+2)/(2 pi) * 2 pi/(n+2) = 1.
  for (int n : kExponents) {
    double total = 0;
    for (int sx : {-1, 1})
      for (int sy : {-1, 1}) {
        auto octant = make_spherical_polygon<double>(std::vector<V>{{double(sx), 0, 0}, {0, 0, 1}, {0, double(sy), 0}});
        if (polygon_solid_angle(octant) < 0) octant = reversed(octant);
        total += integrate_phong_over_polygon_light(octant, V(0, 0, 1), V(0, 0, 1), n, LightSidedness::one_sided)
                     .brdf_times_cosine;
      }
    EXPECT_NEAR(total, 1.0, 1e-13) << "n=" << n;
  }
  EXPECT_DOUBLE_EQ(normalized_phong_brdf(0, -0.5), 1 / kPi);
  EXPECT_DOUBLE_EQ(normalized_phong_brdf(3, 0.5), 5 / (2 * kPi) * 0.125);
  EXPECT_EQ(normalized_phong_brdf(3, -0.5), 0.0);
  EXPECT_NEAR(normalized_phong_brdf(10000, 1.0f), 10002 / (2 * std::numbers::pi_v<float>), 1e-3f);
}

TEST(ArvoPhong, ReversalNegatesAndSidednessFollowsTheFacing) {
  const DirectionFrame frame(V(0.2, 0.3, 1));
  for (int k : {3, 8})
    for (const LobeConfiguration& lobe : kLobes)
      for (int n : kExponents) {
        const auto light = make<double>(regular_polygon(frame, k, 0.4));
        const V normal = frame.at(0.3, 2.0), axis = frame.at(lobe.polar(0.4, n), 0.3);
        const auto front = clamped_axial_moments(clip_polygon_to_hemisphere(light, normal), axis, n, normal);
        const auto back = clamped_axial_moments(clip_polygon_to_hemisphere(reversed(light), normal), axis, n, normal);
        // Not bit for bit (the edges start at other vertices): each side within the accuracy bound.
        const double tolerance = 2 * automatic_bound(n).double_error;
        EXPECT_NEAR(back.cosine_power, -front.cosine_power, tolerance * std::fabs(front.cosine_power));
        EXPECT_NEAR(back.cosine_power_times_cosine, -front.cosine_power_times_cosine,
                    tolerance * std::fabs(front.cosine_power_times_cosine));
        // A light facing the point: one- and two-sided agree; seen from behind (reversed), a
        // one-sided light gives 0 and a two-sided one the front's value.
        const auto one = integrate_phong_over_polygon_light(light, normal, axis, n, LightSidedness::one_sided);
        const auto two = integrate_phong_over_polygon_light(light, normal, axis, n, LightSidedness::two_sided);
        const auto one_back = integrate_phong_over_polygon_light(reversed(light), normal, axis, n, LightSidedness::one_sided);
        const auto two_back = integrate_phong_over_polygon_light(reversed(light), normal, axis, n, LightSidedness::two_sided);
        EXPECT_EQ(one.brdf_times_cosine, two.brdf_times_cosine);
        EXPECT_GE(one.brdf_times_cosine, 0.0);
        EXPECT_EQ(one_back.brdf_times_cosine, 0.0);
        EXPECT_EQ(one_back.cosine_power, 0.0);
        EXPECT_NEAR(two_back.brdf_times_cosine, one.brdf_times_cosine, tolerance * one.brdf_times_cosine);
        EXPECT_NEAR(two_back.cosine_power, one.cosine_power, tolerance * one.cosine_power);
      }
}

TEST(ArvoPhong, DirectionsMayHaveAnyLength) {
  const DirectionFrame frame(V(0.2, 0.3, 1));
  const auto light = make<double>(regular_polygon(frame, 5, 0.4));
  const V normal = frame.at(0.3, 2.0), axis = frame.at(0.5, 0.7);
  const auto unit = integrate_phong_over_polygon_light(light, normal, axis, 50, LightSidedness::one_sided);
  const auto scaled = integrate_phong_over_polygon_light(light, normal * 1e-30, axis * 3e20, 50, LightSidedness::one_sided);
  EXPECT_NEAR(scaled.brdf_times_cosine, unit.brdf_times_cosine, 1e-14 * unit.brdf_times_cosine);
  EXPECT_NEAR(scaled.cosine_power, unit.cosine_power, 1e-14 * unit.cosine_power);
}

TEST(ArvoPhong, InvalidInputThrows) {
  const DirectionFrame frame(V(0.2, 0.3, 1));
  const auto light = make<double>(regular_polygon(frame, 3, 0.4));
  const V normal(0, 0, 1), axis = frame.centre;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const auto phong = [&](const SphericalPolygon<double>& p, V nrm, V r, int n) {
    return integrate_phong_over_polygon_light(p, nrm, r, n, LightSidedness::one_sided);
  };
  EXPECT_THROW(phong(light, normal, axis, -1), InvalidInput);
  EXPECT_THROW(phong(light, normal, axis, kMaxPhongExponent + 1), InvalidInput);
  EXPECT_NO_THROW(phong(light, normal, axis, kMaxPhongExponent));
  EXPECT_THROW(phong(light, V(0, 0, 0), axis, 5), InvalidInput);
  EXPECT_THROW(phong(light, V(nan, 0, 1), axis, 5), InvalidInput);
  EXPECT_THROW(phong(light, normal, V(0, 0, 0), 5), InvalidInput);
  EXPECT_THROW(phong(light, normal, V(0, inf, 1), 5), InvalidInput);
  EXPECT_THROW(clamped_axial_moments(light, axis, -3, normal), InvalidInput);
  EXPECT_THROW(clamped_axial_moments(light, V(0, 0, 0), 3, normal), InvalidInput);
  EXPECT_THROW(clamped_axial_moments(light, axis, 3, V(nan, nan, nan)), InvalidInput);
  EXPECT_THROW(normalized_phong_brdf(-1, 0.5), InvalidInput);
  // A bad polygon: rejected by make_spherical_polygon, and a hand-made one here.
  EXPECT_THROW(make_spherical_polygon<double>(std::vector<V>{{1, 0, 0}, {0, 1, 0}}), InvalidInput);
  EXPECT_THROW(make_spherical_polygon<double>(std::vector<V>{{1, 0, 0}, {0, nan, 0}, {0, 0, 1}}), InvalidInput);
  EXPECT_THROW(make_spherical_polygon<double>(std::vector<V>{{1, 0, 0}, {-1, 0, 0}, {0, 0, 1}}), InvalidInput);
  SphericalPolygon<double> bad = light;
  bad.vertices[1] = V(0, nan, 1);
  EXPECT_THROW(phong(bad, normal, axis, 5), InvalidInput);
  bad = light;
  bad.vertices[2] = V(0, 0, 0);
  EXPECT_THROW(clamped_axial_moments(bad, axis, 5, normal), InvalidInput);
  bad = light;
  bad.size = kMaxClippedPolygonVertices + 1;
  EXPECT_THROW(phong(bad, normal, axis, 5), InvalidInput);
  bad.size = -1;
  EXPECT_THROW(phong(bad, normal, axis, 5), InvalidInput);
  // An empty polygon (clipped away) is valid and integrates to 0.
  const auto nothing = phong(clip_polygon_to_hemisphere(light, -frame.centre), normal, axis, 5);
  EXPECT_EQ(nothing.brdf_times_cosine, 0.0);
  EXPECT_EQ(nothing.cosine_power, 0.0);
}

// Each method on cases where it is accurate agrees with the others, and the automatic choice takes
// the documented one on either side of each switch.
TEST(ArvoPhong, MethodsAgreeAndTheAutomaticChoiceFollowsTheDocumentedSwitches) {
  const DirectionFrame frame(V(0.2, 0.3, 1));
  const V normal = frame.at(0.2, 2.0);
  const auto light = make<double>(regular_polygon(frame, 6, 0.4));
  const auto above = clip_polygon_to_hemisphere(light, normal);
  const auto moments = [&](const SphericalPolygon<double>& p, double polar, int n, AxialMomentMethod method) {
    return clamped_axial_moments(p, frame.at(polar, 0.7), n, normal, method);
  };
  // Axis inside: the forward recurrence (the tail series is not possible; asked for, it falls back).
  EXPECT_EQ(moments(above, 0.1, 100, AxialMomentMethod::automatic).method_used, AxialMomentMethod::forward_recurrence);
  EXPECT_EQ(moments(above, 0.1, 100, AxialMomentMethod::tail_series).method_used, AxialMomentMethod::forward_recurrence);
  // Axis outside with t_max^n well above epsilon^(1/8): forward; well below: tail series; both
  // agree where t_max^n is moderate (polar 0.9, n = 2 to 20) and both are accurate.
  EXPECT_EQ(moments(above, 0.45, 100, AxialMomentMethod::automatic).method_used, AxialMomentMethod::forward_recurrence);
  EXPECT_EQ(moments(above, 0.9, 100, AxialMomentMethod::automatic).method_used, AxialMomentMethod::tail_series);
  for (int n : {2, 5, 20}) {
    const auto forward = moments(above, 0.9, n, AxialMomentMethod::forward_recurrence);
    const auto tail = moments(above, 0.9, n, AxialMomentMethod::tail_series);
    EXPECT_EQ(tail.method_used, AxialMomentMethod::tail_series);
    EXPECT_NEAR(tail.cosine_power, forward.cosine_power, 1e-11 * forward.cosine_power) << n;
    EXPECT_NEAR(tail.cosine_power_times_cosine, forward.cosine_power_times_cosine,
                1e-11 * forward.cosine_power_times_cosine) << n;
  }
  // Forced forward where it cancels (n = 100, t_max^n ~ 1e-22): the cancellation is reported.
  const auto cancelled = moments(above, 1.3, 100, AxialMomentMethod::forward_recurrence);
  EXPECT_GT(cancelled.cancellation, 1e15);
  EXPECT_LT(moments(above, 1.3, 100, AxialMomentMethod::automatic).cancellation, 1e3);
  // A small polygon: the cubature; on it the boundary routes (forced) agree with it.
  const auto small = clip_polygon_to_hemisphere(make<double>(regular_polygon(frame, 6, 0.01)), normal);
  for (int n : {0, 3, 40}) {
    const auto cubature = moments(small, 0.05, n, AxialMomentMethod::automatic);
    EXPECT_EQ(cubature.method_used, AxialMomentMethod::small_polygon_cubature) << n;
    const auto boundary = moments(small, 0.05, n, AxialMomentMethod::forward_recurrence);
    EXPECT_NEAR(boundary.cosine_power_times_cosine, cubature.cosine_power_times_cosine,
                1e-11 * cubature.cosine_power_times_cosine) << n;
  }
  // ... but not when the lobe is too narrow for it, nor across the lobe's horizon at high n.
  EXPECT_NE(moments(small, 0.05, 100000, AxialMomentMethod::automatic).method_used,
            AxialMomentMethod::small_polygon_cubature);
  EXPECT_NE(moments(small, kPi / 2, 40, AxialMomentMethod::automatic).method_used,
            AxialMomentMethod::small_polygon_cubature);
  EXPECT_STREQ(axial_moment_method_name(AxialMomentMethod::tail_series), "tail_series");
}

// The measurement behind the header's "Numerical stability" figures: Arvo's forward recurrence
// alone and the automatic choice, in float and double, for a triangle of radius 0.4 rad and the
// lobe axis moving from inside it to the side, against the ground truth. T = t_max^n, with t_max
// the largest cosine to the lobe axis over the region (here from a dense sampling of its edges).
// Asserted: the forward recurrence's error stays within the model n eps / T (measured ratio <= 1,
// the ratio printed), which is what the switch to the tail series at T < eps^(1/8) relies on; and
// the automatic result meets automatic_bound.
TEST(ArvoPhongStability, WhereTheForwardRecurrenceBreaks) {
  const DirectionFrame frame(V(0.2, 0.3, 1));
  const double radius = 0.4;
  const std::vector<V> vertices = regular_polygon(frame, 3, radius);
  const V normal = float_exact(frame.at(0.3, 2.0));
  const auto light_double = make<double>(vertices);
  const auto light_float = make<float>(vertices);
  double worst_ratio[2] = {0, 0};
  std::printf("%6s %7s %9s | %9s %9s | %9s %9s   (relative errors; forward / automatic)\n", "n", "polar", "T",
              "double", "", "float", "");
  for (int n : {10, 100, 1000, 10000}) {
    // The axis inside, then 0.5 to 8 lobe widths (1/sqrt(n)) outside the nearest vertex, then far.
    const double width = 1 / std::sqrt(double(n));
    std::vector<double> polars = {0.0, kPi / 2};
    for (double offset : {0.5 * width, 1.5 * width, 3 * width, 5 * width, 8 * width, 0.3, 0.6})
      if (radius + offset < kPi / 2) polars.push_back(radius + offset);
    std::sort(polars.begin(), polars.end());
    polars.erase(std::unique(polars.begin(), polars.end(), [](double a, double b) { return b - a < 1e-9; }),
                 polars.end());
    for (double polar : polars) {
      const V axis = float_exact(frame.at(polar, 0.3));  // towards vertex 0: polar - radius from it
      const Reference reference = testing::phong_lobe_reference(vertices, normal, axis, n, polar > radius);
      const long double exact = (n + 2) / (2 * std::numbers::pi_v<long double>) * reference.times_cosine;
      const double reference_error =
          static_cast<double>(reference.error / std::fmax(std::fabs(reference.times_cosine), 1e-300L));
      if (reference_error > 1e-10 || std::fabs(exact) < 1e-300L) {
        std::printf("%6d %7.3f  (skipped: exact %.2Le, quadrature error %.1e)\n", n, polar, exact, reference_error);
        continue;
      }
      const bool in_float_range = std::fabs(exact) >= 1e-30L;
      // T from the region's boundary (the axis is outside the region for polar > radius).
      auto region = clip_polygon_to_hemisphere(clip_polygon_to_hemisphere(light_double, normal), axis);
      double peak = polar < radius ? 1 : 0;
      for (int i = 0; i < region.size; ++i)
        for (int s = 0; s <= 4000; ++s) {
          const V p = normalize(normalize(region[i]) * (1 - s / 4000.0) + normalize(region.next(i)) * (s / 4000.0));
          peak = std::fmax(peak, dot(p, normalize(axis)));
        }
      const double t_power = std::pow(peak, n);
      double errors[2][2];
      for (int route = 0; route < 2; ++route) {
        const auto method = route == 0 ? AxialMomentMethod::forward_recurrence : AxialMomentMethod::automatic;
        errors[0][route] = relative_error(
            integrate_phong_over_polygon_light(light_double, normal, axis, n, LightSidedness::one_sided, method)
                .brdf_times_cosine, exact, 1e-300L);
        errors[1][route] = relative_error(
            integrate_phong_over_polygon_light(light_float, Vector3<float>(normal), Vector3<float>(axis), n,
                                               LightSidedness::one_sided, method).brdf_times_cosine, exact, 1e-30L);
      }
      if (!in_float_range) errors[1][0] = errors[1][1] = std::numeric_limits<double>::quiet_NaN();
      std::printf("%6d %7.3f %9.2e | %9.2e %9.2e | %9.2e %9.2e\n", n, polar, t_power, errors[0][0], errors[0][1],
                  errors[1][0], errors[1][1]);
      const double epsilon[2] = {std::numeric_limits<double>::epsilon(), std::numeric_limits<float>::epsilon()};
      for (int precision = 0; precision < (in_float_range ? 2 : 1); ++precision) {
        const double model = n * epsilon[precision] / t_power;
        if (model < 1) worst_ratio[precision] = std::fmax(worst_ratio[precision], errors[precision][0] / model);
      }
      const testing::ArvoErrorBound bound = automatic_bound(n);
      EXPECT_LE(errors[0][1], bound.double_error + 10 * reference_error) << "n=" << n << " polar " << polar;
      if (in_float_range)
        EXPECT_LE(errors[1][1], bound.float_error + 10 * reference_error) << "n=" << n << " polar " << polar;
    }
  }
  std::printf("forward recurrence: worst error / (n eps / T), where n eps / T < 1: double %.2f, float %.2f\n",
              worst_ratio[0], worst_ratio[1]);
  EXPECT_LE(worst_ratio[0], 1.0);
  EXPECT_LE(worst_ratio[1], 1.0);
}

}  // namespace
}  // namespace shclip
