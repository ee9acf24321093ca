// Zonal integrals by the paper's route: cosine-power integrals (Arvo 1995) and the monomial
// coefficients of the Legendre polynomials (Belcour et al. 2018, Eq. 10-11).
#include <array>
#include <cmath>
#include <type_traits>
#include <vector>

#include "shclip/spherical_harmonics.h"
#include "shclip/zonal_integrals.h"
#include "compensated_arithmetic.h"

namespace shclip {

namespace {
template <typename Real>
struct MonomialTable {
  std::array<std::array<Real, kMaxOrder>, kMaxOrder> coefficients{};
  // The rounding error of each coefficient (coefficients + low = p to ~eps^2 relative).
  std::array<std::array<Real, kMaxOrder>, kMaxOrder> low{};
  MonomialTable() {
    // P_0 = 1, P_1 = t, l P_l = (2l-1) t P_{l-1} - (l-1) P_{l-2}; computed in long double (the
    // coefficients are rationals up to ~1e10 at l = 39; long double keeps them to ~1e-19 relative).
    std::array<std::array<long double, kMaxOrder>, kMaxOrder> p{};
    p[0][0] = 1;
    if (kMaxOrder > 1) p[1][1] = 1;
    for (int l = 2; l < kMaxOrder; ++l)
      for (int k = 0; k <= l; ++k) {
        long double value = -(l - 1) * p[l - 2][k];
        if (k > 0) value += (2 * l - 1) * p[l - 1][k - 1];
        p[l][k] = value / l;
      }
    for (int l = 0; l < kMaxOrder; ++l)
      for (int k = 0; k < kMaxOrder; ++k) {
        coefficients[l][k] = static_cast<Real>(p[l][k]);
        low[l][k] = static_cast<Real>(p[l][k] - coefficients[l][k]);
      }
  }
};
template <typename Real>
const MonomialTable<Real>& monomial_table() {
  static const MonomialTable<Real> table;
  return table;
}
}  // namespace

template <typename Real>
const Real* legendre_monomial_coefficients(int band) {
  return monomial_table<Real>().coefficients.at(band).data();
}

template <typename Real>
const Real* legendre_monomial_coefficients_low(int band) {
  return monomial_table<Real>().low.at(band).data();
}

// Arvo (1995), "Applications of irradiance tensors to the simulation of non-Lambertian phenomena":
//   tau_k(w) = [Omega (k even) + sum over edges (n_e . w) G_e,k] / (k+1),
//   G_e,k = sum_{j = k-1, k-3, ... >= 0} c^j F_j,   F_j = integral over the edge's angle of cos^j,
// in the edge frame where w . u(phi) = c cos(phi - phi0). With E_j = c^j F_j, and using
// c cos(lo) = a, c sin(lo) = -b, c cos(hi) = z(x), c sin(hi) = s (math-notes.md):
//   E_0 = x,  E_1 = s + b,  E_{j+2} = (z(x)^{j+1} s + a^{j+1} b + (j+1) (1 - c_n^2) E_j) / (j+2),
// with c_n = w . n_e, so no trigonometry per lobe. G_k = E_{k-1} + G_{k-2}.
// For even k the result is Omega minus a boundary sum: it cancels when the lobe points away from the
// polygon, which is what makes this route lose accuracy at high powers (numerics.md).
template <typename Real>
SHCLIP_VECTORIZED_KERNEL void cosine_power_integrals(const PolygonEdges<Real>& edges, Real solid_angle,
                            const Vector3<Real>* lobe_directions, int lobe_count, int power_count,
                            Real* moments, int stride) {
  constexpr int kLanes = 2 * kMaxOrder;
  Real boundary[kMaxOrder][kLanes];  // sum over edges of (n_e . w) G_e,k
  for (int k = 0; k < power_count; ++k)
    for (int d = 0; d < lobe_count; ++d) boundary[k][d] = 0;
  Real a[kLanes], b[kLanes], c_n[kLanes], s[kLanes], z_end[kLanes];
  Real a_power[kLanes], z_power[kLanes];           // a^{j+1}, z(x)^{j+1}
  Real e_previous[kLanes], e_before_previous[kLanes];  // E_{j-1}, E_{j-2} while building E_j
  Real g_previous[kLanes], g_before_previous[kLanes];  // G_{k-1}, G_{k-2}
  for (int e = 0; e < edges.count; ++e) {
    const auto& edge = edges.edges[e];
    for (int d = 0; d < lobe_count; ++d) {
      const Vector3<Real>& w = lobe_directions[d];
      a[d] = dot(w, edge.start);
      b[d] = dot(w, edge.tangent);
      c_n[d] = dot(w, edge.normal);
      s[d] = a[d] * edge.sin_arc - b[d] * edge.cos_arc;
      z_end[d] = a[d] * edge.cos_arc + b[d] * edge.sin_arc;
      g_before_previous[d] = 0;  // G_{-1}
      g_previous[d] = 0;         // G_0 = 0 (no j <= -1)
    }
    // k = 1: G_1 = E_0 = x.  k = 2: G_2 = E_1.  k >= 3: G_k = E_{k-1} + G_{k-2}.
    for (int k = 1; k < power_count; ++k) {
      for (int d = 0; d < lobe_count; ++d) {
        Real e_value;  // E_{k-1}
        const int j = k - 1;
        if (j == 0) {
          e_value = edge.arc;
          a_power[d] = a[d];
          z_power[d] = z_end[d];
        } else if (j == 1) {
          e_value = s[d] + b[d];
        } else {
          // E_j from E_{j-2}: (z^{j-1} s + a^{j-1} b + (j-1)(1 - c_n^2) E_{j-2}) / j
          e_value = (z_power[d] * s[d] + a_power[d] * b[d] +
                     Real(j - 1) * (Real(1) - c_n[d] * c_n[d]) * e_before_previous[d]) / Real(j);
          a_power[d] *= a[d];
          z_power[d] *= z_end[d];
        }
        if (j >= 1) e_before_previous[d] = e_previous[d];
        e_previous[d] = e_value;
        const Real g_k = e_value + g_before_previous[d];
        g_before_previous[d] = g_previous[d];
        g_previous[d] = g_k;
        boundary[k][d] += c_n[d] * g_k;
      }
    }
  }
  // The library's orientation is the opposite of Arvo's (seen from outside): negate the boundary.
  for (int k = 0; k < power_count; ++k) {
    const Real inverse = Real(1) / Real(k + 1);
    for (int d = 0; d < lobe_count; ++d)
      moments[k * stride + d] = ((k % 2 == 0 ? solid_angle : Real(0)) - boundary[k][d]) * inverse;
  }
}

// The same recurrence in compensated (float-float) arithmetic, for the float route: every quantity
// is a pair high + low (compensated_arithmetic.h), so each tau_k comes out to ~eps^2 of its terms
// instead of ~eps. Why: S_l = sum_k p_lk tau_k has weights |p_lk| up to ~550 at l = 10 (~1e10 at
// l = 39) with alternating signs, so a plain float tau_k's rounding (eps of the boundary terms)
// comes back multiplied: on the paper's comparison triangle (zhf_papers_code_test) the float
// route reached 2.0e-4 at order 11 with plain float moments and reaches 5.7e-7 with the moments,
// coefficients and sums kept as pairs. The pairs are stored as separate high and low arrays so that
// the loops over lobes vectorise; the cost is several times the plain kernel's (README, Speed).
SHCLIP_VECTORIZED_KERNEL void compensated_cosine_power_integrals(const PolygonEdges<float>& edges, float solid_angle,
                                                                 const Vector3<float>* lobe_directions, int lobe_count,
                                                                 int power_count, float* moments, float* moments_low,
                                                                 int stride) {
  using compensated::Pair;
  using compensated::add;
  using compensated::multiply;
  constexpr int kLanes = 2 * kMaxOrder;
  // Every pair is stored as two arrays (high, low) so that the loops over lobes vectorise.
  struct Lanes {
    float high[kLanes], low[kLanes];
    Pair<float> get(int d) const { return {high[d], low[d]}; }
    void set(int d, Pair<float> value) {
      high[d] = value.high;
      low[d] = value.low;
    }
  };
  Lanes boundary[kMaxOrder];  // sum over edges of (n_e . w) G_e,k
  for (int k = 0; k < power_count; ++k)
    for (int d = 0; d < lobe_count; ++d) boundary[k].set(d, {});
  Lanes a, b, c_n, s, z_end, one_minus_c_n_squared, a_power, z_power, e_previous, e_before_previous, g_previous,
      g_before_previous;
  for (int e = 0; e < edges.count; ++e) {
    const auto& edge = edges.edges[e];
    for (int d = 0; d < lobe_count; ++d) {
      const Vector3<float>& w = lobe_directions[d];
      const Pair<float> a_d = compensated::dot(w, edge.start), b_d = compensated::dot(w, edge.tangent);
      const Pair<float> c_d = compensated::dot(w, edge.normal);
      a.set(d, a_d);
      b.set(d, b_d);
      c_n.set(d, c_d);
      s.set(d, add(multiply(a_d, edge.sin_arc), multiply(b_d, -edge.cos_arc)));
      z_end.set(d, add(multiply(a_d, edge.cos_arc), multiply(b_d, edge.sin_arc)));
      one_minus_c_n_squared.set(d, add(Pair<float>{1, 0}, compensated::negate(multiply(c_d, c_d))));
      g_before_previous.set(d, {});
      g_previous.set(d, {});
    }
    for (int k = 1; k < power_count; ++k) {
      const int j = k - 1;
      // E_{k-1} into e_value: E_0 = x, E_1 = s + b, else from E_{j-2} (three loops, no branch inside).
      Lanes e_value;
      if (j == 0) {
        for (int d = 0; d < lobe_count; ++d) {
          e_value.set(d, {edge.arc, 0});
          a_power.set(d, a.get(d));
          z_power.set(d, z_end.get(d));
        }
      } else if (j == 1) {
        for (int d = 0; d < lobe_count; ++d) e_value.set(d, add(s.get(d), b.get(d)));
      } else {
        for (int d = 0; d < lobe_count; ++d) {
          const Pair<float> ends = add(multiply(z_power.get(d), s.get(d)), multiply(a_power.get(d), b.get(d)));
          const Pair<float> inner =
              multiply(multiply(one_minus_c_n_squared.get(d), float(j - 1)), e_before_previous.get(d));
          e_value.set(d, compensated::divide(add(ends, inner), j));
          a_power.set(d, multiply(a_power.get(d), a.get(d)));
          z_power.set(d, multiply(z_power.get(d), z_end.get(d)));
        }
      }
      for (int d = 0; d < lobe_count; ++d) {
        if (j >= 1) e_before_previous.set(d, e_previous.get(d));
        e_previous.set(d, e_value.get(d));
        const Pair<float> g_k = add(e_value.get(d), g_before_previous.get(d));
        g_before_previous.set(d, g_previous.get(d));
        g_previous.set(d, g_k);
        boundary[k].set(d, add(boundary[k].get(d), multiply(c_n.get(d), g_k)));
      }
    }
  }
  for (int k = 0; k < power_count; ++k)
    for (int d = 0; d < lobe_count; ++d) {
      const Pair<float> moment = compensated::divide(
          add(Pair<float>{k % 2 == 0 ? solid_angle : 0.0f, 0}, compensated::negate(boundary[k].get(d))), k + 1);
      moments[k * stride + d] = moment.high;
      moments_low[k * stride + d] = moment.low;
    }
}

template <typename Real>
void zonal_integrals_axial_moments(const PolygonEdges<Real>& edges, Real solid_angle,
                                   const Vector3<Real>* lobe_directions, int lobe_count, int order,
                                   Real* zonal_integrals, int stride) {
  constexpr int kLanes = 2 * kMaxOrder;
  Real moments[kMaxOrder * kLanes];
  if constexpr (std::is_same_v<Real, float>) {
    // Float: the moments and the coefficients as pairs (compensated_cosine_power_integrals), the sum
    // in pairs, rounded once.
    float moments_low[kMaxOrder * kLanes];
    compensated_cosine_power_integrals(edges, solid_angle, lobe_directions, lobe_count, order, moments, moments_low,
                                       kLanes);
    for (int l = 0; l < order; ++l) {
      const float* p = legendre_monomial_coefficients<float>(l);
      const float* p_low = legendre_monomial_coefficients_low<float>(l);
      for (int d = 0; d < lobe_count; ++d) {
        compensated::Pair<float> sum;
        for (int k = l % 2; k <= l; k += 2)
          sum = compensated::add(sum, compensated::multiply(compensated::Pair<float>{p[k], p_low[k]},
                                                            compensated::Pair<float>{moments[k * kLanes + d],
                                                                                     moments_low[k * kLanes + d]}));
        zonal_integrals[l * stride + d] = sum.high + sum.low;
      }
    }
    return;
  }
  cosine_power_integrals(edges, solid_angle, lobe_directions, lobe_count, order, moments, kLanes);
  // S_l = sum_k p_lk tau_k: terms up to ~|p_lk| ~ 1e2..1e10 times tau_k sum to S_l ~ tau_0, so the
  // sum is accumulated with a compensated (two-sum, Neumaier 1974) summation of exact fma products.
  for (int l = 0; l < order; ++l) {
    const Real* p = legendre_monomial_coefficients<Real>(l);
    for (int d = 0; d < lobe_count; ++d) {
      Real sum = 0, compensation = 0;
      for (int k = l % 2; k <= l; k += 2) {
        const Real product = p[k] * moments[k * kLanes + d];
        const Real product_error = std::fma(p[k], moments[k * kLanes + d], -product);
        const Real next = sum + product;
        compensation += (std::fabs(sum) >= std::fabs(product)) ? (sum - next) + product : (product - next) + sum;
        compensation += product_error;
        sum = next;
      }
      zonal_integrals[l * stride + d] = sum + compensation;
    }
  }
}

#define SHCLIP_INSTANTIATE(Real)                                                                   \
  template const Real* legendre_monomial_coefficients<Real>(int);                                  \
  template const Real* legendre_monomial_coefficients_low<Real>(int);                              \
  template void cosine_power_integrals<Real>(const PolygonEdges<Real>&, Real, const Vector3<Real>*, \
                                             int, int, Real*, int);                                \
  template void zonal_integrals_axial_moments<Real>(const PolygonEdges<Real>&, Real,               \
                                                    const Vector3<Real>*, int, int, Real*, int);
SHCLIP_INSTANTIATE(float)
SHCLIP_INSTANTIATE(double)
#undef SHCLIP_INSTANTIATE

}  // namespace shclip
