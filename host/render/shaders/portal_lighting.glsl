// shclip-render lighting pass: portal-masked environment light for the sh methods (OpenGL),
// included by lighting.frag under SHCLIP_FEATURE_PORTALS (Belcour et al. 2018, Sec. 5.1, Eq. 13).
// Needs lighting.frag's SurfacePoint, TripleProduct table (and, with shadows,
// monte_carlo_portal_estimate) and the defines SHCLIP_BRDF_ORDER N,
// SHCLIP_EMISSION_ORDER M (here: the environment's SH order) and SHCLIP_MAX_ORDER = N + M - 1.
//
// Per pixel and portal:
//   1. the environment's order-M SH vector in the shading frame (normal = z, view in xz), from its
//      zonal lobe weights beta (host/environment/environment_projection.h, computed once at load):
//      the map L is in world coordinates, and L(F s) for a shading-frame direction s (F: the frame's
//      axes as columns) has band-l coefficients sum_d beta_(l, d) y_l(F^T w_d), w_d the library's
//      lobe directions (ZHF, Nowrouzezahrai et al. 2012): 2M - 1 SH evaluations and
//      sum_l (2l+1)^2 = M (4 M^2 - 1) / 3 multiply-adds per channel;
//   2. the portal seen from the point, clipped to the horizon and projected to order N + M - 1
//      (basis integrals p), as a light's polygon;
//   3. per channel, q_k = sum G(k, i, j) p_i e_j (k < N^2): the integrals over the portal of y_k
//      times the environment, exact for the order-M environment (the product y_k e is band-limited
//      to N + M - 1); this is the environment's SH product matrix (Eq. 14 and the remark after it,
//      the triple-product tensor contracted with e) applied to p, formed in the shading frame;
//   4. q in place of p in the BRDF table's sum, once per channel.
// Written for llvmpipe like lighting.frag: loops to uniform or constant bounds, straight-line
// bodies.
#ifndef SHCLIP_RENDER_PORTAL_LIGHTING
#define SHCLIP_RENDER_PORTAL_LIGHTING

#include "portal_environment.glsl"

// The outgoing radiance towards the viewer from the environment through one portal (unshadowed;
// with SHCLIP_FEATURE_SHADOWS plus the occluded residual's estimate).
vec3 portal_contribution(int portal, SurfacePoint point) {
  vec3 directions[SHCLIP_MAX_POLYGON_VERTICES];
  int count = min(render_portals[portal].vertex_count, SHCLIP_MAX_POLYGON_VERTICES);
  for (int k = 0; k < count; ++k)
    directions[k] = shclip_to_shading_frame(point.frame, render_portals[portal].vertices[k].xyz - point.position);
  ShclipPolygon polygon = shclip_make_polygon(directions, count);
  // One-sided: 1 in front of the portal, 0 behind it (shclip_apply_light_sidedness's rule).
  float facing = shclip_apply_light_sidedness(1.0, shclip_polygon_solid_angle(polygon), false);
  float above_horizon = point.frame.cos_theta_view > 0.0 ? 1.0 : 0.0;
  ShclipPolygon visible = shclip_clip_polygon_to_hemisphere(polygon, vec3(0.0, 0.0, 1.0));
  float basis_integrals[SHCLIP_MAX_COEFFICIENT_COUNT];
  shclip_project_polygon_onto_spherical_harmonics(visible, RENDER_PROJECTION_ORDER(point), basis_integrals);
  vec3 environment[SHCLIP_ENVIRONMENT_COEFFICIENT_COUNT];
  environment_in_shading_frame(render_portals[portal].environment, point.frame, environment);
  vec3 weighted[SHCLIP_MAX_COEFFICIENT_COUNT];
  for (int k = 0; k < SHCLIP_MAX_COEFFICIENT_COUNT; ++k) weighted[k] = vec3(0.0);
  for (int t = 0; t < RENDER_TRIPLE_PRODUCT_COUNT(point); ++t) {
    TripleProduct entry = triple_products[t];
    weighted[entry.result_index] += (entry.value * basis_integrals[entry.polygon_index]) * environment[entry.emission_index];
  }
  float red[SHCLIP_MAX_COEFFICIENT_COUNT];
  float green[SHCLIP_MAX_COEFFICIENT_COUNT];
  float blue[SHCLIP_MAX_COEFFICIENT_COUNT];
  for (int k = 0; k < SHCLIP_MAX_COEFFICIENT_COUNT; ++k) {
    red[k] = weighted[k].r;
    green[k] = weighted[k].g;
    blue[k] = weighted[k].b;
  }
  // (integral of A, of B, of C) per channel, as a light's (lighting.frag).
  vec3 red_parts = shclip_brdf_sh_integrate_parts(red, point.roughness, point.frame.cos_theta_view, RENDER_BRDF_ORDER(point));
  vec3 green_parts = shclip_brdf_sh_integrate_parts(green, point.roughness, point.frame.cos_theta_view, RENDER_BRDF_ORDER(point));
  vec3 blue_parts = shclip_brdf_sh_integrate_parts(blue, point.roughness, point.frame.cos_theta_view, RENDER_BRDF_ORDER(point));
  vec3 brdf_integral = vec3(point.specular_f0.r * red_parts.x + red_parts.y + point.diffuse_albedo.r * red_parts.z,
                            point.specular_f0.g * green_parts.x + green_parts.y + point.diffuse_albedo.g * green_parts.z,
                            point.specular_f0.b * blue_parts.x + blue_parts.y + point.diffuse_albedo.b * blue_parts.z);
#if defined(SHCLIP_FEATURE_SHADOWS)
  // The control variate (Belcour et al. 2018, Eq. 17), as a light's (lighting.frag): the
  // unoccluded SH integral plus the Monte Carlo estimate of the occluded residual, whose samples
  // carry the same projected environment (environment_radiance).
  return above_horizon * facing * brdf_integral + monte_carlo_portal_estimate(portal, point);
#else
  return above_horizon * facing * brdf_integral;
#endif
}

#endif  // SHCLIP_RENDER_PORTAL_LIGHTING
