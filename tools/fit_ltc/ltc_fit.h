// The LTC fit behind shclip-fit-ltc (fit_ltc.cpp): per cell of the 64 x 64 grid of ltc.h, the
// quadrature of the lobe's magnitude and Fresnel part, the error between an LTC and the lobe, and
// its minimisation by Nelder-Mead. A library so that the test (ltc_fit_test.cpp) can recompute
// what the committed table says.
//
// Notation: v = (sin theta_v, 0, cos theta_v) the view, g(l) = f_spec(v, l) cos_i with F = 1
// (ggx_brdf.h), magnitude n = integral of g over the sphere, p = g / n the normalised lobe, D the
// LTC distribution of a set of coefficients (ltc.h).
#pragma once

#include <functional>
#include <vector>

#include "shclip/ltc.h"
#include "shclip/vector3.h"

namespace shclip::ltc_fit {

// The magnitude n = integral of g, the Fresnel part = integral of (1 - h.v)^5 g, and the lobe's
// average direction: the unit vector along the integral of l g(l) (in the xz-plane; Heitz et al.
// orient the fitted matrix by it).
struct LobeIntegrals {
  double magnitude = 0;
  double fresnel = 0;
  Vector3<double> average_direction{0, 0, 1};
};

// Quadrature in half-vector space: with u the cumulative distribution of theta_h under
// D(h) cos theta_h (tan^2 theta_h = alpha^2 u / (1 - u)) and phi_h the azimuth,
//   n = (1 / pi) integral over u in [0, 1), phi in [0, pi] of G2(v, l) (v.h) / (cos theta_v cos theta_h),
// (dl = 4 (v.h) dh, and D(h) cos theta_h dh = du dphi / (2 pi); the two halves of phi are
// mirror images). The light l = 2 (v.h) h - v is above the horizon exactly for
//   cos phi > -cos theta_v cos 2 theta_h / (sin theta_v sin 2 theta_h),
// so theta_h <= pi/4 - theta_v/2 keeps the whole phi range, theta_h >= pi/4 + theta_v/2 none, and
// in between phi runs to an arccos: the integrand is smooth inside each of the two u intervals
// and the phi interval. Composite Gauss-Legendre on each (12 points on equal panels, 6 on panels
// halving towards the ends, where the integrand has a boundary layer or a square-root end; see
// ltc_fit.cpp); `refinement` multiplies the panels (the table uses 1; ltc_fit_test checks that
// refinement 2 changes the results by less than 1e-9 relative).
LobeIntegrals integrate_ggx_lobe(double alpha, double cos_theta_view, int refinement = 1);

// The LTC distribution D(l) = max(0, (M^-1 l)_z) det M^-1 / (pi |M^-1 l|^4) for a UNIT l (the
// clamped cosine pushed through M; see ltc.h).
double ltc_distribution(const LtcCoefficients<double>& coefficients, const Vector3<double>& light);

// The errors between D and p (written in the table): L3 = integral of |D - p|^3, L1 = integral of
// |D - p|. Estimated by multiple importance sampling with the balance heuristic: K x K stratified
// points (cell centres) drawn from D (a cosine sample pushed through M) and K x K drawn from p's
// half-vector sampling (h with density D(h) cos theta_h, l its reflection of v, density
// D(h) cos theta_h / (4 |v.h|)); the estimate is (1 / K^2) sum over all 2 K^2 points of
// |D - p|^k / (pdf_D + pdf_p). Deterministic: the points are fixed, so the error is a fixed
// function of the coefficients. Uses coefficients.magnitude as n. Throws InvalidInput for
// coefficients that validate_ltc_coefficients rejects. distribution_mass is the same estimate of
// the integral of D, which is 1: a check that the samples resolve D.
struct FitErrors {
  double l3 = 0;
  double l1 = 0;
  double distribution_mass = 0;
};
FitErrors measure_fit_errors(double alpha, double cos_theta_view, const LtcCoefficients<double>& coefficients,
                             int samples_per_axis);

// K of the objective the fit minimises, and of the errors the table reports. Measured accuracy of
// the K = 128 figures on ltc_fit_test's cells, against K = 512: l1 within 10% (worst 8%), l3
// within 40% (worst 32%, at the grazing end of the roughest row, where the lobe's boundary layer
// at the horizon, of width ~cos theta_v, is thin; l3 of the other cells within 1%). There the
// K = 32 objective underestimates l3 about threefold (alpha = 1, cos theta_v = 0.001), so the
// grazing-end fits are the least reliable.
inline constexpr int kFitSamplesPerAxis = 32;
inline constexpr int kReportSamplesPerAxis = 128;

// The fit's unknowns (as in Heitz et al.'s fitting code): the forward matrix in the frame of the
// lobe's average direction, M = R N with N = [[a, 0, b], [0, c, 0], [d, 0, 1]] and R the rotation
// about y taking z to the average direction A = (A_x, 0, A_z): R = [[A_z, 0, A_x], [0, 1, 0],
// [-A_x, 0, A_z]]. M keeps the table's zero pattern (R and N mix x and z only), so its inverse
// scaled to m22 = 1 is the table's [[m00, 0, m02], [0, m11, 0], [m20, 0, 1]]; with M's entries
// M_rc and e = M00 M22 - M02 M20:
//   m00 = M22 / M00, m02 = -M02 / M00, m20 = -M20 / M00, m11 = e / (M00 M11).
// In this frame the neighbouring cell's N is a good start even when the lobe is much narrower
// than the step in view angle between cells (small alpha): the frame follows the lobe.
struct FitParameters {
  double a = 1, b = 0, c = 1, d = 0;
};
// The table's coefficients of N in the frame of `lobe` (with its magnitude and Fresnel part).
// Requires M00 > 0 (so that the scale to m22 = 1 is positive).
LtcCoefficients<double> inverse_coefficients(const FitParameters& parameters, const LobeIntegrals& lobe);
// The parameters N of table coefficients in the frame of `lobe` (the inverse of the map above).
FitParameters fit_parameters(const LtcCoefficients<double>& coefficients, const LobeIntegrals& lobe);

// The objective the fit minimises for one cell: measure_fit_errors(..., kFitSamplesPerAxis).l3 of
// the parameters' inverse coefficients; +infinity for a <= 0, c <= 0, det N <= 0 or M00 <= 0, for
// an inverse entry larger than kMaximumInverseEntry in magnitude, and when the estimated mass of D
// is off 1 by more than kDistributionMassTolerance. The bound: the fitted entries grow like
// 1 / alpha (about 1e3 at the alpha floor); at the grazing end of the smoothest rows Nelder-Mead
// otherwise drifts along a valley of the objective towards singular matrices (entries ~1e15, worse
// fits than the bounded ones, and past float range in a shader). The mass check rejects matrices
// whose needle-like D its own samples no longer resolve.
inline constexpr double kMaximumInverseEntry = 1e4;
inline constexpr double kDistributionMassTolerance = 0.05;
double fit_objective(double alpha, double cos_theta_view, const LobeIntegrals& lobe, const FitParameters& parameters);

// Nelder & Mead (1965) downhill simplex, with the standard coefficients (reflection 1, expansion
// 2, contraction 1/2, shrink 1/2). Starts from the simplex {start, start + steps[k] e_k}; stops
// when the spread of the simplex values is at most relative_tolerance * |best| (or 1e-300), or
// after max_evaluations evaluations.
struct MinimisationResult {
  std::vector<double> point;
  double value = 0;
  int evaluations = 0;
};
MinimisationResult minimise_nelder_mead(const std::function<double(const std::vector<double>&)>& function,
                                        const std::vector<double>& start, const std::vector<double>& steps,
                                        int max_evaluations, double relative_tolerance);

// Fits one cell. Nelder-Mead starts from the best (by the objective) of `starts` (the fits of
// the neighbouring cells, the isotropic diag(a, a, 1) of the row's normal-incidence fit...), and
// is restarted from its result until a restart gains less than 1e-6 relative (at most 4 runs). At
// normal incidence (view_index 0) the lobe is symmetric about z, so only N = diag(a, a, 1) is
// fitted (b, c, d of the starts are ignored). The returned cell carries the grid point, the
// coefficients, and the errors measured with kReportSamplesPerAxis.
struct CellFit {
  FitParameters parameters;
  LtcTableCell cell;
  int evaluations = 0;
};
CellFit fit_cell(int roughness_index, int view_index, const std::vector<FitParameters>& starts);

}  // namespace shclip::ltc_fit
