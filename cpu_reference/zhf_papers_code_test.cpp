// The paper's integrator (ZHF + axial moments) against the paper's own code, on the case
// ../shared/numerics.md measured that code on (label accuracy). In float the moments are kept in
// compensated arithmetic (zonal_integrals.h, compensated_cosine_power_integrals): with plain float
// moments this route reached 2.0e-4 at order 11 here, 5x the paper code's 3.9e-5.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "shclip/ground_truth.h"
#include "shclip/polygon_integrator.h"

namespace shclip {
namespace {

// The paper's integrator must be at least as accurate as the paper's own code. numerics.md measured
// that code on one triangle of ~0.28 sr against an independent quadrature (error of a basis integral
// over the solid angle); the bounds below are its figures (the upper end where it gives a range).
TEST(Accuracy, ZonalHarmonicFactorisationIsAtLeastAsAccurateAsThePapersCode) {
  const double radius = 0.47;
  std::vector<Vector3<double>> vertices;
  const Vector3<double> centre = normalize(Vector3<double>(0.3, -0.2, 0.9));
  const Vector3<double> e1 = normalize(cross(Vector3<double>(1, 0, 0), centre)), e2 = cross(centre, e1);
  for (int i = 0; i < 3; ++i) {
    const double phi = -2 * std::numbers::pi * i / 3 + 0.4;
    vertices.push_back(Vector3<double>(Vector3<float>(std::cos(radius) * centre +
                                                      std::sin(radius) * (std::cos(phi) * e1 + std::sin(phi) * e2))));
  }
  const int reference_order = 31, count = reference_order * reference_order;
  std::vector<ground_truth::Direction> long_vertices;
  for (const auto& v : vertices) long_vertices.push_back(ground_truth::Direction(v));
  const auto reference = ground_truth::integrate_over_polygon(
      long_vertices, ground_truth::Direction(centre), count,
      [](const ground_truth::Direction& u, long double* values) { evaluate_spherical_harmonics(31, u, values); });
  const double omega = static_cast<double>(reference.values[0] * std::sqrt(4 * std::numbers::pi_v<long double>));
  EXPECT_NEAR(omega, 0.28, 0.03);
  // The paper code's figures (-1: not measured there).
  struct Bound { int order; double float_error, double_error; };
  const Bound papers_code[] = {{6, 8.5e-7, 6e-15}, {11, 3.9e-5, 7e-12}, {16, 8e-3, 3e-10},
                               {19, 0.30, -1}, {21, 0.45, 4e-9}, {31, -1, 2e-4}};
  const auto polygon_double = make_spherical_polygon<double>(vertices);
  std::vector<Vector3<float>> float_vertices;
  for (const auto& v : vertices) float_vertices.push_back(Vector3<float>(v));
  const auto polygon_float = make_spherical_polygon<float>(float_vertices);
  for (const Bound& bound : papers_code) {
    std::vector<double> basis_double(count);
    std::vector<float> basis_float(count);
    // The route itself, unguarded (the public functions fall back to Legendre above
    // max_stable_order); ZHF has no small-polygon rule, so this is its whole route.
    project_polygon_by_boundary_formulas(polygon_double, bound.order, basis_double.data(),
                                         IntegrationMethod::zonal_harmonic_factorization);
    project_polygon_by_boundary_formulas(polygon_float, bound.order, basis_float.data(),
                                         IntegrationMethod::zonal_harmonic_factorization);
    double error_double = 0, error_float = 0;
    for (int i = 0; i < bound.order * bound.order; ++i) {
      error_double = std::fmax(error_double, std::fabs(static_cast<double>(basis_double[i] - reference.values[i])));
      error_float = std::fmax(error_float, std::fabs(static_cast<double>(basis_float[i] - reference.values[i])));
    }
    std::printf("order %d: zhf double %.2g (paper's code %.2g), zhf float %.2g (paper's code %.2g)\n",
                bound.order, error_double / omega, bound.double_error, error_float / omega, bound.float_error);
    if (bound.double_error > 0) EXPECT_LE(error_double / omega, bound.double_error) << bound.order;
    if (bound.float_error > 0) EXPECT_LE(error_float / omega, bound.float_error) << bound.order;
  }
}

}  // namespace
}  // namespace shclip
