// shclip example: the query buffers and the per-query work shared by integrate_queries.comp (one
// compute invocation per query) and integrate_queries.frag (one fragment per query), the layout the
// GPU parity backends use (glsl/README.md, "Buffer layout of integrate_queries.comp").
//
// Per query: the polygon (up to 32 vertices), the SH order, an optional clipping normal, the
// offset of the query's SH vector in the coefficient buffer, and an optional zonal lobe. Per query
// result: the order^2 SH basis integrals, the integral of the SH vector, the lobe's integral and
// the solid angle.
#ifndef SHCLIP_EXAMPLE_INTEGRATE_QUERY
#define SHCLIP_EXAMPLE_INTEGRATE_QUERY

#ifndef SHCLIP_MAX_ORDER
#define SHCLIP_MAX_ORDER 8
#endif
// Vulkan: the small-polygon rule's loop budget for CPU drivers (SHCLIP_SMALL_POLYGON_LOOP_BUDGET,
// shclip/small_polygon_cubature.glsl) as specialization constant 0, which the host sets for
// lavapipe (host/gpu_compute: gpu::cpu_driver_loop_budget); an OpenGL host #defines it instead.
#if defined(VULKAN) && !defined(SHCLIP_SMALL_POLYGON_LOOP_BUDGET)
layout(constant_id = 0) const int query_small_polygon_loop_budget = 2147483647;
#define SHCLIP_SMALL_POLYGON_LOOP_BUDGET query_small_polygon_loop_budget
#endif
#include "shclip/shclip.glsl"

#define QUERY_MAX_VERTICES 32
#define QUERY_FLAG_CLIP_TO_NORMAL 1
#define QUERY_FLAG_HAS_COEFFICIENTS 2
#define QUERY_FLAG_HAS_LOBE 4

struct Query {
  vec4 vertices[QUERY_MAX_VERTICES];  // xyz: directions from the shading point; w unused
  vec4 normal;                        // xyz: clipping normal (used with QUERY_FLAG_CLIP_TO_NORMAL)
  vec4 lobe_axis;                     // xyz: lobe axis (used with QUERY_FLAG_HAS_LOBE)
  int vertex_count;                   // 3..32
  int order;                          // 1..SHCLIP_MAX_ORDER (else every result is 0)
  int flags;                          // QUERY_FLAG_*
  int coefficient_offset;             // first float of the query's order^2 SH vector in Coefficients
  int lobe_kind;                      // SHCLIP_LOBE_*: 0 cosine, 1 Phong, 2 HG, 3 Schlick
  float lobe_exponent;                // Phong n
  float lobe_asymmetry;               // HG g / Schlick k
  int result_offset;                  // first float of the query's results in Results
};

layout(std430, binding = 0) readonly buffer Queries {
  int query_count;
  int pad0, pad1, pad2;
  Query queries[];
};
layout(std430, binding = 1) readonly buffer Coefficients {
  float coefficients[];
};
// Per query at result_offset: order^2 basis integrals, then the SH vector's integral, the lobe's
// integral and the solid angle (order^2 + 3 floats; all 0 for invalid input, never NaN).
layout(std430, binding = 2) writeonly buffer Results {
  float results[];
};

void answer_query(int index) {
  if (index >= query_count) return;
  int count = min(queries[index].vertex_count, QUERY_MAX_VERTICES);
  vec3 directions[SHCLIP_MAX_POLYGON_VERTICES];
  for (int i = 0; i < SHCLIP_MAX_POLYGON_VERTICES; ++i) directions[i] = vec3(0.0);
  for (int i = 0; i < count && i < SHCLIP_MAX_POLYGON_VERTICES; ++i) directions[i] = queries[index].vertices[i].xyz;
  ShclipPolygon polygon = shclip_make_polygon(directions, queries[index].vertex_count);
  int flags = queries[index].flags;
  if ((flags & QUERY_FLAG_CLIP_TO_NORMAL) != 0)
    polygon = shclip_clip_polygon_to_hemisphere(polygon, queries[index].normal.xyz);

  int order = queries[index].order;
  bool valid_order = shclip_is_valid_order(order);
  float basis[SHCLIP_MAX_COEFFICIENT_COUNT];
  shclip_project_polygon_onto_spherical_harmonics(polygon, order, basis);
  float sh_integral = 0.0;
  if (valid_order && (flags & QUERY_FLAG_HAS_COEFFICIENTS) != 0) {
    int offset = queries[index].coefficient_offset;
    for (int i = 0; i < order * order; ++i) sh_integral += coefficients[offset + i] * basis[i];
  }
  float lobe_integral = 0.0;
  if ((flags & QUERY_FLAG_HAS_LOBE) != 0) {
    ShclipLobeShape shape = ShclipLobeShape(queries[index].lobe_kind, queries[index].lobe_exponent,
                                            queries[index].lobe_asymmetry);
    lobe_integral = shclip_integrate_zonal_lobe_over_polygon(polygon, shape, queries[index].lobe_axis.xyz, order);
  }
  // The layout depends only on the requested order (order^2 + 3 floats, order clamped to 0..32),
  // so a host that sized the buffer by it finds zeros, not a shifted record, for an invalid order.
  int result = queries[index].result_offset;
  int requested = clamp(order, 0, 32);
  int basis_count = requested * requested;
  for (int i = 0; i < basis_count; ++i) results[result + i] = valid_order && i < SHCLIP_MAX_COEFFICIENT_COUNT ? basis[i] : 0.0;
  results[result + basis_count] = sh_integral;
  results[result + basis_count + 1] = lobe_integral;
  results[result + basis_count + 2] = shclip_polygon_solid_angle(polygon);
}

#endif
