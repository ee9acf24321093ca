// The stability suite's GPU columns (tools/stability_table/gpu_integrators.h): the GLSL library's
// query shader, Legendre integrator, on this machine's OpenGL and Vulkan drivers (llvmpipe and
// lavapipe in CI), every case at orders 1..16, against the ground truth (label gpu, stability).
// A CPU driver runs with the loop budget its backend sets (SHCLIP_SMALL_POLYGON_LOOP_BUDGET): a
// polygon whose small-polygon rule would exceed it takes the boundary formulas instead, with
// their float error. The float Legendre target (<= 1e-4 for N <= 16, thin slivers <= 1e-2) is
// asserted on every case where it is met; the cases where it is not are the known gaps below
// (KnownGap.*, label known-gap), which assert the figure reached.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "gpu_integrators.h"
#include "testing/stability_cases.h"

namespace shclip::testing {
namespace {

constexpr int kGpuMaxOrder = 16;

// The cases where a CPU driver misses the float target, with the figure reached there for N <= 16
// (measured on llvmpipe, Mesa 22.3.6: shclip-stability-table --gpu-backends gl).
struct KnownGap {
  std::string case_name;
  double reached;
};
// The thin-polygon rule on long slivers (a light seen from just off its plane among them) takes
// more loop iterations than the budget at some orders, so those orders take the boundary formulas:
// their errors are those of the C++ float "boundary formulas only" column (docs/stability.md), not
// a corruption by the loop limit. (Since the SH basis sum runs four bands per loop iteration, the
// 16-vertex tiny star, the 1e-6 rad sliver and needle and the 3e-3 rad sliver fit the budget and
// meet the target.)
const std::vector<KnownGap> kKnownGaps = {
    {"long_sliver_1e-5_rad", 2.67e-2},
    {"sliver_quad_1e-5_rad", 1.60e-2},
    {"shading_point_1e-6_off_light_plane", 3.93e-1},
};

const KnownGap* known_gap(const std::string& name) {
  for (const KnownGap& gap : kKnownGaps)
    if (gap.case_name == name) return &gap;
  return nullptr;
}

// The GPU columns on the cases passing `filter` (all when null).
StabilitySuite gpu_suite(const std::function<bool(const StabilityCase&)>& filter) {
  GpuStabilityOptions gpu_options;
  gpu_options.max_order = kGpuMaxOrder;
  gpu_options.show_progress = true;
  const std::vector<StabilityCase> cases = stability_cases();
  StabilitySuiteOptions options;
  options.case_filter = filter;
  StabilitySuite s = run_stability_suite(cases, gpu_stability_integrators(cases, filter, gpu_options), options);
  for (const StabilityIntegrator& integrator : s.integrators)
    std::printf("%s: %s\n", integrator.name.c_str(),
                integrator.not_run_reason.empty() ? integrator.device.c_str() : integrator.not_run_reason.c_str());
  return s;
}

bool skip_if_not_run(const StabilityIntegrator& integrator) {
  if (integrator.not_run_reason.empty()) return false;
  if (std::getenv("SHCLIP_REQUIRE_GPU_BACKENDS")) ADD_FAILURE() << integrator.name << ": " << integrator.not_run_reason;
  return true;
}

TEST(StabilityGpu, FloatTargetIsMetOnEveryOtherCaseAndNoNanOrRejection) {
  const StabilitySuite s = gpu_suite(nullptr);
  const StabilityTarget target = stability_targets({kGlslOnOpenGlLegendreName}).back();
  int run = 0;
  for (size_t i = 0; i < s.integrators.size(); ++i) {
    if (skip_if_not_run(s.integrators[i])) continue;
    ++run;
    for (const StabilityCaseResult& r : s.results) {
      const StabilityCase& c = *r.stability_case;
      const auto& series = r.measurements[i];
      if (series.empty()) {  // only a case that starts above the orders run (grazing_phong_20: N >= 21)
        EXPECT_GT(c.min_order, kGpuMaxOrder) << c.name;
        continue;
      }
      EXPECT_FALSE(any_failure_up_to(series, kGpuMaxOrder)) << s.integrators[i].name << " on " << c.name;
      if (known_gap(c.name) && is_cpu_driver_column(s.integrators[i])) continue;
      EXPECT_LE(max_error_up_to(series, target.max_order), target.bound(c))
          << target.description << ": " << s.integrators[i].name << " on " << c.name;
    }
  }
  if (run == 0) GTEST_SKIP() << "no GPU column could run here";
}

// Known gaps: the target missed on a CPU driver, and the figure reached asserted (a change that
// closes a gap fails here: move the case out of the list).
TEST(KnownGap, GpuColumnsOnCpuDriversMissTheFloatTargetOnTheseCases) {
  const StabilitySuite s = gpu_suite([](const StabilityCase& c) { return known_gap(c.name) != nullptr; });
  const StabilityTarget target = stability_targets({kGlslOnOpenGlLegendreName}).back();
  int run = 0;
  for (size_t i = 0; i < s.integrators.size(); ++i) {
    if (skip_if_not_run(s.integrators[i]) || !is_cpu_driver_column(s.integrators[i])) continue;
    ++run;
    for (const StabilityCaseResult& r : s.results) {
      const KnownGap* gap = known_gap(r.stability_case->name);
      if (!gap) continue;
      const double error = max_error_up_to(r.measurements[i], target.max_order);
      std::printf("%s on %s: %.2e (target %.0e: %s)\n", s.integrators[i].name.c_str(), gap->case_name.c_str(), error,
                  target.bound(*r.stability_case), target.description.c_str());
      EXPECT_GT(error, target.bound(*r.stability_case)) << "the gap closed: " << gap->case_name;
      EXPECT_LE(error, 2 * gap->reached) << gap->case_name;
    }
  }
  if (run == 0) GTEST_SKIP() << "no GPU column on a CPU driver here";
}

}  // namespace
}  // namespace shclip::testing
