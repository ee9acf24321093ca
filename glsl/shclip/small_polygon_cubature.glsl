// shclip GLSL library: the small-polygon rule (port of cpu_reference/small_polygon_cubature.*).
//
// Why: boundary formulas sum edge terms of size ~perimeter to a result of size ~area, so a polygon
// of angular size r loses a factor ~1/r of relative precision (in float a 3e-6 sr polygon loses
// ~1e-4). A product Gauss rule on the polygon's fan triangles has no such cancellation. On a
// triangle of angular size r the integrand (degree < N on the sphere, times the smooth Jacobian of
// the central projection) varies on the scale 1/N, and a q x q Gauss-Legendre rule on the
// Duffy-collapsed square integrates polynomials of degree 2q-1 exactly, so its error falls like
// ((N + c) r)^(2q) / (2q)!, c ~ 4. With q = 6 the float error is ~5e-7 (rounding) for
// (N + 4) r <= 4 (measured on the C++ reference), which is the switch used here.
#include "polygon.glsl"
#include "spherical_harmonics.glsl"
#include "generated/quadrature_tables.glsl"

#define SHCLIP_SMALL_POLYGON_ORDER_OFFSET 4
#define SHCLIP_SMALL_POLYGON_THRESHOLD 4.0

// The polygon's angular radius about its first vertex (max chord |v_i - v_0| of unit vectors).
#ifndef SHCLIP_POLYGON_RADIUS_ABOUT_FIRST_VERTEX
#define SHCLIP_POLYGON_RADIUS_ABOUT_FIRST_VERTEX
float shclip_polygon_radius_about_first_vertex(ShclipPolygon polygon) {
  vec3 apex = shclip_normalize(polygon.vertices[0]);
  float radius = 0.0;
  for (int i = 1; i < polygon.size; ++i)
    radius = max(radius, shclip_length(shclip_normalize(polygon.vertices[i]) - apex));
  return radius;
}
#endif

// True when (order + 4) * radius <= 4, the float bound of the C++ reference.
#ifndef SHCLIP_SMALL_POLYGON_RULE_APPLIES
#define SHCLIP_SMALL_POLYGON_RULE_APPLIES
bool shclip_small_polygon_rule_applies(ShclipPolygon polygon, int order) {
  if (shclip_polygon_is_empty(polygon)) return false;
  return float(order + SHCLIP_SMALL_POLYGON_ORDER_OFFSET) * shclip_polygon_radius_about_first_vertex(polygon) <=
         SHCLIP_SMALL_POLYGON_THRESHOLD;
}
#endif

// One cubature node: a unit direction and its signed solid-angle weight.
#ifndef SHCLIP_CUBATURE_NODE
#define SHCLIP_CUBATURE_NODE
struct ShclipCubatureNode {
  vec3 direction;
  float weight;
};
#endif

// Node (a, b) of the fan triangle (apex, apex + edge1, apex + edge2), whose orientation is
// -det[apex, edge1, edge2]. The planar triangle through the three vertices maps onto the spherical
// triangle by central projection; at p = A + s (B - A) + t (C - A) the solid-angle element is
// det[A, B, C] / |p|^3 ds dt. Duffy collapse of the unit square onto the triangle: s = xi,
// t = (1 - xi) eta, ds dt = (1 - xi) dxi deta.
#ifndef SHCLIP_SMALL_POLYGON_NODE
#define SHCLIP_SMALL_POLYGON_NODE
ShclipCubatureNode shclip_small_polygon_node(vec3 apex, vec3 edge1, vec3 edge2, float orientation, int a, int b) {
  float xi = shclip_gauss_legendre_nodes[a];
  float eta = shclip_gauss_legendre_nodes[b];
  vec3 p = apex + xi * edge1 + ((1.0 - xi) * eta) * edge2;
  float point_length = shclip_length(p);
  float weight = shclip_gauss_legendre_weights[a] * shclip_gauss_legendre_weights[b] * (1.0 - xi) * orientation /
                 (point_length * point_length * point_length);
  return ShclipCubatureNode(p / point_length, weight);
}
#endif

// The 6x6 nodes per fan triangle, as one loop whose trip count the shader compiler cannot see as
// a constant (0 for order < 1, where nothing is integrated): a constant count is unrolled 36 times,
// which costs CPU drivers (llvmpipe, lavapipe) many seconds of compile time for nothing.
#ifndef SHCLIP_SMALL_POLYGON_NODE_COUNT
#define SHCLIP_SMALL_POLYGON_NODE_COUNT
int shclip_small_polygon_node_count(int order) {
  return order >= 1 ? SHCLIP_SMALL_POLYGON_GAUSS_POINTS * SHCLIP_SMALL_POLYGON_GAUSS_POINTS : 0;
}
#endif

// All order^2 SH basis integrals by the rule (0 beyond order^2).
#ifndef SHCLIP_PROJECT_SMALL_POLYGON
#define SHCLIP_PROJECT_SMALL_POLYGON
void shclip_project_small_polygon(ShclipPolygon polygon, int order,
                                  out float basis_integrals[SHCLIP_MAX_COEFFICIENT_COUNT]) {
  for (int i = 0; i < SHCLIP_MAX_COEFFICIENT_COUNT; ++i) basis_integrals[i] = 0.0;
  int count = order * order;
  float values[SHCLIP_MAX_COEFFICIENT_COUNT];
  vec3 apex = polygon.vertices[0];
  int node_count = shclip_small_polygon_node_count(order);
  for (int i = 1; i + 1 < polygon.size; ++i) {
    vec3 edge1 = polygon.vertices[i] - apex, edge2 = polygon.vertices[i + 1] - apex;
    float orientation = -shclip_determinant(apex, edge1, edge2);  // library orientation: det < 0 is +
    // A degenerate fan triangle (orientation 0) has zero weights: it contributes nothing.
    for (int node_index = 0; node_index < node_count; ++node_index) {
      int a = node_index / SHCLIP_SMALL_POLYGON_GAUSS_POINTS, b = node_index % SHCLIP_SMALL_POLYGON_GAUSS_POINTS;
      ShclipCubatureNode node = shclip_small_polygon_node(apex, edge1, edge2, orientation, a, b);
      shclip_evaluate_spherical_harmonics(order, node.direction, values);
      for (int k = 0; k < count; ++k) basis_integrals[k] += node.weight * values[k];
    }
  }
}
#endif

// S_l(axis) = integral of P_l(axis . u) for l < order by the rule (0 beyond).
#ifndef SHCLIP_SMALL_POLYGON_ZONAL_INTEGRALS
#define SHCLIP_SMALL_POLYGON_ZONAL_INTEGRALS
void shclip_small_polygon_zonal_integrals(ShclipPolygon polygon, vec3 axis, int order,
                                          out float zonal_integrals[SHCLIP_MAX_ORDER]) {
  for (int l = 0; l < SHCLIP_MAX_ORDER; ++l) zonal_integrals[l] = 0.0;
  vec3 apex = polygon.vertices[0];
  int node_count = shclip_small_polygon_node_count(order);
  for (int i = 1; i + 1 < polygon.size; ++i) {
    vec3 edge1 = polygon.vertices[i] - apex, edge2 = polygon.vertices[i + 1] - apex;
    float orientation = -shclip_determinant(apex, edge1, edge2);
    for (int node_index = 0; node_index < node_count; ++node_index) {
      int a = node_index / SHCLIP_SMALL_POLYGON_GAUSS_POINTS, b = node_index % SHCLIP_SMALL_POLYGON_GAUSS_POINTS;
      ShclipCubatureNode node = shclip_small_polygon_node(apex, edge1, edge2, orientation, a, b);
      float t = shclip_dot(axis, node.direction);
      float previous = 1.0, current = t;  // P_0, P_1
      zonal_integrals[0] += node.weight;
#if SHCLIP_MAX_ORDER > 1
      if (order > 1) zonal_integrals[1] += node.weight * t;
#endif
      for (int l = 2; l < order; ++l) {
        float next = (float(2 * l - 1) * t * current - float(l - 1) * previous) / float(l);
        previous = current;
        current = next;
        zonal_integrals[l] += node.weight * current;
      }
    }
  }
}
#endif
