// The independent ground truth for the two baselines (Arvo's Phong moments and LTC), shared by the
// Arvo tests and the baseline part of the stability suite. Both integrate over the region by
// ground_truth::integrate_over_polygon (adaptive quadrature in long double), never by an edge
// formula. Not part of the installed library.
#pragma once

#include <vector>

#include "shclip/ltc.h"
#include "shclip/vector3.h"

namespace shclip::testing {

// The integrals of t^n and t^n (N . u), t = r . u (r the lobe axis, N the receiver's normal), over
// a polygon light clipped to N's hemisphere and, for n >= 1, to the lobe's (clipped in double by
// clip_polygon_to_hemisphere, so that the integrand is smooth on the region); signed as the polygon.
struct PhongLobeReference {
  long double cosine_power = 0, times_cosine = 0;
  long double error = 0;  // the quadrature's error estimate (absolute, the larger of the two)
};

// By quadrature. The fan apex: the region's centroid, or, with apex_at_peak_vertex (for a lobe
// axis outside the region), the region's vertex of largest t. (With the centroid, a peak of width
// ~1/(n tan theta) at a vertex shared by two fan triangles can be missed by one of them while both
// report tiny error estimates: measured, half of the integral lost at n = 7000 on a triangle.
// With the peak at the apex of every fan triangle, the quadrature resolves it.) t^n is evaluated
// as exp(n log1p(-|r - u|^2 / 2)), so no rounding of t is amplified n times near the peak.
PhongLobeReference phong_lobe_reference(const std::vector<Vector3<double>>& vertices, const Vector3<double>& normal,
                                        const Vector3<double>& axis, int exponent, bool apex_at_peak_vertex);

// When the whole lobe lies inside the region (its axis at angular distance delta from the region's
// boundary and the horizon, cos(delta)^n < 1e-30), the integrals are those over the lobe's
// hemisphere: 2 pi / (n + 1) and (r . N) 2 pi / (n + 2) (the part of N orthogonal to r integrates
// to zero by symmetry), to within cos(delta)^n. The quadrature's error estimate stalls at ~1e-9
// there (a peak of width 1/sqrt(n) in a large region), so these closed forms are the reference.
bool lobe_inside_region(double distance_to_boundary, int exponent);
PhongLobeReference whole_lobe_phong_reference(const Vector3<double>& normal, const Vector3<double>& axis,
                                              int exponent);

// The relative-error bound that Arvo's `automatic` route is documented to meet (arvo_phong.h:
// float <= 7.9e-6 for n <= 10, ... 1.0e-3 at n = 10^4; double <= 6.6e-11 at n = 10^4) with a
// margin of 2-5: the float bound grows with n as the rounding of the normalised axis (~6e-8) does
// in t^n (relative n * 6e-8).
struct ArvoErrorBound {
  double float_error, double_error;
};
ArvoErrorBound arvo_automatic_error_bound(int exponent);

// The integral over a polygon (directions, any lengths) of the LTC distribution of `coefficients`
// (ltc.h): by the change of variables l = M w / |M w|, the clamped cosine max(0, z) / pi over the
// polygon M^-1 P (transformed in long double, rounded to double and clipped there to z >= 0), by
// quadrature. Signed as the polygon. error: the quadrature's estimate (absolute).
// edge_term_magnitude: the sum of the magnitudes of the terms of Lambert's edge formula (ltc.h) on
// that clipped polygon, (1 / (2 pi)) sum_e |theta_e (normalize(v_e+1 x v_e) . z)|: the condition
// of the boundary route (its cancellation is edge_term_magnitude / |value|).
struct LtcDistributionReference {
  long double value = 0, error = 0, edge_term_magnitude = 0;
};
LtcDistributionReference ltc_distribution_reference(const std::vector<Vector3<double>>& vertices,
                                                    const LtcCoefficients<double>& coefficients);

}  // namespace shclip::testing
