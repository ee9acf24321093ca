// The LTC baseline: polygon lights shaded with linearly transformed cosines (Heitz, Dupuy, Hill &
// Neubelt 2016, "Real-Time Polygonal-Light Shading with Linearly Transformed Cosines"), fitted
// to the project's own GGX (ggx_brdf.h) by tools/fit_ltc (shclip-fit-ltc).
//
// The idea. A clamped cosine D_o(w) = max(0, w_z) / pi, pushed through a 3x3 matrix M (w ->
// M w / |M w|), gives a distribution D(l) = D_o(M^-1 l / |M^-1 l|) |det M^-1| / |M^-1 l|^3 whose
// integral over any polygon P is the clamped cosine's integral over the polygon M^-1 P: a
// closed-form edge sum. Per (roughness, view angle) a matrix is fitted so that D approximates the
// normalised cosine-weighted GGX lobe f_spec cos_i / magnitude (with F = 1); then
//   integral over P of f_spec(view, l) cos_i dl  ~=  (F0 (magnitude - fresnel) + fresnel) * integral over P of D,
// with magnitude = integral of f_spec cos_i with F = 1 (the directional albedo, A + B in
// ggx_brdf.h) and fresnel = integral of w f_spec cos_i with F = 1 (B alone). The magnitude and
// Fresnel parts are exact quadratures; the distribution's shape is the approximation, plus the
// assumption that Fresnel is constant over the lobe.
//
// Shading frame: vertices are directions from the shading point expressed in the frame of
// make_shading_frame (ggx_brdf.h): normal +z, view in the xz-plane with x >= 0. Only there is the
// fitted matrix, which has the symmetric form below, valid.
//
// The inverse matrix has 4 free entries, as in Heitz et al. 2016: the isotropic BRDF is symmetric
// about the plane of incidence (xz), so M mixes x and z only and keeps y apart, and D does not
// change when M is scaled, so m22 = 1:
//   M^-1 = [[m00, 0, m02], [0, m11, 0], [m20, 0, 1]]   (rows), det M^-1 = m11 (m00 - m02 m20) > 0.
//
// The grid (node-centred, 64 x 64, documented in docs/ltc-fit.md):
//   roughness index j = 0..63: perceptual roughness r_j = j / 63, alpha_j = max(r_j^2, 1e-3);
//   view index i = 0..63: s_i = i / 63 = sqrt(1 - cos theta_view), cos theta_view = max(1 - s_i^2, 1e-3).
// s = sqrt(1 - cos) spends the rows where the lobe changes fastest (towards grazing angles) and
// includes normal incidence (i = 0) exactly; the floors keep the end cells non-degenerate (alpha
// = 0 is a mirror, cos = 0 a view along the surface). A lookup at (r, cos theta) interpolates
// bilinearly in (r, s); outside the floors it uses the end cells.
//
// Numerical accuracy of the integral of D over a polygon (integrate_ltc_distribution_over_polygon;
// measured by the stability suite's baseline part, docs/stability.md, "Baselines": roughness 0.01
// to 1, cos theta_view 1 to 1e-3, polygons from 1e-8 sr and 1e-5 rad slivers to nearly a
// hemisphere). Lambert's edge formula on the transformed polygon M^-1 P sums terms whose
// magnitudes, over the result, are its cancellation C; where M^-1 P lies close to the horizon (a
// light near the horizon or on the view's side at low roughness) C is large: 6.3e10 for a quad
// 1e-3 rad above the horizon at roughness 0.01 and normal incidence, whose integral is 2.0e-12.
// The relative error stays below 512 eps C in float and double (measured worst: 265 eps C in
// float, on a 1e-8 sr triangle at the mirror direction, cos theta_view = 0.5, roughness 0.01; 199
// eps C in double), so it is small wherever C is: <= 8.1e-5 in float wherever C < 10. Where C is
// huge the relative error reaches 1 in float (that quad: the float result has no correct digit)
// and 2.1e-6 in double, while the absolute error, ~eps times the edge terms, stays far below
// anything visible (there 2e-12). No case gives NaN or Inf.
#pragma once

#include <string>
#include <vector>

#include "shclip/ggx_brdf.h"
#include "shclip/polygon_integrator.h"
#include "shclip/spherical_polygon.h"

namespace shclip {

inline constexpr int kLtcTableSize = 64;
inline constexpr double kLtcMinimumAlpha = 1e-3;
inline constexpr double kLtcMinimumCosThetaView = 1e-3;

// The grid above. Indices outside 0..63 throw InvalidInput.
double ltc_grid_roughness(int roughness_index);
double ltc_grid_alpha(int roughness_index);
double ltc_grid_view_coordinate(int view_index);
double ltc_grid_cos_theta_view(int view_index);

// One table cell, or a bilinear mix of four.
template <typename Real>
struct LtcCoefficients {
  Real m00 = 1, m02 = 0, m11 = 1, m20 = 0;  // the inverse matrix (above)
  Real magnitude = 0;                       // integral of f_spec cos_i with F = 1
  Real fresnel = 0;                         // integral of (1 - h.v)^5 f_spec cos_i with F = 1
};

// Throws InvalidInput if a coefficient is not finite or det M^-1 <= 0.
template <typename Real>
void validate_ltc_coefficients(const LtcCoefficients<Real>& coefficients);

// One row of the table file: the grid point, the coefficients and the fit's errors.
struct LtcTableCell {
  int roughness_index = 0, view_index = 0;
  double roughness = 0, alpha = 0, view_coordinate = 0, cos_theta_view = 0;
  LtcCoefficients<double> coefficients;
  // The fit's errors between D and the normalised lobe p (tools/fit_ltc/ltc_fit.h says how they
  // are estimated): l3 = integral of |D - p|^3 (what the fit minimises), l1 = integral of |D - p|
  // (in [0, 2]; half of it is the probability mass the LTC puts in the wrong place).
  double l3_error = 0, l1_error = 0;
};

class LtcTable {
 public:
  // cells: every (roughness_index, view_index) of the 64 x 64 grid exactly once, in any order,
  // with grid coordinates equal to the ltc_grid_* values (to 1e-12) and valid coefficients, a
  // magnitude in (0, 1], a fresnel part in [0, magnitude] and finite non-negative errors.
  // Throws InvalidInput naming the first offending cell otherwise.
  explicit LtcTable(std::vector<LtcTableCell> cells);

  const LtcTableCell& cell(int roughness_index, int view_index) const;
  // All cells, roughness-major: index roughness_index * 64 + view_index.
  const std::vector<LtcTableCell>& cells() const { return cells_; }

  // Bilinear interpolation of the coefficients in (roughness, sqrt(1 - cos theta_view)), both
  // clamped to [0, 1]: exactly the cell at grid points. Throws InvalidInput for a NaN argument.
  template <typename Real>
  LtcCoefficients<Real> lookup(Real roughness, Real cos_theta_view) const;

 private:
  std::vector<LtcTableCell> cells_;
};

// Reads a table written by write_ltc_table (the committed one: assets/ltc/ggx_ltc_64x64.csv).
// Lines starting with '#' are comments; then the column header, then one line per cell. Throws
// InvalidInput for a file that cannot be opened, a wrong header, a line with the wrong number of
// fields or a field that is not a number (naming the file, line and column), and anything the
// LtcTable constructor rejects.
LtcTable load_ltc_table(const std::string& path);

// The column header of the table file.
const char* ltc_table_column_header();

// Writes the table: each line of `comment` as a '#' line, the header, then the cells
// roughness-major, every number round-trip exact (%.17g). Throws InvalidInput if the file cannot
// be written.
void write_ltc_table(const std::string& path, const LtcTable& table, const std::string& comment);

// The clamped cosine's form factor of a polygon, (1/pi) * integral over P of max(0, z): the
// polygon is clipped to z >= 0 (clip_polygon_to_hemisphere) and the edge formula of Lambert
// (1760) / Baum, Rushmeier & Winget (1989),
//   (1 / (2 pi)) sum over edges of theta_e (normalize(v_e+1 x v_e)) . z,  theta_e = angle(v_e, v_e+1),
// is summed, with theta_e = atan2(|v_e x v_e+1|, v_e . v_e+1) (no acos: well conditioned for
// short and for nearly half-circle edges) and no normalisation of the vertices (every term is
// scale-invariant). Signed: positive for a polygon counter-clockwise seen from the centre. For a
// Lambert surface of albedo rho, rho * this is the integral over P of (rho / pi) cos_i.
template <typename Real>
Real polygon_clamped_cosine_form_factor(const SphericalPolygon<Real>& polygon);

// The integral over the polygon of the LTC distribution D: the polygon transformed by M^-1 (the
// coefficients' inverse matrix), then polygon_clamped_cosine_form_factor. Signed. Throws as
// validate_ltc_coefficients.
template <typename Real>
Real integrate_ltc_distribution_over_polygon(const SphericalPolygon<Real>& polygon,
                                             const LtcCoefficients<Real>& coefficients);

// The LTC estimate of the integral over the polygon light of f_spec(view, l) cos_i (unit
// radiance): (F0 (magnitude - fresnel) + fresnel) * integrate_ltc_distribution_over_polygon.
// Sidedness: for a simple polygon the sign of a non-zero signed integral of a positive lobe is
// the polygon's orientation (the facing apply_light_sidedness reads from the solid angle), so the
// signed result is kept (one-sided, front), zeroed (one-sided, back) or made positive (two-sided).
template <typename Real>
Real integrate_ltc_over_polygon(const SphericalPolygon<Real>& polygon, const LtcCoefficients<Real>& coefficients,
                                Real f0, LightSidedness sidedness);

// The whole BRDF of ggx_brdf.h over the polygon, per RGB channel: the Lambert term exactly
// (diffuse_albedo * polygon_clamped_cosine_form_factor) plus the LTC specular estimate with the
// material's F0. The material's alpha is not used: the coefficients carry the roughness.
template <typename Real>
Vector3<Real> integrate_brdf_over_polygon_with_ltc(const SphericalPolygon<Real>& polygon,
                                                   const LtcCoefficients<Real>& coefficients,
                                                   const GgxMaterial<Real>& material,
                                                   LightSidedness sidedness);

}  // namespace shclip
