// Tests of the BRDF SH projection (brdf_sh_projection.h): the coefficients against an independent
// quadrature (the ground truth of ground_truth.h over the hemisphere), the symmetry in y, the
// diffuse lobe against its analytic coefficients, the quadrature's convergence, the L2 convergence
// of the reconstruction, and the order-N polygon integrals against the ground truth.
#include "brdf_sh_projection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "shclip/errors.h"
#include "shclip/ggx_brdf.h"
#include "shclip/ground_truth.h"
#include "shclip/solid_angle.h"
#include "shclip/spherical_harmonics.h"
#include "shclip/spherical_polygon.h"

namespace shclip::brdf_sh {
namespace {

using Long = long double;
constexpr double kPi = std::numbers::pi;

struct Cell {
  double roughness, cos_theta_view;
};

// The ground truth of every coefficient c_i = integral over z >= 0 of A y_i (and of B y_i): the
// upper hemisphere as four fan triangles from the pole to equator vertices at azimuths
// -0.3 - k pi/2 (clockwise seen from above, so counter-clockwise seen from the centre: positive).
// The azimuths are not symmetric about the xz-plane, so the symmetry of the result is not built in.
struct GroundTruthCoefficients {
  std::vector<double> f0_part, constant_part;
  double error_estimate = 0;
};
GroundTruthCoefficients ground_truth_coefficients(const Cell& cell, int order) {
  const Long alpha = Long(cell.roughness) * cell.roughness;
  const Long c = cell.cos_theta_view;
  const Vector3<Long> view{std::sqrt(1 - c * c), 0, c};
  std::vector<Vector3<Long>> equator;
  for (int k = 0; k < 4; ++k) {
    const Long phi = -0.3L - k * std::numbers::pi_v<Long> / 2;
    equator.push_back({std::cos(phi), std::sin(phi), 0});
  }
  const int count = order * order;
  ground_truth::QuadratureOptions options;
  options.relative_tolerance = 1e-14L;
  options.max_depth = 16;
  const ground_truth::QuadratureResult result = ground_truth::integrate_over_polygon(
      equator, Vector3<Long>(0, 0, 1), 2 * count,
      [&](const Vector3<Long>& light, Long* values) {
        const GgxSpecularParts<Long> parts = ggx_cosine_weighted_specular_parts(alpha, view, light);
        std::vector<Long> basis(count);
        evaluate_spherical_harmonics(order, light, basis.data());
        for (int k = 0; k < count; ++k) {
          values[k] = parts.f0_part * basis[k];
          values[count + k] = parts.constant_part * basis[k];
        }
      },
      options);
  GroundTruthCoefficients truth;
  for (int k = 0; k < count; ++k) {
    truth.f0_part.push_back(static_cast<double>(result.values[k]));
    truth.constant_part.push_back(static_cast<double>(result.values[count + k]));
  }
  truth.error_estimate = static_cast<double>(result.error_estimate);
  return truth;
}

// Rough, glossy, and the glossiest roughness of the table at a steep view.
const Cell kGroundTruthCells[] = {{1.0, 0.7}, {0.3, 0.5}, {0.05, 0.3}};
constexpr int kGroundTruthOrder = 8;

TEST(BrdfShProjection, CoefficientsMatchTheGroundTruthOverTheHemisphere) {
  for (const Cell& cell : kGroundTruthCells) {
    const double alpha = cell.roughness * cell.roughness;
    const SpecularCoefficients projected =
        project_specular_parts(alpha, cell.cos_theta_view, kGroundTruthOrder, kTableRefinement);
    const GroundTruthCoefficients truth = ground_truth_coefficients(cell, kGroundTruthOrder);
    const double scale = projected.f0_part[0];
    // The ground truth must be accurate enough for the comparison to mean something.
    ASSERT_LT(truth.error_estimate, 1e-8 * scale) << cell.roughness;
    double worst = 0;
    for (int band = 0; band < kGroundTruthOrder; ++band)
      for (int m = 0; m <= band; ++m) {
        const int index = spherical_harmonic_index(band, m);
        const double tolerance = 2 * truth.error_estimate + 1e-12 * scale;
        EXPECT_NEAR(projected.f0_part[index], truth.f0_part[index], tolerance) << cell.roughness << " " << index;
        EXPECT_NEAR(projected.constant_part[index], truth.constant_part[index], tolerance) << cell.roughness << " " << index;
        worst = std::max({worst, std::fabs(projected.f0_part[index] - truth.f0_part[index]),
                          std::fabs(projected.constant_part[index] - truth.constant_part[index])});
      }
    std::printf("roughness %.2f cos %.2f: |projection - ground truth| <= %.2e (c_00 %.6f, ground truth error %.1e)\n",
                cell.roughness, cell.cos_theta_view, worst, scale, truth.error_estimate);
  }
}

TEST(BrdfShProjection, CoefficientsOddInYVanish) {
  // The lobes are even in y (the view lies in the xz-plane): the BRDF parts at mirrored lights agree...
  const Vector3<double> view = view_direction(0.4);
  for (const Vector3<double>& light : {Vector3<double>(0.3, 0.5, 0.81), Vector3<double>(-0.6, 0.2, 0.77)}) {
    const Vector3<double> mirrored{light.x, -light.y, light.z};
    const auto a = ggx_cosine_weighted_specular_parts(0.2, view, normalize(light));
    const auto b = ggx_cosine_weighted_specular_parts(0.2, view, normalize(mirrored));
    EXPECT_NEAR(a.f0_part, b.f0_part, 1e-15 * a.f0_part);
    EXPECT_NEAR(a.constant_part, b.constant_part, 1e-15 * a.constant_part);
  }
  // ... so the integrals of the m < 0 basis functions (odd in y) vanish: the independent quadrature,
  // on a tiling without that symmetry, finds them 0 within its error estimate; the projection sets them 0.
  for (const Cell& cell : kGroundTruthCells) {
    const GroundTruthCoefficients truth = ground_truth_coefficients(cell, kGroundTruthOrder);
    const SpecularCoefficients projected = project_specular_parts(cell.roughness * cell.roughness,
                                                                  cell.cos_theta_view, kGroundTruthOrder, 1);
    const double scale = truth.f0_part[0];
    double largest_odd = 0, largest_even = 0;
    for (int band = 1; band < kGroundTruthOrder; ++band)
      for (int m = -band; m <= band; ++m) {
        const int index = spherical_harmonic_index(band, m);
        const double magnitude = std::max(std::fabs(truth.f0_part[index]), std::fabs(truth.constant_part[index]));
        (m < 0 ? largest_odd : largest_even) = std::max(m < 0 ? largest_odd : largest_even, magnitude);
        if (m < 0) {
          EXPECT_LE(magnitude, 2 * truth.error_estimate + 1e-15 * scale) << cell.roughness << " " << index;
          EXPECT_EQ(projected.f0_part[index], 0.0);
          EXPECT_EQ(projected.constant_part[index], 0.0);
        }
      }
    EXPECT_GT(largest_even, 1e-3 * scale);  // the lobes are far from zonal: m >= 0 terms are not small
    std::printf("roughness %.2f: largest |c| with m < 0 %.1e, with m >= 0 %.1e\n", cell.roughness, largest_odd,
                largest_even);
  }
}

TEST(BrdfShProjection, DiffuseLobeMatchesTheAnalyticClampedCosine) {
  constexpr int order = 16;
  const std::vector<double> analytic = diffuse_zonal_coefficients(order);
  // The analytic route (zonal_lobes.h) against the closed forms of ../shared/math-notes.md.
  EXPECT_NEAR(analytic[0], std::sqrt(kPi) / 2 / kPi, 1e-16);
  EXPECT_NEAR(analytic[1], std::sqrt(kPi / 3) / kPi, 1e-16);
  EXPECT_NEAR(analytic[2], std::sqrt(5 * kPi) / 8 / kPi, 1e-16);
  EXPECT_NEAR(analytic[3], 0, 1e-16);
  EXPECT_NEAR(analytic[4], -std::sqrt(kPi) / 16 / kPi, 1e-16);
  // The quadrature of the lobe rule (built for a peaky GGX lobe) reproduces the broad C too.
  double worst = 0;
  for (const Cell& cell : {Cell{0.05, 1.0 / 256}, Cell{0.05, 1.0}, Cell{0.3, 0.6}, Cell{1.0, 1.0}}) {
    const std::vector<double> projected =
        project_function_on_lobe_quadrature(cell.roughness * cell.roughness, cell.cos_theta_view, order,
                                            kTableRefinement,
                                            [](const Vector3<double>& l) { return std::fmax(0.0, l.z) / kPi; });
    for (int band = 0; band < order; ++band)
      for (int m = -band; m <= band; ++m) {
        const double expected = m == 0 ? analytic[band] : 0.0;
        const double error = std::fabs(projected[spherical_harmonic_index(band, m)] - expected);
        worst = std::max(worst, error);
        EXPECT_LE(error, 1e-12 * analytic[0]) << cell.roughness << " " << cell.cos_theta_view << " " << band << " " << m;
      }
  }
  std::printf("diffuse lobe on the lobe rules: largest error %.2e (c_00 = %.6f)\n", worst, analytic[0]);
}

TEST(BrdfShProjection, QuadratureConvergesOnTheHardestCells) {
  // The glossiest roughness at a grazing view and a glossy one at normal incidence: refinement 2
  // (the table's) agrees with refinement 3 to the rounding level of the sums, refinement 1 less so.
  for (const Cell& cell : {Cell{0.05, 1.0 / 256}, Cell{0.2, 1.0 / 256}, Cell{0.05, 1.0}}) {
    const double alpha = cell.roughness * cell.roughness;
    const SpecularCoefficients r1 = project_specular_parts(alpha, cell.cos_theta_view, 16, 1);
    const SpecularCoefficients r2 = project_specular_parts(alpha, cell.cos_theta_view, 16, 2);
    const SpecularCoefficients r3 = project_specular_parts(alpha, cell.cos_theta_view, 16, 3);
    double difference_12 = 0, difference_23 = 0;
    for (int k = 0; k < 256; ++k) {
      difference_12 = std::max({difference_12, std::fabs(r1.f0_part[k] - r2.f0_part[k]) / r2.f0_part[0],
                                std::fabs(r1.constant_part[k] - r2.constant_part[k]) / r2.constant_part[0]});
      difference_23 = std::max({difference_23, std::fabs(r2.f0_part[k] - r3.f0_part[k]) / r3.f0_part[0],
                                std::fabs(r2.constant_part[k] - r3.constant_part[k]) / r3.constant_part[0]});
    }
    std::printf("roughness %.2f cos %.4f: |r1 - r2| %.2e, |r2 - r3| %.2e (relative to c_00)\n", cell.roughness,
                cell.cos_theta_view, difference_12, difference_23);
    EXPECT_LT(difference_23, 1e-10);
  }
}

// The L2 error ||f - f_N|| over the sphere of the order-N reconstruction of f = A + B (F = 1),
// measured directly: the integral of (f - f_N)^2 over z >= 0 and of f_N^2 over z < 0 (where f = 0),
// both on the lobe rule (for z < 0 at the nodes mirrored in the horizon; f_N^2 is even in y).
struct L2Errors {
  std::vector<double> direct, parseval;  // per order N = 1..16, relative to ||f||
};
L2Errors reconstruction_l2_errors(const Cell& cell) {
  constexpr int order = 16;
  const double alpha = cell.roughness * cell.roughness;
  const SpecularCoefficients c = project_specular_parts(alpha, cell.cos_theta_view, order, kTableRefinement);
  std::vector<double> sum(order * order);
  for (int k = 0; k < order * order; ++k) sum[k] = c.f0_part[k] + c.constant_part[k];
  // Adds weight * (f - f_N)^2 to squared_errors[N] for N = 1..order at one direction.
  std::vector<double> squared_errors(order + 1, 0.0), basis(order * order);
  auto add = [&](const Vector3<double>& direction, double weight, double f) {
    evaluate_spherical_harmonics(order, direction, basis.data());
    double reconstruction = 0;
    for (int band = 0; band < order; ++band) {
      for (int m = -band; m <= band; ++m)
        reconstruction += sum[spherical_harmonic_index(band, m)] * basis[spherical_harmonic_index(band, m)];
      squared_errors[band + 1] += weight * (f - reconstruction) * (f - reconstruction);
    }
  };
  double norm_squared = 0;
  const Vector3<double> view = view_direction(cell.cos_theta_view);
  for_each_lobe_quadrature_node(alpha, cell.cos_theta_view, kTableRefinement, [&](const LightQuadratureNode& node) {
    const auto parts = ggx_cosine_weighted_specular_parts(alpha, view, node.light);
    const double f = parts.f0_part + parts.constant_part;
    norm_squared += node.weight * f * f;
    add(node.light, node.weight, f);
    add({node.light.x, node.light.y, -node.light.z}, node.weight, 0);
  });
  L2Errors errors;
  double captured = 0;
  for (int n = 1; n <= order; ++n) {
    for (int m = -(n - 1); m <= n - 1; ++m)
      captured += sum[spherical_harmonic_index(n - 1, m)] * sum[spherical_harmonic_index(n - 1, m)];
    errors.direct.push_back(std::sqrt(squared_errors[n] / norm_squared));
    errors.parseval.push_back(std::sqrt(std::fmax(0.0, norm_squared - captured) / norm_squared));
  }
  return errors;
}

TEST(BrdfShProjection, ReconstructionConvergesInL2) {
  std::printf("relative L2 error ||f - f_N|| / ||f|| of A + B, measured directly (Parseval's value in brackets)\n");
  std::printf("  N   rough (r = 1, cos 0.7)     glossy (r = 0.3, cos 0.7)\n");
  const L2Errors rough = reconstruction_l2_errors({1.0, 0.7});
  const L2Errors glossy = reconstruction_l2_errors({0.3, 0.7});
  for (int n = 1; n <= 16; ++n)
    std::printf("%3d   %.4e [%.4e]    %.4e [%.4e]\n", n, rough.direct[n - 1], rough.parseval[n - 1],
                glossy.direct[n - 1], glossy.parseval[n - 1]);
  for (const L2Errors* errors : {&rough, &glossy})
    for (int n = 1; n <= 16; ++n) {
      // The direct measure agrees with Parseval's: the coefficients are the L2 projection (and the
      // lobe rule integrates products of basis functions accurately).
      EXPECT_NEAR(errors->direct[n - 1], errors->parseval[n - 1], 1e-6) << n;
      if (n > 1) EXPECT_LT(errors->direct[n - 1], errors->direct[n - 2]) << n;
    }
  // The measured trend: the rough lobe converges (the zero extension below the horizon leaves a
  // kink, so only algebraically), the glossy one is far from resolved at order 16.
  EXPECT_LT(rough.direct[15], 0.1 * rough.direct[0]);
  EXPECT_LT(glossy.direct[15], 0.8 * glossy.direct[0]);
  EXPECT_GT(glossy.direct[15], rough.direct[15]);
}

TEST(BrdfShProjection, PolygonIntegralsApproachTheGroundTruth) {
  // A square light over the lobe, shifted off the mirror direction so that its edges cut the lobe.
  std::printf("|order-N SH integral - ground truth| / ground truth over a square light near the mirror direction\n");
  std::printf("  N   rough (r = 1)   glossy (r = 0.3)   (cos theta_v = 0.7)\n");
  const double cos_view = 0.7;
  const Vector3<double> centre = normalize(mirror_direction(cos_view) + Vector3<double>(0.15, 0.1, 0.1));
  const std::vector<Vector3<double>> light = square_light(centre);
  std::vector<double> errors[2];
  const double roughnesses[2] = {1.0, 0.3};
  for (int k = 0; k < 2; ++k) {
    const double alpha = roughnesses[k] * roughnesses[k];
    const GroundTruthIntegral truth = ground_truth_cell_integral(light, centre, alpha, cos_view, {1, 1, 0});
    ASSERT_LT(truth.error_estimate, 1e-10 * truth.value);
    const SpecularCoefficients c = project_specular_parts(alpha, cos_view, 16, kTableRefinement);
    std::vector<double> sum(256);
    for (int i = 0; i < 256; ++i) sum[i] = c.f0_part[i] + c.constant_part[i];
    for (int n = 1; n <= 16; ++n)
      errors[k].push_back(std::fabs(polygon_integral_of_expansion(light, sum, n) - truth.value) / truth.value);
  }
  for (int n = 1; n <= 16; ++n) std::printf("%3d   %.3e       %.3e\n", n, errors[0][n - 1], errors[1][n - 1]);
  // The measured trend: the error at orders 13..16 is far below the error at orders 1..4 (the
  // sequence is not monotone: the expansion rings).
  for (int k = 0; k < 2; ++k) {
    double low = 0, high = 0;
    for (int n = 1; n <= 4; ++n) low = std::max(low, errors[k][n - 1]);
    for (int n = 13; n <= 16; ++n) high = std::max(high, errors[k][n - 1]);
    EXPECT_LT(high, 0.2 * low) << roughnesses[k];
  }
  EXPECT_LT(errors[0][15], 0.02);  // rough: within 2% at order 16
}

TEST(BrdfShProjection, HemisphereIntegralOfExpansion) {
  // Integrals of single basis functions over z >= 0: y_00 gives sqrt(pi), y_10 gives sqrt(3 pi) / 2,
  // y_20 gives 0, y_30 gives -sqrt(7 pi) / 8 (2 pi sqrt((2l+1)/(4 pi)) times the integral of P_l over [0, 1]).
  const double expected[4] = {std::sqrt(kPi), std::sqrt(3 * kPi) / 2, 0, -std::sqrt(7 * kPi) / 8};
  for (int band = 0; band < 4; ++band) {
    std::vector<double> c(16, 0.0);
    c[spherical_harmonic_index(band, 0)] = 1;
    c[spherical_harmonic_index(3, 2)] = 5;  // m != 0 integrates to 0 over the hemisphere
    EXPECT_NEAR(hemisphere_integral_of_expansion(c, 4), expected[band], 1e-15) << band;
  }
}

TEST(BrdfShProjection, SquareLightIsCounterClockwiseSeenFromTheCentre) {
  const std::vector<Vector3<double>> light = square_light(normalize(Vector3<double>(-0.4, 0.2, 0.8)));
  EXPECT_LT(dot(light[0], cross(light[1], light[2])), 0.0);
  const double solid_angle = polygon_solid_angle(make_spherical_polygon<double>(light));
  // A rectangle of half-sides x, y at distance d: 4 atan(x y / (d sqrt(x^2 + y^2 + d^2))).
  EXPECT_NEAR(solid_angle, 4 * std::atan(0.25 / (2 * std::sqrt(4.5))), 1e-12);
}

TEST(BrdfShProjection, RejectsCellsOutsideTheDomain) {
  EXPECT_THROW(project_specular_parts(0, 0.5, 4, 1), InvalidInput);
  EXPECT_THROW(project_specular_parts(1.5, 0.5, 4, 1), InvalidInput);
  EXPECT_THROW(project_specular_parts(0.5, 0, 4, 1), InvalidInput);
  EXPECT_THROW(project_specular_parts(0.5, 0.5, 4, 0), InvalidInput);
  EXPECT_THROW(project_specular_parts(0.5, 0.5, 0, 1), InvalidInput);
}

}  // namespace
}  // namespace shclip::brdf_sh
