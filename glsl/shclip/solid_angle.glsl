// shclip GLSL library: the signed solid angle of a spherical polygon (port of
// cpu_reference/solid_angle.cpp).
#include "polygon.glsl"

// The signed solid angle of the spherical triangle (a, b, c), positive counter-clockwise seen from
// the centre. Van Oosterom & Strackee (1983):
//   tan(Omega/2) = det[a,b,c] / (|a||b||c| + (a.b)|c| + (b.c)|a| + (c.a)|b|),
// evaluated with atan2 (signed, and right above pi), with det computed as det[a, b-a, c-a] so that
// tiny triangles (1e-10 sr) keep their relative precision. The library's positive orientation is
// det < 0, hence the minus sign.
#ifndef SHCLIP_TRIANGLE_SOLID_ANGLE
#define SHCLIP_TRIANGLE_SOLID_ANGLE
float shclip_triangle_solid_angle(vec3 a, vec3 b, vec3 c) {
  float numerator = -shclip_determinant(a, b - a, c - a);
  float la = shclip_length(a), lb = shclip_length(b), lc = shclip_length(c);
  float denominator = la * lb * lc + shclip_dot(a, b) * lc + shclip_dot(b, c) * la + shclip_dot(c, a) * lb;
  return 2.0 * shclip_atan2(numerator, denominator);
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
  vec3 vector_area = vec3(0.0);
  for (int i = 0; i < polygon.size; ++i)
    vector_area += cross(shclip_normalize(polygon.vertices[i]),
                         shclip_normalize(polygon.vertices[shclip_next_vertex_index(i, polygon.size)]));
  bool central_apex = !in_open_hemisphere && shclip_dot(vector_area, vector_area) > 0.0;
  vec3 apex = central_apex ? -shclip_normalize(vector_area) : polygon.vertices[0];
  int first = central_apex ? 0 : 1;
  float solid_angle = 0.0;
  for (int i = first; i < polygon.size - first; ++i)  // v0's fan: i = 1 .. n-2; else all n edges
    solid_angle += shclip_triangle_solid_angle(apex, polygon.vertices[i],
                                               polygon.vertices[shclip_next_vertex_index(i, polygon.size)]);
  if (solid_angle < 0.0 && !in_open_hemisphere) solid_angle += 4.0 * SHCLIP_PI;
  return shclip_polygon_is_empty(polygon) ? 0.0 : solid_angle;
}
#endif
