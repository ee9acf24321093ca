// shclip GLSL library: the signed solid angle of a spherical polygon (port of
// cpu_reference/solid_angle.cpp).
#include "error_free_arithmetic.glsl"
#include "polygon.glsl"

// a x b with each component an error-free difference of two products (TwoProduct), so that the
// cross product of nearly antipodal vertices keeps its relative precision (C++: wide_cross).
#ifndef SHCLIP_ACCURATE_CROSS
#define SHCLIP_ACCURATE_CROSS
float shclip_difference_of_products(float p, float q, float r, float s) {
  vec2 first = shclip_two_product(p, q), second = shclip_two_product(r, s);
  SHCLIP_PRECISE float high = first.x - second.x;
  SHCLIP_PRECISE float low = first.y - second.y;
  return high + low;
}
vec3 shclip_accurate_cross(vec3 a, vec3 b) {
  return vec3(shclip_difference_of_products(a.y, b.z, a.z, b.y), shclip_difference_of_products(a.z, b.x, a.x, b.z),
              shclip_difference_of_products(a.x, b.y, a.y, b.x));
}
#endif

// The signed solid angle of the spherical triangle (a, b, c), positive counter-clockwise seen from
// the centre (C++: triangle_solid_angle). Van Oosterom & Strackee (1983):
//   tan(Omega/2) = det[a,b,c] / (|a||b||c| + (a.b)|c| + (b.c)|a| + (c.a)|b|),
// evaluated with atan2 (signed, and right above pi), with det computed as det[a, b-a, c-a] so that
// tiny triangles (1e-10 sr) keep their relative precision. The library's positive orientation is
// det < 0, hence the minus sign. With two nearly antipodal vertices (cosine below -0.9) the
// denominator cancels, and Girard's excess A + B + C - pi is used instead, each interior angle
// atan2(|p| |det|, (p x q) . (p x r)) from accurate cross products.
#ifndef SHCLIP_TRIANGLE_SOLID_ANGLE
#define SHCLIP_TRIANGLE_SOLID_ANGLE
float shclip_girard_triangle_solid_angle(vec3 a, vec3 b, vec3 c) {
  vec3 cross_ab = shclip_accurate_cross(a, b), cross_bc = shclip_accurate_cross(b, c), cross_ca = shclip_accurate_cross(c, a);
  float lab = shclip_length(cross_ab), lbc = shclip_length(cross_bc), lca = shclip_length(cross_ca);
  float det = lab <= lbc && lab <= lca ? shclip_dot(cross_ab, c) : (lbc <= lca ? shclip_dot(cross_bc, a) : shclip_dot(cross_ca, b));
  float magnitude = abs(det);
  float angle_a = shclip_atan2(shclip_length(a) * magnitude, -shclip_dot(cross_ab, cross_ca));
  float angle_b = shclip_atan2(shclip_length(b) * magnitude, -shclip_dot(cross_bc, cross_ab));
  float angle_c = shclip_atan2(shclip_length(c) * magnitude, -shclip_dot(cross_ca, cross_bc));
  float excess = angle_a + angle_b + angle_c - SHCLIP_PI;
  // det = 0: the three on one great circle (e.g. a repeated vertex), area 0.
  return det == 0.0 ? 0.0 : (det < 0.0 ? excess : -excess);
}
float shclip_triangle_solid_angle(vec3 a, vec3 b, vec3 c) {
  float la = shclip_length(a), lb = shclip_length(b), lc = shclip_length(c);
  float ab = shclip_dot(a, b), bc = shclip_dot(b, c), ca = shclip_dot(c, a);
  float numerator = -shclip_determinant(a, b - a, c - a);
  float denominator = la * lb * lc + ab * lc + bc * la + ca * lb;
  bool nearly_antipodal = ab < -0.9 * la * lb || bc < -0.9 * lb * lc || ca < -0.9 * lc * la;
  return nearly_antipodal ? shclip_girard_triangle_solid_angle(a, b, c) : 2.0 * shclip_atan2(numerator, denominator);
}
#endif

// Solid angle in steradians by a fan (apex, v_i, v_i+1), which measures the region that does not
// contain -apex (C++: polygon_solid_angle). For a polygon in an open hemisphere the apex is v0 and
// that region is the one inside the hemisphere. Otherwise the convention wants the region enclosed
// counter-clockwise, whose area is the fan's value modulo 4 pi; there the apex is the direction of
// the polygon's vector area (-sum v_i x v_i+1), since from v0 an exact hemisphere (vertices on one
// great circle) would give a fan of degenerate triangles and 0 instead of 2 pi. An empty polygon has
// solid angle 0.
#ifndef SHCLIP_POLYGON_SOLID_ANGLE
#define SHCLIP_POLYGON_SOLID_ANGLE
float shclip_polygon_solid_angle(ShclipPolygon polygon) {
  bool in_open_hemisphere = shclip_lies_in_open_hemisphere(polygon);
  // The vector area only where it is used (no loop exits early, so the branch costs nothing).
  vec3 vector_area = vec3(0.0);
  if (!in_open_hemisphere) {
    for (int i = 0; i < polygon.size; ++i)
      vector_area += cross(shclip_normalize(polygon.vertices[i]),
                           shclip_normalize(polygon.vertices[shclip_next_vertex_index(i, polygon.size)]));
  }
  bool central_apex = !in_open_hemisphere && shclip_dot(vector_area, vector_area) > 0.0;
  vec3 apex = central_apex ? -shclip_normalize(vector_area) : polygon.vertices[0];
  int first = central_apex ? 0 : 1;  // v0's fan: i = 1 .. n-2; a central apex: all n edges
  float solid_angle = 0.0;
  for (int i = first; i < polygon.size - first; ++i)
    solid_angle += shclip_triangle_solid_angle(apex, polygon.vertices[i],
                                               polygon.vertices[shclip_next_vertex_index(i, polygon.size)]);
  if (solid_angle < 0.0 && !in_open_hemisphere) solid_angle += 4.0 * SHCLIP_PI;
  return shclip_polygon_is_empty(polygon) ? 0.0 : solid_angle;
}
#endif
