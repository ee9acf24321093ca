// shclip GLSL library: the per-edge geometry shared by every lobe and band (port of
// prepare_polygon_edges in cpu_reference/zonal_integrals_legendre.cpp). The only transcendental
// work of the boundary routes: one atan2 per edge.
#include "polygon.glsl"

// Edge e runs from start[e] along u(phi) = cos(phi) start + sin(phi) tangent, phi in [0, arc].
#ifndef SHCLIP_POLYGON_EDGES
#define SHCLIP_POLYGON_EDGES
struct ShclipPolygonEdges {
  vec3 start[SHCLIP_MAX_CLIPPED_POLYGON_VERTICES];    // v_i, unit
  vec3 normal[SHCLIP_MAX_CLIPPED_POLYGON_VERTICES];   // g = normalize(v_i x v_i+1)
  vec3 tangent[SHCLIP_MAX_CLIPPED_POLYGON_VERTICES];  // g' = g x v_i
  float arc[SHCLIP_MAX_CLIPPED_POLYGON_VERTICES];     // x = angle from v_i to v_i+1
  float sin_arc[SHCLIP_MAX_CLIPPED_POLYGON_VERTICES];
  float cos_arc[SHCLIP_MAX_CLIPPED_POLYGON_VERTICES];
  float one_minus_cos_arc[SHCLIP_MAX_CLIPPED_POLYGON_VERTICES];
  int count;  // zero-length edges are dropped: they contribute nothing
};
#endif

#ifndef SHCLIP_PREPARE_POLYGON_EDGES
#define SHCLIP_PREPARE_POLYGON_EDGES
ShclipPolygonEdges shclip_prepare_polygon_edges(ShclipPolygon polygon) {
  // Straight-line loop body, no early return or continue (see shclip_make_polygon): a zero-length
  // edge (or an exactly antipodal one, rejected on input) is written and then not counted.
  ShclipPolygonEdges edges;
  edges.count = 0;
  int count = shclip_polygon_is_empty(polygon) ? 0 : polygon.size;
  for (int i = 0; i < count; ++i) {
    vec3 a = shclip_normalize(polygon.vertices[i]);
    vec3 b = shclip_normalize(polygon.vertices[shclip_next_vertex_index(i, count)]);
    vec3 c = cross(a, b);
    float sin_arc = shclip_length(c);
    bool keep = sin_arc > 0.0;
    int e = edges.count;
    vec3 normal = c / (keep ? sin_arc : 1.0);
    float cos_arc = shclip_dot(a, b);
    // 1 - cos x = |a - b|^2 / 2, free of the cancellation of 1 - (a . b) for short edges.
    vec3 difference = a - b;
    edges.start[e] = a;
    edges.normal[e] = normal;
    edges.tangent[e] = cross(normal, a);
    edges.cos_arc[e] = cos_arc;
    edges.sin_arc[e] = sin_arc;
    edges.arc[e] = shclip_atan2(sin_arc, cos_arc);
    edges.one_minus_cos_arc[e] = shclip_dot(difference, difference) / 2.0;
    edges.count += keep ? 1 : 0;
  }
  return edges;
}
#endif
