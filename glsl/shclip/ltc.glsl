// shclip GLSL library: the LTC baseline, polygon lights shaded with linearly transformed cosines
// (Heitz, Dupuy, Hill & Neubelt 2016, "Real-Time Polygonal-Light Shading with Linearly
// Transformed Cosines"), for the GGX of ggx_brdf.glsl (port of cpu_reference/ltc.cpp; the method,
// the table's grid and the fit are documented in cpu_reference/include/shclip/ltc.h and
// docs/ltc-fit.md).
//
// Use: express the polygon (vertices relative to the shading point) in the shading frame
// (shclip_make_shading_frame / shclip_to_shading_frame of ggx_brdf.glsl), build it with
// shclip_make_polygon (polygon.glsl), fetch the cell's coefficients at shclip_ltc_table_uv(r,
// cos theta_view) and call shclip_integrate_ltc_over_polygon (specular) or
// shclip_integrate_brdf_over_polygon_with_ltc (diffuse + specular, RGB). Lights of up to 8
// vertices: `#define SHCLIP_MAX_POLYGON_VERTICES 8` before the first include keeps the polygon
// arrays small (18 vertices after clipping).
//
// Textures the host builds from assets/ltc/ggx_ltc_64x64.csv (one line per cell: roughness_index
// j, view_index i, ..., m00, m02, m11, m20, magnitude, fresnel, ...): two 64 x 64 RGBA32F
// textures, texel (x = j, y = i), i.e. element i * 64 + j of a row-major upload,
//   texture 0: (m00, m02, m11, m20)          texture 1: (magnitude, fresnel, 0, 0)
// with LINEAR filtering and CLAMP_TO_EDGE, sampled at shclip_ltc_table_uv(roughness, cos theta_view)
// (the grid's nodes are the texel centres, so the hardware's bilinear filter is the C++
// reference's LtcTable::lookup, up to the filter's weight precision). Then
// shclip_ltc_coefficients_from_texels(texture(t0, uv), texture(t1, uv)).
//
// Bad input never gives NaN: an empty polygon (shclip_make_polygon's answer to a NaN, infinite or
// zero vertex, too few or too many vertices), non-finite coefficients or det M^-1 <= 0 give 0; a
// degenerate (zero-area) polygon gives 0 up to rounding.
#include "ggx_brdf.glsl"
#include "horizon_clipping.glsl"

#ifndef SHCLIP_LTC_TABLE_SIZE
#define SHCLIP_LTC_TABLE_SIZE 64
#endif

// One cell of the table (or the filtered mix of four): the inverse matrix
// M^-1 = [[m00, 0, m02], [0, m11, 0], [m20, 0, 1]], the magnitude (integral of f_spec cos_i with
// F = 1) and the Fresnel part (its (1 - h.v)^5-weighted part).
#ifndef SHCLIP_LTC_COEFFICIENTS
#define SHCLIP_LTC_COEFFICIENTS
struct ShclipLtcCoefficients {
  float m00;
  float m02;
  float m11;
  float m20;
  float magnitude;
  float fresnel;
};
ShclipLtcCoefficients shclip_ltc_coefficients_from_texels(vec4 matrix_texel, vec4 albedo_texel) {
  ShclipLtcCoefficients c;
  c.m00 = matrix_texel.x;
  c.m02 = matrix_texel.y;
  c.m11 = matrix_texel.z;
  c.m20 = matrix_texel.w;
  c.magnitude = albedo_texel.x;
  c.fresnel = albedo_texel.y;
  return c;
}
bool shclip_ltc_coefficients_are_valid(ShclipLtcCoefficients c) {
  if (!shclip_is_finite(c.m00) || !shclip_is_finite(c.m02) || !shclip_is_finite(c.m11) || !shclip_is_finite(c.m20) ||
      !shclip_is_finite(c.magnitude) || !shclip_is_finite(c.fresnel))
    return false;
  return c.m11 * (c.m00 - c.m02 * c.m20) > 0.0;
}
#endif

// The texture coordinate of (perceptual roughness r, cos theta_view) in the 64 x 64 textures:
// grid coordinates r and s = sqrt(1 - cos theta_view), both clamped to [0, 1], mapped so that
// node k / 63 falls on the centre (k + 0.5) / 64 of texel k.
#ifndef SHCLIP_LTC_TABLE_UV
#define SHCLIP_LTC_TABLE_UV
vec2 shclip_ltc_table_uv(float roughness, float cos_theta_view) {
  float r = roughness > 0.0 ? min(roughness, 1.0) : 0.0;
  float c = cos_theta_view > 0.0 ? min(cos_theta_view, 1.0) : 0.0;
  float s = sqrt(1.0 - c);
  float last = float(SHCLIP_LTC_TABLE_SIZE - 1), size = float(SHCLIP_LTC_TABLE_SIZE);
  return vec2((r * last + 0.5) / size, (s * last + 0.5) / size);
}
#endif

// The clamped cosine's form factor (1/pi) integral over P of max(0, z): the polygon clipped to
// z >= 0, then the edge formula of Lambert (1760) / Baum, Rushmeier & Winget (1989),
//   (1 / (2 pi)) sum over edges of theta_e (normalize(v_e+1 x v_e)) . z,
// with theta_e = atan2(|v_e x v_e+1|, v_e . v_e+1) (no acos) and no normalisation (every term is
// scale-invariant). Signed: positive counter-clockwise seen from the centre.
#ifndef SHCLIP_POLYGON_CLAMPED_COSINE_FORM_FACTOR
#define SHCLIP_POLYGON_CLAMPED_COSINE_FORM_FACTOR
float shclip_polygon_clamped_cosine_form_factor(ShclipPolygon polygon) {
  ShclipPolygon clipped = shclip_clip_polygon_to_hemisphere(polygon, vec3(0.0, 0.0, 1.0));
  float sum = 0.0;
  for (int e = 0; e < clipped.size; ++e) {
    vec3 a = clipped.vertices[e];
    vec3 b = clipped.vertices[shclip_next_vertex_index(e, clipped.size)];
    vec3 c = cross(a, b);
    float sin_length = shclip_length(c);
    if (!(sin_length > 0.0)) continue;  // a zero-length edge contributes nothing
    sum += shclip_atan2(sin_length, shclip_dot(a, b)) * (-c.z / sin_length);
  }
  return sum / (2.0 * SHCLIP_PI);
}
#endif

// The integral over the polygon of the LTC distribution: the polygon transformed by M^-1, then
// the form factor. Signed.
#ifndef SHCLIP_INTEGRATE_LTC_DISTRIBUTION_OVER_POLYGON
#define SHCLIP_INTEGRATE_LTC_DISTRIBUTION_OVER_POLYGON
float shclip_integrate_ltc_distribution_over_polygon(ShclipPolygon polygon, ShclipLtcCoefficients c) {
  if (!shclip_ltc_coefficients_are_valid(c) || shclip_polygon_is_empty(polygon)) return 0.0;
  ShclipPolygon transformed = polygon;
  for (int k = 0; k < polygon.size; ++k) {
    vec3 v = polygon.vertices[k];
    vec3 w = vec3(c.m00 * v.x + c.m02 * v.z, c.m11 * v.y, c.m20 * v.x + v.z);
    if (!shclip_is_finite(w)) return 0.0;
    transformed.vertices[k] = shclip_rescale_by_power_of_two(w);
  }
  return shclip_polygon_clamped_cosine_form_factor(transformed);
}
#endif

// A signed integral of a positive lobe made into a light's contribution: for a simple polygon its
// sign is the polygon's orientation, so it is kept (front), zeroed (back of a one-sided light) or
// made positive (two-sided light).
#ifndef SHCLIP_APPLY_SIDEDNESS_TO_SIGNED_INTEGRAL
#define SHCLIP_APPLY_SIDEDNESS_TO_SIGNED_INTEGRAL
float shclip_apply_sidedness_to_signed_integral(float signed_integral, bool two_sided) {
  if (signed_integral >= 0.0) return signed_integral;
  return two_sided ? -signed_integral : 0.0;
}
#endif

// The LTC estimate of the integral over a unit-radiance polygon light of f_spec(view, l) cos_i:
// (F0 (magnitude - fresnel) + fresnel) * the distribution's integral.
#ifndef SHCLIP_INTEGRATE_LTC_OVER_POLYGON
#define SHCLIP_INTEGRATE_LTC_OVER_POLYGON
float shclip_integrate_ltc_over_polygon(ShclipPolygon polygon, ShclipLtcCoefficients c, float f0, bool two_sided) {
  if (!shclip_is_finite(f0) || !shclip_ltc_coefficients_are_valid(c)) return 0.0;
  float distribution_integral = shclip_integrate_ltc_distribution_over_polygon(polygon, c);
  float albedo = f0 * (c.magnitude - c.fresnel) + c.fresnel;
  return albedo * shclip_apply_sidedness_to_signed_integral(distribution_integral, two_sided);
}
#endif

// The whole BRDF over the polygon per RGB channel: the Lambert term exactly (diffuse_albedo *
// form factor) plus the LTC specular estimate with the material's F0 (its alpha is not used: the
// coefficients carry the roughness). Invalid coefficients drop the specular term only.
#ifndef SHCLIP_INTEGRATE_BRDF_OVER_POLYGON_WITH_LTC
#define SHCLIP_INTEGRATE_BRDF_OVER_POLYGON_WITH_LTC
vec3 shclip_integrate_brdf_over_polygon_with_ltc(ShclipPolygon polygon, ShclipLtcCoefficients c,
                                                 ShclipGgxMaterial material, bool two_sided) {
  if (!shclip_is_finite(material.f0) || !shclip_is_finite(material.diffuse_albedo)) return vec3(0.0);
  float form_factor = shclip_apply_sidedness_to_signed_integral(shclip_polygon_clamped_cosine_form_factor(polygon),
                                                                two_sided);
  float f0_weight = 0.0, constant = 0.0;  // invalid coefficients: no specular term
  if (shclip_ltc_coefficients_are_valid(c)) {
    float distribution_integral =
        shclip_apply_sidedness_to_signed_integral(shclip_integrate_ltc_distribution_over_polygon(polygon, c), two_sided);
    f0_weight = (c.magnitude - c.fresnel) * distribution_integral;
    constant = c.fresnel * distribution_integral;
  }
  return vec3(material.diffuse_albedo.x * form_factor + material.f0.x * f0_weight + constant,
              material.diffuse_albedo.y * form_factor + material.f0.y * f0_weight + constant,
              material.diffuse_albedo.z * form_factor + material.f0.z * f0_weight + constant);
}
#endif
