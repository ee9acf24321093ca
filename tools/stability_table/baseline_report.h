// The baselines' section of docs/stability.md and their CSV (docs/stability-baselines.csv), from a
// run of the baseline suite (cpu_reference/testing/baseline_stability.h).
#pragma once

#include <string>
#include <vector>

#include "testing/baseline_stability.h"

namespace shclip::testing {

// A target over the baseline suite: an integrator within its documented bound on every case
// without a documented limit, and finite (no NaN, Inf or rejection) on every case.
struct BaselineTargetOutcome {
  std::string description;
  const BaselineIntegrator* integrator = nullptr;
  bool met = true;
  std::string failing_cases;  // each case above the bound or not finite, with its error
  std::string worst_case;
  double worst_error = 0;
  double worst_bound = 0;  // the bound on that case
};
std::vector<BaselineTargetOutcome> evaluate_baseline_targets(const BaselineSuite& suite);

// The Markdown section (starting with "## Baselines").
std::string baseline_markdown(const BaselineSuite& suite);

// One row per case and integrator of its kind.
std::string baseline_csv(const BaselineSuite& suite);

}  // namespace shclip::testing
