// shclip GLSL library: the zonal harmonic factorisation (ZHF) tables, generated from the C++
// reference (generated/zhf_tables.glsl; see that file and README.md for the layout).
//
// ZHF (Nowrouzezahrai et al. 2012; Belcour et al. 2018, Eq. 5-6): by the addition theorem
//   P_l(w . u) = 4 pi / (2l+1) sum_m y_lm(w) y_lm(u),
// so for 2l+1 directions w_d with Y_l[d][m] = y_lm(w_d) invertible and S_l(w) = integral of P_l(w . u),
//   [integral of y_lm]_m = (2l+1)/(4 pi) Y_l^{-1} [S_l(w_d)]_d.
// The directions are shared and nested across bands (band l uses the first 2l+1), chosen greedily
// for well-conditioned Y_l (cpu_reference/lobe_directions.h).
#include "constants.glsl"
#include "generated/zhf_tables.glsl"

// Direction w_d (unit vector), d < 2 SHCLIP_MAX_ORDER - 1.
#ifndef SHCLIP_ZONAL_LOBE_DIRECTION
#define SHCLIP_ZONAL_LOBE_DIRECTION
vec3 shclip_zonal_lobe_direction(int d) {
  return shclip_zonal_lobe_directions[d];
}
#endif

// Entry [m + band][d] of (2l+1)/(4 pi) Y_l^{-1} for l = band.
#ifndef SHCLIP_ZONAL_TO_SPHERICAL_HARMONIC_MATRIX_ENTRY
#define SHCLIP_ZONAL_TO_SPHERICAL_HARMONIC_MATRIX_ENTRY
float shclip_zonal_to_spherical_harmonic_matrix_entry(int band, int row, int d) {
  return shclip_zonal_to_spherical_harmonic_matrices[SHCLIP_ZHF_MATRIX_OFFSET(band) + row * (2 * band + 1) + d];
}
#endif

// p_lk, the coefficient of t^k in P_l(t) (k <= l).
#ifndef SHCLIP_LEGENDRE_MONOMIAL_COEFFICIENT
#define SHCLIP_LEGENDRE_MONOMIAL_COEFFICIENT
float shclip_legendre_monomial_coefficient(int band, int k) {
  return shclip_legendre_monomial_coefficients[SHCLIP_LEGENDRE_MONOMIAL_OFFSET(band) + k];
}
// p_lk and its rounding error (the exact rational to ~eps^2), for compensated sums.
vec2 shclip_legendre_monomial_coefficient_pair(int band, int k) {
  int index = SHCLIP_LEGENDRE_MONOMIAL_OFFSET(band) + k;
  return vec2(shclip_legendre_monomial_coefficients[index], shclip_legendre_monomial_coefficients_low[index]);
}
#endif
