#include "environment_projection.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <gtest/gtest.h>

#include "shclip/spherical_harmonic_product.h"
#include "shclip/spherical_harmonics.h"
#include "sky_environment.h"

namespace shclip::host {
namespace {

// Random order-4 coefficients per channel with a large constant term (the map must be >= 0).
std::vector<glm::dvec3> random_coefficients(int order, unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> value(-0.3, 0.3);
  std::vector<glm::dvec3> coefficients(static_cast<std::size_t>(order * order));
  for (glm::dvec3& c : coefficients) c = {value(generator), value(generator), value(generator)};
  coefficients[0] += glm::dvec3(8.0);  // y_00 = 0.282: a constant of about 2.3
  return coefficients;
}

EnvironmentMap map_of(const EnvironmentProjection& expansion, int width, int height) {
  RgbImage image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const glm::dvec3 value = expansion.radiance(environment_direction((x + 0.5) / width, (y + 0.5) / height));
      for (int c = 0; c < 3; ++c) image.at(x, y, c) = static_cast<float>(value[c]);
    }
  return make_environment_map(image);
}

double largest_difference(const EnvironmentProjection& a, const std::vector<glm::dvec3>& b) {
  double largest = 0;
  for (std::size_t k = 0; k < b.size(); ++k)
    for (int c = 0; c < 3; ++c) largest = std::max(largest, std::abs(a.coefficients[k][c] - b[k][c]));
  return largest;
}

// The midpoint rule with exact pixel solid angles recovers a band-limited map's coefficients up to
// the rule's O(h^2) error: 4x smaller at twice the resolution (a wrong weight, e.g. the sine of
// the polar angle missing, would leave an O(1) error).
TEST(EnvironmentProjection, AMapOfKnownCoefficientsProjectsBackOntoThem) {
  const int order = 4;
  const EnvironmentProjection known{order, random_coefficients(order, 7)};
  const double coarse = largest_difference(project_environment_onto_spherical_harmonics(map_of(known, 128, 64), order),
                                           known.coefficients);
  const double fine = largest_difference(project_environment_onto_spherical_harmonics(map_of(known, 256, 128), order),
                                         known.coefficients);
  std::printf("largest coefficient error: %.3g at 128 x 64, %.3g at 256 x 128 (coefficients up to 8)\n", coarse, fine);
  EXPECT_LT(coarse, 2e-3);
  EXPECT_LT(fine, 0.3 * coarse);
  // A higher projection order finds nothing in the bands the map does not have.
  const EnvironmentProjection higher = project_environment_onto_spherical_harmonics(map_of(known, 128, 64), 6);
  for (std::size_t k = 16; k < 36; ++k)
    for (int c = 0; c < 3; ++c) EXPECT_LT(std::abs(higher.coefficients[k][c]), 2e-3) << k;
}

// L f (the product matrix times a vector) is the SH product of f and the expansion.
TEST(EnvironmentProjection, TheProductMatrixTimesAVectorIsTheShProduct) {
  const int order = 3, first_order = 4, result_order = first_order + order - 1;
  const EnvironmentProjection environment{order, random_coefficients(order, 11)};
  std::mt19937 generator(5);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<double> f(static_cast<std::size_t>(first_order * first_order));
  for (double& x : f) x = value(generator);
  for (int channel = 0; channel < 3; ++channel) {
    const std::vector<double> l = projection_channel(environment, channel);
    const std::vector<double> matrix = spherical_harmonic_product_matrix(l, order, result_order, first_order);
    std::vector<double> expected(static_cast<std::size_t>(result_order * result_order));
    multiply_spherical_harmonics<double>(f.data(), first_order, l.data(), order, expected.data(), result_order);
    for (std::size_t k = 0; k < expected.size(); ++k) {
      double product = 0;
      for (std::size_t i = 0; i < f.size(); ++i) product += matrix[k * f.size() + i] * f[i];
      EXPECT_NEAR(product, expected[k], 1e-12) << k;
    }
  }
  EXPECT_THROW(spherical_harmonic_product_matrix({1.0, 2.0}, order, result_order, first_order), InvalidInput);
}

// The lobe-weight rotation gives the coefficients of s -> L(R s): evaluated at s they equal the
// expansion at R s, for frames made like the shading frame (normal = z).
TEST(EnvironmentProjection, LobeWeightsRotateTheExpansionIntoAnyFrame) {
  const int order = 5;
  const EnvironmentProjection environment{order, random_coefficients(order, 3)};
  const std::vector<glm::dvec3> weights = environment_lobe_weights(environment);
  std::mt19937 generator(9);
  std::normal_distribution<double> gaussian;
  const auto random_unit = [&] { return glm::normalize(glm::dvec3(gaussian(generator), gaussian(generator), gaussian(generator))); };
  double largest = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const glm::dvec3 normal = random_unit();
    const glm::dvec3 tangent = glm::normalize(glm::cross(random_unit(), normal));
    const glm::dvec3 bitangent = glm::cross(normal, tangent);
    const glm::dmat3 local_to_world(tangent, bitangent, normal);  // columns: s -> R s
    const EnvironmentProjection rotated{
        order, rotate_environment_by_lobe_weights(weights, order, glm::transpose(local_to_world))};
    for (int sample = 0; sample < 10; ++sample) {
      const glm::dvec3 s = random_unit();
      largest = std::max(largest, glm::length(rotated.radiance(s) - environment.radiance(local_to_world * s)));
    }
  }
  std::printf("largest difference of the rotated expansion: %.3g\n", largest);
  EXPECT_LT(largest, 1e-10);
  // The identity rotation gives the coefficients back.
  const std::vector<glm::dvec3> same = rotate_environment_by_lobe_weights(weights, order, glm::dmat3(1.0));
  EXPECT_LT(largest_difference(environment, same), 1e-10);
}

// The sky is band-limited at order 7 (sky_environment.h): its order-7 projection reproduces it up
// to the pixel rule's error; order 5 drops the sun's bands 5 and 6 (the GL renderer's default).
TEST(EnvironmentProjection, TheSkyIsBandLimitedAtOrderSeven) {
  const EnvironmentMap sky = make_environment_map(make_sky_environment_image());
  const EnvironmentProjection exact = project_environment_onto_spherical_harmonics(sky, 7);
  const EnvironmentProjection truncated = project_environment_onto_spherical_harmonics(sky, kDefaultEnvironmentOrder);
  std::mt19937 generator(1);
  std::normal_distribution<double> gaussian;
  double exact_error = 0, truncated_error = 0, largest = 0;
  for (int sample = 0; sample < 2000; ++sample) {
    const glm::dvec3 w(gaussian(generator), gaussian(generator), gaussian(generator));
    const glm::dvec3 value = sky_radiance(w);
    for (int c = 0; c < 3; ++c) {
      exact_error = std::max(exact_error, std::abs(exact.radiance(w)[c] - value[c]));
      truncated_error = std::max(truncated_error, std::abs(truncated.radiance(w)[c] - value[c]));
      largest = std::max(largest, value[c]);
    }
  }
  std::printf("sky (largest value %.3g): order 7 differs by at most %.3g, order %d by %.3g\n", largest, exact_error,
              kDefaultEnvironmentOrder, truncated_error);
  EXPECT_LT(exact_error, 0.01 * largest);
  EXPECT_GT(truncated_error, 3.0 * exact_error);
}

}  // namespace
}  // namespace shclip::host
