// Real spherical harmonics, the basis every part of shclip shares.
//
// Conventions (README, "Conventions"):
//  - order N means bands l < N: N^2 coefficients, coefficient (l, m) at index l(l+1)+m;
//  - real SH with the Condon-Shortley phase, as in Sloan, "Stupid Spherical Harmonics Tricks" (2008)
//    and PBRT:  y(1,-1) = -sqrt(3/4pi) y,  y(1,0) = sqrt(3/4pi) z,  y(1,1) = -sqrt(3/4pi) x;
//  - y(l,m) for m > 0 is sqrt(2) K(l,m) cos(m phi) P(l,m)(cos theta), for m < 0
//    sqrt(2) K(l,|m|) sin(|m| phi) P(l,|m|)(cos theta), with P(l,m) carrying (-1)^m.
#pragma once

#include "shclip/vector3.h"

namespace shclip {

// The largest order (number of bands) the library supports.
inline constexpr int kMaxOrder = 40;

constexpr int spherical_harmonic_count(int order) { return order * order; }
constexpr int spherical_harmonic_index(int band, int m) { return band * (band + 1) + m; }

// Throws InvalidInput unless 1 <= order <= kMaxOrder.
void validate_order(int order);

// Writes the order^2 basis functions at `direction` (any non-zero length; it is normalised) to
// `values`. Uses the normalised associated-Legendre recurrence in cos(theta) (in float rewritten
// about the nearer pole, as the GLSL port does: spherical_harmonics.cpp) and the complex power
// (x + i y)^m for the azimuth, so no trigonometric function is called and nothing overflows at
// order 40 in float. Accuracy: a few ulp times the band index (in double and long double ~l^2 ulp
// within ~0.3 rad of the poles).
template <typename Real>
void evaluate_spherical_harmonics(int order, const Vector3<Real>& direction, Real* values);

// The associated-Legendre recurrence's coefficients, in long double (the C++ tables and the GLSL
// generator both use these): Q(m,m), and for band l >= m + 2
//   a = sqrt((4l^2-1)/(l^2-m^2)), b = sqrt(((l-1)^2-m^2)/(4(l-1)^2-1))  (the recurrence in z),
//   r = Q(l,m)(1) / Q(l-1,m)(1) = sqrt((2l+1)(l+m) / ((2l-1)(l-m))), a - r = r (l-m-1)/(l+m)
//   (the recurrence about the pole; r(m+1,m) = a(m+1,m) = sqrt(2m+3)).
long double spherical_harmonic_diagonal(int m);
struct SphericalHarmonicRecurrenceStep {
  long double a = 0, b = 0, ratio_at_pole = 0, a_minus_ratio_at_pole = 0;
};
SphericalHarmonicRecurrenceStep spherical_harmonic_recurrence_step(int band, int m);

// Legendre polynomial P_l(t) by the three-term (Bonnet) recurrence.
template <typename Real>
Real legendre_polynomial(int band, Real t);

}  // namespace shclip
