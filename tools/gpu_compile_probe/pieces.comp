// Pieces of the GLSL library, one per PIECE value, for measuring what a CPU driver's compile costs
// (shclip-gpu-compile-probe; glsl/README.md, "Writing GLSL that CPU drivers compile"):
//   0 validate a polygon and its solid angle     3 the small-polygon rule (all N^2 integrals)
//   1 ... after horizon clipping                 4 projection by boundary formulas
//   2 ... one Legendre zonal recurrence          5 an SH vector's integral (the public function)
// Resolve includes first: shclip-resolve-glsl-includes -I glsl pieces.comp -o pieces.resolved.comp
#version 450
#extension GL_GOOGLE_include_directive : require
#include "shclip/shclip.glsl"
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Queries { int query_count; int pad0, pad1, pad2; vec4 v[]; };
layout(std430, binding = 1) readonly buffer Coefficients { float coefficients[]; };
layout(std430, binding = 2) writeonly buffer Results { float results[]; };
void main() {
  int index = int(gl_GlobalInvocationID.x);
  if (index >= query_count) return;
  vec3 directions[SHCLIP_MAX_POLYGON_VERTICES];
  for (int i = 0; i < SHCLIP_MAX_POLYGON_VERTICES; ++i) directions[i] = v[index * 8 + i].xyz;
  ShclipPolygon polygon = shclip_make_polygon(directions, pad0);
  float r = 0.0;
#if PIECE >= 1
  polygon = shclip_clip_polygon_to_hemisphere(polygon, v[1].xyz);
#endif
#if PIECE == 0 || PIECE == 1
  r = shclip_polygon_solid_angle(polygon);
#elif PIECE == 2
  ShclipPolygonEdges edges = shclip_prepare_polygon_edges(polygon);
  float zonal[SHCLIP_MAX_ORDER];
  shclip_zonal_integrals_legendre(edges, 1.0, v[2].xyz, pad1, zonal);
  for (int i = 0; i < pad1; ++i) r += zonal[i];
#elif PIECE == 3
  float basis[SHCLIP_MAX_COEFFICIENT_COUNT];
  shclip_project_small_polygon(polygon, pad1, basis);
  for (int i = 0; i < pad1 * pad1; ++i) r += basis[i];
#elif PIECE == 4
  float basis[SHCLIP_MAX_COEFFICIENT_COUNT];
  shclip_project_polygon_by_boundary_formulas(polygon, pad1, basis);
  for (int i = 0; i < pad1 * pad1; ++i) r += basis[i];
#elif PIECE == 5
  float c[SHCLIP_MAX_COEFFICIENT_COUNT];
  for (int i = 0; i < SHCLIP_MAX_COEFFICIENT_COUNT; ++i) c[i] = coefficients[i];
  r = shclip_integrate_spherical_harmonics_over_polygon(polygon, pad1, c);
#endif
  results[index] = r;
}
