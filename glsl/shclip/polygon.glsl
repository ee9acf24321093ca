// shclip GLSL library: the fixed-capacity spherical polygon and its validation (port of
// cpu_reference/spherical_polygon.cpp).
//
// A polygon is the list of directions from the shading point (the sphere's centre) to its vertices,
// joined by minor great-circle arcs. Conventions (as the C++ reference):
//  - vertices are directions: any positive scaling of a vertex gives the same polygon;
//  - counter-clockwise seen from the centre is positive (det[v0, v1, v2] < 0 for a small triangle);
//    reversing the vertex order negates every integral;
//  - a polygon in an open hemisphere bounds the region inside that hemisphere; one that fits in no
//    open hemisphere bounds the region it encloses counter-clockwise seen from the centre.
//
// Bad input never produces NaN or Inf: shclip_make_polygon returns an EMPTY polygon (size 0) for
// fewer than 3 or more than SHCLIP_MAX_POLYGON_VERTICES vertices, a NaN, infinite or zero vertex,
// or two consecutive vertices that are antipodal; every integral over an empty polygon is 0.
// (The C++ reference throws InvalidInput for the same inputs.)
#include "math.glsl"

// Vertices are stored rescaled by exact powers of two to lengths in [0.5, 1) (not normalised).
// size < 3 means empty.
#ifndef SHCLIP_POLYGON
#define SHCLIP_POLYGON
struct ShclipPolygon {
  vec3 vertices[SHCLIP_MAX_CLIPPED_POLYGON_VERTICES];
  int size;
};
#endif

#ifndef SHCLIP_EMPTY_POLYGON
#define SHCLIP_EMPTY_POLYGON
ShclipPolygon shclip_empty_polygon() {
  ShclipPolygon polygon;
  for (int i = 0; i < SHCLIP_MAX_CLIPPED_POLYGON_VERTICES; ++i) polygon.vertices[i] = vec3(0.0);
  polygon.size = 0;
  return polygon;
}
#endif

#ifndef SHCLIP_POLYGON_IS_EMPTY
#define SHCLIP_POLYGON_IS_EMPTY
bool shclip_polygon_is_empty(ShclipPolygon polygon) {
  return polygon.size < 3;
}
#endif

// The index after i, cyclically.
#ifndef SHCLIP_NEXT_VERTEX_INDEX
#define SHCLIP_NEXT_VERTEX_INDEX
int shclip_next_vertex_index(int i, int size) {
  return i + 1 == size ? 0 : i + 1;
}
#endif

// Validates user input and builds the polygon from vertices[0 .. count-1]; see the top of the file
// for what makes it empty. Duplicate consecutive vertices and zero-area polygons are valid.
#ifndef SHCLIP_MAKE_POLYGON
#define SHCLIP_MAKE_POLYGON
ShclipPolygon shclip_make_polygon(vec3 vertices[SHCLIP_MAX_POLYGON_VERTICES], int count) {
  // Written without early returns from inside loops: shader compilers for CPUs (llvmpipe,
  // lavapipe) turn each into masked copies of the whole polygon, which made this function alone
  // cost ~10 s of compile time there. An invalid polygon gets size 0 (vertices unspecified).
  ShclipPolygon polygon = shclip_empty_polygon();
  bool valid = count >= 3 && count <= SHCLIP_MAX_POLYGON_VERTICES;
  int n = clamp(count, 0, SHCLIP_MAX_POLYGON_VERTICES);
  for (int i = 0; i < n; ++i) {
    vec3 v = vertices[i];
    valid = valid && shclip_is_finite(v) && !(v.x == 0.0 && v.y == 0.0 && v.z == 0.0);
    polygon.vertices[i] = shclip_rescale_by_power_of_two(v);
  }
  // Antipodal consecutive vertices: the great-circle arc between them is not unique.
  float tolerance = 16.0 * SHCLIP_FLOAT_EPSILON;
  for (int i = 0; i < n; ++i) {
    vec3 a = shclip_normalize(polygon.vertices[i]);
    vec3 b = shclip_normalize(polygon.vertices[shclip_next_vertex_index(i, n)]);
    valid = valid && !(shclip_dot(a, b) < 0.0 && shclip_length(cross(a, b)) <= tolerance);
  }
  polygon.size = valid ? n : 0;
  return polygon;
}
#endif

// The same polygon with its vertex order reversed (every integral negated).
#ifndef SHCLIP_REVERSED_POLYGON
#define SHCLIP_REVERSED_POLYGON
ShclipPolygon shclip_reversed_polygon(ShclipPolygon polygon) {
  ShclipPolygon result = shclip_empty_polygon();
  result.size = polygon.size;
  for (int i = 0; i < polygon.size; ++i) result.vertices[i] = polygon.vertices[polygon.size - 1 - i];
  return result;
}
#endif

// True if every vertex is strictly on the positive side of the pole (helper of the next function).
#ifndef SHCLIP_POLE_SEPARATES_POLYGON
#define SHCLIP_POLE_SEPARATES_POLYGON
bool shclip_pole_separates_polygon(ShclipPolygon polygon, vec3 pole) {
  bool separates = shclip_length(pole) > 0.0;
  vec3 c = shclip_normalize(separates ? pole : vec3(0.0, 0.0, 1.0));
  for (int i = 0; i < polygon.size; ++i)
    separates = separates && shclip_dot(c, shclip_normalize(polygon.vertices[i])) > 0.0;
  return separates;
}
#endif

// True if some open hemisphere contains every vertex. Tries the vertex vertex_sum, the polygon's
// vector-area normal (both signs) and each vertex as the pole, then every bisector of two vertices
// (the C++ reference's lies_in_open_hemisphere; a false "no" needs vertices within ~1e-7 of a great
// circle). Cost: O(n) for the usual polygon, O(n^3) only in that near-degenerate case.
#ifndef SHCLIP_LIES_IN_OPEN_HEMISPHERE
#define SHCLIP_LIES_IN_OPEN_HEMISPHERE
bool shclip_lies_in_open_hemisphere(ShclipPolygon polygon) {
  // Loops end on `found` instead of returning from inside them (see shclip_make_polygon).
  vec3 vertex_sum = vec3(0.0), vector_area = vec3(0.0);
  for (int i = 0; i < polygon.size; ++i) {
    vec3 a = shclip_normalize(polygon.vertices[i]);
    vec3 b = shclip_normalize(polygon.vertices[shclip_next_vertex_index(i, polygon.size)]);
    vertex_sum += a;
    vector_area += cross(a, b);
  }
  bool found = shclip_pole_separates_polygon(polygon, vertex_sum) ||
               shclip_pole_separates_polygon(polygon, vector_area) ||
               shclip_pole_separates_polygon(polygon, -vector_area);
  for (int i = 0; i < polygon.size && !found; ++i) {
    found = shclip_pole_separates_polygon(polygon, polygon.vertices[i]);
    for (int j = i + 1; j < polygon.size && !found; ++j)
      found = shclip_pole_separates_polygon(polygon, shclip_normalize(polygon.vertices[i]) +
                                                         shclip_normalize(polygon.vertices[j]));
  }
  return found;
}
#endif
