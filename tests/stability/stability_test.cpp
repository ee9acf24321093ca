// The numerical stability suite (issue 4): every named hard case (cpu_reference/testing/
// stability_cases.h) recomputed against the ground truth with every CPU integrator and the GLSL
// library compiled as C++, and the issue's targets asserted on every case (label stability). The
// last known gaps (exact hemispheres; a triangle edge of pi - 1e-5 rad in float) were closed in
// polygon_solid_angle; a target missed again must be fixed or listed here as a known gap with its
// own test (label known-gap) asserting the figure reached.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "glsl_integrators.h"
#include "shclip/errors.h"
#include "shclip/ground_truth.h"
#include "shclip/lobe_directions.h"
#include "shclip/polygon_integrator.h"
#include "shclip/solid_angle.h"
#include "shclip/spherical_polygon.h"
#include "shclip/vector3.h"
#include "testing/stability_cases.h"

namespace shclip::testing {
namespace {


std::vector<StabilityIntegrator> all_integrators() {
  std::vector<StabilityIntegrator> integrators = cpu_stability_integrators();
  for (StabilityIntegrator& integrator : glsl_stability_integrators()) integrators.push_back(std::move(integrator));
  return integrators;
}

// The whole suite, computed once per process (the test binary runs as one ctest per label).
const StabilitySuite& suite() {
  static const StabilitySuite instance = [] {
    StabilitySuiteOptions options;
    options.show_progress = true;
    StabilitySuite s = run_stability_suite(stability_cases(), all_integrators(), options);
    std::printf("stability suite: %zu cases, %zu integrators, %.1f s\n", s.cases.size(), s.integrators.size(),
                s.seconds);
    return s;
  }();
  return instance;
}

bool is_float_exact(const Vector3<double>& v) { return Vector3<double>(Vector3<float>(v)) == v; }

TEST(Stability, CasesCoverTheIssuesList) {
  const std::vector<StabilityCase> cases = stability_cases();
  std::map<std::string, int> per_category;
  std::set<std::string> names;
  for (const StabilityCase& c : cases) {
    ++per_category[c.category];
    EXPECT_TRUE(names.insert(c.name).second) << "duplicate name " << c.name;
    for (const auto& v : c.vertices) EXPECT_TRUE(is_float_exact(v)) << c.name;
    for (const auto& v : c.unclipped_vertices) EXPECT_TRUE(is_float_exact(v)) << c.name;
    if (!c.vertices.empty()) {
      std::vector<Vector3<float>> vertices;
      for (const auto& v : c.vertices) vertices.push_back(Vector3<float>(v));
      EXPECT_NO_THROW(make_spherical_polygon<float>(vertices)) << c.name;
    }
    EXPECT_EQ(c.vertices.empty(), c.zero_area && c.horizon_normal.has_value()) << c.name;
  }
  for (const char* category : {"tiny", "huge", "sliver", "collinear", "long-edge", "duplicate", "distance", "axis",
                               "lobe-direction", "horizon", "below-horizon", "in-plane", "grazing-lobe"})
    EXPECT_GT(per_category[category], 0) << category;
  // The named sizes: tiny solid angles, huge ones, slivers' widths.
  const auto omega = [&](const std::string& name) {
    for (const StabilityCase& c : cases)
      if (c.name == name) return double(polygon_solid_angle(make_spherical_polygon<double>(c.vertices)));
    ADD_FAILURE() << name;
    return 0.0;
  };
  EXPECT_NEAR(omega("tiny_triangle_1e-10_sr"), 1e-10, 0.05e-10);
  EXPECT_NEAR(omega("tiny_triangle_1e-8_sr"), 1e-8, 0.05e-8);
  EXPECT_GT(omega("hemisphere_minus_1e-3"), 2 * std::numbers::pi - 0.05);
  EXPECT_LT(omega("hemisphere_minus_1e-3"), 2 * std::numbers::pi);
  EXPECT_GT(omega("crown_above_2pi"), 2 * std::numbers::pi);
  EXPECT_GT(omega("deep_crown_above_2pi"), 2 * std::numbers::pi);
  EXPECT_LT(omega("cap_clockwise_around_minus_z"), -2.5);
  // Sliver width ~ 2 area / length: within 10% of the named height (float rounding moves it).
  EXPECT_NEAR(2 * omega("sliver_1e-6_rad") / 0.5, 1e-6, 1e-7);
  EXPECT_NEAR(2 * omega("sliver_1e-4_rad") / 0.5, 1e-4, 1e-5);
  // The lobe-direction cases sit on the actual ZHF directions (to float rounding).
  const auto& lobes = zonal_lobe_directions<double>();
  for (const StabilityCase& c : cases) {
    if (c.name != "vertex_on_lobe_direction_39") continue;
    double nearest = 1;
    for (const auto& v : c.vertices) nearest = std::fmin(nearest, length(normalize(v) - lobes[39]));
    EXPECT_LT(nearest, 1e-7);
  }
}

TEST(Stability, ReferencesAreFarMoreAccurateThanTheTargets) {
  for (const StabilityCaseResult& r : suite().results) {
    std::printf("%-40s Omega %-10.3g reference error %.1e%s, %lld evaluations, %.1f s\n",
                r.stability_case->name.c_str(), r.reference.solid_angle, r.reference.relative_error_estimate,
                r.stability_case->zero_area ? " (abs)" : "", r.reference.integrand_evaluations, r.reference.seconds);
    EXPECT_LE(r.reference.relative_error_estimate, 1e-14) << r.stability_case->name;
    // An independent check of the reference's solid angle, by a closed form instead of quadrature:
    // the quadrature's own fan (apex, v_i, v_i+1), each triangle by Van Oosterom & Strackee in long
    // double (l'Huilier's theorem is ill-conditioned on slivers).
    const StabilityCase& c = *r.stability_case;
    if (!c.zero_area && !c.vertices.empty()) {
      const ground_truth::Direction apex = normalize(ground_truth::Direction(c.fan_apex));
      long double fan = 0;
      for (size_t i = 0; i < c.vertices.size(); ++i) {
        const ground_truth::Direction a = normalize(ground_truth::Direction(c.vertices[i]));
        const ground_truth::Direction b = normalize(ground_truth::Direction(c.vertices[(i + 1) % c.vertices.size()]));
        const long double det = determinant(apex, a - apex, b - apex);
        fan -= 2 * std::atan2(det, 1 + dot(apex, a) + dot(a, b) + dot(b, apex));
      }
      EXPECT_NEAR(r.reference.solid_angle, double(fan), 1e-12 * std::fabs(r.reference.solid_angle)) << c.name;
    }
  }
}

TEST(Stability, NoIntegratorGivesNanOrInfOrRejectsAValidCase) {
  const StabilitySuite& s = suite();
  for (size_t i = 0; i < s.integrators.size(); ++i)
    for (const StabilityCaseResult& r : s.results)
      for (const StabilityMeasurement& m : r.measurements[i]) {
        EXPECT_FALSE(m.non_finite) << s.integrators[i].name << " " << s.integrators[i].precision << " on "
                                   << r.stability_case->name << " at order " << m.order;
        EXPECT_EQ(m.rejected, "") << s.integrators[i].name << " " << s.integrators[i].precision << " on "
                                  << r.stability_case->name << " at order " << m.order;
      }
}

TEST(Stability, TargetsAreMetOnEveryCase) {
  const StabilitySuite& s = suite();
  std::vector<std::string> glsl_legendre_names;
  if (glsl_as_cpp_available()) glsl_legendre_names.push_back(kGlslAsCppLegendreName);
  const auto targets = stability_targets(glsl_legendre_names);
  for (const StabilityTarget& target : targets) {
    const int index = s.index_of(target.integrator, target.precision);
    ASSERT_GE(index, 0) << target.integrator;
    for (const StabilityCaseResult& r : s.results) {
      const StabilityCase& c = *r.stability_case;
      const auto& series = r.measurements[index];
      ASSERT_FALSE(series.empty()) << c.name;
      EXPECT_LE(max_error_up_to(series, target.max_order), target.bound(c))
          << target.description << ": " << target.integrator << " " << target.precision << " on " << c.name;
    }
  }
}

TEST(Stability, ZhfGuardFallsBackToLegendreAboveTheMeasuredStableOrder) {
  const StabilitySuite& s = suite();
  EXPECT_EQ(max_stable_order<double>(IntegrationMethod::legendre), kMaxOrder);
  EXPECT_EQ(max_stable_order<float>(IntegrationMethod::legendre), kMaxOrder);
  for (const std::string precision : {"double", "float"}) {
    const bool single = precision == "float";
    const double target = single ? 1e-4 : 1e-10;
    const int limit = single ? max_stable_order<float>(IntegrationMethod::zonal_harmonic_factorization)
                             : max_stable_order<double>(IntegrationMethod::zonal_harmonic_factorization);
    const int raw = s.index_of("zhf, boundary formulas (unguarded)", precision);
    const int guarded = s.index_of("zhf (public route, guarded)", precision);
    const int legendre = s.index_of("legendre", precision);
    // The limit is where the route's own error crosses the target: within it at the limit, above it
    // within two orders (the crossing order moves by one with the compiler's rounding in float), on
    // the cases that judge it.
    double at_limit = 0, above_limit = 0;
    for (const StabilityCaseResult& r : s.results) {
      if (!judges_order_limits(s, r, precision)) continue;
      for (const StabilityMeasurement& m : r.measurements[raw]) {
        if (m.order == limit) at_limit = std::fmax(at_limit, m.error);
        if (m.order == limit + 1 || m.order == limit + 2) above_limit = std::fmax(above_limit, m.error);
      }
    }
    std::printf("zhf %s: error %.2g at its max_stable_order %d, %.2g at %d..%d (target %.0e)\n", precision.c_str(),
                at_limit, limit, above_limit, limit + 1, limit + 2, target);
    EXPECT_LE(at_limit, target) << precision;
    EXPECT_GT(above_limit, target) << precision;
    // The public route is the ZHF route up to the limit and the Legendre route above it.
    for (const StabilityCaseResult& r : s.results) {
      if (r.stability_case->lobe) continue;  // no unguarded single-lobe entry point: checked below
      for (size_t k = 0; k < r.measurements[guarded].size(); ++k) {
        const StabilityMeasurement& m = r.measurements[guarded][k];
        const auto& expected = m.order <= limit ? r.measurements[raw] : r.measurements[legendre];
        ASSERT_LT(k, expected.size());
        EXPECT_EQ(m.error, expected[k].error) << r.stability_case->name << " " << precision << " order " << m.order;
      }
    }
  }
  // The cached expansion and the single-lobe path are guarded too; integrate_unguarded is not.
  const std::vector<Vector3<double>> triangle = {{0.9, 0.1, 0.4}, {0.2, 0.3, 1.0}, {0.1, 0.9, 0.2}};
  const auto polygon = make_spherical_polygon<double>(triangle);
  const int order = 30;
  std::vector<double> coefficients(order * order);
  for (size_t i = 0; i < coefficients.size(); ++i) coefficients[i] = std::sin(1.0 + 0.7 * double(i));
  const ZonalHarmonicExpansion<double> expansion(order, coefficients);
  const double legendre_value = expansion.integrate(polygon, IntegrationMethod::legendre);
  EXPECT_EQ(expansion.integrate(polygon, IntegrationMethod::zonal_harmonic_factorization), legendre_value);
  EXPECT_NE(expansion.integrate_unguarded(polygon, IntegrationMethod::zonal_harmonic_factorization), legendre_value);
  const LobeShape<double> lobe{LobeKind::henyey_greenstein, 1, 0.7};
  const Vector3<double> axis(0.3, 0.4, 0.87);
  EXPECT_EQ(integrate_zonal_lobe_over_polygon(polygon, lobe, axis, order, IntegrationMethod::zonal_harmonic_factorization),
            integrate_zonal_lobe_over_polygon(polygon, lobe, axis, order, IntegrationMethod::legendre));
  EXPECT_NE(integrate_zonal_lobe_over_polygon(polygon, lobe, axis, 10, IntegrationMethod::zonal_harmonic_factorization),
            integrate_zonal_lobe_over_polygon(polygon, lobe, axis, 10, IntegrationMethod::legendre));
}

}  // namespace
}  // namespace shclip::testing
