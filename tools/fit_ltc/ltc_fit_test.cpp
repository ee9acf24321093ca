// Tests of the LTC fit (ltc_fit.h) and of the committed table against it: the table says what
// the fit computes (magnitude, Fresnel part and errors recomputed for a spread of cells), the
// quadrature is converged, each fitted cell is a local minimum of the objective, and the
// building blocks (Nelder-Mead, the parameter maps) do what they claim.
#include "ltc_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>
#include <vector>

#include "shclip/ltc.h"

namespace shclip::ltc_fit {
namespace {

const LtcTable& committed_table() {
  static const LtcTable table = load_ltc_table(SHCLIP_LTC_TABLE_PATH);
  return table;
}

// Cells spread over the grid: both ends of both axes, the floors, and some inside.
const std::vector<std::pair<int, int>> kCells = {{0, 0},   {2, 17},  {2, 63},  {9, 40},  {20, 0}, {31, 31},
                                                 {40, 62}, {47, 12}, {55, 50}, {63, 0},  {63, 63}};

TEST(LtcFit, TableHoldsWhatTheFitComputes) {
  for (const auto& [j, i] : kCells) {
    const LtcTableCell& cell = committed_table().cell(j, i);
    const LobeIntegrals lobe = integrate_ggx_lobe(cell.alpha, cell.cos_theta_view);
    EXPECT_NEAR(cell.coefficients.magnitude, lobe.magnitude, 1e-13) << j << ", " << i;
    EXPECT_NEAR(cell.coefficients.fresnel, lobe.fresnel, 1e-13) << j << ", " << i;
    const FitErrors errors =
        measure_fit_errors(cell.alpha, cell.cos_theta_view, cell.coefficients, kReportSamplesPerAxis);
    EXPECT_NEAR(cell.l3_error, errors.l3, 1e-10 * errors.l3) << j << ", " << i;
    EXPECT_NEAR(cell.l1_error, errors.l1, 1e-10 * errors.l1) << j << ", " << i;
    std::printf("cell (%2d, %2d): alpha %.4g cos %.4g magnitude %.6f fresnel %.6f l1 %.4f l3 %.3g\n", j, i, cell.alpha,
                cell.cos_theta_view, lobe.magnitude, lobe.fresnel, errors.l1, errors.l3);
  }
}

TEST(LtcFit, LobeQuadratureIsConverged) {
  for (const auto& [j, i] : kCells) {
    const double alpha = ltc_grid_alpha(j), cos_theta_view = ltc_grid_cos_theta_view(i);
    const LobeIntegrals coarse = integrate_ggx_lobe(alpha, cos_theta_view, 1);
    const LobeIntegrals fine = integrate_ggx_lobe(alpha, cos_theta_view, 2);
    EXPECT_NEAR(coarse.magnitude, fine.magnitude, 1e-9 * fine.magnitude) << j << ", " << i;
    EXPECT_NEAR(coarse.fresnel, fine.fresnel, 1e-9 * fine.magnitude) << j << ", " << i;
    EXPECT_NEAR(coarse.average_direction.x, fine.average_direction.x, 1e-9) << j << ", " << i;
  }
}

// The report's errors are estimates (K = 128): against K = 512, the l1 figures are within 10%
// (measured worst: 8%, at the grazing end of the roughest row, where the lobe's boundary layer at
// the horizon is thin) and the l3 figures within 40% (the same cell: 32%; elsewhere below 1%).
TEST(LtcFit, ReportedErrorsAreConvergedEstimates) {
  double worst_l1 = 0, worst_l3 = 0;
  for (const auto& [j, i] : kCells) {
    const LtcTableCell& cell = committed_table().cell(j, i);
    const FitErrors finer = measure_fit_errors(cell.alpha, cell.cos_theta_view, cell.coefficients, 512);
    worst_l1 = std::fmax(worst_l1, std::fabs(cell.l1_error - finer.l1) / (finer.l1 + 1e-4));
    worst_l3 = std::fmax(worst_l3, std::fabs(cell.l3_error - finer.l3) / finer.l3);
    EXPECT_NEAR(finer.distribution_mass, 1, 1e-3) << j << ", " << i;
  }
  std::printf("K = 128 against K = 512: l1 within %.1f%%, l3 within %.1f%%\n", 100 * worst_l1, 100 * worst_l3);
  EXPECT_LE(worst_l1, 0.10);
  EXPECT_LE(worst_l3, 0.40);
}

// Every fitted entry is inside the fit's bound (no drift towards singular matrices).
TEST(LtcFit, FittedEntriesAreBounded) {
  for (const LtcTableCell& cell : committed_table().cells()) {
    const LtcCoefficients<double>& c = cell.coefficients;
    for (const double entry : {c.m00, c.m02, c.m11, c.m20})
      EXPECT_LE(std::fabs(entry), kMaximumInverseEntry) << cell.roughness_index << ", " << cell.view_index;
  }
}

// Nelder-Mead stopped at a minimum: moving any parameter by 1% of its size (or 1% of alpha for
// the off-diagonal ones near 0) does not lower the objective.
TEST(LtcFit, FittedCellsAreLocalMinimaOfTheObjective) {
  for (const auto& [j, i] : kCells) {
    const LtcTableCell& cell = committed_table().cell(j, i);
    const LobeIntegrals lobe = integrate_ggx_lobe(cell.alpha, cell.cos_theta_view);
    const FitParameters fitted = fit_parameters(cell.coefficients, lobe);
    const double best = fit_objective(cell.alpha, cell.cos_theta_view, lobe, fitted);
    for (int k = 0; k < (i == 0 ? 1 : 4); ++k) {
      for (const double sign : {1.0, -1.0}) {
        FitParameters moved = fitted;
        double* entry = k == 0 ? &moved.a : k == 1 ? &moved.b : k == 2 ? &moved.c : &moved.d;
        *entry += sign * std::fmax(0.01 * std::fabs(*entry), 0.01 * cell.alpha);
        if (i == 0) moved.c = moved.a;  // the symmetric fit keeps a = c
        EXPECT_GE(fit_objective(cell.alpha, cell.cos_theta_view, lobe, moved), best * (1 - 1e-9))
            << "cell (" << j << ", " << i << "), parameter " << k << ", sign " << sign;
      }
    }
  }
}

TEST(LtcFit, ParameterMapsAreInverse) {
  const LobeIntegrals lobe = integrate_ggx_lobe(0.3, 0.4);
  const FitParameters parameters{0.7, -0.2, 0.5, 0.1};
  const LtcCoefficients<double> coefficients = inverse_coefficients(parameters, lobe);
  const FitParameters back = fit_parameters(coefficients, lobe);
  EXPECT_NEAR(back.a, parameters.a, 1e-14);
  EXPECT_NEAR(back.b, parameters.b, 1e-14);
  EXPECT_NEAR(back.c, parameters.c, 1e-14);
  EXPECT_NEAR(back.d, parameters.d, 1e-14);
  // The inverse coefficients do invert M = R N: M^-1 (M z) is along z.
  const Vector3<double> a = lobe.average_direction;
  const Vector3<double> mz(a.z * parameters.b + a.x, 0, -a.x * parameters.b + a.z);  // M z = R (b, 0, 1)
  const Vector3<double> back_to_z(coefficients.m00 * mz.x + coefficients.m02 * mz.z, 0,
                                  coefficients.m20 * mz.x + mz.z);
  EXPECT_NEAR(back_to_z.x, 0, 1e-14);
  EXPECT_GT(back_to_z.z, 0);
  EXPECT_LT(a.x, 0);  // the lobe leans away from the view (which has x > 0)
}

TEST(LtcFit, NelderMeadFindsMinima) {
  const auto quadratic = [](const std::vector<double>& x) {
    return (x[0] - 1) * (x[0] - 1) + 10 * (x[1] + 2) * (x[1] + 2) + 3;
  };
  const MinimisationResult a = minimise_nelder_mead(quadratic, {5, 5}, {1, 1}, 2000, 1e-14);
  EXPECT_NEAR(a.point[0], 1, 1e-6);
  EXPECT_NEAR(a.point[1], -2, 1e-6);
  EXPECT_NEAR(a.value, 3, 1e-12);
  const auto rosenbrock = [](const std::vector<double>& x) {
    return 100 * (x[1] - x[0] * x[0]) * (x[1] - x[0] * x[0]) + (1 - x[0]) * (1 - x[0]);
  };
  const MinimisationResult b = minimise_nelder_mead(rosenbrock, {-1.2, 1}, {0.1, 0.1}, 5000, 1e-16);
  EXPECT_NEAR(b.point[0], 1, 1e-4);
  EXPECT_NEAR(b.point[1], 1, 1e-4);
  EXPECT_LE(b.evaluations, 5000 + 3);
  // Infinite values (an infeasible region) are avoided.
  const auto walled = [](const std::vector<double>& x) {
    return x[0] < 0 ? std::numeric_limits<double>::infinity() : (x[0] - 0.5) * (x[0] - 0.5);
  };
  const MinimisationResult c = minimise_nelder_mead(walled, {3}, {1}, 500, 1e-14);
  EXPECT_NEAR(c.point[0], 0.5, 1e-6);
}

}  // namespace
}  // namespace shclip::ltc_fit
