// shclip GLSL library: zonal integrals by the paper's route (Belcour et al. 2018, Eq. 10-11):
// cosine-power integrals tau_k(w) by Arvo's (1995) axial moments, then S_l = sum_k p_lk tau_k with
// the monomial coefficients of P_l (port of cpu_reference/zonal_integrals_axial_moments.cpp).
// SHCLIP_INTEGRATOR_ZHF selects it. In plain float it loses accuracy quickly with order (the
// monomial weights grow like ~1e3 at order 11, and even powers are Omega minus a boundary sum, which
// cancels when the lobe points away: ~1e-6 relative at order 6, ~1e-4 at 11, ~1e-2 at 16, numerics.md),
// so its moments are kept in compensated pairs (below). Kept as the paper's baseline; the Legendre
// route is cheaper at the same accuracy.
#include "error_free_arithmetic.glsl"
#include "polygon_edges.glsl"
#include "lobe_directions.glsl"

// tau_k(w) = integral over the polygon of (w . u)^k for k < power_count (Arvo 1995):
//   tau_k = [Omega (k even) + sum over edges (n_e . w) G_e,k] / (k+1),
//   G_e,k = sum_{j = k-1, k-3, ... >= 0} c^j F_j,  F_j = integral over the edge's angle of cos^j,
// in the edge frame where w . u(phi) = c cos(phi - phi0). With E_j = c^j F_j, c cos(lo) = a,
// c sin(lo) = -b, c cos(hi) = z(x), c sin(hi) = s:
//   E_0 = x,  E_1 = s + b,  E_{j+2} = (z(x)^{j+1} s + a^{j+1} b + (j+1)(1 - c_n^2) E_j) / (j+2),
// with c_n = w . n_e (no trigonometry per lobe); G_k = E_{k-1} + G_{k-2}. The library's orientation
// is the opposite of Arvo's, so the boundary is negated. Every quantity is a compensated pair
// (error_free_arithmetic.glsl), as in the C++ float route (compensated_cosine_power_integrals): the
// monomial weights (~550 at l = 10, ~1e10 at l = 39, alternating in sign) would otherwise multiply
// the moments' float rounding; with pairs the route stays within 1e-4 to order ~28 instead of ~10
// (docs/stability.md), for ~15x the float operations of plain float moments.
#ifndef SHCLIP_COSINE_POWER_INTEGRALS
#define SHCLIP_COSINE_POWER_INTEGRALS
void shclip_cosine_power_integrals(ShclipPolygonEdges edges, float solid_angle, vec3 w, int power_count,
                                   out vec2 moments[SHCLIP_MAX_ORDER]) {
  vec2 boundary[SHCLIP_MAX_ORDER];  // sum over edges of (n_e . w) G_e,k
  for (int k = 0; k < SHCLIP_MAX_ORDER; ++k) boundary[k] = vec2(0.0);
  for (int e = 0; e < edges.count; ++e) {
    vec2 a = shclip_pair_dot(w, edges.start[e]);
    vec2 b = shclip_pair_dot(w, edges.tangent[e]);
    vec2 c_n = shclip_pair_dot(w, edges.normal[e]);
    vec2 s = shclip_pair_add(shclip_pair_scale(a, edges.sin_arc[e]), shclip_pair_scale(b, -edges.cos_arc[e]));
    vec2 z_end = shclip_pair_add(shclip_pair_scale(a, edges.cos_arc[e]), shclip_pair_scale(b, edges.sin_arc[e]));
    vec2 one_minus_c_n_squared = shclip_pair_add(vec2(1.0, 0.0), -shclip_pair_multiply(c_n, c_n));
    vec2 a_power = vec2(0.0), z_power = vec2(0.0);                // a^{j-1}, z(x)^{j-1}
    vec2 e_previous = vec2(0.0), e_before_previous = vec2(0.0);   // E_{j-1}, E_{j-2} while building E_j
    vec2 g_previous = vec2(0.0), g_before_previous = vec2(0.0);   // G_{k-1}, G_{k-2}; G_{-1} = G_0 = 0
    for (int k = 1; k < power_count; ++k) {
      vec2 e_value;  // E_{k-1}
      int j = k - 1;
      if (j == 0) {
        e_value = vec2(edges.arc[e], 0.0);
        a_power = a;
        z_power = z_end;
      } else if (j == 1) {
        e_value = shclip_pair_add(s, b);
      } else {
        // E_j from E_{j-2}: (z^{j-1} s + a^{j-1} b + (j-1)(1 - c_n^2) E_{j-2}) / j
        vec2 ends = shclip_pair_add(shclip_pair_multiply(z_power, s), shclip_pair_multiply(a_power, b));
        vec2 inner = shclip_pair_multiply(shclip_pair_scale(one_minus_c_n_squared, float(j - 1)), e_before_previous);
        e_value = shclip_pair_divide(shclip_pair_add(ends, inner), j);
        a_power = shclip_pair_multiply(a_power, a);
        z_power = shclip_pair_multiply(z_power, z_end);
      }
      if (j >= 1) e_before_previous = e_previous;
      e_previous = e_value;
      vec2 g_k = shclip_pair_add(e_value, g_before_previous);
      g_before_previous = g_previous;
      g_previous = g_k;
      boundary[k] = shclip_pair_add(boundary[k], shclip_pair_multiply(c_n, g_k));
    }
  }
  for (int k = 0; k < SHCLIP_MAX_ORDER; ++k) moments[k] = vec2(0.0);
  for (int k = 0; k < power_count; ++k)
    moments[k] = shclip_pair_divide(shclip_pair_add(vec2(k % 2 == 0 ? solid_angle : 0.0, 0.0), -boundary[k]), k + 1);
}
#endif

// S_l(w) = sum_{k <= l, k = l mod 2} p_lk tau_k(w) for l < order (0 beyond), summed in pairs with the
// coefficients' pairs (p_lk and its rounding error), rounded once.
#ifndef SHCLIP_ZONAL_INTEGRALS_AXIAL_MOMENTS
#define SHCLIP_ZONAL_INTEGRALS_AXIAL_MOMENTS
void shclip_zonal_integrals_axial_moments(ShclipPolygonEdges edges, float solid_angle, vec3 w, int order,
                                          out float zonal_integrals[SHCLIP_MAX_ORDER]) {
  vec2 moments[SHCLIP_MAX_ORDER];
  shclip_cosine_power_integrals(edges, solid_angle, w, order, moments);
  for (int l = 0; l < SHCLIP_MAX_ORDER; ++l) zonal_integrals[l] = 0.0;
  for (int l = 0; l < order; ++l) {
    vec2 sum = vec2(0.0);
    for (int k = l % 2; k <= l; k += 2)
      sum = shclip_pair_add(sum, shclip_pair_multiply(shclip_legendre_monomial_coefficient_pair(l, k), moments[k]));
    zonal_integrals[l] = sum.x + sum.y;
  }
}
#endif
