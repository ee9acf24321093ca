// The baselines' part of the numerical stability suite (issue 4: "Phong exponents up to 10^4 and
// GGX roughness down to 0.01 in the baselines"; "where an integrator is inherently unstable (...
// Arvo's moments at high exponents when the lobe points away), the table shows where it breaks,
// and the library guards the user").
//
// Cases. Arvo (arvo_phong.h): a Phong lobe of exponent n in {1, 10, 100, 1000, 10^4} times the
// receiver's cosine over a polygon light (brdf_times_cosine of integrate_phong_over_polygon_light),
// for five polygons (a 0.4 rad triangle, an 8-gon across the horizon, a 1e-8 sr triangle, a 1e-5
// rad sliver, a quad 1e-3 rad above the horizon) and five lobe placements (axis at the polygon's
// centre, just outside it, far outside, sideways (the lobe's horizon through the centre) and
// behind (nothing of the lobe on the light)). LTC (ltc.h): the integral of the LTC distribution
// over a polygon in the shading frame, with the coefficients the committed table gives at
// roughness r in {0.01, 0.1, 0.5, 1} (r = 0.01 is below the table's alpha floor 1e-3: the floor
// cell, what a user gets) and cos theta_view in {1, 0.5, 1e-3}, for six polygons (a 0.4 rad quad
// around the mirror direction, a 1e-8 sr triangle there, a quad 1e-3 rad above the horizon, a
// 8-gon 1e-3 rad inside the hemisphere (the GLSL LTC takes 8 vertices at most), a 1e-5 rad sliver at the mirror direction, a quad on the
// view's side). Every vertex and direction is float-exact; LTC's coefficients are the float
// lookup, widened, so every precision integrates the same function.
//
// Expected values: baseline_references.h (adaptive quadrature over the region, long double).
// Error metric: relative, |value - exact| / max(|exact|, floor), floor = 1e-30 in float (results
// below it are round-off and underflow territory) and 1e-300 in double.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "shclip/ltc.h"
#include "shclip/vector3.h"

namespace shclip::testing {

enum class BaselineKind { arvo_phong, ltc };

struct BaselineCase {
  BaselineKind kind = BaselineKind::arvo_phong;
  std::string geometry;       // the polygon, e.g. "triangle_0.4_rad" (with the view, for LTC)
  std::string configuration;  // Arvo: the lobe placement; LTC: the view
  std::string parameter;      // "n=1000" or "r=0.01": one entry of a table cell
  std::string name() const { return geometry + " / " + configuration + " / " + parameter; }
  std::vector<Vector3<double>> vertices;  // float-exact; LTC: in the shading frame (normal +z)
  // Arvo: the receiver's normal and the lobe axis (the reflected direction), float-exact.
  Vector3<double> normal, axis;
  int exponent = 0;
  // LTC: the lookup point and its coefficients (LtcTable::lookup<float>, widened to double).
  double roughness = 0, cos_theta_view = 1;
  LtcCoefficients<double> coefficients;
  // Non-empty: the case lies outside the baseline's documented accuracy (and where that is said).
  std::string documented_limit;
};

// Every baseline case, Arvo's then LTC's, in table order. `ltc_table`: the committed table.
std::vector<BaselineCase> baseline_cases(const LtcTable& ltc_table);

struct BaselineReference {
  long double value = 0;                // Arvo: brdf_times_cosine; LTC: the distribution's integral
  double relative_error_estimate = 0;   // the quadrature's estimate over max(|value|, 1e-300)
  // LTC: the boundary route's cancellation, the magnitudes of its edge terms over the result
  // (LtcDistributionReference::edge_term_magnitude / |value|; 1 where the value is 0). Arvo: the
  // cancellation arvo_phong.h's double automatic route reports (at least 1).
  double cancellation = 1;
};
BaselineReference compute_baseline_reference(const BaselineCase& baseline_case);

// One baseline integrator in one precision; `evaluate` returns its value for a case of its kind
// (it may throw: a rejection counts as a failure on these valid cases).
struct BaselineIntegrator {
  std::string name;       // e.g. "arvo, automatic (guarded)"
  std::string precision;  // "double" or "float"
  BaselineKind kind = BaselineKind::arvo_phong;
  std::function<double(const BaselineCase&)> evaluate;
  bool guarded = false;   // the library's default route (the one the targets apply to)
};

// The C++ reference's: Arvo's forward recurrence as published (unguarded) and the automatic route
// (guarded), LTC; each in double and float.
std::vector<BaselineIntegrator> cpu_baseline_integrators();

struct BaselineMeasurement {
  double value = 0;
  double error = 0;         // relative (above); +inf if non-finite or rejected
  bool non_finite = false;
  std::string rejected;     // non-empty: the integrator threw this
};

struct BaselineCaseResult {
  const BaselineCase* baseline_case = nullptr;
  BaselineReference reference;
  std::vector<BaselineMeasurement> measurements;  // [integrator]; default (error 0) where the kind differs
};

struct BaselineSuite {
  std::vector<BaselineCase> cases;
  std::vector<BaselineIntegrator> integrators;
  std::vector<BaselineCaseResult> results;  // one per case, in case order
  double seconds = 0;
};

// The relative-error floor of a precision (above).
double baseline_error_floor(const std::string& precision);

// The bound a guarded integrator is documented to meet on a case without a documented limit
// (Arvo: arvo_automatic_error_bound; LTC: ltc.h), plus 10x the reference's own error estimate.
double baseline_error_bound(const BaselineIntegrator& integrator, const BaselineCaseResult& result);

// Computes every reference and runs every integrator of the case's kind on it, cases spread over
// `threads` threads (0: one per hardware thread).
BaselineSuite run_baseline_suite(std::vector<BaselineCase> cases, std::vector<BaselineIntegrator> integrators,
                                 int threads);

}  // namespace shclip::testing
