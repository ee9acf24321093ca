// The Arvo (1995) baseline: a Phong lobe times the receiver's cosine over a diffuse polygon
// emitter, in closed form from the polygon's edges.
//
// Arvo, "Applications of Irradiance Tensors to the Simulation of Non-Lambertian Phenomena",
// SIGGRAPH 1995: axial moments tau_n(w) = integral over a polygon of (w . u)^n, by a recurrence
// along each edge, and double-axis moments (w . u)^n (v . u).
//
// The BRDF (the host shades with it; normalized_phong_brdf below). The physically normalised Phong
// lobe around the mirror direction r of the view about the normal N (Lafortune & Willems 1994):
//     f(l) = (n + 2) / (2 pi) * max(0, r . l)^n,    integer n >= 0  (n = 0: f = 1/pi, Lambertian),
// normalised so that its integral times cos(theta_i) = N . l over the hemisphere is 1 when r = N
// (and below 1 otherwise, the lobe being cut by the horizon). A diffuse polygon emitter of radiance
// L_e then reflects L_e * brdf_times_cosine, with
//     brdf_times_cosine = integral over P ∩ {N . u >= 0} of f(u) (N . u) du   (the double-axis moment)
//     cosine_power      = integral over P ∩ {N . u >= 0} of max(0, r . u)^n du (the single-axis moment).
//
// Formulas (the library's orientation: counter-clockwise seen from the centre is positive, as in
// README.md; Arvo's is the opposite, so his edge normals are negated here). The lobe clamp is exact:
// max(0, t)^n is t^n on the lobe's hemisphere, so the polygon is clipped to it (n >= 1) with
// clip_polygon_to_hemisphere and the moments of t^n are taken over the region R that is left. For
// edge e from v_i to v_i+1, m_e = -normalize(v_i x v_i+1) (the inward normal), arc x_e, and
//     E_e,j = integral along the edge of (w . u)^j dphi,
// which obey E_0 = x, E_1 = a sin x + b (1 - cos x), E_j = (a^{j-1} b + t(x)^{j-1} s + (j-1) c^2 E_{j-2}) / j
// (integration by parts; t = w . u along the edge, a = t(0), b = t'(0), s = -t'(x), c^2 = a^2 + b^2:
// ../shared/math-notes.md, "Cosine-power integrals"). Then
//   Arvo's forward recurrence   (k+1) tau_k = Omega [k even] + sum_e (w . m_e) sum_{j <= k-1, j = k-1 mod 2} E_e,j,
//   the tail series (w outside R, t_max < 1)
//                               (k+1) tau_k = - sum_e (w . m_e) sum_{j >= k+1, j = k+1 mod 2} E_e,j,
// the second from the first by (k+1) tau_k -> 0 as k -> oo (the two sums over all j cancel Omega;
// equivalently (k+1) tau_k = -sum_e (w . m_e) integral along e of t^{k+1} / (1 - t^2)), and the
// double-axis moment from v = (w . v) w + v_perp and the divergence theorem on the sphere
// (div of g (v - (v . u) u) is n (w . v) t^{n-1} - (n+2) t^n (v . u) for g = t^n):
//     integral of t^n (v . u) = (w . v) tau_{n+1} + (1/(n+2)) sum_e (v_perp . m_e) E_e,n.
// (n = 0 gives Lambert's form-factor formula; n = 1 with v = w, the same with w as the normal.)
//
// Numerical stability: what breaks, and the guard.
// Arvo's forward recurrence builds tau_n, of size ~t_max^n (t_max the largest w . u over R), as
// Omega minus (or a sum of) boundary terms of size ~Omega: when the lobe points away from the polygon
// at high n the terms are O(1) and the result tiny, and everything cancels. Measured
// (ArvoPhongStability.WhereTheForwardRecurrenceBreaks in arvo_phong_test.cpp, a 0.4 rad triangle,
// the lobe axis moving out of it, against the ground truth): the forward recurrence's relative error
// is at most 0.49 n eps / T in double and 0.60 n eps / T in float, T = t_max^n (eps = 2.2e-16,
// 1.2e-7): all digits are gone in double at T ~ n 1e-16 (n = 100, axis 0.8 rad outside:
// 4.3e+1; n = 1000, 0.25 rad outside: 3.2), in float at T ~ n 1e-7 (n = 100, 0.5 rad outside: 0.87;
// n = 10^4, 0.05 rad outside: 1.0e+2). The guard, `automatic`:
//   1. A region small against the lobe goes to the small-polygon rule (small_polygon_cubature.h; the
//      boundary formulas lose ~1/radius there): each fan triangle cut into 1, 4, 16 or 64 pieces, as
//      few as keep (N + 4) r / parts within the rule's bound, with the effective degree
//      N = n tan(theta_max) + sqrt(n) + 2 (t^n = exp(n ln t) varies over R as fast as n ln t does;
//      across the lobe's horizon, where that is unbounded, only for n <= 9, where the rule is exact).
//   2. Otherwise, when T < eps^(1/8) (double 1.1e-2, float 0.14) and w lies outside R: the tail
//      series, which has no cancellation beyond the geometric one between edges. Its edge sums are
//      evaluated stably: upwards (Arvo's direction) on an edge whose great circle does not rise
//      above t_max by more than eps^(-1/8) after the n-th power, else downwards (Miller's backward
//      recurrence in E_j / p^j, p the edge's peak, started 0 at J = n + 2 + ln(eps)/ln(p/c): exact
//      to rounding at j <= n + 2), so no rounding error is amplified.
//   3. Otherwise Arvo's forward recurrence, whose measured error bound 0.6 n eps / T then is below
//      0.6 n eps^(7/8): 1.2e-14 n in double, 5.2e-7 n in float; its sums are compensated (Neumaier).
//   The result also reports `cancellation` (terms over result) and `method_used`.
// Measured error of `automatic` against the ground truth (relative; ArvoPhong.MatchesTheGroundTruth
// over triangles and 8-gons, the lobe toward, just outside, sideways, away and behind, above and
// across the horizon, n in {0,1,2,5,10,100,1000,10^4}; and the stability sweep above): double
// <= 6.3e-13 for n <= 1000 (a sliver at the lobe's horizon, n = 2) and 6.6e-11 at n = 10^4 (T just
// above the switch); float <= 7.9e-6 for n <= 10, 2.6e-5 at n = 100, 9.6e-5 at n = 1000 and
// 1.0e-3 at n = 10^4. The float figures grow like n eps because the normalised axis and vertices
// are rounded: t carries ~eps, t^n ~n eps. Results below the smallest normal number (1e-38 float,
// 1e-308 double) underflow to 0.
// Known limits (not guarded), with the worst relative errors of `automatic` that the stability
// suite's baseline part measures (docs/stability.md, "Baselines"; exponents 1..10^4):
//   - a region whose N . u is small everywhere (a light just above the horizon) cancels in the
//     double-axis moment as Lambert's formula does (~eps / (r cos theta)): a quad 1e-3..3e-3 rad
//     above the horizon, 6.0e-2 in float, 1.6e-10 in double;
//   - a thin region (a sliver of width w) cancels in every boundary sum (edge terms ~L, result
//     ~L w), as the SH integrator's boundary formulas do: ~eps / w, times the growth with n; a
//     0.5 rad x 1e-5 rad sliver, 0.15 in float and 1.7e-9 in double (n = 10^4, axis just outside);
//   - a small region cut by the lobe's horizon, where t is tiny everywhere: a 1e-8 sr triangle with
//     the lobe's horizon through it, 1.6e-4 in float (n = 1; the value is 5.9e-14) and 1.2e-8 in
//     double (n = 10; the value is 3.3e-51);
//   - a tiny polygon too large for the rule in double ((N + 4) r > 6.4) keeps the ~eps / r
//     boundary loss;
//   - a concave region clipped into pieces may overestimate t_max through its horizon edges (then
//     the forward recurrence may be chosen where the tail series would be better).
// Outside these, the same suite's worst cases are 9.5e-4 in float (a 0.4 rad triangle, n = 10^4,
// the axis just outside) and 9.6e-9 in double (an 8-gon across the horizon, n = 10^4, the axis 4
// lobe widths outside; the ground truth's own error estimate there is 3e-8, so that figure is the
// reference's as much as the route's; the next worst in double is 4.9e-12). Arvo's forward recurrence alone, unguarded, exceeds 1e-2
// on 26 of its 150 cases in double and 74 in float (up to 1e+283 relative).
// Cost: the forward recurrence n steps per edge; the tail series, by construction, about 9 n at
// most: on an edge summed upwards n + 2M steps, M ~ ln(eps) / (2 ln t_max) < 4 n when T < eps^(1/8),
// on one summed downwards n + ln(eps) / ln(p / c) < 9 n; the cubature 36 parts^2 nodes per fan
// triangle. The GLSL port (glsl/shclip/arvo_phong.glsl) takes the same steps, 16 per loop
// iteration: Mesa's CPU drivers end a shader's loops after 65535 iterations (glsl/README.md).
//
// Polygons: as spherical_polygon.h (3..32 vertices as input; up to 72 after two clips); they must
// lie in an open hemisphere (every planar light seen from a point off its plane), as the clipper
// requires. Thread safety: every function may be called from many threads.
#pragma once

#include "shclip/polygon_integrator.h"
#include "shclip/spherical_polygon.h"

namespace shclip {

// The largest Phong exponent accepted (the cost is linear in n).
inline constexpr int kMaxPhongExponent = 100000;

// How the moments are evaluated. `automatic` is the guarded choice described above; the others
// force one route (for comparisons and tests): `forward_recurrence` is Arvo's published method as
// is; `tail_series` falls back to the forward recurrence where it is not possible (w inside the
// region, t_max = 1) or not affordable (more than 64 (n + 16) terms: a lobe axis just outside the
// region at low n); `small_polygon_cubature` applies the rule at whatever size (at most 64 pieces
// per fan triangle), accurate only where `automatic` would choose it.
enum class AxialMomentMethod { automatic, forward_recurrence, tail_series, small_polygon_cubature };

// "automatic", "forward_recurrence", "tail_series", "small_polygon_cubature".
const char* axial_moment_method_name(AxialMomentMethod method);

template <typename Real>
struct ClampedAxialMoments {
  Real cosine_power = 0;               // integral over the region of max(0, w . u)^n
  Real cosine_power_times_cosine = 0;  // integral over the region of max(0, w . u)^n (v . u)
  AxialMomentMethod method_used = AxialMomentMethod::forward_recurrence;
  // For the boundary routes, the largest ratio of the summed magnitudes of the terms to the
  // magnitude of the result (1: no cancellation; a relative error ~cancellation * eps is to be
  // expected); 1 for the cubature.
  Real cancellation = 1;
};

// The single- and double-axis moments of the clamped lobe max(0, w . u)^n over the polygon, signed
// by its orientation (reversing the polygon negates both). w = axis and v = second_axis are
// directions (any non-zero length). The region integrated: the polygon clipped to w's hemisphere
// for n >= 1; the whole polygon for n = 0 (the constant 1: the solid angle and the integral of
// v . u). An empty polygon gives zeros.
// Throws InvalidInput for n outside 0..kMaxPhongExponent, a zero or non-finite axis, and a
// polygon with a size outside 0..kMaxClippedPolygonVertices or a zero or non-finite vertex.
template <typename Real>
ClampedAxialMoments<Real> clamped_axial_moments(const SphericalPolygon<Real>& polygon, const Vector3<Real>& axis,
                                                int exponent, const Vector3<Real>& second_axis,
                                                AxialMomentMethod method = AxialMomentMethod::automatic);

// The BRDF above at a light direction l: (n + 2) / (2 pi) max(0, r . l)^n, where the argument is
// r . l (1/pi for n = 0). Throws InvalidInput for n outside 0..kMaxPhongExponent.
template <typename Real>
Real normalized_phong_brdf(int exponent, Real cos_angle_to_reflected_direction);

template <typename Real>
struct PhongPolygonLightIntegrals {
  Real brdf_times_cosine = 0;  // integral over the light above the horizon of f(u) (N . u)
  Real cosine_power = 0;       // integral over the light above the horizon of max(0, r . u)^n
  AxialMomentMethod method_used = AxialMomentMethod::forward_recurrence;
};

// The Phong lobe of exponent n around reflected_direction r, times the cosine to `normal` N, over
// a polygon light: the light is clipped to N's hemisphere (the horizon), then clamped_axial_moments
// with w = r and v = N, times (n + 2) / (2 pi) for brdf_times_cosine. Both results are >= 0 for a
// light facing the shading point (counter-clockwise seen from it); a light seen from behind gives
// 0 if one-sided and the value of its front if two-sided (apply_light_sidedness, by the sign of
// the light's solid angle). Throws InvalidInput as clamped_axial_moments, and for a zero or
// non-finite normal or reflected direction.
template <typename Real>
PhongPolygonLightIntegrals<Real> integrate_phong_over_polygon_light(
    const SphericalPolygon<Real>& light, const Vector3<Real>& normal, const Vector3<Real>& reflected_direction,
    int exponent, LightSidedness sidedness, AxialMomentMethod method = AxialMomentMethod::automatic);

}  // namespace shclip
