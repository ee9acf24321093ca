// shclip GLSL library: the BRDF every method shares, Lambert diffuse + GGX specular with
// height-correlated Smith masking-shadowing and Schlick's Fresnel (port of
// cpu_reference/ggx_brdf.cpp; the formulas, their sources and the F0 split are documented in
// cpu_reference/include/shclip/ggx_brdf.h).
//
// Directions are in the shading frame (normal +z; shclip_make_shading_frame puts the view in the
// xz-plane with x >= 0), point away from the surface, and are UNIT vectors. Everything is 0 when
// view or light is at or below the horizon.
//   D(h)     = alpha^2 |h|^4 / (pi (h_x^2 + h_y^2 + alpha^2 h_z^2)^2)   (Walter et al. 2007; no 1 - cos^2)
//   q(w)     = sqrt(w_z^2 + alpha^2 (w_x^2 + w_y^2))
//   G1(w)    = 2 w_z / (w_z + q(w)),  G2(o, i) = 2 cos_o cos_i / (q(o) cos_i + q(i) cos_o)   (Heitz 2014)
//   F        = F0 (1 - w) + w,  w = (1 - h.view)^5                       (Schlick 1994)
//   f        = diffuse_albedo / pi + D F / (2 (q(o) cos_i + q(i) cos_o))
// Cosine-weighted specular lobe: f_spec cos_i = F0 A + B, A = D G2 (1 - w) / (4 cos_o),
// B = D G2 w / (4 cos_o).
// glTF metallic-roughness: alpha = roughness^2, F0 = mix(0.04, base_color, metallic), diffuse
// albedo = base_color (1 - metallic).
//
// Bad input never gives NaN: a non-finite or non-positive alpha, or a non-finite direction, gives
// 0 (the C++ reference throws InvalidInput instead). alpha = 0 (roughness 0, a mirror) has no GGX
// lobe to evaluate: its specular terms are 0.
#include "math.glsl"

#ifndef SHCLIP_GGX_MATERIAL
#define SHCLIP_GGX_MATERIAL
struct ShclipGgxMaterial {
  float alpha;          // roughness^2
  vec3 f0;              // specular reflectance at normal incidence (linear RGB)
  vec3 diffuse_albedo;  // Lambert albedo (linear RGB)
};
#endif

// Inputs are clamped to [0, 1] (NaN to 0).
#ifndef SHCLIP_GGX_MATERIAL_FROM_METALLIC_ROUGHNESS
#define SHCLIP_GGX_MATERIAL_FROM_METALLIC_ROUGHNESS
float shclip_clamp_to_unit_interval(float x) {
  return x > 0.0 ? min(x, 1.0) : 0.0;
}
ShclipGgxMaterial shclip_ggx_material_from_metallic_roughness(vec3 base_color, float metallic, float roughness) {
  vec3 color = vec3(shclip_clamp_to_unit_interval(base_color.x), shclip_clamp_to_unit_interval(base_color.y),
                    shclip_clamp_to_unit_interval(base_color.z));
  float m = shclip_clamp_to_unit_interval(metallic);
  float r = shclip_clamp_to_unit_interval(roughness);
  ShclipGgxMaterial material;
  material.alpha = r * r;
  float dielectric_f0 = 0.04;
  // mix(a, b, t) written as a + (b - a) t, per channel, as the C++ reference.
  material.f0 = vec3(dielectric_f0 + (color.x - dielectric_f0) * m, dielectric_f0 + (color.y - dielectric_f0) * m,
                     dielectric_f0 + (color.z - dielectric_f0) * m);
  material.diffuse_albedo = color * (1.0 - m);
  return material;
}
#endif

#ifndef SHCLIP_GGX_ALPHA_IS_VALID
#define SHCLIP_GGX_ALPHA_IS_VALID
bool shclip_ggx_alpha_is_valid(float alpha) {
  return alpha > 0.0 && shclip_is_finite(alpha);
}
#endif

// D(h) for a half vector of any positive length; 0 for h_z <= 0.
#ifndef SHCLIP_GGX_NORMAL_DISTRIBUTION
#define SHCLIP_GGX_NORMAL_DISTRIBUTION
float shclip_ggx_normal_distribution(float alpha, vec3 half_vector) {
  if (!shclip_ggx_alpha_is_valid(alpha) || !shclip_is_finite(half_vector)) return 0.0;
  vec3 h = half_vector;
  if (!(h.z > 0.0)) return 0.0;
  float sin_squared = h.x * h.x + h.y * h.y;
  float length_squared = sin_squared + h.z * h.z;
  float alpha_squared = alpha * alpha;
  float denominator = sin_squared + alpha_squared * h.z * h.z;
  return alpha_squared * length_squared * length_squared / (SHCLIP_PI * denominator * denominator);
}
#endif

// q(w) = sqrt(w_z^2 + alpha^2 (w_x^2 + w_y^2)): tan theta without 1 - cos^2 or a division by w_z.
#ifndef SHCLIP_GGX_PROJECTED_ROUGHNESS_LENGTH
#define SHCLIP_GGX_PROJECTED_ROUGHNESS_LENGTH
float shclip_ggx_projected_roughness_length(float alpha, vec3 w) {
  return sqrt(w.z * w.z + alpha * alpha * (w.x * w.x + w.y * w.y));
}
#endif

// Smith's masking G1(w); 0 for w_z <= 0.
#ifndef SHCLIP_GGX_SMITH_MASKING
#define SHCLIP_GGX_SMITH_MASKING
float shclip_ggx_smith_masking(float alpha, vec3 direction) {
  if (!shclip_ggx_alpha_is_valid(alpha) || !shclip_is_finite(direction)) return 0.0;
  if (!(direction.z > 0.0)) return 0.0;
  return 2.0 * direction.z / (direction.z + shclip_ggx_projected_roughness_length(alpha, direction));
}
#endif

// The height-correlated G2(o, i); 0 when either direction is at or below the horizon.
#ifndef SHCLIP_GGX_HEIGHT_CORRELATED_MASKING_SHADOWING
#define SHCLIP_GGX_HEIGHT_CORRELATED_MASKING_SHADOWING
float shclip_ggx_height_correlated_masking_shadowing(float alpha, vec3 view, vec3 light) {
  if (!shclip_ggx_alpha_is_valid(alpha) || !shclip_is_finite(view) || !shclip_is_finite(light)) return 0.0;
  if (!(view.z > 0.0) || !(light.z > 0.0)) return 0.0;
  float q_view = shclip_ggx_projected_roughness_length(alpha, view);
  float q_light = shclip_ggx_projected_roughness_length(alpha, light);
  return 2.0 * view.z * light.z / (q_view * light.z + q_light * view.z);
}
#endif

// Schlick's weight (1 - c)^5, c clamped to [0, 1].
#ifndef SHCLIP_SCHLICK_FRESNEL_WEIGHT
#define SHCLIP_SCHLICK_FRESNEL_WEIGHT
float shclip_schlick_fresnel_weight(float cos_angle) {
  float c = min(max(cos_angle, 0.0), 1.0);
  float m = 1.0 - c;
  float m2 = m * m;
  return m2 * m2 * m;
}
#endif

// The specular BRDF with F = 1 (D G2 / (4 cos_o cos_i)) in x and the Schlick weight in y, for
// valid input strictly above the horizon (callers check).
#ifndef SHCLIP_GGX_SPECULAR_TERMS
#define SHCLIP_GGX_SPECULAR_TERMS
vec2 shclip_ggx_specular_terms(float alpha, vec3 view, vec3 light) {
  vec3 half_vector = shclip_normalize(view + light);
  float q_view = shclip_ggx_projected_roughness_length(alpha, view);
  float q_light = shclip_ggx_projected_roughness_length(alpha, light);
  return vec2(shclip_ggx_normal_distribution(alpha, half_vector) / (2.0 * (q_view * light.z + q_light * view.z)),
              shclip_schlick_fresnel_weight(shclip_dot(half_vector, view)));
}
#endif

#ifndef SHCLIP_GGX_INPUT_IS_ABOVE_HORIZON
#define SHCLIP_GGX_INPUT_IS_ABOVE_HORIZON
bool shclip_ggx_input_is_above_horizon(float alpha, vec3 view, vec3 light) {
  return shclip_ggx_alpha_is_valid(alpha) && shclip_is_finite(view) && shclip_is_finite(light) && view.z > 0.0 &&
         light.z > 0.0;
}
#endif

// The two parts of f_spec cos_i = F0 f0_part + constant_part.
#ifndef SHCLIP_GGX_SPECULAR_PARTS
#define SHCLIP_GGX_SPECULAR_PARTS
struct ShclipGgxSpecularParts {
  float f0_part;        // A = D G2 (1 - w) / (4 cos_o)
  float constant_part;  // B = D G2 w / (4 cos_o)
};
ShclipGgxSpecularParts shclip_ggx_cosine_weighted_specular_parts(float alpha, vec3 view, vec3 light) {
  ShclipGgxSpecularParts parts;
  parts.f0_part = 0.0;
  parts.constant_part = 0.0;
  if (!shclip_ggx_input_is_above_horizon(alpha, view, light)) return parts;
  vec2 terms = shclip_ggx_specular_terms(alpha, view, light);
  float lobe = terms.x * light.z;  // D G2 / (4 cos_o)
  parts.f0_part = lobe * (1.0 - terms.y);
  parts.constant_part = lobe * terms.y;
  return parts;
}
#endif

// The specular BRDF D G2 F / (4 cos_o cos_i) for a scalar F0 (not multiplied by cos_i).
#ifndef SHCLIP_GGX_SPECULAR_BRDF
#define SHCLIP_GGX_SPECULAR_BRDF
float shclip_ggx_specular_brdf(float alpha, float f0, vec3 view, vec3 light) {
  if (!shclip_ggx_input_is_above_horizon(alpha, view, light) || !shclip_is_finite(f0)) return 0.0;
  vec2 terms = shclip_ggx_specular_terms(alpha, view, light);
  return terms.x * (f0 * (1.0 - terms.y) + terms.y);
}
#endif

// The whole BRDF f(view, light) per RGB channel (not multiplied by cos_i).
#ifndef SHCLIP_EVALUATE_BRDF
#define SHCLIP_EVALUATE_BRDF
vec3 shclip_evaluate_brdf(ShclipGgxMaterial material, vec3 view, vec3 light) {
  if (!shclip_ggx_input_is_above_horizon(material.alpha, view, light) || !shclip_is_finite(material.f0) ||
      !shclip_is_finite(material.diffuse_albedo))
    return vec3(0.0);
  vec2 terms = shclip_ggx_specular_terms(material.alpha, view, light);
  float a = terms.x * (1.0 - terms.y);
  float b = terms.x * terms.y;
  float inverse_pi = 1.0 / SHCLIP_PI;
  return vec3(material.diffuse_albedo.x * inverse_pi + material.f0.x * a + b,
              material.diffuse_albedo.y * inverse_pi + material.f0.y * a + b,
              material.diffuse_albedo.z * inverse_pi + material.f0.z * a + b);
}
#endif

// The shading frame: z = normal, x = the view's projection onto the surface (the view in the
// xz-plane, x >= 0), y = z cross x. When view is (nearly) parallel to the normal, x comes from the
// world axis least aligned with the normal. A zero or non-finite normal or view gives the world
// frame with cos_theta_view 0 (the C++ reference throws).
#ifndef SHCLIP_SHADING_FRAME
#define SHCLIP_SHADING_FRAME
struct ShclipShadingFrame {
  vec3 tangent;
  vec3 bitangent;
  vec3 normal;
  float cos_theta_view;
};
ShclipShadingFrame shclip_make_shading_frame(vec3 normal, vec3 view) {
  ShclipShadingFrame frame;
  frame.tangent = vec3(1.0, 0.0, 0.0);
  frame.bitangent = vec3(0.0, 1.0, 0.0);
  frame.normal = vec3(0.0, 0.0, 1.0);
  frame.cos_theta_view = 0.0;
  if (!shclip_is_finite(normal) || !shclip_is_finite(view) || shclip_length(normal) == 0.0 ||
      shclip_length(view) == 0.0)
    return frame;
  frame.normal = shclip_normalize(normal);
  vec3 unit_view = shclip_normalize(view);
  frame.cos_theta_view = shclip_dot(frame.normal, unit_view);
  vec3 tangent = unit_view - frame.normal * frame.cos_theta_view;
  float parallel_threshold = 64.0 * SHCLIP_FLOAT_EPSILON;
  if (!(shclip_length(tangent) > parallel_threshold)) {
    float ax = abs(frame.normal.x), ay = abs(frame.normal.y), az = abs(frame.normal.z);
    vec3 axis = (ax <= ay && ax <= az) ? vec3(1.0, 0.0, 0.0) : ((ay <= az) ? vec3(0.0, 1.0, 0.0) : vec3(0.0, 0.0, 1.0));
    tangent = axis - frame.normal * shclip_dot(frame.normal, axis);
  }
  frame.tangent = shclip_normalize(tangent);
  frame.bitangent = cross(frame.normal, frame.tangent);
  return frame;
}
// w in the frame: (tangent . w, bitangent . w, normal . w).
vec3 shclip_to_shading_frame(ShclipShadingFrame frame, vec3 w) {
  return vec3(shclip_dot(frame.tangent, w), shclip_dot(frame.bitangent, w), shclip_dot(frame.normal, w));
}
#endif
