// shclip-render: the portals and their environments' SH vectors, shared by the lighting pass
// (portal_lighting.glsl) and the ray-march pass (ray_march.frag) under SHCLIP_FEATURE_PORTALS.
// Needs SHCLIP_EMISSION_ORDER M (the order of the vectors it gives), the library (shclip.glsl) and
// ShclipShadingFrame (ggx_brdf.glsl); SHCLIP_ENVIRONMENT_ORDER M_e <= M, the environments' own SH
// order (the weights buffer's stride), defaults to M. The lighting pass of a scene with both
// emitters and portals has M = the larger of the emitters' profile order and M_e: there the
// environment's bands l >= M_e are 0.
//
// environment_in_shading_frame: the environment's order-M SH vector in a frame F (z = the frame's
// normal), from its zonal lobe weights beta (host/environment/environment_projection.h, computed
// once at load): the map L is in world coordinates, and L(F s) for a frame direction s (F: the
// frame's axes as columns) has band-l coefficients sum_d beta_(l, d) y_l(F^T w_d), w_d the
// library's lobe directions (ZHF, Nowrouzezahrai et al. 2012): 2M - 1 SH evaluations and
// sum_l (2l+1)^2 = M (4 M^2 - 1) / 3 multiply-adds per channel.
#ifndef SHCLIP_RENDER_PORTAL_ENVIRONMENT
#define SHCLIP_RENDER_PORTAL_ENVIRONMENT

#ifndef SHCLIP_ENVIRONMENT_ORDER
#define SHCLIP_ENVIRONMENT_ORDER SHCLIP_EMISSION_ORDER
#endif
#if SHCLIP_ENVIRONMENT_ORDER > SHCLIP_EMISSION_ORDER
#error "SHCLIP_ENVIRONMENT_ORDER must not exceed SHCLIP_EMISSION_ORDER"
#endif
// The coefficients of an environment's vector (order M) and its lobe weights per environment (M_e).
#define SHCLIP_ENVIRONMENT_COEFFICIENT_COUNT (SHCLIP_EMISSION_ORDER * SHCLIP_EMISSION_ORDER)
#define SHCLIP_ENVIRONMENT_WEIGHT_COUNT (SHCLIP_ENVIRONMENT_ORDER * SHCLIP_ENVIRONMENT_ORDER)

// One portal, std430 (144 bytes; GlDeferredRenderer packs the same layout): world-space vertices
// counter-clockwise seen from the front, and which environment it shows.
struct RenderPortal {
  vec4 vertices[8];
  int vertex_count;
  int environment;
  int padding0;
  int padding1;
};
layout(std430, binding = 4) readonly buffer RenderPortals {
  RenderPortal render_portals[];
};
// Per environment, SHCLIP_ENVIRONMENT_WEIGHT_COUNT lobe weights beta_(l, d) (rgb) at l^2 + d
// (environment_lobe_weights).
layout(std430, binding = 5) readonly buffer EnvironmentLobeWeights {
  vec4 environment_lobe_weights[];
};
uniform int portal_count;

// The environment's SH vector in the frame, per channel (above).
void environment_in_shading_frame(int environment, ShclipShadingFrame frame,
                                  out vec3 coefficients[SHCLIP_ENVIRONMENT_COEFFICIENT_COUNT]) {
  for (int k = 0; k < SHCLIP_ENVIRONMENT_COEFFICIENT_COUNT; ++k) coefficients[k] = vec3(0.0);
  int base = environment * SHCLIP_ENVIRONMENT_WEIGHT_COUNT;
  float basis[SHCLIP_MAX_COEFFICIENT_COUNT];
  for (int d = 0; d < 2 * SHCLIP_ENVIRONMENT_ORDER - 1; ++d) {
    shclip_evaluate_spherical_harmonics(SHCLIP_ENVIRONMENT_ORDER,
                                        shclip_to_shading_frame(frame, shclip_zonal_lobe_direction(d)), basis);
    // Band l uses the directions d < 2l + 1.
    for (int l = (d + 1) / 2; l < SHCLIP_ENVIRONMENT_ORDER; ++l) {
      vec3 weight = environment_lobe_weights[base + l * l + d].rgb;
      for (int m = -l; m <= l; ++m) coefficients[l * (l + 1) + m] += weight * basis[l * (l + 1) + m];
    }
  }
}

// The environment's radiance along a world direction w, from the same order-M_e projection:
// L(w) = sum_l c_l . y_l(w) with c_lm = sum_d beta_(l, d) y_lm(w_d) (above, with F the identity),
// and sum_m y_lm(a) y_lm(b) = (2l + 1) / (4 pi) P_l(a . b) (the addition theorem), so
//   L(w) = sum_(d < 2 M_e - 1) sum_(l >= (d + 1) / 2) beta_(l, d) (2l + 1) / (4 pi) P_l(w_d . w),
// P_l by Bonnet's recurrence, (l + 1) P_(l+1) = (2l + 1) x P_l - l P_(l-1): (2 M_e - 1) M_e
// multiply-adds per channel, no SH evaluation. The radiance that the Monte Carlo estimator's
// samples through a portal carry (lighting.frag: mc, and the sh methods' shadow residual), so that
// both converge to the integral of the projected environment, as the sh methods' portal term does.
vec3 environment_radiance(int environment, vec3 direction) {
  vec3 radiance = vec3(0.0);
  int base = environment * SHCLIP_ENVIRONMENT_WEIGHT_COUNT;
  for (int d = 0; d < 2 * SHCLIP_ENVIRONMENT_ORDER - 1; ++d) {
    float x = dot(shclip_zonal_lobe_direction(d), direction);
    float legendre = 1.0;  // P_l(x)
    float previous = 0.0;  // P_(l-1)(x)
    for (int l = 0; l < SHCLIP_ENVIRONMENT_ORDER; ++l) {
      // Band l uses the directions d < 2l + 1 (the index stays inside the weights for the others,
      // which are multiplied by 0).
      float used = d < 2 * l + 1 ? float(2 * l + 1) / float(SHCLIP_FOUR_PI) : 0.0;
      radiance += environment_lobe_weights[base + min(l * l + d, SHCLIP_ENVIRONMENT_WEIGHT_COUNT - 1)].rgb * (used * legendre);
      float next = (float(2 * l + 1) * x * legendre - float(l) * previous) / float(l + 1);
      previous = legendre;
      legendre = next;
    }
  }
  return radiance;
}

#endif  // SHCLIP_RENDER_PORTAL_ENVIRONMENT
