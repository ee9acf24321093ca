// The numerical stability suite (issue 4): named hard cases for every integrator, their expected
// values from the independent ground truth, and the measurement of each integrator on each case.
// Used by tests/stability (which asserts the targets) and by `shclip-stability-table` (which writes
// docs/stability.md and docs/stability.csv). Not part of the installed library.
//
// Cases. Each is a polygon with vertex coordinates exactly representable in float (so a float
// integrator sees exactly the polygon the ground truth integrates, and the error measured is the
// integrator's own), in one category: tiny, huge, sliver, collinear, long-edge, duplicate,
// distance, axis, lobe-direction, horizon, below-horizon, in-plane, grazing-lobe. Horizon cases are
// clipped first (clip_polygon_to_hemisphere in double, then every clipped coordinate rounded to
// float): the clipped polygon is the case, and the ground truth integrates over its region. A case
// clipped away entirely keeps its unclipped polygon and normal, and each integrator clips it in
// its own precision (the result must be zero). Lobe-direction cases are built on the actual ZHF lobe
// directions (lobe_directions.h). Grazing-lobe cases integrate one zonal lobe
// (integrate_zonal_lobe_over_polygon) around the mirror direction of a grazing view, instead of
// projecting onto the SH basis.
//
// Expected values. Projection cases: all 40^2 SH basis integrals, by ground_truth::integrate_over_
// polygon (SH evaluated and accumulated in long double). Lobe cases: the clamped Phong lobe over the polygon clipped (in double) to the
// lobe's hemisphere, or the integrals of P_l(axis . u), l < 40, for Henyey-Greenstein truncations.
// Each reference carries the quadrature's error estimate; the suite requires it below 1e-14 of
// the region's solid angle (absolute, for zero-area cases). Nothing is cached on disk.
//
// Error metric (the core issue's): max over the order^2 basis integrals of |I - I_exact| / Omega,
// with Omega the solid angle of the region integrated; for a lobe case |value - exact| / Omega.
// For a zero-area case (Omega = 0: a polygon in a plane through the shading point, one clipped
// away) the absolute error is used instead.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "shclip/vector3.h"
#include "shclip/zonal_lobes.h"

namespace shclip::testing {

// The largest order measured in double, in float by the GLSL library (its generated-table limit),
// and in float by the C++ reference (its own limit, as in double).
inline constexpr int kStabilityMaxOrderDouble = 40;
inline constexpr int kStabilityMaxOrderFloat = 24;
inline constexpr int kStabilityMaxOrderCppFloat = 40;

struct StabilityLobe {
  LobeShape<double> shape;  // clamped_cosine, phong (integer exponent) or henyey_greenstein
  Vector3<double> axis;     // float-exact, so unit only to float rounding (normalised where used)
};

struct StabilityCase {
  std::string name;         // short identifier, e.g. "tiny_1e-10_sr"
  std::string category;     // "tiny", "huge", "sliver", ...
  std::string description;  // one sentence for the table
  // The polygon integrated (directions, float-exact; counter-clockwise seen from the centre unless
  // the description says otherwise). Empty when a horizon case is clipped away entirely.
  std::vector<Vector3<double>> vertices;
  // Horizon cases: the polygon before clipping and the surface normal it was clipped against.
  std::vector<Vector3<double>> unclipped_vertices;
  std::optional<Vector3<double>> horizon_normal;
  // A direction inside the region (the ground truth's fan apex: see ground_truth.h).
  Vector3<double> fan_apex;
  // A sliver much thinner than long, thinner than 1e-3 rad (its float target is 1e-2, not 1e-4).
  bool thin_sliver = false;
  // The region has zero area: the error is absolute.
  bool zero_area = false;
  // Orders min_order .. max (40 in double and in the C++ float integrators, 24 in the GLSL ones) apply.
  int min_order = 1;
  // A lobe case (integrate_zonal_lobe_over_polygon) instead of a projection case.
  std::optional<StabilityLobe> lobe;
};

// Every case of the suite, in table order. Deterministic: built from closed-form geometry.
std::vector<StabilityCase> stability_cases();

// The expected values of one case.
struct StabilityReference {
  // Projection case: the 40^2 basis integrals. Lobe case: the lobe integral for a clamped lobe
  // (one value, every order), or S_l(axis), l < 40, for a truncated lobe.
  std::vector<long double> values;
  double solid_angle = 0;             // Omega of the region (signed; 0 for zero-area cases)
  double error_estimate = 0;          // the quadrature's estimate, absolute
  double relative_error_estimate = 0; // error_estimate / |Omega| (absolute for zero-area cases)
  long long integrand_evaluations = 0;
  double seconds = 0;
};
StabilityReference compute_stability_reference(const StabilityCase& stability_case);

// The exact value a lobe case should give at `order` (from its reference).
long double expected_lobe_value(const StabilityCase& stability_case, const StabilityReference& reference,
                                int order);

// One integrator under test, in one precision. `evaluate` writes the order^2 basis integrals of a
// projection case (or the lobe integral, for a lobe case, in values[0]), converted to double, and
// returns false if the integrator does not apply to the case (e.g. a boundary-formula entry point
// for a lobe case). It may throw (a rejection counts as a failure on these valid cases).
struct StabilityIntegrator {
  std::string name;       // e.g. "legendre", "zhf (boundary formulas)"
  std::string precision;  // "double" or "float"
  int max_order = kStabilityMaxOrderDouble;
  std::function<bool(const StabilityCase&, int order, double* values)> evaluate;
  // Set for an integrator that is listed but not run here (e.g. GLSL on OpenGL / Vulkan, which
  // needs a GPU): the reason, shown in the table instead of figures.
  std::string not_run_reason;
  // Where a GPU column ran: the driver and device, and what it cost (empty for the CPU ones).
  std::string device;
};

// The C++ reference's integrators, float and double: the public route (Legendre with the
// small-polygon rule), Legendre by boundary formulas only, the ZHF route by boundary formulas (the
// paper's route, unguarded) and the public ZHF route (guarded, polygon_integrator.h).
std::vector<StabilityIntegrator> cpu_stability_integrators();

// The result of one integrator on one case: per order, the error and whether any value was
// non-finite (NaN or Inf) or the integrator threw.
struct StabilityMeasurement {
  int order = 0;
  double error = 0;         // the metric above; +inf if non-finite or rejected
  bool non_finite = false;  // some value was NaN or Inf
  std::string rejected;     // non-empty: the integrator threw this message
};

struct StabilityCaseResult {
  const StabilityCase* stability_case = nullptr;
  StabilityReference reference;
  // [integrator][k]: one measurement per applicable order, ascending; empty if not applicable or
  // not run.
  std::vector<std::vector<StabilityMeasurement>> measurements;
};

// The largest error of a measurement series over orders <= max_order (0 if none apply), and whether
// any of those had a non-finite value or a rejection.
double max_error_up_to(const std::vector<StabilityMeasurement>& series, int max_order);
bool any_failure_up_to(const std::vector<StabilityMeasurement>& series, int max_order);

struct StabilitySuiteOptions {
  int threads = 0;             // 0: one per hardware thread
  bool show_progress = false;  // progress lines on stderr
  // Only the cases whose names pass this filter (all when empty).
  std::function<bool(const StabilityCase&)> case_filter;
};

struct StabilitySuite {
  std::vector<StabilityCase> cases;
  std::vector<StabilityIntegrator> integrators;
  std::vector<StabilityCaseResult> results;  // one per case, in case order
  double seconds = 0;
  int index_of(const std::string& integrator_name, const std::string& precision) const;  // -1 if none
};

// A target of the issue: an integrator (by name and precision) must stay within bound(case) at
// every order <= max_order of every case. The float Legendre target holds for the C++ reference
// and for the GLSL library alike, so it is listed once per integrator it applies to.
struct StabilityTarget {
  std::string description;  // e.g. "Legendre double <= 1e-10 for N <= 30"
  std::string integrator;
  std::string precision;
  int max_order = 0;
  std::function<double(const StabilityCase&)> bound;
};
// The targets: Legendre double <= 1e-10 for N <= 30 on every case; Legendre float <= 1e-4
// for N <= 16 on every case except slivers thinner than 1e-3 rad, <= 1e-2 on those; for the
// integrators named (the public route, and each GLSL Legendre integrator of
// `glsl_legendre_names` that is in the suite and run: the GLSL library compiled as C++, on OpenGL,
// on Vulkan). No NaN/Inf applies to every integrator (checked separately: any_failure_up_to).
std::vector<StabilityTarget> stability_targets(const std::vector<std::string>& glsl_legendre_names);

// Whether a case judges a per-order limit (where a route breaks down with the order; the ZHF
// guard's max_stable_order) in `precision`: not tiny or thin (where no boundary route is accurate
// at any order and only the small-polygon rule helps), not zero-area, not a lobe case, and with
// the region itself right: the Legendre result at order 1 within the precision's target (1e-10
// double, 1e-4 float), which leaves out the cases whose solid angle is wrong at every order.
bool judges_order_limits(const StabilitySuite& suite, const StabilityCaseResult& result, const std::string& precision);

// Computes every case's reference and runs every integrator on it at every applicable order, the
// cases spread over threads.
StabilitySuite run_stability_suite(std::vector<StabilityCase> cases, std::vector<StabilityIntegrator> integrators,
                                   const StabilitySuiteOptions& options);

}  // namespace shclip::testing
