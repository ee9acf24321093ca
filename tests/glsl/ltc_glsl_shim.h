// Plain C++ entry points into glsl/shclip/ggx_brdf.glsl and glsl/shclip/ltc.glsl compiled as C++
// (ltc_glsl_shim.cpp, with SHCLIP_MAX_POLYGON_VERTICES 8: the LTC configuration). Directions are
// x, y, z floats; polygons `count` vertices as x, y, z floats.
#pragma once

namespace glsl_ltc {

struct Coefficients {
  float m00, m02, m11, m20, magnitude, fresnel;
};

struct Material {
  float alpha;
  float f0[3];
  float diffuse_albedo[3];
};

int max_polygon_vertices();
Material material_from_metallic_roughness(const float base_color[3], float metallic, float roughness);
float normal_distribution(float alpha, const float half_vector[3]);
float smith_masking(float alpha, const float direction[3]);
float masking_shadowing(float alpha, const float view[3], const float light[3]);
float schlick_fresnel_weight(float cos_angle);
void specular_parts(float alpha, const float view[3], const float light[3], float* f0_part, float* constant_part);
float specular_brdf(float alpha, float f0, const float view[3], const float light[3]);
void evaluate_brdf(const Material& material, const float view[3], const float light[3], float rgb[3]);
// tangent, bitangent, normal (9 floats) and cos theta_view.
float shading_frame(const float normal[3], const float view[3], float axes[9]);

float form_factor(const float* xyz, int count);
float ltc_distribution_integral(const float* xyz, int count, const Coefficients& coefficients);
float ltc_integral(const float* xyz, int count, const Coefficients& coefficients, float f0, bool two_sided);
void brdf_integral(const float* xyz, int count, const Coefficients& coefficients, const Material& material,
                   bool two_sided, float rgb[3]);
// Through shclip_ltc_coefficients_from_texels: matrix texel then albedo texel.
Coefficients coefficients_from_texels(const float matrix_texel[4], const float albedo_texel[4]);
void table_uv(float roughness, float cos_theta_view, float uv[2]);

}  // namespace glsl_ltc
