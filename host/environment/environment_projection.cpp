#include "environment_projection.h"

#include <cmath>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

#include "shclip/errors.h"
#include "shclip/lobe_directions.h"
#include "shclip/spherical_harmonic_product.h"
#include "shclip/spherical_harmonics.h"

namespace shclip::host {
namespace {

constexpr int kMaximumEnvironmentOrder = 16;

void check_environment_order(int order) {
  if (order < 1 || order > kMaximumEnvironmentOrder)
    throw InvalidInput("environment order " + std::to_string(order) + " (1 to " +
                       std::to_string(kMaximumEnvironmentOrder) + ")");
}

std::vector<double> basis_at(int order, const glm::dvec3& direction) {
  std::vector<double> values(static_cast<std::size_t>(order * order));
  evaluate_spherical_harmonics<double>(order, Vector3<double>(direction.x, direction.y, direction.z), values.data());
  return values;
}

}  // namespace

glm::dvec3 EnvironmentProjection::radiance(const glm::dvec3& direction) const {
  const std::vector<double> basis = basis_at(order, direction);
  glm::dvec3 sum(0.0);
  for (std::size_t k = 0; k < basis.size(); ++k) sum += coefficients[k] * basis[k];
  return sum;
}

EnvironmentProjection project_environment_onto_spherical_harmonics(const EnvironmentMap& map, int order) {
  check_environment_order(order);
  const RgbImage& image = map.image;
  EnvironmentProjection projection{order, std::vector<glm::dvec3>(static_cast<std::size_t>(order * order), glm::dvec3(0.0))};
  for (int y = 0; y < image.height; ++y) {
    const double solid_angle = environment_pixel_solid_angle(y, image.width, image.height);
    const double v = (y + 0.5) / image.height;
    for (int x = 0; x < image.width; ++x) {
      const std::vector<double> basis = basis_at(order, environment_direction((x + 0.5) / image.width, v));
      const glm::dvec3 value(image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2));
      for (std::size_t k = 0; k < basis.size(); ++k) projection.coefficients[k] += value * (basis[k] * solid_angle);
    }
  }
  return projection;
}

std::vector<double> projection_channel(const EnvironmentProjection& projection, int channel) {
  std::vector<double> values;
  for (const glm::dvec3& coefficient : projection.coefficients) values.push_back(coefficient[channel]);
  return values;
}

std::vector<double> spherical_harmonic_product_matrix(const std::vector<double>& coefficients, int order,
                                                      int result_order, int first_order) {
  check_environment_order(order);
  if (coefficients.size() != static_cast<std::size_t>(order * order))
    throw InvalidInput("product matrix: " + std::to_string(coefficients.size()) + " coefficients for order " +
                       std::to_string(order));
  const std::size_t columns = static_cast<std::size_t>(first_order * first_order);
  std::vector<double> matrix(static_cast<std::size_t>(result_order * result_order) * columns, 0.0);
  for (const SphericalHarmonicTripleProduct& entry : spherical_harmonic_triple_products(result_order, first_order, order))
    matrix[static_cast<std::size_t>(entry.result) * columns + static_cast<std::size_t>(entry.first)] +=
        entry.value * coefficients[static_cast<std::size_t>(entry.second)];
  return matrix;
}

std::vector<glm::dvec3> environment_lobe_weights(const EnvironmentProjection& projection) {
  const int order = projection.order;
  std::vector<glm::dvec3> weights(static_cast<std::size_t>(order * order), glm::dvec3(0.0));
  for (int l = 0; l < order; ++l) {
    const int size = 2 * l + 1;
    const double* z = zonal_to_spherical_harmonic_matrix<double>(l);  // entry [m + l][d], row-major
    const double scale = 4.0 * std::numbers::pi / size;
    for (int d = 0; d < size; ++d) {
      glm::dvec3 alpha(0.0);  // (Z_l^T L_l)_d = sum_m Z[m + l][d] L_lm
      for (int row = 0; row < size; ++row)
        alpha += z[row * size + d] * projection.coefficients[static_cast<std::size_t>(l * l + row)];
      weights[static_cast<std::size_t>(l * l + d)] = scale * alpha;
    }
  }
  return weights;
}

std::vector<glm::dvec3> rotate_environment_by_lobe_weights(const std::vector<glm::dvec3>& lobe_weights, int order,
                                                           const glm::dmat3& world_to_local) {
  check_environment_order(order);
  if (lobe_weights.size() != static_cast<std::size_t>(order * order))
    throw InvalidInput("lobe weights: " + std::to_string(lobe_weights.size()) + " for order " + std::to_string(order));
  std::vector<glm::dvec3> result(lobe_weights.size(), glm::dvec3(0.0));
  const auto& directions = zonal_lobe_directions<double>();
  for (int d = 0; d < 2 * order - 1; ++d) {
    const Vector3<double>& w = directions[static_cast<std::size_t>(d)];
    const std::vector<double> basis = basis_at(order, world_to_local * glm::dvec3(w.x, w.y, w.z));
    for (int l = (d + 1) / 2; l < order; ++l)  // band l uses the directions d < 2l + 1
      for (int m = -l; m <= l; ++m)
        result[static_cast<std::size_t>(l * (l + 1) + m)] +=
            lobe_weights[static_cast<std::size_t>(l * l + d)] * basis[static_cast<std::size_t>(l * (l + 1) + m)];
  }
  return result;
}

}  // namespace shclip::host
