// An environment map's real SH projection (order M, per RGB channel, in world coordinates), its SH
// product matrix (Belcour et al. 2018, Eq. 13-14) and its zonal lobe weights, the form in which
// the OpenGL renderer rotates it into each pixel's shading frame (host/environment/README.md).
#pragma once

#include <array>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "environment_map.h"

namespace shclip::host {

// The order the OpenGL renderer projects environments to by default (README.md: the truncation
// error this leaves on assets/environments/sky.exr).
inline constexpr int kDefaultEnvironmentOrder = 5;

struct EnvironmentProjection {
  int order = 0;
  // coefficients[k] = (R, G, B) integral of L(w) y_k(w) over the sphere, k = l(l+1)+m < order^2.
  std::vector<glm::dvec3> coefficients;

  // The truncated expansion sum_k coefficients[k] y_k(direction) (any non-zero length).
  glm::dvec3 radiance(const glm::dvec3& direction) const;
};

// The projection of the map's pixels: sum over pixels of L(pixel) y_k(pixel centre) times the
// pixel's exact solid angle (environment_pixel_solid_angle): the midpoint rule of each pixel, so
// the projection of the piecewise-constant map up to O(pixel size^2). Order 1..16.
EnvironmentProjection project_environment_onto_spherical_harmonics(const EnvironmentMap& map, int order);

// The SH product matrix of one channel (Belcour et al. 2018, Eq. 13-14 and the remark after it:
// a product matrix is the triple-product tensor contracted with the vector):
//   (L)_(k, i) = sum_j G(k, i, j) L_j,  k < result_order^2, i < first_order^2, j < order^2,
// row-major (result_order^2 rows, first_order^2 columns), from the generated Gaunt coefficients
// (shclip/spherical_harmonic_product.h). L f is the first result_order bands of the SH product of
// f (order first_order) and the expansion L: exact for result_order >= first_order + order - 1.
std::vector<double> spherical_harmonic_product_matrix(const std::vector<double>& coefficients, int order,
                                                      int result_order, int first_order);
// coefficients of one channel (0, 1, 2) of a projection.
std::vector<double> projection_channel(const EnvironmentProjection& projection, int channel);

// The zonal lobe weights of the expansion (ZHF: Nowrouzezahrai et al. 2012; Belcour et al. 2018,
// Eq. 5-6), for rotating it: with the library's nested lobe directions w_d (shclip/lobe_directions.h;
// band l uses d < 2l + 1) and Y_l[d][m] = y_lm(w_d), band l of the expansion is
//   L_l(w) = sum_d alpha_d P_l(w . w_d) = sum_m (4 pi / (2l+1) sum_d alpha_d y_lm(w_d)) y_lm(w)
// (the addition theorem), so alpha = (4 pi / (2l+1))^-1 Y_l^-T L_l = Z_l^T L_l with
// Z_l = (2l+1)/(4 pi) Y_l^-1 (zonal_to_spherical_harmonic_matrix). The weights stored are
// beta_(l, d) = 4 pi / (2l+1) alpha_(l, d), at index l^2 + d (order^2 in all), RGB.
// Rotation: for any rotation R, L(R s) = sum_d alpha_d P_l(s . R^T w_d), so the coefficients of
// the rotated function s -> L(R s) are sum_d beta_(l, d) y_l(R^T w_d): 2l+1 SH evaluations shared
// by all bands, (2l+1)^2 multiply-adds per band and channel, no matrix inversion.
std::vector<glm::dvec3> environment_lobe_weights(const EnvironmentProjection& projection);

// The coefficients of s -> L(R s) (R^T = world_to_local: the map in the frame whose axes are the
// rows of world_to_local) from the lobe weights, as shaders/portal_lighting.glsl computes them.
std::vector<glm::dvec3> rotate_environment_by_lobe_weights(const std::vector<glm::dvec3>& lobe_weights, int order,
                                                           const glm::dmat3& world_to_local);

}  // namespace shclip::host
