// The baselines' part of the stability suite (cpu_reference/testing/baseline_stability.h): Arvo's
// Phong moments up to n = 10^4 and LTC down to roughness 0.01, in double, float and the GLSL
// compiled as C++, against the ground truth. Asserts what docs/stability.md's "Baselines" section
// reports: every route finite on every case, the guarded routes within their documented bounds,
// the documented limits within the figures arvo_phong.h states, and the unguarded forward
// recurrence failing where the guard is needed.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "glsl_baselines.h"
#include "shclip/ltc.h"
#include "testing/baseline_stability.h"

namespace shclip::testing {
namespace {

const BaselineSuite& suite() {
  static const BaselineSuite instance = [] {
    std::vector<BaselineIntegrator> integrators = cpu_baseline_integrators();
    for (BaselineIntegrator& integrator : glsl_baseline_integrators()) integrators.push_back(std::move(integrator));
    return run_baseline_suite(baseline_cases(load_ltc_table(SHCLIP_LTC_TABLE_PATH)), std::move(integrators), 0);
  }();
  return instance;
}

TEST(BaselineStability, CoversTheIssuesRanges) {
  int highest_exponent = 0;
  double lowest_roughness = 1;
  for (const BaselineCase& c : suite().cases) {
    if (c.kind == BaselineKind::arvo_phong) highest_exponent = std::max(highest_exponent, c.exponent);
    else lowest_roughness = std::min(lowest_roughness, c.roughness);
  }
  EXPECT_EQ(highest_exponent, 10000);
  EXPECT_EQ(lowest_roughness, 0.01);
  EXPECT_GE(suite().integrators.size(), 6u);
}

TEST(BaselineStability, ReferencesAreConverged) {
  for (const BaselineCaseResult& r : suite().results) {
    EXPECT_TRUE(std::isfinite(static_cast<double>(r.reference.value))) << r.baseline_case->name();
    // The worst, 3e-8, is the 8-gon across the horizon at n = 10^4 (docs/stability.md lists it).
    EXPECT_LE(r.reference.relative_error_estimate, 1e-7) << r.baseline_case->name();
  }
}

TEST(BaselineStability, EveryRouteIsFiniteOnEveryCase) {
  const BaselineSuite& s = suite();
  for (const BaselineCaseResult& r : s.results)
    for (std::size_t i = 0; i < s.integrators.size(); ++i) {
      if (s.integrators[i].kind != r.baseline_case->kind) continue;
      const BaselineMeasurement& m = r.measurements[i];
      EXPECT_FALSE(m.non_finite) << s.integrators[i].name << " " << s.integrators[i].precision << ": "
                                 << r.baseline_case->name();
      EXPECT_EQ(m.rejected, "") << s.integrators[i].name << ": " << r.baseline_case->name();
      // Nothing of the lobe on the light: exactly zero, whatever the route.
      if (r.baseline_case->configuration == "behind") {
        EXPECT_EQ(m.value, 0.0) << r.baseline_case->name();
      }
    }
}

TEST(BaselineStability, GuardedRoutesMeetTheirDocumentedBounds) {
  const BaselineSuite& s = suite();
  int checked = 0;
  for (std::size_t i = 0; i < s.integrators.size(); ++i) {
    if (!s.integrators[i].guarded) continue;
    for (const BaselineCaseResult& r : s.results) {
      if (r.baseline_case->kind != s.integrators[i].kind || !r.baseline_case->documented_limit.empty()) continue;
      EXPECT_LE(r.measurements[i].error, baseline_error_bound(s.integrators[i], r))
          << s.integrators[i].name << " " << s.integrators[i].precision << ": " << r.baseline_case->name();
      ++checked;
    }
  }
  EXPECT_GT(checked, 300);
}

// The worst relative errors arvo_phong.h states for its known limits, per precision (the figures
// there, rounded up in their last digit).
double stated_limit_figure(const BaselineCase& c, const std::string& precision) {
  const bool in_float = precision == "float";
  if (c.geometry == "quad_1e-3_above_horizon") return in_float ? 6.0e-2 : 1.7e-10;
  if (c.geometry == "sliver_1e-5_rad") return in_float ? 0.15 : 1.7e-9;
  return in_float ? 1.6e-4 : 1.2e-8;  // the small region cut by the lobe's horizon
}

TEST(BaselineStability, DocumentedLimitsStayWithinTheStatedFigures) {
  const BaselineSuite& s = suite();
  int checked = 0;
  for (std::size_t i = 0; i < s.integrators.size(); ++i) {
    if (!s.integrators[i].guarded || s.integrators[i].kind != BaselineKind::arvo_phong) continue;
    for (const BaselineCaseResult& r : s.results) {
      if (r.baseline_case->kind != BaselineKind::arvo_phong || r.baseline_case->documented_limit.empty()) continue;
      EXPECT_LE(r.measurements[i].error, stated_limit_figure(*r.baseline_case, s.integrators[i].precision))
          << s.integrators[i].name << " " << s.integrators[i].precision << ": " << r.baseline_case->name();
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

// The guard matters: Arvo's published forward recurrence loses every digit where the lobe points
// away from the light at high exponents, and `automatic` stays within its bound on the same cases.
TEST(BaselineStability, TheForwardRecurrenceBreaksWhereTheGuardIsNeeded) {
  const BaselineSuite& s = suite();
  for (const char* precision : {"double", "float"}) {
    int forward = -1, automatic = -1;
    for (std::size_t i = 0; i < s.integrators.size(); ++i) {
      if (s.integrators[i].precision != precision || s.integrators[i].kind != BaselineKind::arvo_phong) continue;
      if (s.integrators[i].name.starts_with("arvo, forward")) forward = int(i);
      if (s.integrators[i].name.starts_with("arvo (automatic")) automatic = int(i);
    }
    ASSERT_GE(forward, 0);
    ASSERT_GE(automatic, 0);
    for (const BaselineCaseResult& r : s.results) {
      const BaselineCase& c = *r.baseline_case;
      if (c.kind != BaselineKind::arvo_phong || c.geometry != "triangle_0.4_rad" || c.configuration != "sideways" ||
          c.exponent < 100 || c.exponent > 1000)
        continue;
      EXPECT_GT(r.measurements[forward].error, 1.0) << precision << " " << c.name();
      EXPECT_LE(r.measurements[automatic].error, baseline_error_bound(s.integrators[automatic], r))
          << precision << " " << c.name();
    }
  }
}

}  // namespace
}  // namespace shclip::testing
