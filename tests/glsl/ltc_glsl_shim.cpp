// Compiles glsl/shclip/ltc.glsl (and ggx_brdf.glsl, which it includes) as C++ in namespace
// glsl_ltc::glsl and exposes plain wrappers (ltc_glsl_shim.h). Built with
// -fsingle-precision-constant -ffp-contract=off like the other shim instances.
#include "ltc_glsl_shim.h"

#include "glsl_cpp_shim.h"

#define SHCLIP_MAX_POLYGON_VERTICES 8

namespace glsl_ltc {
namespace glsl {
using namespace shclip_glsl_shim;
#define in
#define out
#define inout
#include "shclip/ltc.glsl"
#undef in
#undef out
#undef inout

vec3 to_vec3(const float* v) { return vec3(v[0], v[1], v[2]); }

ShclipPolygon make(const float* xyz, int count) {
  vec3 vertices[SHCLIP_MAX_POLYGON_VERTICES];
  for (int i = 0; i < count && i < SHCLIP_MAX_POLYGON_VERTICES; ++i) vertices[i] = to_vec3(xyz + 3 * i);
  return shclip_make_polygon(vertices, count);
}

// Through the texel layout a host uses.
ShclipLtcCoefficients convert(const Coefficients& c) {
  return shclip_ltc_coefficients_from_texels(vec4(c.m00, c.m02, c.m11, c.m20), vec4(c.magnitude, c.fresnel, 0.0, 0.0));
}

ShclipGgxMaterial convert(const Material& m) {
  ShclipGgxMaterial result;
  result.alpha = m.alpha;
  result.f0 = to_vec3(m.f0);
  result.diffuse_albedo = to_vec3(m.diffuse_albedo);
  return result;
}

void store(const vec3& v, float* out_values) {
  out_values[0] = v.x;
  out_values[1] = v.y;
  out_values[2] = v.z;
}
}  // namespace glsl

int max_polygon_vertices() { return SHCLIP_MAX_POLYGON_VERTICES; }

Material material_from_metallic_roughness(const float base_color[3], float metallic, float roughness) {
  const glsl::ShclipGgxMaterial m =
      glsl::shclip_ggx_material_from_metallic_roughness(glsl::to_vec3(base_color), metallic, roughness);
  Material result;
  result.alpha = m.alpha;
  glsl::store(m.f0, result.f0);
  glsl::store(m.diffuse_albedo, result.diffuse_albedo);
  return result;
}
float normal_distribution(float alpha, const float h[3]) {
  return glsl::shclip_ggx_normal_distribution(alpha, glsl::to_vec3(h));
}
float smith_masking(float alpha, const float w[3]) { return glsl::shclip_ggx_smith_masking(alpha, glsl::to_vec3(w)); }
float masking_shadowing(float alpha, const float view[3], const float light[3]) {
  return glsl::shclip_ggx_height_correlated_masking_shadowing(alpha, glsl::to_vec3(view), glsl::to_vec3(light));
}
float schlick_fresnel_weight(float cos_angle) { return glsl::shclip_schlick_fresnel_weight(cos_angle); }
void specular_parts(float alpha, const float view[3], const float light[3], float* f0_part, float* constant_part) {
  const glsl::ShclipGgxSpecularParts parts =
      glsl::shclip_ggx_cosine_weighted_specular_parts(alpha, glsl::to_vec3(view), glsl::to_vec3(light));
  *f0_part = parts.f0_part;
  *constant_part = parts.constant_part;
}
float specular_brdf(float alpha, float f0, const float view[3], const float light[3]) {
  return glsl::shclip_ggx_specular_brdf(alpha, f0, glsl::to_vec3(view), glsl::to_vec3(light));
}
void evaluate_brdf(const Material& material, const float view[3], const float light[3], float rgb[3]) {
  glsl::store(glsl::shclip_evaluate_brdf(glsl::convert(material), glsl::to_vec3(view), glsl::to_vec3(light)), rgb);
}
float shading_frame(const float normal[3], const float view[3], float axes[9]) {
  const glsl::ShclipShadingFrame frame = glsl::shclip_make_shading_frame(glsl::to_vec3(normal), glsl::to_vec3(view));
  glsl::store(frame.tangent, axes);
  glsl::store(frame.bitangent, axes + 3);
  glsl::store(frame.normal, axes + 6);
  return frame.cos_theta_view;
}

float form_factor(const float* xyz, int count) {
  return glsl::shclip_polygon_clamped_cosine_form_factor(glsl::make(xyz, count));
}
float ltc_distribution_integral(const float* xyz, int count, const Coefficients& coefficients) {
  return glsl::shclip_integrate_ltc_distribution_over_polygon(glsl::make(xyz, count), glsl::convert(coefficients));
}
float ltc_integral(const float* xyz, int count, const Coefficients& coefficients, float f0, bool two_sided) {
  return glsl::shclip_integrate_ltc_over_polygon(glsl::make(xyz, count), glsl::convert(coefficients), f0, two_sided);
}
void brdf_integral(const float* xyz, int count, const Coefficients& coefficients, const Material& material,
                   bool two_sided, float rgb[3]) {
  glsl::store(glsl::shclip_integrate_brdf_over_polygon_with_ltc(glsl::make(xyz, count), glsl::convert(coefficients),
                                                                glsl::convert(material), two_sided),
              rgb);
}
Coefficients coefficients_from_texels(const float matrix_texel[4], const float albedo_texel[4]) {
  const glsl::ShclipLtcCoefficients c = glsl::shclip_ltc_coefficients_from_texels(
      glsl::vec4(matrix_texel[0], matrix_texel[1], matrix_texel[2], matrix_texel[3]),
      glsl::vec4(albedo_texel[0], albedo_texel[1], albedo_texel[2], albedo_texel[3]));
  return {c.m00, c.m02, c.m11, c.m20, c.magnitude, c.fresnel};
}
void table_uv(float roughness, float cos_theta_view, float uv[2]) {
  const glsl::vec2 result = glsl::shclip_ltc_table_uv(roughness, cos_theta_view);
  uv[0] = result.x;
  uv[1] = result.y;
}

}  // namespace glsl_ltc
