#include "shclip/spherical_harmonic_product.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "shclip/errors.h"
#include "shclip/ground_truth.h"
#include "shclip/polygon_integrator.h"
#include "shclip/spherical_harmonics.h"
#include "shclip/spherical_polygon.h"

namespace shclip {
namespace {

using ground_truth::Direction;
using ground_truth::Real;

std::vector<double> random_coefficients(int order, unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<double> values(static_cast<std::size_t>(order * order));
  for (double& value : values) value = uniform(generator);
  return values;
}

double evaluate_expansion(const std::vector<double>& coefficients, int order, const Vector3<double>& direction) {
  std::vector<double> basis(static_cast<std::size_t>(order * order));
  evaluate_spherical_harmonics(order, direction, basis.data());
  double sum = 0.0;
  for (std::size_t k = 0; k < basis.size(); ++k) sum += coefficients[k] * basis[k];
  return sum;
}

Vector3<double> to_double(const Direction& u) {
  return {static_cast<double>(u.x), static_cast<double>(u.y), static_cast<double>(u.z)};
}

// The projection of f onto the order-N basis by the ground truth's adaptive quadrature over the
// eight octants of the sphere (independent of the triple-product table's quadrature).
std::vector<double> project_by_ground_truth(int order, const std::function<double(const Vector3<double>&)>& f) {
  const int count = order * order;
  std::vector<double> projection(static_cast<std::size_t>(count), 0.0);
  for (int octant = 0; octant < 8; ++octant) {
    const Real sx = octant & 1 ? -1 : 1, sy = octant & 2 ? -1 : 1, sz = octant & 4 ? -1 : 1;
    Direction a{sx, 0, 0}, b{0, sy, 0}, c{0, 0, sz};
    if (sx * sy * sz > 0) std::swap(b, c);  // positive orientation: det[a, b, c] < 0
    const ground_truth::QuadratureResult result = ground_truth::integrate_over_spherical_triangle(
        a, b, c, count, [&](const Direction& u, Real* values) {
          const Vector3<double> w = to_double(u);
          std::vector<double> basis(static_cast<std::size_t>(count));
          evaluate_spherical_harmonics(order, w, basis.data());
          const double value = f(w);
          for (int k = 0; k < count; ++k) values[k] = static_cast<Real>(value * basis[static_cast<std::size_t>(k)]);
        });
    for (int k = 0; k < count; ++k) projection[static_cast<std::size_t>(k)] += static_cast<double>(result.values[static_cast<std::size_t>(k)]);
  }
  return projection;
}

TEST(SphericalHarmonicTripleProducts, TheConstantBandIsTheIdentityAndTheTableIsSymmetric) {
  const std::vector<SphericalHarmonicTripleProduct> table = spherical_harmonic_triple_products(4, 4, 4);
  const double y00 = 1.0 / std::sqrt(4.0 * std::numbers::pi);
  std::vector<double> dense(16 * 16 * 16, 0.0);
  for (const SphericalHarmonicTripleProduct& entry : table) dense[(entry.result * 16 + entry.first) * 16 + entry.second] = entry.value;
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j) {
      EXPECT_NEAR(dense[(0 * 16 + i) * 16 + j], i == j ? y00 : 0.0, 1e-15) << i << " " << j;
      EXPECT_NEAR(dense[(i * 16 + j) * 16 + 0], i == j ? y00 : 0.0, 1e-15) << i << " " << j;
      for (int k = 0; k < 16; ++k) {
        const double value = dense[(k * 16 + i) * 16 + j];
        EXPECT_NEAR(value, dense[(k * 16 + j) * 16 + i], 1e-15);
        EXPECT_NEAR(value, dense[(i * 16 + k) * 16 + j], 1e-15);
      }
    }
  // The real basis zeroes most triples: fewer than a fifth survive.
  EXPECT_LT(table.size(), 16u * 16u * 16u / 5u);
  EXPECT_GT(table.size(), 16u);
}

TEST(SphericalHarmonicProduct, MatchesTheQuadratureProjectionOfTheProductOfTheTwoFunctions) {
  const int first_order = 4, second_order = 3, result_order = first_order + second_order - 1;
  const std::vector<double> f = random_coefficients(first_order, 1), g = random_coefficients(second_order, 2);
  std::vector<double> product(static_cast<std::size_t>(result_order * result_order));
  multiply_spherical_harmonics(f.data(), first_order, g.data(), second_order, product.data(), result_order);
  const std::vector<double> expected = project_by_ground_truth(result_order, [&](const Vector3<double>& w) {
    return evaluate_expansion(f, first_order, w) * evaluate_expansion(g, second_order, w);
  });
  for (std::size_t k = 0; k < product.size(); ++k) EXPECT_NEAR(product[k], expected[k], 1e-12) << k;
  // The exact product: the expansion reproduces f g pointwise.
  std::mt19937 generator(3);
  std::normal_distribution<double> normal;
  for (int sample = 0; sample < 20; ++sample) {
    const Vector3<double> w{normal(generator), normal(generator), normal(generator)};
    EXPECT_NEAR(evaluate_expansion(product, result_order, w),
                evaluate_expansion(f, first_order, w) * evaluate_expansion(g, second_order, w), 1e-12);
  }
  // A truncated product is the first bands of the exact one.
  std::vector<double> truncated(9);
  multiply_spherical_harmonics(f.data(), first_order, g.data(), second_order, truncated.data(), 3);
  for (std::size_t k = 0; k < truncated.size(); ++k) EXPECT_NEAR(truncated[k], product[k], 1e-15);
  std::vector<float> f_float(f.begin(), f.end()), g_float(g.begin(), g.end()), product_float(product.size());
  multiply_spherical_harmonics(f_float.data(), first_order, g_float.data(), second_order, product_float.data(), result_order);
  for (std::size_t k = 0; k < product.size(); ++k) EXPECT_NEAR(product_float[k], product[k], 1e-5);
}

TEST(RotatedZonalCoefficients, ReproduceTheZonalProfileAboutTheAxis) {
  const std::vector<double> legendre = {1.0, 0.8, 0.3, -0.1, 0.05};
  const Vector3<double> axis{0.3, -0.5, 0.8};
  std::vector<double> coefficients(25);
  rotated_zonal_coefficients(legendre.data(), 5, axis, coefficients.data());
  const Vector3<double> unit_axis = normalize(axis);
  std::mt19937 generator(4);
  std::normal_distribution<double> normal;
  for (int sample = 0; sample < 50; ++sample) {
    const Vector3<double> w = normalize(Vector3<double>{normal(generator), normal(generator), normal(generator)});
    double expected = 0.0;
    for (int l = 0; l < 5; ++l) expected += legendre[static_cast<std::size_t>(l)] * legendre_polynomial(l, dot(w, unit_axis));
    EXPECT_NEAR(evaluate_expansion(coefficients, 5, w), expected, 1e-13);
  }
}

// Sec. 5.1's integrand for a band-limited emitter: the product of a BRDF-like SH vector b and the
// emission profile E (zonal about the light's normal), integrated over the light polygon as the
// product's SH vector against the polygon's basis integrals, matches the ground truth's
// quadrature of b(w) E(w) over the polygon.
TEST(SphericalHarmonicProduct, IntegratesABrdfTimesABandLimitedEmissionOverAPolygon) {
  const int brdf_order = 5, emission_order = 3, result_order = brdf_order + emission_order - 1;
  const std::vector<double> brdf = random_coefficients(brdf_order, 5);
  // A quad light above the point, facing down (normal -z); emission 1 + 0.8 P_1 + 0.3 P_2 of the
  // cosine between the light's normal and the direction leaving it (-w): the axis is +z.
  const std::vector<double> legendre = {1.0, 0.8, 0.3};
  const Vector3<double> light_normal{0.1, 0.05, -1.0};
  std::vector<double> emission(9);
  rotated_zonal_coefficients(legendre.data(), emission_order, -1.0 * light_normal, emission.data());
  std::vector<double> product(static_cast<std::size_t>(result_order * result_order));
  multiply_spherical_harmonics(brdf.data(), brdf_order, emission.data(), emission_order, product.data(), result_order);
  const std::vector<Vector3<double>> quad = {{-0.6, -0.4, 1.0}, {-0.5, 0.7, 1.1}, {0.8, 0.5, 0.9}, {0.7, -0.6, 1.0}};
  const SphericalPolygon<double> polygon = make_spherical_polygon<double>(quad);
  std::vector<double> basis(product.size());
  project_polygon_onto_spherical_harmonics(polygon, result_order, basis.data());
  double value = 0.0;
  for (std::size_t k = 0; k < basis.size(); ++k) value += product[k] * basis[k];

  std::vector<Direction> vertices;
  for (const Vector3<double>& v : quad) vertices.push_back({v.x, v.y, v.z});
  const Vector3<double> unit_normal = normalize(light_normal);
  const ground_truth::QuadratureResult expected = ground_truth::integrate_over_polygon(
      vertices, Direction{0, 0, 1}, 1, [&](const Direction& u, Real* values) {
        const Vector3<double> w = to_double(u);
        double profile = 0.0;
        for (int l = 0; l < emission_order; ++l) profile += legendre[static_cast<std::size_t>(l)] * legendre_polynomial(l, -dot(w, unit_normal));
        values[0] = static_cast<Real>(evaluate_expansion(brdf, brdf_order, w) * profile);
      });
  EXPECT_NEAR(value, static_cast<double>(expected.values[0]), 1e-12 * std::abs(static_cast<double>(expected.values[0])) + 1e-13);
  EXPECT_GT(std::abs(value), 1e-3);  // not a vanishing integral
}

TEST(SphericalHarmonicProduct, RejectsBadOrdersAndAxes) {
  EXPECT_THROW(spherical_harmonic_triple_products(0, 2, 2), InvalidInput);
  EXPECT_THROW(spherical_harmonic_triple_products(2, 41, 2), InvalidInput);
  const double legendre[2] = {1.0, 0.5};
  double result[4];
  EXPECT_THROW(rotated_zonal_coefficients(legendre, 2, Vector3<double>{0, 0, 0}, result), InvalidInput);
  const std::vector<SphericalHarmonicTripleProduct> table = spherical_harmonic_triple_products(3, 2, 2);
  const double a[4] = {1, 0, 0, 0};
  double small[1];
  EXPECT_THROW(multiply_spherical_harmonics_with_table(table, a, a, small, 1), InvalidInput);
}

}  // namespace
}  // namespace shclip
