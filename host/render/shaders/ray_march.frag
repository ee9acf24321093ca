// shclip-render ray-march pass (host/features: the `ray-march` pass of a scene with a medium;
// host/reference/README.md, "The medium", for the model): a full-screen triangle that, per pixel,
// attenuates the lighting pass's radiance along the eye ray's part inside the medium's region (an
// axis-aligned box) and adds the single scattering of the polygon lights along it (Belcour et al.
// 2018, Sec. 5.1, Eq. 15, with the light's transmittance at its polygon centre):
//   L = T(b - a) L_lit + sum_i sigma_s T(s_i) sum_lights L_e T(|x_i - c|) Phi(x_i) ds,
//   Phi(x) = integral over the light's polygon seen from x of p(w . d) dw
//          = sum_l w_l S_l(d),  w_l = c_l sqrt((2l+1) / (4 pi))  (the phase lobe's zonal
//            coefficients c_l up to the order, computed on the host; S_l the zonal integrals of
//            the polygon about the eye ray's direction d: shclip_single_lobe_zonal_integrals),
// midpoint rule: medium_march_steps equal steps, s_i = (i + 1/2) ds from the segment's start a,
// deterministic. Sidedness as for surfaces (shclip_apply_light_sidedness).
// Portals (SHCLIP_FEATURE_PORTALS; Eq. 16, with the portal's transmittance at its centre c_P):
//   sum_i sigma_s T(s_i) sum_portals T(|x_i - c_P|) Phi_P(x_i) ds,
//   Phi_P(x) = integral over the portal seen from x of p(w . d) L_env(w) dw = sum_k u_k p_k(x),
// in the frame F of the eye ray (z = d): e the environment's order-M SH vector in F (its lobe
// weights rotated, portal_environment.glsl; once per pixel and portal, d being fixed along the
// ray), u_k = sum_(i, j) H(k, j) e_j with H(k, j) = sum_(l < N) c_l G(l(l+1), k, j) (the host's
// table, binding 3: the product of the zonal phase lobe's order-N vector and the environment,
// exact to order N + M - 1), and p(x) the portal's basis integrals in F at order N + M - 1
// (per step). One-sided: nothing from behind the portal's plane.
// Shadows (SHCLIP_FEATURE_SHADOWS; control variates, Belcour et al. 2018, Sec. 5.2, Eq. 17, applied
// to Eq. 15-16): at each step and source the integral above times the visibility V(x, w) is the SH
// integral plus the occluded residual, the integral of p_N(w . d) L(w) (V(x, w) - 1) over the
// polygon, estimated by one direction uniform in solid angle over it (the Monte Carlo estimator's
// light sampling, shaders/monte_carlo_lighting.glsl, with its winding signs for concave polygons)
// and a shadow ray against the scene's BVH (shaders/lighting_shadows.glsl). p_N is the phase lobe's
// order-N truncation sum_l w_l P_l, the lobe the SH term integrates, and L a light's radiance or a
// portal's environment_radiance (the projected environment), so the estimate converges to the
// shadowed integral of what the unshadowed pass integrates.
// mc (SHCLIP_RENDER_METHOD_MC): no SH; the whole in-scattering of each source at each step is
// estimated by the same sampling with the exact phase function p (shclip_evaluate_lobe_profile,
// the lobe phase_lobe_kind, phase_asymmetry) and, with shadows, times V: the Monte Carlo reference
// of the medium (long runs), unbiased for the midpoint sum above.
// The sampled part (the residual, or mc's in-scattering) is the progressive one: location 1
// receives its running mean over frames (mc_frame_index, residual_previous_mean: the mean of
// frames 0..k-1), location 0 the pixel's radiance with it.
// The host inserts after the version line: SHCLIP_PHASE_ORDER N (the order of the phase lobe; 1
// for mc) and SHCLIP_MAX_ORDER (N, or N + M - 1 with portals, with SHCLIP_EMISSION_ORDER M and
// SHCLIP_FEATURE_PORTALS), SHCLIP_INTEGRATOR_ZHF or SHCLIP_INTEGRATOR_LEGENDRE, a CPU driver's
// loop budget, SHCLIP_FEATURE_SHADOWS for a shadowed render and SHCLIP_RENDER_METHOD_MC for mc.
// Loops run to uniform bounds with straight-line bodies (glsl/README.md).
#version 450
#extension GL_GOOGLE_include_directive : require

#define SHCLIP_MAX_POLYGON_VERTICES 8
#include "shclip/shclip.glsl"
#if defined(SHCLIP_FEATURE_PORTALS)
#include "shclip/ggx_brdf.glsl"  // ShclipShadingFrame
#include "portal_environment.glsl"
// H(k, j) above, std430: (k, j, value, unused).
struct PortalPhaseProduct {
  int polygon_index;
  int environment_index;
  float value;
  int padding;
};
layout(std430, binding = 3) readonly buffer PortalPhaseProducts {
  PortalPhaseProduct portal_phase_products[];
};
uniform int portal_phase_product_count;
#endif

// One light, std430: lighting.frag's struct RenderLight (GlDeferredRenderer packs it).
struct RenderLight {
  vec4 vertices[8];
  vec4 radiance;
  int vertex_count;
  int two_sided;
  int padding0;
  int padding1;
};
layout(std430, binding = 1) readonly buffer RenderLights {
  RenderLight render_lights[];
};

layout(binding = 0) uniform sampler2D gbuffer_position_and_kind;  // xyz world position, w kind
layout(binding = 7) uniform sampler2D lit_radiance;               // the lighting pass's output

uniform int light_count;
uniform vec3 camera_position;
uniform mat4 inverse_view_projection;  // OpenGL NDC -> world (background pixels' rays)
uniform float viewport_width;   // pixels
uniform float viewport_height;
uniform float medium_extinction;       // sigma_t, 1/m
uniform vec3 medium_scattering;        // sigma_s = albedo sigma_t, per channel
uniform vec3 medium_region_lower;
uniform vec3 medium_region_upper;
uniform int medium_march_steps;
uniform float phase_weights[SHCLIP_PHASE_ORDER];  // w_l above

layout(location = 0) out vec4 color;

// The variants with a sampled part: shadows (the sh methods' residual) and mc.
#if defined(SHCLIP_FEATURE_SHADOWS) || defined(SHCLIP_RENDER_METHOD_MC)
#define RENDER_MARCH_SAMPLED
#endif

#if defined(RENDER_MARCH_SAMPLED)
#if defined(SHCLIP_FEATURE_SHADOWS)
// The BVH (bindings 6, 7), the shadow rays, SHCLIP_MC_INTEGRAND 2 (V - 1; 1, V, for mc).
#include "lighting_shadows.glsl"
#endif
#define SHCLIP_MC_MAX_LIGHT_VERTICES SHCLIP_MAX_POLYGON_VERTICES
#include "shaders/monte_carlo_lighting.glsl"  // light sampling and shclip_mc_integrand_factor
uniform int mc_frame_index;  // k: this frame's index in the progressive sequence, from 0
uniform int mc_first_frame;  // the seed's frame is mc_first_frame + k
layout(binding = 8) uniform sampler2D residual_previous_mean;  // the residual's mean of frames 0..k-1
layout(location = 1) out vec4 residual_mean;

#if defined(SHCLIP_RENDER_METHOD_MC)
uniform int phase_lobe_kind;    // SHCLIP_LOBE_HENYEY_GREENSTEIN or SHCLIP_LOBE_SCHLICK (zonal_lobes.glsl)
uniform float phase_asymmetry;  // g or k
// The exact phase function p(x), x the cosine of the scattering angle.
float march_phase(float x) {
  return shclip_evaluate_lobe_profile(ShclipLobeShape(phase_lobe_kind, 1.0, phase_asymmetry), x);
}
#else
// p_N(x) = sum_(l < N) w_l P_l(x), P_l by Bonnet's recurrence (a straight-line loop body).
float march_phase(float x) {
  float sum = 0.0;
  float legendre = 1.0, previous = 0.0;  // P_l, P_(l-1)
  for (int l = 0; l < SHCLIP_PHASE_ORDER; ++l) {
    sum += phase_weights[l] * legendre;
    float next = (float(2 * l + 1) * x * legendre - float(l) * previous) / float(l + 1);
    previous = legendre;
    legendre = next;
  }
  return sum;
}
#endif

// One sample of the sampled part at x for the eye ray direction d, of the polygon of `count`
// world-space vertices (sidedness as for the SH term): T(|x - c|) s_t Omega p(w . d) F for a
// direction w uniform in solid angle over the polygon, c the vertex mean (the transmittance at the
// polygon's centre, as the SH terms'), s_t its fan triangle's winding sign, p march_phase and F
// the integrand's factor: V - 1 (the sh methods' residual), V (mc with shadows) or 1 (mc); 0 when
// x sees nothing of it. The caller multiplies by L(w) (world_direction = w). The shading frame of
// the sampler has z towards the polygon's plane, so that the whole polygon is above its horizon
// (a point off a plane sees a planar polygon inside that half-space) and the clip keeps it all.
float sampled_inscattering(vec3 vertices[SHCLIP_MAX_POLYGON_VERTICES], int count, bool two_sided, vec3 x,
                                   vec3 direction, uint random_base, int sample_index, out vec3 world_direction) {
  vec3 newell = vec3(0.0);
  vec3 centre = vec3(0.0);
  for (int k = 0; k < count; ++k) {
    newell += cross(vertices[k] - x, vertices[k + 1 < count ? k + 1 : 0] - x);
    centre += vertices[k];
  }
  centre /= float(max(count, 1));
  vec3 towards_plane = shclip_normalize(newell) * (shclip_dot(newell, centre - x) < 0.0 ? -1.0 : 1.0);
  ShclipShadingFrame frame = shclip_make_shading_frame(towards_plane, towards_plane);
  vec3 local[SHCLIP_MAX_POLYGON_VERTICES];
  for (int k = 0; k < count; ++k) local[k] = shclip_to_shading_frame(frame, vertices[k] - x);
  ShclipMcPreparedLight light = shclip_mc_prepare_light(local, count, two_sided);
  light.world_position = x;
  light.frame = frame;
  // Dimensions 8-10: apart from the lighting pass's (0-5) under the same seed.
  ShclipMcLightSample light_sample = shclip_mc_sample_light(light, shclip_mc_random(random_base, sample_index, 8),
                                                            shclip_mc_random(random_base, sample_index, 9),
                                                            shclip_mc_random(random_base, sample_index, 10));
  world_direction = towards_plane;
  float weight = 0.0;
  if (light.triangle_count > 0 && light_sample.triangle >= 0) {
    world_direction = shclip_mc_world_direction(light, light_sample.direction);
    weight = light_sample.winding_sign * light.total_solid_angle * march_phase(dot(world_direction, direction));
#if SHCLIP_MC_INTEGRAND != 0
    weight *= shclip_mc_integrand_factor(light, light_sample.direction);
#endif
  }
  weight *= exp(-medium_extinction * length(x - centre));
  return shclip_is_finite(weight) ? weight : 0.0;
}

// The random numbers of a pixel's source (a light, or light_count + a portal) in this frame.
uint sampled_inscattering_random_base(int source) {
#if defined(SHCLIP_FEATURE_PORTALS)
  int sources = light_count + portal_count;
#else
  int sources = light_count;
#endif
  return shclip_mc_random_base(uvec3(uvec2(gl_FragCoord.xy), uint((mc_first_frame + mc_frame_index) * sources + source)));
}

// L_e times one sample of the light's sampled part at step `step`.
vec3 light_sampled_inscattering(int light, vec3 x, vec3 direction, int step) {
  vec3 vertices[SHCLIP_MAX_POLYGON_VERTICES];
  int count = min(render_lights[light].vertex_count, SHCLIP_MAX_POLYGON_VERTICES);
  for (int k = 0; k < count; ++k) vertices[k] = render_lights[light].vertices[k].xyz;
  vec3 world_direction;
  float weight = sampled_inscattering(vertices, count, render_lights[light].two_sided != 0, x, direction,
                                              sampled_inscattering_random_base(light), step, world_direction);
  return render_lights[light].radiance.rgb * weight;
}
#endif

// [enter, exit] of the ray inside the box, limited to [0, max_distance] (enter >= exit: empty).
vec2 ray_segment_in_region(vec3 origin, vec3 direction, float max_distance) {
  float enter = 0.0;
  float exit = max_distance;
  for (int axis = 0; axis < 3; ++axis) {
    float o = origin[axis];
    float d = direction[axis];
    bool parallel = abs(d) < 1e-20;
    float safe = parallel ? 1.0 : d;
    float near = (medium_region_lower[axis] - o) / safe;
    float far = (medium_region_upper[axis] - o) / safe;
    float low = parallel ? ((o < medium_region_lower[axis] || o > medium_region_upper[axis]) ? 1e30 : -1e30) : min(near, far);
    float high = parallel ? ((o < medium_region_lower[axis] || o > medium_region_upper[axis]) ? -1e30 : 1e30) : max(near, far);
    enter = max(enter, low);
    exit = min(exit, high);
  }
  return vec2(enter, exit);
}

// L_e T(|x - c|) Phi(x) for one light, per channel.
vec3 light_inscattering(int light, vec3 x, vec3 direction) {
  vec3 directions[SHCLIP_MAX_POLYGON_VERTICES];
  int count = min(render_lights[light].vertex_count, SHCLIP_MAX_POLYGON_VERTICES);
  vec3 centre = vec3(0.0);
  for (int k = 0; k < count; ++k) {
    directions[k] = render_lights[light].vertices[k].xyz - x;
    centre += render_lights[light].vertices[k].xyz;
  }
  centre /= float(max(count, 1));
  ShclipPolygon polygon = shclip_make_polygon(directions, count);
  float zonal[SHCLIP_MAX_ORDER];
  shclip_single_lobe_zonal_integrals(polygon, direction, SHCLIP_PHASE_ORDER, zonal);
  float phase = 0.0;
  for (int l = 0; l < SHCLIP_PHASE_ORDER; ++l) phase += phase_weights[l] * zonal[l];
  phase = shclip_apply_light_sidedness(phase, shclip_polygon_solid_angle(polygon), render_lights[light].two_sided != 0);
  return render_lights[light].radiance.rgb * (exp(-medium_extinction * length(x - centre)) * phase);
}

#if defined(SHCLIP_FEATURE_PORTALS)
// u above for one portal, per channel, in the eye ray's frame.
void portal_phase_environment(int portal, ShclipShadingFrame frame, out vec3 product[SHCLIP_MAX_COEFFICIENT_COUNT]) {
  vec3 environment[SHCLIP_ENVIRONMENT_COEFFICIENT_COUNT];
  environment_in_shading_frame(render_portals[portal].environment, frame, environment);
  for (int k = 0; k < SHCLIP_MAX_COEFFICIENT_COUNT; ++k) product[k] = vec3(0.0);
  for (int t = 0; t < portal_phase_product_count; ++t) {
    PortalPhaseProduct entry = portal_phase_products[t];
    product[entry.polygon_index] += entry.value * environment[entry.environment_index];
  }
}

// T(|x - c_P|) Phi_P(x) for one portal, per channel, given its u.
vec3 portal_inscattering(int portal, vec3 x, ShclipShadingFrame frame, vec3 product[SHCLIP_MAX_COEFFICIENT_COUNT]) {
  vec3 directions[SHCLIP_MAX_POLYGON_VERTICES];
  int count = min(render_portals[portal].vertex_count, SHCLIP_MAX_POLYGON_VERTICES);
  vec3 centre = vec3(0.0);
  for (int k = 0; k < count; ++k) {
    directions[k] = shclip_to_shading_frame(frame, render_portals[portal].vertices[k].xyz - x);
    centre += render_portals[portal].vertices[k].xyz;
  }
  centre /= float(max(count, 1));
  ShclipPolygon polygon = shclip_make_polygon(directions, count);
  float basis_integrals[SHCLIP_MAX_COEFFICIENT_COUNT];
  shclip_project_polygon_onto_spherical_harmonics(polygon, SHCLIP_MAX_ORDER, basis_integrals);
  vec3 phase = vec3(0.0);
  for (int k = 0; k < SHCLIP_MAX_COEFFICIENT_COUNT; ++k) phase += basis_integrals[k] * product[k];
  // One-sided: 1 in front of the portal, 0 behind it (shclip_apply_light_sidedness's rule).
  float facing = shclip_apply_light_sidedness(1.0, shclip_polygon_solid_angle(polygon), false);
  return (facing * exp(-medium_extinction * length(x - centre))) * phase;
}
#endif

#if defined(SHCLIP_FEATURE_PORTALS) && defined(RENDER_MARCH_SAMPLED)
// L_env(w) times one sample of the portal's sampled part at step `step`.
vec3 portal_sampled_inscattering(int portal, vec3 x, vec3 direction, int step) {
  vec3 vertices[SHCLIP_MAX_POLYGON_VERTICES];
  int count = min(render_portals[portal].vertex_count, SHCLIP_MAX_POLYGON_VERTICES);
  for (int k = 0; k < count; ++k) vertices[k] = render_portals[portal].vertices[k].xyz;
  vec3 world_direction;
  float weight = sampled_inscattering(vertices, count, false, x, direction,
                                              sampled_inscattering_random_base(light_count + portal), step,
                                              world_direction);
  return environment_radiance(render_portals[portal].environment, world_direction) * weight;
}
#endif

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec4 position_and_kind = texelFetch(gbuffer_position_and_kind, pixel, 0);
  vec3 lit = texelFetch(lit_radiance, pixel, 0).rgb;
  int kind = int(position_and_kind.w + 0.5);
  // The eye ray: to the surface or light the pixel sees, else through the pixel's centre.
  vec2 ndc = 2.0 * gl_FragCoord.xy / vec2(viewport_width, viewport_height) - 1.0;
  vec4 near_point = inverse_view_projection * vec4(ndc, -1.0, 1.0);
  vec3 to_point = kind == 0 ? near_point.xyz / near_point.w - camera_position : position_and_kind.xyz - camera_position;
  float distance_to_point = length(to_point);
  vec3 direction = to_point / distance_to_point;
  vec2 segment = ray_segment_in_region(camera_position, direction, kind == 0 ? 1e30 : distance_to_point);
  float length_inside = max(0.0, segment.y - segment.x);
  float step_length = length_inside / float(medium_march_steps);
  vec3 scattered = vec3(0.0);  // the SH terms (deterministic)
  vec3 sampled = vec3(0.0);    // this frame's estimate of the sampled part (shadows, mc)
  for (int i = 0; i < medium_march_steps; ++i) {
    float s = (float(i) + 0.5) * step_length;
    vec3 x = camera_position + (segment.x + s) * direction;
#if !defined(SHCLIP_RENDER_METHOD_MC)
    vec3 at_step = vec3(0.0);
    for (int light = 0; light < light_count; ++light) at_step += light_inscattering(light, x, direction);
    scattered += exp(-medium_extinction * s) * step_length * at_step;
#endif
#if defined(RENDER_MARCH_SAMPLED)
    vec3 sampled_at_step = vec3(0.0);
    for (int light = 0; light < light_count; ++light) sampled_at_step += light_sampled_inscattering(light, x, direction, i);
    sampled += exp(-medium_extinction * s) * step_length * sampled_at_step;
#endif
  }
#if defined(SHCLIP_FEATURE_PORTALS)
#if !defined(SHCLIP_RENDER_METHOD_MC)
  // The eye ray's frame (z = d; the tangent from the world axis least aligned with d).
  ShclipShadingFrame frame = shclip_make_shading_frame(direction, direction);
#endif
  for (int portal = 0; portal < portal_count; ++portal) {
#if !defined(SHCLIP_RENDER_METHOD_MC)
    vec3 product[SHCLIP_MAX_COEFFICIENT_COUNT];
    portal_phase_environment(portal, frame, product);
#endif
    for (int i = 0; i < medium_march_steps; ++i) {
      float s = (float(i) + 0.5) * step_length;
      vec3 x = camera_position + (segment.x + s) * direction;
#if !defined(SHCLIP_RENDER_METHOD_MC)
      scattered += (exp(-medium_extinction * s) * step_length) * portal_inscattering(portal, x, frame, product);
#endif
#if defined(RENDER_MARCH_SAMPLED)
      sampled += (exp(-medium_extinction * s) * step_length) * portal_sampled_inscattering(portal, x, direction, i);
#endif
    }
  }
#endif
#if defined(RENDER_MARCH_SAMPLED)
  // The sampled part's running mean: mean_k = mean_(k-1) + (x_k - mean_(k-1)) / (k + 1).
  vec3 residual = medium_scattering * sampled;
  if (mc_frame_index > 0) {
    vec3 previous = texelFetch(residual_previous_mean, pixel, 0).rgb;
    residual = previous + (residual - previous) / float(mc_frame_index + 1);
  }
  residual_mean = vec4(residual, 1.0);
  color = vec4(exp(-medium_extinction * length_inside) * lit + medium_scattering * scattered + residual, 1.0);
#else
  color = vec4(exp(-medium_extinction * length_inside) * lit + medium_scattering * scattered, 1.0);
#endif
}
