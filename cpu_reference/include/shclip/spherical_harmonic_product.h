// Products of SH expansions (Belcour et al. 2018, Sec. 5.1: the integrand of a band-limited
// emitter, or of an environment seen through a portal, is the product of the BRDF's SH vector and
// the emission's), and the SH vector of a rotated zonal profile.
//
// The product of f (order A) and g (order B) is band-limited to order A + B - 1; its coefficient
// k is sum_(i, j) G(k, i, j) f_i g_j with the triple-product (Gaunt) coefficients of the real basis
//   G(k, i, j) = integral over the sphere of y_k y_i y_j.
// The coefficients are GENERATED here, never typed: y_k y_i y_j is a spherical polynomial of
// degree L = l_k + l_i + l_j, so a product rule of Gauss-Legendre nodes in cos theta
// (ceil((L + 1) / 2) of them, exact for polynomials of degree <= L in cos theta after the azimuthal
// average) times L + 1 equally spaced azimuths (exact for trigonometric polynomials of degree <= L)
// integrates it exactly, up to rounding (~1e-16). Only entries allowed by the selection rules
// (|l_i - l_j| <= l_k <= l_i + l_j, l_i + l_j + l_k even) are computed; those below 1e-13 in
// magnitude are dropped (the real basis zeroes many more by its azimuthal structure).
#pragma once

#include <vector>

#include "shclip/vector3.h"

namespace shclip {

struct SphericalHarmonicTripleProduct {
  int result = 0, first = 0, second = 0;  // SH indices l(l+1)+m
  double value = 0.0;                     // G(result, first, second)
};

// The non-zero G(k, i, j) for k < result_order^2, i < first_order^2, j < second_order^2, in
// increasing (k, i, j) order. Orders 1..kMaxOrder (InvalidInput otherwise). The cost grows as the
// number of (k, i, j) triples times the quadrature's ~L^2 / 2 nodes: meant for the small orders of
// emission profiles (a table built once per renderer), a few seconds at (16, 8, 8).
std::vector<SphericalHarmonicTripleProduct> spherical_harmonic_triple_products(int result_order, int first_order,
                                                                               int second_order);

// result (result_order^2 values) = the first result_order bands of the product of `first` (order
// first_order) and `second` (order second_order). result_order = first_order + second_order - 1
// gives the exact product. Builds the table each call: for repeated products keep the table and
// use multiply_spherical_harmonics_with_table.
template <typename Real>
void multiply_spherical_harmonics(const Real* first, int first_order, const Real* second, int second_order,
                                  Real* result, int result_order);

// The same with a table from spherical_harmonic_triple_products(result_order, first_order,
// second_order); result must have result_order^2 values.
template <typename Real>
void multiply_spherical_harmonics_with_table(const std::vector<SphericalHarmonicTripleProduct>& table,
                                             const Real* first, const Real* second, Real* result,
                                             int result_order);

// The SH vector (order^2 values) of the zonal function sum_(l < order) legendre_coefficients[l]
// P_l(w . axis): by the addition theorem P_l(w . a) = 4 pi / (2l + 1) sum_m y_lm(w) y_lm(a), the
// coefficient (l, m) is legendre_coefficients[l] 4 pi / (2l + 1) y_lm(a). axis: any non-zero
// length (normalised); O(order^2).
template <typename Real>
void rotated_zonal_coefficients(const Real* legendre_coefficients, int order, const Vector3<Real>& axis, Real* result);

}  // namespace shclip
