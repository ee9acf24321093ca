// The projection behind shclip-generate-brdf-sh-table (generate_brdf_sh_table.cpp): the SH
// coefficients of the cosine-weighted GGX parts A and B of one table cell (host/brdf_sh/
// brdf_sh_table.h defines the parts, the grid and the layout), by a quadrature built for the peaky
// GGX lobe, plus the truncation measures of the tool's report. A library so that the tests can
// recompute what the committed table says.
//
// The quadrature (make_lobe_quadrature). The light l is the mirror image of the view v about the
// half vector h, l = 2 (v.h) h - v, so dl = 4 (v.h) dh (Walter et al. 2007, "Microfacet Models for
// Refraction through Rough Surfaces", Eq. 14). The half vector is parametrised by its azimuth phi
// and a stretched polar angle t in [0, pi/2):
//   tan theta_h = alpha tan t,   rho = sqrt(cos^2 t + alpha^2 sin^2 t),
//   cos theta_h = cos t / rho,   sin theta_h = alpha sin t / rho,   dh = alpha^2 sin t / rho^3 dt dphi.
// This is the GGX importance map (u = sin^2 t is the cumulative distribution of D(h) cos theta_h,
// Walter et al. Eq. 35), so D dl ~ (v.h) rho sin t dt dphi: the narrowest lobe (alpha = 0.0025)
// is spread over the whole t range and the integrand stays bounded. The light is above the horizon
// exactly when
//   sin theta_v sin(2 theta_h) cos phi + cos theta_v cos(2 theta_h) > 0,
// i.e. for every phi when theta_h <= pi/4 - theta_v/2, for none when theta_h >= pi/4 + theta_v/2, and
// for cos phi > -cot(theta_v) cot(2 theta_h) in between. So t runs over two intervals, [0, t1] with
// the full phi range and [t1, t2] with phi in [0, phi_max(t)] (t1, t2 the stretched angles of
// pi/4 -+ theta_v/2; one interval at normal incidence), and phi over [0, phi_max]: the integrand is
// smooth on each piece, with boundary layers (the G2 factor across l.z ~ alpha) and (t - t_k)^{3/2}
// ends at the interval ends. Each interval is a composite Gauss-Legendre rule: 8 equal panels over
// its middle and, towards every end that needs it (both ends of [t1, t2], t1 of [0, t1], phi_max),
// panels halving in width over the last quarter, 20 levels deep, all with 8 * refinement points.
// Only phi in [0, pi] is integrated (h_y >= 0, hence l_y >= 0) and every weight is doubled: the
// rule is for integrands even in y, which A, B, C and every SH basis function with m >= 0 are.
// The table uses refinement 2 and estimates the projection error of each cell by refinement 1.
#pragma once

#include <functional>
#include <span>
#include <vector>

#include "brdf_sh_table.h"
#include "shclip/vector3.h"

namespace shclip::brdf_sh {

// One node of a quadrature rule over light directions (unit vectors with y >= 0, z > 0).
struct LightQuadratureNode {
  Vector3<double> light;
  double weight = 0;
};

// Calls visit(node) for every node of the rule above for the lobes of (alpha, cos theta_view):
// sum over nodes of weight * g(light) approximates the integral of g over the upper hemisphere for
// g even in y. Throws InvalidInput for alpha not in (0, 1], cos theta_view not in (0, 1] or
// refinement < 1.
void for_each_lobe_quadrature_node(double alpha, double cos_theta_view, int refinement,
                                   const std::function<void(const LightQuadratureNode&)>& visit);

// The view direction of a cell: (sqrt(1 - c^2), 0, c).
Vector3<double> view_direction(double cos_theta_view);

// SH coefficients (order^2 each, index l (l + 1) + m; the m < 0 entries are 0 by the symmetry the
// rule relies on) of the two specular parts of ggx_brdf.h at (alpha, cos theta_view).
struct SpecularCoefficients {
  int order = 0;
  std::vector<double> f0_part;        // A = D G2 (1 - w) / (4 cos_o)
  std::vector<double> constant_part;  // B = D G2 w / (4 cos_o)
};
SpecularCoefficients project_specular_parts(double alpha, double cos_theta_view, int order, int refinement);

// The projection of any function g (even in y, 0 below the horizon) on the same nodes; used by the
// tests and the report to check the rule on the diffuse lobe.
std::vector<double> project_function_on_lobe_quadrature(double alpha, double cos_theta_view, int order, int refinement,
                                                        const std::function<double(const Vector3<double>&)>& g);

// The analytic zonal coefficients c_l (l < order) of C = max(0, z) / pi:
// shclip::zonal_lobe_coefficients of the clamped cosine divided by pi.
std::vector<double> diffuse_zonal_coefficients(int order);

// The refinement the table uses, and the one its error estimate compares with.
inline constexpr int kTableRefinement = 2;
inline constexpr int kErrorEstimateRefinement = 1;

// One generated cell: the stored float values (packed m >= 0, brdf_sh_table.h) of A and B, and the
// projection error estimate max_i |c_i(refinement 2) - c_i(refinement 1)| / c_00(refinement 2),
// the larger over A and B.
struct GeneratedCell {
  std::vector<float> f0_part, constant_part;
  double projection_error_estimate = 0;
};
GeneratedCell generate_cell(const host::BrdfShGrid& grid, int roughness_index, int view_index, int order);

// Packs the m >= 0 coefficients of an order^2 vector (index l (l + 1) + m) into the table's order
// p(l, m), rounded to float.
std::vector<float> pack_to_float(std::span<const double> coefficients, int order);

// Truncation measures. hemisphere_integral_of_expansion: the integral over the upper hemisphere of
// the order-N expansion sum_{i < N^2} c_i y_i (only m = 0 contributes: 2 pi sqrt((2l+1)/(4 pi))
// times the integral of P_l over [0, 1]). The true integral of the lobe is sqrt(4 pi) c_00.
double hemisphere_integral_of_expansion(std::span<const double> coefficients, int order);
// The integral of the order-N expansion over the polygon clipped to the horizon z >= 0 (shclip's
// Legendre integrator, double).
double polygon_integral_of_expansion(std::span<const Vector3<double>> polygon, std::span<const double> coefficients,
                                     int order);
// The ground truth (ground_truth.h, long double, relative tolerance 1e-13) of the integral over the
// polygon (above the horizon, counter-clockwise seen from the origin) of
// f0_weight A + constant_weight B + diffuse_weight C at (alpha, view); the fan apex is `apex`
// (inside the polygon; the lobe's peak is a good choice).
struct GroundTruthIntegral {
  double value = 0;
  double error_estimate = 0;
};
struct PartWeights {
  double f0_part = 1, constant_part = 1, diffuse_part = 0;
};
GroundTruthIntegral ground_truth_cell_integral(std::span<const Vector3<double>> polygon, const Vector3<double>& apex,
                                               double alpha, double cos_theta_view, const PartWeights& weights);

// The test light of the report: a square of side 1 at distance 2, facing the shading point,
// counter-clockwise seen from it, centred on the direction `centre` (a unit vector with z > 0.3).
std::vector<Vector3<double>> square_light(const Vector3<double>& centre);
// The mirror direction of the view: (-sin theta_v, 0, cos theta_v).
Vector3<double> mirror_direction(double cos_theta_view);

}  // namespace shclip::brdf_sh
