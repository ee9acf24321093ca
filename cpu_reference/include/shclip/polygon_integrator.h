// The public integrators: SH basis integrals over a spherical polygon (the polygon's SH projection)
// and integrals of an SH expansion over it (Belcour et al. 2018, Algorithm 1).
//
// Route: the SH expansion is factored into rotated zonal lobes along 2N-1 shared directions
// (lobe_directions.h); each lobe's integral over the polygon is a zonal integral S_l(w_d)
// computed from the polygon's edges (zonal_integrals.h) by one of two methods:
//   IntegrationMethod::legendre                  Legendre boundary recurrence; stable to order 40.
//   IntegrationMethod::zonal_harmonic_factorization the paper's monomial + axial-moment route.
// With the Legendre method, polygons small against the expansion's wavelength use the
// small-polygon rule instead of boundary formulas (small_polygon_cubature.h).
//
// Limits: order 1..kMaxOrder (40); polygons as in spherical_polygon.h (3..32 vertices on input,
// up to 72 after clipping). Accuracy, as error of a basis integral over the polygon's solid angle
// (measured by the accuracy test and tabulated in the README): Legendre double <= 1e-12 to order 20
// and <= 1e-9 to order 40; Legendre float <= 1e-5 to order 20 on float-exact input; the ZHF method
// grows quickly with order (README table). Thread safety: every function may be called from many
// threads at once (tables are built once, thread-safely, on first use).
//
// The ZHF guard. The ZHF route breaks down with the order (its monomial weights grow fast; the
// stability suite, docs/stability.md, shows where). The public functions below therefore use the
// requested method only up to max_stable_order (the highest order at which it meets the library's
// targets) and fall back to the Legendre method above it: asking for ZHF at order 30 gives the
// Legendre result, never garbage. Falling back rather than throwing keeps every order valid for
// every method (the CLI's --method zhf, the tools). The routes as requested, unguarded, stay
// available for studies and benchmarks: project_polygon_by_boundary_formulas and
// ZonalHarmonicExpansion::integrate_unguarded.
#pragma once

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "shclip/spherical_harmonics.h"
#include "shclip/spherical_polygon.h"
#include "shclip/zonal_lobes.h"

namespace shclip {

enum class IntegrationMethod { legendre, zonal_harmonic_factorization };

// "legendre" and "zhf".
const char* integration_method_name(IntegrationMethod method);
std::optional<IntegrationMethod> parse_integration_method(std::string_view name);

// The highest order at which `method` in precision Real meets the library's accuracy targets
// (error over the solid angle <= 1e-10 in double, <= 1e-4 in float) on polygons that are not tiny
// or thin, as measured by the stability suite (docs/stability.md, per-order table; the test
// stability_test checks the limit and that the error crosses the target within two orders above
// it): kMaxOrder for Legendre; for ZHF 17 in double (5e-11 there, 1.5e-10 to 1.7e-10 at 18) and 27
// in float (7.6e-6 there, 7.3e-5 at 28, 1.4e-4 at 29: one order of margin; the float route keeps its
// moments in compensated arithmetic, zonal_integrals.h, without which it crossed 1e-4 at order 10).
// (On tiny polygons ZHF, which has no small-polygon rule, fails at any order in float; the README's
// accuracy table.)
template <typename Real>
int max_stable_order(IntegrationMethod method);

// The method the public functions use when `method` is asked for at `order`: `method` itself up to
// max_stable_order<Real>(method), Legendre above it.
template <typename Real>
IntegrationMethod stable_integration_method(IntegrationMethod method, int order);

// Writes the order^2 integrals over the polygon of every SH basis function (index l(l+1)+m).
// An empty polygon (fewer than 3 vertices, e.g. clipped away) gives zeros. Guarded (above).
template <typename Real>
void project_polygon_onto_spherical_harmonics(const SphericalPolygon<Real>& polygon, int order,
                                              Real* basis_integrals,
                                              IntegrationMethod method = IntegrationMethod::legendre);

// The same by boundary formulas only (no small-polygon rule) and unguarded (the method as asked
// for at any order), for tests, the accuracy and stability studies.
template <typename Real>
void project_polygon_by_boundary_formulas(const SphericalPolygon<Real>& polygon, int order,
                                          Real* basis_integrals, IntegrationMethod method);

// The integral over the polygon of sum_i coefficients[i] y_i, coefficients.size() == order^2.
// Converts the SH vector to zonal weights on every call; to integrate one vector over many
// polygons, build a ZonalHarmonicExpansion once instead. Guarded (above).
template <typename Real>
Real integrate_spherical_harmonics_over_polygon(const SphericalPolygon<Real>& polygon, int order,
                                                std::span<const Real> coefficients,
                                                IntegrationMethod method = IntegrationMethod::legendre);

// An SH vector converted once into weights on the zonal integrals (the "SH-to-zonal conversion
// cached per vector"): integrate() then costs the zonal integrals plus one dot product.
template <typename Real>
class ZonalHarmonicExpansion {
 public:
  ZonalHarmonicExpansion(int order, std::span<const Real> coefficients);
  int order() const { return order_; }
  // Guarded (above): the method as asked for up to its max_stable_order, Legendre above.
  Real integrate(const SphericalPolygon<Real>& polygon,
                 IntegrationMethod method = IntegrationMethod::legendre) const;
  // The method as asked for at any order (with the small-polygon rule for Legendre), for
  // benchmarks and studies of the unstable route.
  Real integrate_unguarded(const SphericalPolygon<Real>& polygon, IntegrationMethod method) const;

 private:
  int order_;
  std::vector<Real> coefficients_;     // the SH vector itself (for the small-polygon rule)
  std::vector<Real> zonal_weights_;    // [l * lobe_count + d]: weight of S_l(w_d)
  std::vector<Real> monomial_weights_; // [k * lobe_count + d]: weight of tau_k(w_d) (ZHF route)
  std::vector<Real> monomial_weights_low_;  // their rounding errors (the float ZHF route uses both)
};

// The integral over the polygon of one zonal lobe with the given shape around `axis` (any non-zero
// length). Clamped polynomial lobes are exact: clamped_cosine, and phong with an integer exponent n,
// are integrated by clipping the polygon to the lobe's hemisphere and integrating cos^n there, which
// needs order >= n + 1 (else InvalidInput). henyey_greenstein, schlick and phong with a non-integer
// exponent are not band-limited: their order-N truncation sum_{l<N} c_l y_l0 is integrated.
// One lobe needs no ZHF: the integral is sum_l c_l sqrt((2l+1)/(4 pi)) S_l(axis). Guarded (above),
// by the number of bands it integrates (n + 1 for the clamped polynomial lobes).
template <typename Real>
Real integrate_zonal_lobe_over_polygon(const SphericalPolygon<Real>& polygon, const LobeShape<Real>& shape,
                                       const Vector3<Real>& axis, int order,
                                       IntegrationMethod method = IntegrationMethod::legendre);

// Lights: a signed integral (above) is negative for a polygon seen from its back. A one-sided light
// emits nothing backwards: 0 for a back face. A two-sided light emits both ways: the integral over
// the polygon with the orientation that faces the centre. The facing is the sign of the solid angle.
enum class LightSidedness { one_sided, two_sided };
template <typename Real>
Real apply_light_sidedness(Real signed_integral, Real signed_solid_angle, LightSidedness sidedness);

}  // namespace shclip
