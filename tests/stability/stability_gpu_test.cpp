// The stability suite's GPU columns (tools/stability_table/gpu_integrators.h): the GLSL library's
// query shader, Legendre and ZHF integrators, on this machine's OpenGL and Vulkan drivers (llvmpipe and
// lavapipe in CI), every case at orders 1..16, against the ground truth (label gpu, stability).
// A CPU driver runs with the loop budget its backend sets (SHCLIP_SMALL_POLYGON_LOOP_BUDGET): a
// polygon whose small-polygon rule would exceed it takes the boundary formulas instead, with
// their float error. Since the rule sums its nodes four at a time (a quarter of the loop
// iterations, glsl/README.md) the Legendre columns meet the float Legendre target (<= 1e-4 for
// N <= 16, thin slivers <= 1e-2) on every case, CPU drivers included, and it is asserted on every
// case (until then three long slivers missed it there, asserted as known gaps). The ZHF columns
// are held to no NaN, Inf or rejection only: that route breaks down by construction (docs/stability.md).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "gpu_integrators.h"
#include "testing/stability_cases.h"

namespace shclip::testing {
namespace {

constexpr int kGpuMaxOrder = 16;

// The GPU columns on every case.
StabilitySuite gpu_suite() {
  GpuStabilityOptions gpu_options;
  gpu_options.max_order = kGpuMaxOrder;
  gpu_options.show_progress = true;
  const std::vector<StabilityCase> cases = stability_cases();
  StabilitySuite s = run_stability_suite(cases, gpu_stability_integrators(cases, nullptr, gpu_options), {});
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

// Every column: no NaN, Inf or rejection; the Legendre columns: the float target on every case.
TEST(StabilityGpu, FloatTargetIsMetOnEveryCaseAndNoNanOrRejection) {
  const StabilitySuite s = gpu_suite();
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
      if (!is_gpu_legendre_column_name(s.integrators[i].name)) continue;  // ZHF: no NaN, no rejection
      EXPECT_LE(max_error_up_to(series, target.max_order), target.bound(c))
          << target.description << ": " << s.integrators[i].name << " on " << c.name;
    }
  }
  if (run == 0) GTEST_SKIP() << "no GPU column could run here";
}

}  // namespace
}  // namespace shclip::testing
