// The lighting pass's shadows (SHCLIP_FEATURE_SHADOWS, OpenGL, the sh, sh-legendre and mc methods;
// included by lighting.frag before the Monte Carlo estimator): the scene's triangles as a BVH
// (storage buffers 6 and 7, GlDeferredRenderer uploads host/raycast/triangle_bvh_gpu_layout.h),
// the shadow rays' settings, and how the estimator of shaders/monte_carlo_lighting.glsl uses them:
//   mc                   SHCLIP_MC_INTEGRAND 1: each sample times its visibility V (shadowed mc,
//                        the shadowed reference when run long)
//   sh, sh-legendre      SHCLIP_MC_INTEGRAND 2: the control variate of Belcour et al. 2018,
//                        Sec. 5.2, Eq. 17: the unoccluded integral from the SH integrator plus a
//                        Monte Carlo estimate of the occluded residual, the mean of (V - 1) L f cos
//                        / pdf over the samples (<= 0 each, kept unclamped until the frames'
//                        running mean)
// A segment is blocked when a triangle is hit strictly between the point moved by
// visibility_epsilon along its shading normal and visibility_epsilon before the light's plane
// (monte_carlo_lighting.glsl, SHCLIP_MC_INTEGRAND); triangle_bvh_visibility.glsl has the hit rules.
// A query that reaches visibility_max_steps nodes counts as unblocked (the host sizes the bound
// for CPU drivers' loop limit: host/render/shadow_rays.h).
#ifndef SHCLIP_RENDER_LIGHTING_SHADOWS
#define SHCLIP_RENDER_LIGHTING_SHADOWS

layout(std430, binding = 6) readonly buffer ShadowBvhNodes {
  vec4 shclip_bvh_nodes[];
};
layout(std430, binding = 7) readonly buffer ShadowBvhTriangles {
  vec4 shclip_bvh_triangles[];
};
uniform int shclip_bvh_node_count;  // 0: no triangles
uniform float visibility_epsilon;   // a length (host: kShadowRayEpsilonFraction of the scene's size)
uniform int visibility_max_steps;   // nodes per shadow ray at most

#define SHCLIP_VISIBILITY_MAX_STEPS visibility_max_steps
#include "shaders/triangle_bvh_visibility.glsl"

float shclip_mc_segment_visibility(vec3 origin, vec3 direction, float t_max) {
  return shclip_trace_visibility(origin, direction, 0.0, t_max).occluded ? 0.0 : 1.0;
}

#define SHCLIP_MC_VISIBILITY_EPSILON visibility_epsilon
#if defined(SHCLIP_RENDER_METHOD_MC)
#define SHCLIP_MC_INTEGRAND 1
#else
#define SHCLIP_MC_INTEGRAND 2
#endif

#endif
