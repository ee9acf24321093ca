// shclip GLSL library: clipping a polygon to the hemisphere around a normal (port of
// cpu_reference/horizon_clipping.cpp).
#include "polygon.glsl"

// Keeps the part of the polygon with dot(normal, x) >= 0 (the horizon of a surface, or the positive
// half of a clamped lobe). Sutherland & Hodgman (1974) against the one plane through the centre: a
// general loop over edges, not a case table, so convex and concave polygons with any number of
// crossings are handled (a concave polygon may come out as several pieces joined by edges along
// the horizon; their contributions to every boundary integral cancel). A crossing edge is cut where
// the great-circle arc meets the horizon: the chord a + t (b - a), t = (n.a)/(n.a - n.b), projects
// onto the arc, so no normalisation is needed. Defined for polygons in an open hemisphere.
// Returns an empty polygon when nothing is above the horizon, for a zero or non-finite normal, and
// (instead of the C++ reference's exception) if the result would exceed
// SHCLIP_MAX_CLIPPED_POLYGON_VERTICES (impossible for up to two clips of a valid input).
#ifndef SHCLIP_CLIP_POLYGON_TO_HEMISPHERE
#define SHCLIP_CLIP_POLYGON_TO_HEMISPHERE
ShclipPolygon shclip_clip_polygon_to_hemisphere(ShclipPolygon polygon, vec3 normal) {
  // No early return inside the loop (see shclip_make_polygon). A clipped polygon of n vertices
  // has at most 4n/3 vertices (kept ones plus two crossings per run of kept ones), within the
  // capacity; the size check below only guards the writes.
  ShclipPolygon clipped = shclip_empty_polygon();
  bool valid_normal = shclip_is_finite(normal) && !(normal.x == 0.0 && normal.y == 0.0 && normal.z == 0.0);
  vec3 n = shclip_rescale_by_power_of_two(valid_normal ? normal : vec3(0.0, 0.0, 1.0));
  int size = 0;
  int count = valid_normal ? polygon.size : 0;
  for (int i = 0; i < count; ++i) {
    vec3 a = polygon.vertices[i];
    vec3 b = polygon.vertices[shclip_next_vertex_index(i, count)];
    float height_a = shclip_dot(n, a), height_b = shclip_dot(n, b);
    if (height_a >= 0.0) {
      if (size < SHCLIP_MAX_CLIPPED_POLYGON_VERTICES) clipped.vertices[size] = a;
      ++size;
    }
    if ((height_a > 0.0 && height_b < 0.0) || (height_a < 0.0 && height_b > 0.0)) {
      float t = height_a / (height_a - height_b);
      if (size < SHCLIP_MAX_CLIPPED_POLYGON_VERTICES) clipped.vertices[size] = shclip_rescale_by_power_of_two(a + t * (b - a));
      ++size;
    }
  }
  clipped.size = size < 3 || size > SHCLIP_MAX_CLIPPED_POLYGON_VERTICES ? 0 : size;
  return clipped;
}
#endif
