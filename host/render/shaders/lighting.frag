// shclip-render lighting pass: a full-screen triangle that shades every G-buffer pixel
// (gbuffer.frag's layout) with the scene's polygon lights, by one method chosen at compile time.
// The host inserts after the version line:
//   SHCLIP_RENDER_METHOD_SH   + SHCLIP_INTEGRATOR_ZHF or SHCLIP_INTEGRATOR_LEGENDRE and
//                               SHCLIP_MAX_ORDER N: the light polygon in the shading frame, clipped
//                               to the horizon, projected onto order-N SH (Belcour et al. 2018), then
//                               the BRDF's SH table (brdf_sh_table.glsl):
//                               radiance * (f0 A + B + albedo C)
//   SHCLIP_RENDER_METHOD_LTC  linearly transformed cosines (Heitz et al. 2016) with the project's
//                               fitted 64 x 64 table; the Lambert term exactly (form factor)
//   SHCLIP_RENDER_METHOD_ARVO the Lambert term by the form factor + Arvo 1995's closed form of a
//                               normalised Phong lobe (exponent from the material) times the cosine
//   SHCLIP_RENDER_METHOD_MC   progressive Monte Carlo (host/monte_carlo/shaders/monte_carlo_lighting.glsl:
//                               light + GGX/Lambert BRDF sampling with MIS): mc_samples_per_frame
//                               iterations per light, seeded by (pixel, (mc_first_frame +
//                               mc_frame_index) * light_count + light); surface pixels output the
//                               running mean of frames 0..mc_frame_index (mc_previous_mean holds
//                               frames 0..k-1, ping-pong); emitters and background as above
// Emitter pixels get their light's radiance unchanged; background pixels are black.
// Then the scene's effects (host/features/render_plan.h), each compiled only when defined:
//   SHCLIP_FEATURE_POLYGON_LIGHTS  the loop over the polygon lights (without it, or EMITTERS, a
//                                  pixel sees none)
//   SHCLIP_FEATURE_EMITTERS        band-limited emitters, for the sh methods and mc under OpenGL
//                                  (mc, and the sh methods' shadow residual: each sample times the
//                                  profile along its direction, render_emission_factor); sh with
//                                  SHCLIP_BRDF_ORDER N (the BRDF's order), SHCLIP_EMISSION_ORDER M
//                                  (the profiles' order) and SHCLIP_MAX_ORDER = N + M - 1 (the
//                                  polygon's projection): each light's emission profile, zonal
//                                  about its normal, becomes an order-M SH vector e in the shading
//                                  frame; the integrals of y_k E over the polygon (k < N^2) are
//                                  sum G(k, i, j) p_i e_j over the triple-product table (host-built,
//                                  shclip/spherical_harmonic_product.h) with p the polygon's basis
//                                  integrals, and they replace p in the BRDF table's sum (Belcour
//                                  et al. 2018, Sec. 5.1: the integrand is the SH product of BRDF
//                                  and emission)
//   SHCLIP_FEATURE_MEDIUM          a homogeneous medium (OpenGL): each light's contribution to a
//                                  surface is attenuated by exp(-medium_extinction |x - c|), c the
//                                  light's vertex mean (the transmittance at the polygon centre);
//                                  the eye ray's attenuation and in-scattering are the ray-march
//                                  pass's (shaders/ray_march.frag)
//   SHCLIP_FEATURE_PORTALS         portal-masked environment light, for the sh methods and mc under
//                                  OpenGL. sh (shaders/portal_lighting.glsl), with SHCLIP_BRDF_ORDER N,
//                                  SHCLIP_EMISSION_ORDER M (the order of the product's second
//                                  factor: the environment's, and the emission profiles' in a scene
//                                  with both), SHCLIP_ENVIRONMENT_ORDER M_e <= M (the
//                                  environment's own order; its bands l >= M_e are 0 in the
//                                  product) and SHCLIP_MAX_ORDER = N + M - 1: the environment's SH
//                                  vector rotated into the shading frame, multiplied with the BRDF
//                                  by the triple-product table and integrated over each portal;
//                                  mc (and the sh methods' shadow residual): the estimator over the
//                                  portal, each sample times the environment's radiance from the
//                                  same order-M_e projection (portal_environment.glsl's
//                                  environment_radiance). With SHCLIP_FEATURE_MEDIUM each portal's
//                                  share is attenuated as a light's, at the portal's vertex mean
//   SHCLIP_FEATURE_SHADOWS         shadows (OpenGL; sh, sh-legendre, mc): shadow rays against the
//                                  scene's BVH (shaders/lighting_shadows.glsl). mc multiplies each
//                                  sample by its visibility; the sh methods add to each light's and
//                                  portal's SH integral the Monte Carlo estimate of its occluded
//                                  residual (the control variate, Belcour et al. 2018, Eq. 17), and
//                                  become progressive like mc (the running mean over frames). In a
//                                  medium the shadowed terms are attenuated as the unshadowed ones
//                                  (the in-scattering's shadows are ray_march.frag's)
//   SHCLIP_RENDER_MATERIAL_ORDERS  per-material SH orders (OpenGL sh methods): a surface of
//                                  material k is integrated at BRDF order n = min(material_sh_orders[k],
//                                  SHCLIP_BRDF_ORDER or, without emitters and portals, SHCLIP_MAX_ORDER):
//                                  the BRDF table's sum to n, the polygon projected to n (with
//                                  emitters or portals to n + M - 1, and the triple products of
//                                  results k < n^2 only), the orders chosen by the host from an
//                                  error budget (host/brdf_sh/material_order.h); without it every
//                                  surface at the compiled order
//   SHCLIP_FEATURE_PORTALS for ltc, arvo or under Vulkan, SHCLIP_FEATURE_SHADOWS for ltc,
//                                  arvo or under Vulkan (and EMITTERS for the other methods, MEDIUM
//                                  under Vulkan): not implemented yet (issue 7): each stops the
//                                  compile with an #error naming it (the renderers reject such
//                                  scenes, or drop shadows, earlier)
//
// Written for software drivers (llvmpipe): the light loop runs to a uniform bound with a
// straight-line body (no return, break or continue inside loops), the vertex loop to the light's
// vertex count, and the polygon arrays are sized for 8 vertices (kMaximumLightVertices).
#version 450
#extension GL_GOOGLE_include_directive : require

#define SHCLIP_MAX_POLYGON_VERTICES 8

// Vulkan: the small-polygon rule's loop budget per light for CPU drivers
// (glsl/shclip/small_polygon_cubature.glsl), a specialization constant the host sets for lavapipe;
// OpenGL gets it as a #define from the host (gpu::driver_defines).
#if defined(SHCLIP_RENDER_VULKAN) && defined(SHCLIP_RENDER_METHOD_SH)
layout(constant_id = 0) const int render_small_polygon_loop_budget = 2147483647;
#define SHCLIP_SMALL_POLYGON_LOOP_BUDGET render_small_polygon_loop_budget
#endif

// The methods whose image is the running mean over frames: mc, and the sh methods with shadows
// (their residual is a Monte Carlo estimate).
#if defined(SHCLIP_RENDER_METHOD_MC) || (defined(SHCLIP_RENDER_METHOD_SH) && defined(SHCLIP_FEATURE_SHADOWS))
#define SHCLIP_RENDER_PROGRESSIVE
#endif
#if defined(SHCLIP_RENDER_PROGRESSIVE) && defined(SHCLIP_FEATURE_SHADOWS) && !defined(SHCLIP_RENDER_VULKAN)
#include "lighting_shadows.glsl"  // before the estimator: its integrand and the shadow rays
#endif

#if defined(SHCLIP_FEATURE_EMITTERS)
// Per light (GlDeferredRenderer packs the same std430 layout, 80 bytes): the front normal and the
// Legendre coefficients of the emission profile (1, 0, ... for a uniform light).
struct EmissionProfile {
  vec4 normal;
  float legendre[16];
};
layout(std430, binding = 2) readonly buffer EmissionProfiles {
  EmissionProfile emission_profiles[];
};
#endif
#if defined(SHCLIP_RENDER_PROGRESSIVE) && (defined(SHCLIP_FEATURE_EMITTERS) || defined(SHCLIP_FEATURE_PORTALS))
// The Monte Carlo estimator's samples (mc, and the sh methods' occluded residual with shadows)
// carry the radiance arriving along their direction w (from the point towards the source):
//   an emitter   its profile, sum_l a_l P_l(-w . n) (the radiance leaving the light towards the point);
//   a portal     the environment's radiance L_env(w), from its order-M_e projection
//                (portal_environment.glsl's environment_radiance), so that mc and the residual
//                converge to the integral of the projected environment that the sh methods'
//                portal term computes.
#if defined(SHCLIP_FEATURE_PORTALS)
#include "shclip/shclip.glsl"
#include "shclip/ggx_brdf.glsl"  // ShclipShadingFrame
#include "portal_environment.glsl"
#endif
#if defined(SHCLIP_FEATURE_EMITTERS)
#include "legendre_series.glsl"
#endif
int render_estimated_light = 0;    // the light monte_carlo_light_estimate samples
int render_estimated_portal = -1;  // >= 0: the portal monte_carlo_portal_estimate samples instead
vec3 render_emission_factor(vec3 direction) {
  vec3 factor = vec3(1.0);
#if defined(SHCLIP_FEATURE_EMITTERS)
  factor = vec3(legendre_series(emission_profiles[render_estimated_light].legendre, 16,
                                -dot(direction, emission_profiles[render_estimated_light].normal.xyz)));
#endif
#if defined(SHCLIP_FEATURE_PORTALS)
  if (render_estimated_portal >= 0) factor = environment_radiance(render_portals[render_estimated_portal].environment, direction);
#endif
  return factor;
}
#define SHCLIP_MC_EMISSION_FACTOR(light, l) render_emission_factor(shclip_mc_world_direction(light, l))
#endif

#if defined(SHCLIP_RENDER_METHOD_SH)
#include "shclip/shclip.glsl"
#include "shclip/ggx_brdf.glsl"
#define SHCLIP_BRDF_SH_TABLE_BINDING 0
#include "shclip/brdf_sh_table.glsl"
#if defined(SHCLIP_FEATURE_SHADOWS)
#define SHCLIP_MC_MAX_LIGHT_VERTICES 8
#include "shaders/monte_carlo_lighting.glsl"  // the occluded residual's estimator
#endif
#elif defined(SHCLIP_RENDER_METHOD_LTC)
#include "shclip/ltc.glsl"
#include "shclip/solid_angle.glsl"
#elif defined(SHCLIP_RENDER_METHOD_ARVO)
#include "shclip/arvo_phong.glsl"
#include "shclip/ltc.glsl"  // shclip_polygon_clamped_cosine_form_factor (the Lambert term)
#elif defined(SHCLIP_RENDER_METHOD_MC)
#define SHCLIP_MC_MAX_LIGHT_VERTICES 8
#include "shaders/monte_carlo_lighting.glsl"  // include path: glsl/ and host/monte_carlo/
#else
#error "define SHCLIP_RENDER_METHOD_SH, SHCLIP_RENDER_METHOD_LTC, SHCLIP_RENDER_METHOD_ARVO or SHCLIP_RENDER_METHOD_MC"
#endif

#if defined(SHCLIP_FEATURE_EMITTERS) && (!(defined(SHCLIP_RENDER_METHOD_SH) || defined(SHCLIP_RENDER_METHOD_MC)) || defined(SHCLIP_RENDER_VULKAN))
#error "SHCLIP_FEATURE_EMITTERS: band-limited emitters are not implemented yet in the lighting pass but for the sh methods and mc under OpenGL (issue 7)"
#endif
#if defined(SHCLIP_FEATURE_PORTALS) && (!(defined(SHCLIP_RENDER_METHOD_SH) || defined(SHCLIP_RENDER_METHOD_MC)) || defined(SHCLIP_RENDER_VULKAN))
#error "SHCLIP_FEATURE_PORTALS: portals onto an environment map are not implemented yet in the lighting pass but for the sh methods and mc under OpenGL (issue 7)"
#endif
#if defined(SHCLIP_FEATURE_MEDIUM) && defined(SHCLIP_RENDER_VULKAN)
#error "SHCLIP_FEATURE_MEDIUM: participating media are not implemented yet in the Vulkan lighting pass (issue 7)"
#endif
#if defined(SHCLIP_RENDER_MATERIAL_ORDERS) && (!defined(SHCLIP_RENDER_METHOD_SH) || defined(SHCLIP_RENDER_VULKAN))
#error "SHCLIP_RENDER_MATERIAL_ORDERS: per-material orders are implemented for the sh methods under OpenGL only"
#endif
#if defined(SHCLIP_FEATURE_SHADOWS) && (!defined(SHCLIP_RENDER_PROGRESSIVE) || defined(SHCLIP_RENDER_VULKAN))
#error "SHCLIP_FEATURE_SHADOWS: shadows are not implemented yet in the lighting pass but for the sh, sh-legendre and mc methods under OpenGL (issue 7)"
#endif

// One light, std430 (160 bytes; GlDeferredRenderer packs the same layout).
struct RenderLight {
  vec4 vertices[8];  // xyz: world space, counter-clockwise seen from the front
  vec4 radiance;     // rgb
  int vertex_count;
  int two_sided;
  int padding0;
  int padding1;
};
layout(std430, binding = 1) readonly buffer RenderLights {
  RenderLight render_lights[];
};

#if defined(SHCLIP_RENDER_VULKAN)
// Vulkan (VulkanDeferredRenderer): descriptor set 0 has one binding namespace for buffers and
// images, so the samplers follow the two storage buffers (0, 1), and the two plain uniforms are
// push constants (std430: camera_position at offset 0, light_count at 12).
layout(binding = 2) uniform sampler2D gbuffer_position_and_kind;
layout(binding = 3) uniform sampler2D gbuffer_normal_and_material;
layout(binding = 4) uniform sampler2D gbuffer_diffuse_and_roughness;
layout(binding = 5) uniform sampler2D gbuffer_specular_and_exponent;
#if defined(SHCLIP_RENDER_METHOD_LTC)
layout(binding = 6) uniform sampler2D ltc_matrix_table;  // as below
layout(binding = 7) uniform sampler2D ltc_albedo_table;
#endif
#if defined(SHCLIP_RENDER_METHOD_MC)
layout(binding = 8) uniform sampler2D mc_previous_mean;  // as below
#endif
layout(push_constant) uniform RenderLightingParameters {
  vec3 camera_position;
  int light_count;
#if defined(SHCLIP_RENDER_METHOD_MC)
  int mc_frame_index;  // the mc uniforms below (offsets 16, 20, 24)
  int mc_first_frame;
  int mc_samples_per_frame;
#endif
};
#else
layout(binding = 0) uniform sampler2D gbuffer_position_and_kind;
layout(binding = 1) uniform sampler2D gbuffer_normal_and_material;
layout(binding = 2) uniform sampler2D gbuffer_diffuse_and_roughness;
layout(binding = 3) uniform sampler2D gbuffer_specular_and_exponent;
#if defined(SHCLIP_RENDER_METHOD_LTC)
// texel (x = roughness index, y = view index); LINEAR, CLAMP_TO_EDGE (ltc.glsl's layout).
layout(binding = 4) uniform sampler2D ltc_matrix_table;  // (m00, m02, m11, m20)
layout(binding = 5) uniform sampler2D ltc_albedo_table;  // (magnitude, fresnel, 0, 0)
#endif

uniform int light_count;
uniform vec3 camera_position;
#endif

layout(location = 0) out vec4 color;

#if defined(SHCLIP_FEATURE_EMITTERS) || defined(SHCLIP_FEATURE_PORTALS)
// The non-zero G(k, i, j) = integral of y_k y_i y_j, k < SHCLIP_BRDF_ORDER^2 (result),
// i < SHCLIP_MAX_ORDER^2 (polygon), j < SHCLIP_EMISSION_ORDER^2 (emission or environment).
struct TripleProduct {
  int result_index;
  int polygon_index;
  int emission_index;
  float value;
};
layout(std430, binding = 3) readonly buffer TripleProducts {
  TripleProduct triple_products[];
};
uniform int triple_product_count;
#if defined(SHCLIP_RENDER_MATERIAL_ORDERS) && defined(SHCLIP_BRDF_ORDER)
// [n]: the table's entries of results k < n^2, its first ones (the host writes it in increasing k).
uniform int triple_product_count_below_order[SHCLIP_BRDF_ORDER + 1];
#endif
#endif

#if defined(SHCLIP_RENDER_PROGRESSIVE) && !defined(SHCLIP_RENDER_VULKAN)
// The progressive methods' resources (GlDeferredRenderer::draw_lighting sets them); under Vulkan the
// three ints are in RenderLightingParameters and the sampler is at binding 8 (above).
uniform int mc_frame_index;        // k: this frame's index in the progressive sequence, from 0
uniform int mc_first_frame;        // the seed's frame is mc_first_frame + k (independent runs)
uniform int mc_samples_per_frame;  // estimator iterations per pixel, per light, per frame
layout(binding = 6) uniform sampler2D mc_previous_mean;  // the mean of frames 0..k-1 (unused at k = 0)
#endif

#if defined(SHCLIP_FEATURE_MEDIUM)
uniform float medium_extinction;  // sigma_t, 1/m

// The light's transmittance to a point, taken at the polygon's centre (its vertex mean).
float medium_light_transmittance(int light, vec3 position) {
  vec3 centre = vec3(0.0);
  int count = min(render_lights[light].vertex_count, SHCLIP_MAX_POLYGON_VERTICES);
  for (int k = 0; k < count; ++k) centre += render_lights[light].vertices[k].xyz;
  centre /= float(max(count, 1));
  return exp(-medium_extinction * length(position - centre));
}
#endif

#if defined(SHCLIP_RENDER_MATERIAL_ORDERS)
// The SH order of each scene material (GlDeferredRendererOptions::material_orders), 1..16.
layout(std430, binding = 8) readonly buffer MaterialShOrders {
  int material_sh_orders[];
};
// The BRDF order a surface point is integrated at: its material's, or (without per-material
// orders) the compile-time constant, so that those variants compile exactly as with one order.
#define RENDER_BRDF_ORDER(point) (point).sh_order
#else
#define RENDER_BRDF_ORDER(point) RENDER_COMPILED_BRDF_ORDER
#endif
// With emitters or portals the polygon is projected to the product's order n + M - 1, and the
// triple products read are those of the BRDF's results (k < n^2).
#if defined(SHCLIP_BRDF_ORDER)
#define RENDER_COMPILED_BRDF_ORDER SHCLIP_BRDF_ORDER
#if defined(SHCLIP_RENDER_MATERIAL_ORDERS)
#define RENDER_PROJECTION_ORDER(point) ((point).sh_order + SHCLIP_EMISSION_ORDER - 1)
#define RENDER_TRIPLE_PRODUCT_COUNT(point) triple_product_count_below_order[(point).sh_order]
#else
#define RENDER_PROJECTION_ORDER(point) SHCLIP_MAX_ORDER
#define RENDER_TRIPLE_PRODUCT_COUNT(point) triple_product_count
#endif
#else
#define RENDER_COMPILED_BRDF_ORDER SHCLIP_MAX_ORDER
#define RENDER_PROJECTION_ORDER(point) RENDER_BRDF_ORDER(point)
#endif

struct SurfacePoint {
  vec3 position;
#if defined(SHCLIP_RENDER_MATERIAL_ORDERS)
  int sh_order;  // the order of the sh methods' integral here (its material's)
#endif
  ShclipShadingFrame frame;  // normal = z, view in the xz-plane (ggx_brdf.glsl)
  vec3 diffuse_albedo;
  float roughness;  // perceptual (glTF roughness); GGX alpha = roughness^2
  vec3 specular_f0;
  float phong_exponent;
};

#if defined(SHCLIP_RENDER_PROGRESSIVE)
// The sources whose samples get their own seeds: the lights, then the portals.
#if defined(SHCLIP_FEATURE_PORTALS)
#define RENDER_SAMPLED_SOURCE_COUNT (light_count + portal_count)
#else
#define RENDER_SAMPLED_SOURCE_COUNT light_count
#endif

// One frame's Monte Carlo estimate of the outgoing radiance towards the viewer from one source, a
// polygon of `count` world-space vertices of uniform `radiance` (times render_emission_factor's
// along each sample with emitters or portals), unshadowed or, with shadows, SHCLIP_MC_INTEGRAND's
// integrand: the mean of mc_samples_per_frame MIS iterations. Every (pixel, frame, source) gets its
// own seed, source = the light's index or light_count + the portal's, so frames are independent and
// their running mean converges to the reference.
vec3 monte_carlo_source_estimate(vec3 vertices[SHCLIP_MC_MAX_LIGHT_VERTICES], int count, vec3 radiance, bool two_sided,
                                 int source, SurfacePoint point) {
  ShclipGgxMaterial material;
  material.alpha = point.roughness * point.roughness;
  material.f0 = point.specular_f0;
  material.diffuse_albedo = point.diffuse_albedo;
  uvec3 seed = uvec3(uvec2(gl_FragCoord.xy), uint((mc_first_frame + mc_frame_index) * RENDER_SAMPLED_SOURCE_COUNT + source));
  return shclip_mc_estimate_polygon_light(point.position, point.frame.normal, camera_position - point.position,
                                          material, vertices, count, radiance, two_sided, seed, mc_samples_per_frame);
}

vec3 monte_carlo_light_estimate(int light, SurfacePoint point) {
  vec3 vertices[SHCLIP_MC_MAX_LIGHT_VERTICES];
  int count = min(render_lights[light].vertex_count, SHCLIP_MC_MAX_LIGHT_VERTICES);
  for (int k = 0; k < count; ++k) vertices[k] = render_lights[light].vertices[k].xyz;
#if defined(SHCLIP_FEATURE_EMITTERS)
  render_estimated_light = light;  // render_emission_factor's light
#endif
  return monte_carlo_source_estimate(vertices, count, render_lights[light].radiance.rgb,
                                     render_lights[light].two_sided != 0, light, point);
}

#if defined(SHCLIP_FEATURE_PORTALS)
// The same through a portal (one-sided), each sample carrying the environment's radiance.
vec3 monte_carlo_portal_estimate(int portal, SurfacePoint point) {
  vec3 vertices[SHCLIP_MC_MAX_LIGHT_VERTICES];
  int count = min(render_portals[portal].vertex_count, SHCLIP_MC_MAX_LIGHT_VERTICES);
  for (int k = 0; k < count; ++k) vertices[k] = render_portals[portal].vertices[k].xyz;
  render_estimated_portal = portal;  // render_emission_factor's environment
  vec3 estimate = monte_carlo_source_estimate(vertices, count, vec3(1.0), false, light_count + portal, point);
  render_estimated_portal = -1;
  return estimate;
}
#endif
#endif

#if defined(SHCLIP_RENDER_METHOD_MC)
vec3 light_contribution(int light, SurfacePoint point) {
  return monte_carlo_light_estimate(light, point);
}
#else
// The light's polygon seen from the point, in the shading frame (directions, any scale).
ShclipPolygon light_polygon_in_shading_frame(int light, SurfacePoint point) {
  vec3 directions[SHCLIP_MAX_POLYGON_VERTICES];
  int count = min(render_lights[light].vertex_count, SHCLIP_MAX_POLYGON_VERTICES);
  for (int k = 0; k < count; ++k)
    directions[k] = shclip_to_shading_frame(point.frame, render_lights[light].vertices[k].xyz - point.position);
  return shclip_make_polygon(directions, count);
}

#if defined(SHCLIP_FEATURE_EMITTERS)
// The integrals over the polygon of y_k E for k < SHCLIP_BRDF_ORDER^2, E the light's emission
// profile seen from the point: E(w) = sum_l a_l P_l(-w . n) = sum_lm a_l 4 pi / (2l + 1)
// y_lm(-n) y_lm(w) (the addition theorem), so y_k E = sum G(i, k, j) e_j y_i exactly to order
// N + M - 1, and its integral is sum G(k, i, j) p_i e_j.
void emission_weighted_basis_integrals(int light, SurfacePoint point, float basis_integrals[SHCLIP_MAX_COEFFICIENT_COUNT],
                                       out float weighted[SHCLIP_MAX_COEFFICIENT_COUNT]) {
  vec3 axis = -shclip_to_shading_frame(point.frame, emission_profiles[light].normal.xyz);
  float emission[SHCLIP_MAX_COEFFICIENT_COUNT];
  shclip_evaluate_spherical_harmonics(SHCLIP_EMISSION_ORDER, axis, emission);
  for (int l = 0; l < SHCLIP_EMISSION_ORDER; ++l) {
    float factor = emission_profiles[light].legendre[l] * float(SHCLIP_FOUR_PI) / float(2 * l + 1);
    for (int m = -l; m <= l; ++m) emission[l * (l + 1) + m] *= factor;
  }
  for (int k = 0; k < SHCLIP_MAX_COEFFICIENT_COUNT; ++k) weighted[k] = 0.0;
  for (int t = 0; t < RENDER_TRIPLE_PRODUCT_COUNT(point); ++t) {
    TripleProduct entry = triple_products[t];
    weighted[entry.result_index] += entry.value * basis_integrals[entry.polygon_index] * emission[entry.emission_index];
  }
}
#endif

// The outgoing radiance towards the viewer from one light (unshadowed), per RGB channel.
vec3 light_contribution(int light, SurfacePoint point) {
  ShclipPolygon polygon = light_polygon_in_shading_frame(light, point);
  bool two_sided = render_lights[light].two_sided != 0;
  vec3 radiance = render_lights[light].radiance.rgb;
  // The view at or below the horizon (interpolated normals): the shared BRDF is 0 there, as in
  // the reference (host/reference/polygon_light_integral.h).
  float above_horizon = point.frame.cos_theta_view > 0.0 ? 1.0 : 0.0;
#if defined(SHCLIP_RENDER_METHOD_SH)
  // 1 for the front of the light, 0 for the back of a one-sided light, -1 for the back of a
  // two-sided one (the reversed polygon): the sidedness rule of shclip_apply_light_sidedness.
  float facing = shclip_apply_light_sidedness(1.0, shclip_polygon_solid_angle(polygon), two_sided);
  ShclipPolygon visible = shclip_clip_polygon_to_hemisphere(polygon, vec3(0.0, 0.0, 1.0));
  float basis_integrals[SHCLIP_MAX_COEFFICIENT_COUNT];
#if defined(SHCLIP_FEATURE_EMITTERS)
  shclip_project_polygon_onto_spherical_harmonics(visible, RENDER_PROJECTION_ORDER(point), basis_integrals);
  float emission_weighted[SHCLIP_MAX_COEFFICIENT_COUNT];
  emission_weighted_basis_integrals(light, point, basis_integrals, emission_weighted);
  vec3 parts = shclip_brdf_sh_integrate_parts(emission_weighted, point.roughness, point.frame.cos_theta_view,
                                              RENDER_BRDF_ORDER(point));
#else
  // A uniform light (in a scene with portals too): the polygon at the BRDF's order alone.
  shclip_project_polygon_onto_spherical_harmonics(visible, RENDER_BRDF_ORDER(point), basis_integrals);
  // (integral of A, of B, of C): the cosine-weighted GGX's F0-linear part, its constant part and
  // the Lambert lobe max(0, z) / pi.
  vec3 parts = shclip_brdf_sh_integrate_parts(basis_integrals, point.roughness, point.frame.cos_theta_view,
                                              RENDER_BRDF_ORDER(point));
#endif
  vec3 brdf_integral = point.specular_f0 * parts.x + vec3(parts.y) + point.diffuse_albedo * parts.z;
#if defined(SHCLIP_FEATURE_SHADOWS)
  // The control variate (Eq. 17): the unoccluded SH integral plus the occluded residual's estimate.
  return above_horizon * facing * radiance * brdf_integral + monte_carlo_light_estimate(light, point);
#else
  return above_horizon * facing * radiance * brdf_integral;
#endif
#elif defined(SHCLIP_RENDER_METHOD_LTC)
  vec2 uv = shclip_ltc_table_uv(point.roughness, point.frame.cos_theta_view);
  ShclipLtcCoefficients coefficients = shclip_ltc_coefficients_from_texels(
      textureLod(ltc_matrix_table, uv, 0.0), textureLod(ltc_albedo_table, uv, 0.0));
  ShclipGgxMaterial material;
  material.alpha = point.roughness * point.roughness;
  material.f0 = point.specular_f0;
  material.diffuse_albedo = point.diffuse_albedo;
  return above_horizon * radiance * shclip_integrate_brdf_over_polygon_with_ltc(polygon, coefficients, material, two_sided);
#else
  // shclip_apply_light_sidedness's rule (shclip.glsl, not included here): the solid angle's sign.
  float solid_angle = shclip_polygon_solid_angle(polygon);
  float facing = solid_angle >= 0.0 ? 1.0 : (two_sided ? -1.0 : 0.0);
  // Lambert: albedo * (1/pi) integral of cos over the light above the horizon = albedo * form factor.
  float form_factor = facing * shclip_polygon_clamped_cosine_form_factor(polygon);
  // The mirror direction of the view about the normal (z): view = (sin, 0, cos) in the frame.
  float cos_view = clamp(point.frame.cos_theta_view, 0.0, 1.0);
  vec3 reflected = vec3(-sqrt(max(0.0, 1.0 - cos_view * cos_view)), 0.0, cos_view);
  int exponent = int(clamp(floor(point.phong_exponent + 0.5), 0.0, float(SHCLIP_MAX_PHONG_EXPONENT)));
  // Arvo 1995: (n + 2) / (2 pi) integral of max(0, r.u)^n (N.u) over the clipped light (sided).
  ShclipPhongPolygonLightIntegrals phong =
      shclip_integrate_phong_over_polygon_light(polygon, vec3(0.0, 0.0, 1.0), reflected, exponent, two_sided);
  return above_horizon * radiance * (point.diffuse_albedo * form_factor + point.specular_f0 * phong.brdf_times_cosine);
#endif
}
#endif  // SHCLIP_RENDER_METHOD_MC

#if defined(SHCLIP_FEATURE_PORTALS)
#if defined(SHCLIP_RENDER_METHOD_MC)
// mc through a portal: the estimator with the environment's radiance along each sample.
vec3 portal_contribution(int portal, SurfacePoint point) {
  return monte_carlo_portal_estimate(portal, point);
}
#else
#include "portal_lighting.glsl"
#endif
#if defined(SHCLIP_FEATURE_MEDIUM)
// The portal's transmittance to a point, taken at the polygon's centre (its vertex mean), as a
// light's (the environment is the radiance arriving at the portal).
float medium_portal_transmittance(int portal, vec3 position) {
  vec3 centre = vec3(0.0);
  int count = min(render_portals[portal].vertex_count, SHCLIP_MAX_POLYGON_VERTICES);
  for (int k = 0; k < count; ++k) centre += render_portals[portal].vertices[k].xyz;
  centre /= float(max(count, 1));
  return exp(-medium_extinction * length(position - centre));
}
#endif
#endif

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec4 position_and_kind = texelFetch(gbuffer_position_and_kind, pixel, 0);
  vec4 normal_and_material = texelFetch(gbuffer_normal_and_material, pixel, 0);
  vec4 diffuse_and_roughness = texelFetch(gbuffer_diffuse_and_roughness, pixel, 0);
  vec4 specular_and_exponent = texelFetch(gbuffer_specular_and_exponent, pixel, 0);
  int kind = int(position_and_kind.w + 0.5);

  vec3 radiance = vec3(0.0);
  if (kind == 2) radiance = diffuse_and_roughness.rgb;  // an emitter: its radiance, exactly
  if (kind == 1) {
    SurfacePoint point;
    point.position = position_and_kind.xyz;
    point.frame = shclip_make_shading_frame(normal_and_material.xyz, camera_position - point.position);
    point.diffuse_albedo = diffuse_and_roughness.rgb;
    point.roughness = diffuse_and_roughness.w;
    point.specular_f0 = specular_and_exponent.rgb;
    point.phong_exponent = specular_and_exponent.w;
#if defined(SHCLIP_RENDER_MATERIAL_ORDERS)
    point.sh_order = clamp(material_sh_orders[int(normal_and_material.w + 0.5)], 1, RENDER_COMPILED_BRDF_ORDER);
#endif
#if defined(SHCLIP_FEATURE_POLYGON_LIGHTS) || defined(SHCLIP_FEATURE_EMITTERS)
#if defined(SHCLIP_FEATURE_MEDIUM)
    for (int light = 0; light < light_count; ++light)
      radiance += medium_light_transmittance(light, point.position) * light_contribution(light, point);
#else
    for (int light = 0; light < light_count; ++light) radiance += light_contribution(light, point);
#endif
#endif
#if defined(SHCLIP_FEATURE_PORTALS)
#if defined(SHCLIP_FEATURE_MEDIUM)
    for (int portal = 0; portal < portal_count; ++portal)
      radiance += medium_portal_transmittance(portal, point.position) * portal_contribution(portal, point);
#else
    for (int portal = 0; portal < portal_count; ++portal) radiance += portal_contribution(portal, point);
#endif
#endif
#if defined(SHCLIP_RENDER_PROGRESSIVE)
    // The running mean: mean_k = mean_(k-1) + (x_k - mean_(k-1)) / (k + 1). Emitter and background
    // pixels skip it and so stay exact.
    if (mc_frame_index > 0) {
      vec3 previous = texelFetch(mc_previous_mean, pixel, 0).rgb;
      radiance = previous + (radiance - previous) / float(mc_frame_index + 1);
    }
#endif
  }
  color = vec4(radiance, 1.0);
}
