#include "shclip/spherical_harmonic_product.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "shclip/errors.h"
#include "shclip/spherical_harmonics.h"

namespace shclip {
namespace {

struct GaussLegendreRule {
  std::vector<double> nodes, weights;
};

// The n-point Gauss-Legendre rule on [-1, 1]: the roots of P_n by Newton's method from
// Tricomi's initial guesses, weights 2 / ((1 - x^2) P_n'(x)^2).
GaussLegendreRule gauss_legendre_rule(int n) {
  GaussLegendreRule rule;
  for (int i = 0; i < n; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double derivative = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      const double p = legendre_polynomial<double>(n, x);
      const double previous = legendre_polynomial<double>(n - 1, x);
      derivative = n * (x * p - previous) / (x * x - 1.0);
      const double step = p / derivative;
      x -= step;
      if (std::abs(step) < 1e-16) break;
    }
    const double p = legendre_polynomial<double>(n, x), previous = legendre_polynomial<double>(n - 1, x);
    derivative = n * (x * p - previous) / (x * x - 1.0);
    rule.nodes.push_back(x);
    rule.weights.push_back(2.0 / ((1.0 - x * x) * derivative * derivative));
  }
  return rule;
}

int band_of(int index) { return static_cast<int>(std::sqrt(static_cast<double>(index))); }

}  // namespace

std::vector<SphericalHarmonicTripleProduct> spherical_harmonic_triple_products(int result_order, int first_order,
                                                                               int second_order) {
  validate_order(result_order);
  validate_order(first_order);
  validate_order(second_order);
  const int degree = (result_order - 1) + (first_order - 1) + (second_order - 1);
  const int z_count = (degree + 2) / 2;  // ceil((degree + 1) / 2): exact to degree 2 z_count - 1
  const int azimuth_count = degree + 1;
  const int largest_order = std::max({result_order, first_order, second_order});
  const int basis_count = largest_order * largest_order;
  const GaussLegendreRule rule = gauss_legendre_rule(z_count);
  // Every basis function at every node, and the node weights.
  std::vector<double> basis;
  std::vector<double> weights;
  for (int a = 0; a < z_count; ++a) {
    const double z = rule.nodes[static_cast<std::size_t>(a)];
    const double radius = std::sqrt(std::max(0.0, 1.0 - z * z));
    for (int b = 0; b < azimuth_count; ++b) {
      const double phi = 2.0 * std::numbers::pi * b / azimuth_count;
      const std::size_t offset = basis.size();
      basis.resize(offset + static_cast<std::size_t>(basis_count));
      evaluate_spherical_harmonics(largest_order, Vector3<double>{radius * std::cos(phi), radius * std::sin(phi), z},
                                   basis.data() + offset);
      weights.push_back(rule.weights[static_cast<std::size_t>(a)] * 2.0 * std::numbers::pi / azimuth_count);
    }
  }
  std::vector<SphericalHarmonicTripleProduct> table;
  for (int k = 0; k < result_order * result_order; ++k) {
    const int band_k = band_of(k);
    for (int i = 0; i < first_order * first_order; ++i) {
      const int band_i = band_of(i);
      for (int j = 0; j < second_order * second_order; ++j) {
        const int band_j = band_of(j);
        if (band_k > band_i + band_j || band_k < std::abs(band_i - band_j) || (band_k + band_i + band_j) % 2) continue;
        double sum = 0.0;
        for (std::size_t node = 0; node < weights.size(); ++node) {
          const double* y = basis.data() + node * static_cast<std::size_t>(basis_count);
          sum += weights[node] * y[k] * y[i] * y[j];
        }
        if (std::abs(sum) > 1e-13) table.push_back({k, i, j, sum});
      }
    }
  }
  return table;
}

template <typename Real>
void multiply_spherical_harmonics_with_table(const std::vector<SphericalHarmonicTripleProduct>& table,
                                             const Real* first, const Real* second, Real* result, int result_order) {
  std::fill(result, result + result_order * result_order, Real(0));
  for (const SphericalHarmonicTripleProduct& entry : table) {
    if (entry.result >= result_order * result_order)
      throw InvalidInput("the triple-product table reaches past the result's order");
    result[entry.result] += static_cast<Real>(entry.value) * first[entry.first] * second[entry.second];
  }
}

template <typename Real>
void multiply_spherical_harmonics(const Real* first, int first_order, const Real* second, int second_order,
                                  Real* result, int result_order) {
  multiply_spherical_harmonics_with_table(spherical_harmonic_triple_products(result_order, first_order, second_order),
                                          first, second, result, result_order);
}

template <typename Real>
void rotated_zonal_coefficients(const Real* legendre_coefficients, int order, const Vector3<Real>& axis, Real* result) {
  validate_order(order);
  const Real length = std::sqrt(dot(axis, axis));
  if (!(length > 0) || !std::isfinite(length)) throw InvalidInput("the zonal profile's axis is zero or not finite");
  evaluate_spherical_harmonics(order, axis, result);  // normalises the axis
  for (int l = 0; l < order; ++l) {
    const Real factor = legendre_coefficients[l] * Real(4.0 * std::numbers::pi / (2 * l + 1));
    for (int m = -l; m <= l; ++m) result[spherical_harmonic_index(l, m)] *= factor;
  }
}

template void multiply_spherical_harmonics_with_table<float>(const std::vector<SphericalHarmonicTripleProduct>&,
                                                             const float*, const float*, float*, int);
template void multiply_spherical_harmonics_with_table<double>(const std::vector<SphericalHarmonicTripleProduct>&,
                                                              const double*, const double*, double*, int);
template void multiply_spherical_harmonics<float>(const float*, int, const float*, int, float*, int);
template void multiply_spherical_harmonics<double>(const double*, int, const double*, int, double*, int);
template void rotated_zonal_coefficients<float>(const float*, int, const Vector3<float>&, float*);
template void rotated_zonal_coefficients<double>(const double*, int, const Vector3<double>&, double*);

}  // namespace shclip
