#include "shclip/polygon_integrator.h"

#include <cmath>
#include <numbers>
#include <string>
#include <type_traits>

#include "shclip/horizon_clipping.h"

#include "shclip/errors.h"
#include "shclip/lobe_directions.h"
#include "shclip/small_polygon_cubature.h"
#include "shclip/solid_angle.h"
#include "shclip/zonal_integrals.h"

#include "compensated_arithmetic.h"

namespace shclip {

const char* integration_method_name(IntegrationMethod method) {
  return method == IntegrationMethod::legendre ? "legendre" : "zhf";
}

std::optional<IntegrationMethod> parse_integration_method(std::string_view name) {
  if (name == "legendre") return IntegrationMethod::legendre;
  if (name == "zhf") return IntegrationMethod::zonal_harmonic_factorization;
  return std::nullopt;
}

template <typename Real>
int max_stable_order(IntegrationMethod method) {
  if (method == IntegrationMethod::legendre) return kMaxOrder;
  // Measured by the stability suite (docs/stability.md): the ZHF error on the cases that are not
  // tiny or thin crosses 1e-10 (double) between orders 17 and 18, and 1e-4 (float, with its
  // compensated moments) between 28 and 29, so 27 keeps an order of margin (polygon_integrator.h).
  return sizeof(Real) >= sizeof(double) ? 17 : 27;
}

template <typename Real>
IntegrationMethod stable_integration_method(IntegrationMethod method, int order) {
  return order <= max_stable_order<Real>(method) ? method : IntegrationMethod::legendre;
}

namespace {

constexpr int kLanes = 2 * kMaxOrder;

template <typename Real>
bool uses_small_polygon_rule(const SphericalPolygon<Real>& polygon, int order, IntegrationMethod method) {
  return method == IntegrationMethod::legendre && small_polygon_rule_applies(polygon, order);
}

// S[l * kLanes + d] = S_l(w_d) for the 2N-1 shared lobes.
template <typename Real>
void compute_zonal_integrals(const SphericalPolygon<Real>& polygon, int order, IntegrationMethod method,
                             Real* zonal_integrals) {
  const PolygonEdges<Real> edges = prepare_polygon_edges(polygon);
  const Real solid_angle = polygon_solid_angle(polygon);
  const Vector3<Real>* lobes = zonal_lobe_directions<Real>().data();
  const int lobe_count = lobe_count_for_order(order);
  if (method == IntegrationMethod::legendre)
    zonal_integrals_legendre(edges, solid_angle, lobes, lobe_count, order, zonal_integrals, kLanes);
  else
    zonal_integrals_axial_moments(edges, solid_angle, lobes, lobe_count, order, zonal_integrals, kLanes);
}

void check_coefficient_count(int order, size_t count) {
  if (count != static_cast<size_t>(spherical_harmonic_count(order)))
    throw InvalidInput("order " + std::to_string(order) + " needs " +
                       std::to_string(spherical_harmonic_count(order)) + " coefficients, got " +
                       std::to_string(count));
}

}  // namespace

template <typename Real>
void project_polygon_onto_spherical_harmonics(const SphericalPolygon<Real>& polygon, int order,
                                              Real* basis_integrals, IntegrationMethod method) {
  validate_order(order);
  method = stable_integration_method<Real>(method, order);
  const int count = spherical_harmonic_count(order);
  if (polygon.empty()) {
    for (int i = 0; i < count; ++i) basis_integrals[i] = 0;
    return;
  }
  if (uses_small_polygon_rule(polygon, order, method)) {
    project_small_polygon(polygon, order, basis_integrals);
    return;
  }
  project_polygon_by_boundary_formulas(polygon, order, basis_integrals, method);
}

template <typename Real>
void project_polygon_by_boundary_formulas(const SphericalPolygon<Real>& polygon, int order,
                                          Real* basis_integrals, IntegrationMethod method) {
  validate_order(order);
  if (polygon.empty()) {
    for (int i = 0; i < spherical_harmonic_count(order); ++i) basis_integrals[i] = 0;
    return;
  }
  Real zonal_integrals[kMaxOrder * kLanes];
  compute_zonal_integrals(polygon, order, method, zonal_integrals);
  // Band l: (2l+1)/(4 pi) Y_l^{-1} [S_l(w_d)]_d  (Belcour et al. 2018, Eq. 6 and 9).
  for (int band = 0; band < order; ++band) {
    const int width = 2 * band + 1;
    const Real* matrix = zonal_to_spherical_harmonic_matrix<Real>(band);
    const Real* zonal = zonal_integrals + band * kLanes;
    for (int i = 0; i < width; ++i) {
      Real sum = 0;
      for (int d = 0; d < width; ++d) sum += matrix[i * width + d] * zonal[d];
      basis_integrals[band * band + i] = sum;
    }
  }
}

template <typename Real>
Real integrate_spherical_harmonics_over_polygon(const SphericalPolygon<Real>& polygon, int order,
                                                std::span<const Real> coefficients,
                                                IntegrationMethod method) {
  validate_order(order);
  check_coefficient_count(order, coefficients.size());
  Real basis[spherical_harmonic_count(kMaxOrder)];
  project_polygon_onto_spherical_harmonics(polygon, order, basis, method);
  Real sum = 0;
  for (int i = 0; i < spherical_harmonic_count(order); ++i) sum += coefficients[i] * basis[i];
  return sum;
}

template <typename Real>
ZonalHarmonicExpansion<Real>::ZonalHarmonicExpansion(int order, std::span<const Real> coefficients)
    : order_(order) {
  validate_order(order);
  check_coefficient_count(order, coefficients.size());
  coefficients_.assign(coefficients.begin(), coefficients.end());
  const int lobe_count = lobe_count_for_order(order);
  // integral = sum_l f_l . (M_l S_l) = sum_l (M_l^T f_l) . S_l.
  zonal_weights_.assign(static_cast<size_t>(order) * lobe_count, Real(0));
  for (int band = 0; band < order; ++band) {
    const int width = 2 * band + 1;
    const Real* matrix = zonal_to_spherical_harmonic_matrix<Real>(band);
    for (int d = 0; d < width; ++d) {
      Real sum = 0;
      for (int i = 0; i < width; ++i) sum += matrix[i * width + d] * coefficients_[band * band + i];
      zonal_weights_[band * lobe_count + d] = sum;
    }
  }
  // ZHF route: S_l = sum_k p_lk tau_k, so the weight of tau_k(w_d) is sum_l W_ld p_lk: the
  // precomputed product f^T A P of Belcour et al. (2018), Algorithm 1.
  // Summed in long double and split into a high and a low part (the float route takes both: see
  // compensated_cosine_power_integrals).
  std::vector<long double> monomial_weights(static_cast<size_t>(order) * lobe_count, 0.0L);
  for (int band = 0; band < order; ++band) {
    const Real* p = legendre_monomial_coefficients<Real>(band);
    const Real* p_low = legendre_monomial_coefficients_low<Real>(band);
    for (int k = 0; k <= band; ++k)
      for (int d = 0; d < lobe_count; ++d)
        monomial_weights[k * lobe_count + d] +=
            (static_cast<long double>(p[k]) + p_low[k]) * zonal_weights_[band * lobe_count + d];
  }
  monomial_weights_.resize(monomial_weights.size());
  monomial_weights_low_.resize(monomial_weights.size());
  for (size_t i = 0; i < monomial_weights.size(); ++i) {
    monomial_weights_[i] = static_cast<Real>(monomial_weights[i]);
    monomial_weights_low_[i] = static_cast<Real>(monomial_weights[i] - monomial_weights_[i]);
  }
}

template <typename Real>
Real ZonalHarmonicExpansion<Real>::integrate(const SphericalPolygon<Real>& polygon,
                                             IntegrationMethod method) const {
  return integrate_unguarded(polygon, stable_integration_method<Real>(method, order_));
}

template <typename Real>
Real ZonalHarmonicExpansion<Real>::integrate_unguarded(const SphericalPolygon<Real>& polygon,
                                                       IntegrationMethod method) const {
  if (polygon.empty()) return Real(0);
  if (uses_small_polygon_rule(polygon, order_, method)) {
    Real sum = 0;
    Real values[spherical_harmonic_count(kMaxOrder)];
    const int count = spherical_harmonic_count(order_);
    for_each_small_polygon_rule_node(polygon, order_, [&](const Vector3<Real>& direction, Real weight) {
      evaluate_spherical_harmonics(order_, direction, values);
      Real value = 0;
      for (int i = 0; i < count; ++i) value += coefficients_[i] * values[i];
      sum += weight * value;
    });
    return sum;
  }
  const int lobe_count = lobe_count_for_order(order_);
  const Vector3<Real>* lobes = zonal_lobe_directions<Real>().data();
  const PolygonEdges<Real> edges = prepare_polygon_edges(polygon);
  const Real solid_angle = polygon_solid_angle(polygon);
  Real integrals[kMaxOrder * kLanes];
  const std::vector<Real>& weights =
      method == IntegrationMethod::legendre ? zonal_weights_ : monomial_weights_;
  if constexpr (std::is_same_v<Real, float>) {
    if (method == IntegrationMethod::zonal_harmonic_factorization) {
      // Float ZHF: moments and weights as pairs (compensated_cosine_power_integrals), summed in pairs.
      float integrals_low[kMaxOrder * kLanes];
      compensated_cosine_power_integrals(edges, solid_angle, lobes, lobe_count, order_, integrals, integrals_low, kLanes);
      compensated::Pair<float> sum;
      for (int row = 0; row < order_; ++row)
        for (int d = 0; d < lobe_count; ++d) {
          const int w = row * lobe_count + d, i = row * kLanes + d;
          sum = compensated::add(sum, compensated::multiply(compensated::Pair<float>{weights[w], monomial_weights_low_[w]},
                                                            compensated::Pair<float>{integrals[i], integrals_low[i]}));
        }
      return sum.high + sum.low;
    }
  }
  if (method == IntegrationMethod::legendre)
    zonal_integrals_legendre(edges, solid_angle, lobes, lobe_count, order_, integrals, kLanes);
  else
    cosine_power_integrals(edges, solid_angle, lobes, lobe_count, order_, integrals, kLanes);
  Real sum = 0;
  for (int row = 0; row < order_; ++row)
    for (int d = 0; d < lobe_count; ++d) sum += weights[row * lobe_count + d] * integrals[row * kLanes + d];
  return sum;
}

namespace {
// S_l(axis) for l < order, for one lobe direction: small-polygon rule or boundary route.
template <typename Real>
void single_lobe_zonal_integrals(const SphericalPolygon<Real>& polygon, const Vector3<Real>& axis,
                                 int order, IntegrationMethod method, Real* zonal_integrals) {
  for (int l = 0; l < order; ++l) zonal_integrals[l] = 0;
  if (polygon.empty()) return;
  if (uses_small_polygon_rule(polygon, order, method)) {
    for_each_small_polygon_rule_node(polygon, order, [&](const Vector3<Real>& direction, Real weight) {
      const Real t = dot(axis, direction);
      Real previous = 1, current = t;  // P_0, P_1
      zonal_integrals[0] += weight;
      if (order > 1) zonal_integrals[1] += weight * t;
      for (int l = 2; l < order; ++l) {
        const Real next = (Real(2 * l - 1) * t * current - Real(l - 1) * previous) / Real(l);
        previous = current;
        current = next;
        zonal_integrals[l] += weight * current;
      }
    });
    return;
  }
  const PolygonEdges<Real> edges = prepare_polygon_edges(polygon);
  const Real solid_angle = polygon_solid_angle(polygon);
  if (method == IntegrationMethod::legendre)
    zonal_integrals_legendre(edges, solid_angle, &axis, 1, order, zonal_integrals, 1);
  else
    zonal_integrals_axial_moments(edges, solid_angle, &axis, 1, order, zonal_integrals, 1);
}
}  // namespace

template <typename Real>
Real integrate_zonal_lobe_over_polygon(const SphericalPolygon<Real>& polygon, const LobeShape<Real>& shape,
                                       const Vector3<Real>& axis, int order, IntegrationMethod method) {
  validate_order(order);
  try {
    validate_lobe_shape(shape);
  } catch (const std::invalid_argument& error) {
    throw InvalidInput(error.what());
  }
  if (!is_finite(axis) || (axis.x == 0 && axis.y == 0 && axis.z == 0))
    throw InvalidInput("the lobe axis must be finite and non-zero");
  const Vector3<Real> unit_axis = normalize(axis);
  Real zonal_integrals[kMaxOrder];

  const bool clamped_polynomial =
      shape.kind == LobeKind::clamped_cosine ||
      (shape.kind == LobeKind::phong && shape.exponent == std::floor(shape.exponent));
  if (clamped_polynomial) {
    // Compared before the conversion to int: an exponent beyond int's range (1e30, found by the
    // fuzz test) must be rejected, not converted (undefined behaviour).
    const Real exponent = shape.kind == LobeKind::clamped_cosine ? Real(1) : shape.exponent;
    if (!(exponent + 1 <= Real(order))) {
      if (exponent < Real(kMaxOrder))
        throw InvalidInput("a clamped cos^" + std::to_string(int(exponent)) + " lobe needs order >= " +
                           std::to_string(int(exponent) + 1) + ", got " + std::to_string(order));
      throw InvalidInput("a clamped cos^n lobe needs order >= n + 1 <= " + std::to_string(kMaxOrder) +
                         ", got n = " + std::to_string(exponent));
    }
    const int power = static_cast<int>(exponent);
    // max(0, t)^n is t^n on the lobe's hemisphere: clip, then t^n = sum_l a_l P_l(t).
    const SphericalPolygon<Real> clipped = clip_polygon_to_hemisphere(polygon, unit_axis);
    single_lobe_zonal_integrals(clipped, unit_axis, power + 1, stable_integration_method<Real>(method, power + 1),
                                zonal_integrals);
    Real monomial[kMaxOrder];
    monomial_legendre_coefficients(power, monomial);
    Real sum = 0;
    for (int l = power % 2; l <= power; l += 2) sum += monomial[l] * zonal_integrals[l];
    const Real normalisation = shape.kind == LobeKind::phong
                                   ? Real(power + 1) / (2 * std::numbers::pi_v<Real>)
                                   : Real(1);
    return normalisation * sum;
  }
  Real coefficients[kMaxOrder];
  zonal_lobe_coefficients(shape, order, coefficients);
  single_lobe_zonal_integrals(polygon, unit_axis, order, stable_integration_method<Real>(method, order),
                              zonal_integrals);
  Real sum = 0;
  for (int l = 0; l < order; ++l)
    sum += coefficients[l] * std::sqrt(Real(2 * l + 1) / (4 * std::numbers::pi_v<Real>)) * zonal_integrals[l];
  return sum;
}

template <typename Real>
Real apply_light_sidedness(Real signed_integral, Real signed_solid_angle, LightSidedness sidedness) {
  if (signed_solid_angle >= 0) return signed_integral;
  return sidedness == LightSidedness::one_sided ? Real(0) : -signed_integral;
}

#define SHCLIP_INSTANTIATE(Real)                                                                  \
  template int max_stable_order<Real>(IntegrationMethod);                                         \
  template IntegrationMethod stable_integration_method<Real>(IntegrationMethod, int);             \
  template void project_polygon_onto_spherical_harmonics<Real>(const SphericalPolygon<Real>&, int, \
                                                               Real*, IntegrationMethod);         \
  template void project_polygon_by_boundary_formulas<Real>(const SphericalPolygon<Real>&, int, Real*, \
                                                           IntegrationMethod);                    \
  template Real integrate_spherical_harmonics_over_polygon<Real>(                                 \
      const SphericalPolygon<Real>&, int, std::span<const Real>, IntegrationMethod);              \
  template class ZonalHarmonicExpansion<Real>;                                                    \
  template Real apply_light_sidedness<Real>(Real, Real, LightSidedness);                           \
  template Real integrate_zonal_lobe_over_polygon<Real>(const SphericalPolygon<Real>&,             \
                                                        const LobeShape<Real>&, const Vector3<Real>&, \
                                                        int, IntegrationMethod);
SHCLIP_INSTANTIATE(float)
SHCLIP_INSTANTIATE(double)
#undef SHCLIP_INSTANTIATE

}  // namespace shclip
