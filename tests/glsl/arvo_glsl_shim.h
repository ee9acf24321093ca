// Plain C++ entry points into glsl/shclip/arvo_phong.glsl compiled as C++ (arvo_glsl_shim.cpp).
// Polygons are `count` vertices as x, y, z floats, validated by shclip_make_polygon (so at most
// SHCLIP_MAX_POLYGON_VERTICES, 32); methods are the SHCLIP_AXIAL_MOMENT_* values (0 automatic,
// 1 forward recurrence, 2 tail series, 3 small-polygon cubature), as shclip::AxialMomentMethod.
#pragma once

namespace glsl_arvo {

struct ClampedAxialMoments {
  float cosine_power, cosine_power_times_cosine;
  int method_used;
  float cancellation;
};
struct PhongPolygonLightIntegrals {
  float brdf_times_cosine, cosine_power;
  int method_used;
};

ClampedAxialMoments clamped_axial_moments(const float* xyz, int count, const float axis[3], int exponent,
                                          const float second_axis[3], int method);
PhongPolygonLightIntegrals integrate_phong_over_polygon_light(const float* xyz, int count, const float normal[3],
                                                              const float reflected_direction[3], int exponent,
                                                              bool two_sided, int method);
float normalized_phong_brdf(int exponent, float cos_angle_to_reflected_direction);

}  // namespace glsl_arvo
