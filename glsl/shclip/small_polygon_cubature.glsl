// shclip GLSL library: the small-polygon rule (port of cpu_reference/small_polygon_cubature.*).
//
// Why: boundary formulas sum edge terms of size ~perimeter to a result of size ~area, so a polygon
// of angular size r loses a factor ~1/r of relative precision (in float a 3e-6 sr polygon loses
// ~1e-4). A product Gauss rule on the polygon's fan triangles has no such cancellation. On a
// triangle of angular size r the integrand (degree < N on the sphere, times the smooth Jacobian of
// the central projection) varies on the scale 1/N, and a q x q Gauss-Legendre rule on the
// Duffy-collapsed square integrates polynomials of degree 2q-1 exactly, so its error falls like
// ((N + c) r)^(2q) / (2q)!, c ~ 4. With q = 6 the float error is ~5e-7 (rounding) for
// (N + 4) r <= 4 (measured on the C++ reference), which is the switch used here. As in the C++
// reference (float path): 4 < (N + 4) r <= 8 with r <= 0.3 splits each fan triangle into 4
// (level 1), and thin polygons (slivers) use the thin-polygon rule (level 2): each fan triangle
// cut by longest-edge bisection into pieces of longest chord <= 4 / (N + 4), when the width
// w = 4 area / perimeter predicts a boundary-formula error 8 eps / w above 1e-5 and at most 256
// pieces are needed. The fan triangles' orientation is evaluated error-free (the C++ reference
// uses a wider type): a sliver's triple product would otherwise lose a factor length / width.
#include "error_free_arithmetic.glsl"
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

#define SHCLIP_SMALL_POLYGON_SPLIT_MAX_RADIUS 0.3
#define SHCLIP_THIN_POLYGON_LEVEL 2
#define SHCLIP_THIN_POLYGON_MAX_PIECES 256.0
#define SHCLIP_THIN_POLYGON_MAX_CHORD 1.7320508075688772  // sqrt 3: a fan triangle of 120 degrees
#define SHCLIP_THIN_POLYGON_ERROR_FACTOR 8.0
#define SHCLIP_THIN_POLYGON_ERROR_LIMIT 1e-5
// Depth-first bisection keeps one piece per level (plus one); a piece still too long when the
// stack is full, or when its fan triangle already has 256 pieces, is integrated as it is (a bound
// on the cost whatever the input).
#define SHCLIP_THIN_POLYGON_STACK_SIZE 24

// True when the thin-polygon rule applies (C++: thin_polygon_rule_applies, float). The width
// w = 4 |Omega| / perimeter (chords), Omega summed over the fan triangles as 2 det / den (first-order
// Van Oosterom-Strackee); a fan triangle of pi or more (den <= 0) or spanning more than 120 degrees
// (its planar triangle may pass near the centre) rules it out; per fan triangle the pieces its
// bisection needs, ~2 (L / size) (h / size).
#ifndef SHCLIP_THIN_POLYGON_RULE_APPLIES
#define SHCLIP_THIN_POLYGON_RULE_APPLIES
bool shclip_thin_polygon_rule_applies(ShclipPolygon polygon, int order) {
  float piece_size = SHCLIP_SMALL_POLYGON_THRESHOLD / float(order + SHCLIP_SMALL_POLYGON_ORDER_OFFSET);
  vec3 apex = shclip_normalize(polygon.vertices[0]);
  float perimeter = 0.0;
  for (int i = 0; i < polygon.size; ++i)
    perimeter += shclip_length(shclip_normalize(polygon.vertices[shclip_next_vertex_index(i, polygon.size)]) -
                               shclip_normalize(polygon.vertices[i]));
  float solid_angle = 0.0, pieces = 0.0;
  bool fat = false;
  for (int i = 1; i + 1 < polygon.size; ++i) {
    vec3 b = shclip_normalize(polygon.vertices[i]), c = shclip_normalize(polygon.vertices[i + 1]);
    float denominator = 1.0 + shclip_dot(apex, b) + shclip_dot(b, c) + shclip_dot(c, apex);
    float longest = max(shclip_length(b - apex), max(shclip_length(c - apex), shclip_length(c - b)));
    fat = fat || !(denominator > 0.0) || !(longest <= SHCLIP_THIN_POLYGON_MAX_CHORD);
    float area = 2.0 * shclip_determinant(apex, b - apex, c - apex) / (denominator > 0.0 ? denominator : 1.0);
    solid_angle += area;
    float height = longest > 0.0 ? 2.0 * abs(area) / longest : 0.0;
    pieces += longest > 0.0 ? 2.0 * ceil(longest / piece_size) * max(1.0, ceil(height / piece_size)) : 0.0;
  }
  float width = 4.0 * abs(solid_angle) / perimeter;
  float predicted_error = SHCLIP_THIN_POLYGON_ERROR_FACTOR * SHCLIP_FLOAT_EPSILON / width;
  return !fat && perimeter > 0.0 && predicted_error > SHCLIP_THIN_POLYGON_ERROR_LIMIT &&
         pieces <= SHCLIP_THIN_POLYGON_MAX_PIECES;
}
#endif

// -1: the boundary formulas; 0: one 6 x 6 rule per fan triangle ((N + 4) r <= 4); 1: four per fan
// triangle (4 < (N + 4) r <= 8, r <= 0.3); 2: the thin-polygon rule (C++:
// small_polygon_subdivision_level, float).
#ifndef SHCLIP_SMALL_POLYGON_SUBDIVISION_LEVEL
#define SHCLIP_SMALL_POLYGON_SUBDIVISION_LEVEL
int shclip_small_polygon_subdivision_level(ShclipPolygon polygon, int order) {
  if (shclip_polygon_is_empty(polygon)) return -1;
  float radius = shclip_polygon_radius_about_first_vertex(polygon);
  float size = float(order + SHCLIP_SMALL_POLYGON_ORDER_OFFSET) * radius;
  if (size <= SHCLIP_SMALL_POLYGON_THRESHOLD) return 0;
  if (size <= 2.0 * SHCLIP_SMALL_POLYGON_THRESHOLD && radius <= SHCLIP_SMALL_POLYGON_SPLIT_MAX_RADIUS) return 1;
  return shclip_thin_polygon_rule_applies(polygon, order) ? SHCLIP_THIN_POLYGON_LEVEL : -1;
}
#endif

// True when some level of the rule applies.
#ifndef SHCLIP_SMALL_POLYGON_RULE_APPLIES
#define SHCLIP_SMALL_POLYGON_RULE_APPLIES
bool shclip_small_polygon_rule_applies(ShclipPolygon polygon, int order) {
  return shclip_small_polygon_subdivision_level(polygon, order) >= 0;
}
#endif

// The orientation -det[apex, b - apex, c - apex] of a fan triangle (det < 0 is positive), to about
// an ulp of the result even for a sliver, whose triple product has terms ~L^2 against a result
// ~L w. The differences are split exactly into high and low parts (TwoSum); det[apex, high, high]
// is summed error-free (TwoProduct, then a compensated sum of its 15 parts); the low parts'
// cross terms are small enough to add plainly.
#ifndef SHCLIP_FAN_TRIANGLE_ORIENTATION
#define SHCLIP_FAN_TRIANGLE_ORIENTATION
float shclip_fan_triangle_orientation(vec3 apex, vec3 b, vec3 c) {
  vec2 dx1 = shclip_two_sum(b.x, -apex.x), dy1 = shclip_two_sum(b.y, -apex.y), dz1 = shclip_two_sum(b.z, -apex.z);
  vec2 dx2 = shclip_two_sum(c.x, -apex.x), dy2 = shclip_two_sum(c.y, -apex.y), dz2 = shclip_two_sum(c.z, -apex.z);
  vec3 high1 = vec3(dx1.x, dy1.x, dz1.x), low1 = vec3(dx1.y, dy1.y, dz1.y);
  vec3 high2 = vec3(dx2.x, dy2.x, dz2.x), low2 = vec3(dx2.y, dy2.y, dz2.y);
  // (high1 x high2)_k = p - q, each product exact as two floats.
  vec2 p[3], q[3];
  p[0] = shclip_two_product(high1.y, high2.z);
  q[0] = shclip_two_product(high1.z, high2.y);
  p[1] = shclip_two_product(high1.z, high2.x);
  q[1] = shclip_two_product(high1.x, high2.z);
  p[2] = shclip_two_product(high1.x, high2.y);
  q[2] = shclip_two_product(high1.y, high2.x);
  float a[3];
  a[0] = apex.x;
  a[1] = apex.y;
  a[2] = apex.z;
  vec2 sum = vec2(0.0, 0.0);
  for (int k = 0; k < 3; ++k) {
    vec2 ap = shclip_two_product(a[k], p[k].x), aq = shclip_two_product(a[k], q[k].x);
    sum = shclip_compensated_add(sum, ap.x);
    sum = shclip_compensated_add(sum, ap.y);
    sum = shclip_compensated_add(sum, -aq.x);
    sum = shclip_compensated_add(sum, -aq.y);
    sum = shclip_compensated_add(sum, a[k] * (p[k].y - q[k].y));
  }
  sum = shclip_compensated_add(sum, shclip_determinant(apex, low1, high2));
  sum = shclip_compensated_add(sum, shclip_determinant(apex, high1, low2));
  return -(sum.x + sum.y);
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

// A piece of a fan triangle: a triangle (corner0, corner1, corner2) in its (s, t) parameter plane.
#ifndef SHCLIP_SMALL_POLYGON_PIECE
#define SHCLIP_SMALL_POLYGON_PIECE
struct ShclipSmallPolygonPiece {
  vec2 corner0, corner1, corner2;
};
#endif

// Node (a, b) of the piece q of the fan triangle (apex, apex + edge1, apex + edge2), whose
// orientation is -det[apex, edge1, edge2]; area_factor is q's area over the whole triangle's. The
// planar triangle through the three vertices maps onto the spherical triangle by central
// projection; at p = A + s (B - A) + t (C - A) the solid-angle element is det[A, B, C] / |p|^3
// ds dt. Duffy collapse of the unit square onto the unit triangle: (u, v) = (xi, (1 - xi) eta),
// du dv = (1 - xi) dxi deta; then the affine map onto the piece.
#ifndef SHCLIP_SMALL_POLYGON_NODE
#define SHCLIP_SMALL_POLYGON_NODE
ShclipCubatureNode shclip_small_polygon_node(vec3 apex, vec3 edge1, vec3 edge2, float orientation,
                                             ShclipSmallPolygonPiece q, float area_factor, int a, int b) {
  float xi = shclip_gauss_legendre_nodes[a];
  float u = xi, v = (1.0 - xi) * shclip_gauss_legendre_nodes[b];
  float s = q.corner0.x + u * (q.corner1.x - q.corner0.x) + v * (q.corner2.x - q.corner0.x);
  float t = q.corner0.y + u * (q.corner1.y - q.corner0.y) + v * (q.corner2.y - q.corner0.y);
  vec3 p = apex + s * edge1 + t * edge2;
  float point_length = shclip_length(p);
  float weight = shclip_gauss_legendre_weights[a] * shclip_gauss_legendre_weights[b] * (1.0 - xi) * area_factor *
                 orientation / (point_length * point_length * point_length);
  return ShclipCubatureNode(p / point_length, weight);
}
#endif

// Walks the rule's pieces, as the C++ reference does (for_each_small_polygon_node,
// for_each_thin_polygon_node): fan triangle by fan triangle, each whole (level 0), in 4 (level 1),
// or, at level 2, cut until every piece's longest chord is at most piece_size: a needle (shortest
// edge <= piece_size / 2) into strips parallel to that edge, a sliver at the foot of its third
// vertex, a fat piece at the midpoint of its longest edge, depth first.
// shclip_next_small_polygon_piece returns the cursor moved to the next piece (has_piece false at
// the end): structs are passed by value, as everywhere in the library.
#ifndef SHCLIP_SMALL_POLYGON_CURSOR
#define SHCLIP_SMALL_POLYGON_CURSOR
#define SHCLIP_THIN_POLYGON_MAX_LEAVES 512  // pieces per fan triangle at most (2 x the limit above)
struct ShclipSmallPolygonCursor {
  int level;
  float piece_size;
  int fan;  // the fan triangle (apex, v_fan, v_fan+1)
  vec3 apex, edge1, edge2;
  float orientation;
  ShclipSmallPolygonPiece stack[SHCLIP_THIN_POLYGON_STACK_SIZE];
  int top;
  int leaves;  // pieces of the current fan triangle handed out so far
  // Strips being handed out: strip_count strips from strip_tip toward the edge strip_a -> strip_b;
  // strip_next is the next piece of the sequence (2 strip_count - 1 pieces).
  int strip_count, strip_next;
  vec2 strip_tip, strip_a, strip_b;
  bool has_piece;
  ShclipSmallPolygonPiece piece;
  float area_factor;
};

ShclipSmallPolygonCursor shclip_begin_small_polygon_pieces(ShclipPolygon polygon, int order) {
  ShclipSmallPolygonCursor cursor;
  cursor.level = max(shclip_small_polygon_subdivision_level(polygon, order), 0);
  cursor.piece_size = SHCLIP_SMALL_POLYGON_THRESHOLD / float(order + SHCLIP_SMALL_POLYGON_ORDER_OFFSET);
  cursor.fan = 0;
  cursor.apex = polygon.vertices[0];
  cursor.edge1 = vec3(0.0);
  cursor.edge2 = vec3(0.0);
  cursor.orientation = 0.0;
  cursor.top = 0;
  cursor.leaves = 0;
  cursor.strip_count = 0;
  cursor.strip_next = 0;
  cursor.has_piece = false;
  cursor.area_factor = 0.0;
  return cursor;
}

// Point m / strip_count of the way from the strip tip to corner (toward_a ? a : b).
vec2 shclip_strip_point(ShclipSmallPolygonCursor cursor, int m, bool toward_a) {
  float u = float(m) / float(cursor.strip_count);
  vec2 target = toward_a ? cursor.strip_a : cursor.strip_b;
  return vec2(cursor.strip_tip.x + u * (target.x - cursor.strip_tip.x),
              cursor.strip_tip.y + u * (target.y - cursor.strip_tip.y));
}

ShclipSmallPolygonCursor shclip_next_small_polygon_piece(ShclipPolygon polygon, ShclipSmallPolygonCursor cursor) {
  cursor.has_piece = false;
  bool done = false;
  while (!cursor.has_piece && !done) {
    if (cursor.strip_next < 2 * cursor.strip_count - 1) {
      // Piece j of the strips: j = 0 the tip triangle (tip, A_1, B_1); then per strip m >= 2 the
      // pieces (A_m-1, A_m, B_m) and (A_m-1, B_m, B_m-1), A and B the points toward a and b.
      int j = cursor.strip_next;
      int m = j == 0 ? 1 : 1 + (j + 1) / 2;
      bool first = j == 0 || j % 2 == 1;
      vec2 previous_a = m == 1 ? cursor.strip_tip : shclip_strip_point(cursor, m - 1, true);
      vec2 previous_b = m == 1 ? cursor.strip_tip : shclip_strip_point(cursor, m - 1, false);
      vec2 point_a = shclip_strip_point(cursor, m, true), point_b = shclip_strip_point(cursor, m, false);
      cursor.piece = first ? ShclipSmallPolygonPiece(previous_a, point_a, point_b)
                           : ShclipSmallPolygonPiece(previous_a, point_b, previous_b);
      cursor.strip_next += 1;
      cursor.has_piece = true;
    } else if (cursor.top == 0) {
      // The next fan triangle (one with orientation 0 contributes nothing and is skipped).
      cursor.fan += 1;
      cursor.leaves = 0;
      done = cursor.fan + 1 >= polygon.size;
      if (!done) {
        vec3 b = polygon.vertices[cursor.fan], c = polygon.vertices[cursor.fan + 1];
        cursor.edge1 = b - cursor.apex;
        cursor.edge2 = c - cursor.apex;
        cursor.orientation = shclip_fan_triangle_orientation(cursor.apex, b, c);
        if (cursor.orientation != 0.0 && cursor.level == 1) {
          // The four midpoint pieces of the parameter triangle (an exact tiling), stacked so that
          // they come out in the C++ reference's order.
          cursor.stack[3] = ShclipSmallPolygonPiece(vec2(0.0, 0.0), vec2(0.5, 0.0), vec2(0.0, 0.5));
          cursor.stack[2] = ShclipSmallPolygonPiece(vec2(0.5, 0.0), vec2(1.0, 0.0), vec2(0.5, 0.5));
          cursor.stack[1] = ShclipSmallPolygonPiece(vec2(0.0, 0.5), vec2(0.5, 0.5), vec2(0.0, 1.0));
          cursor.stack[0] = ShclipSmallPolygonPiece(vec2(0.5, 0.5), vec2(0.0, 0.5), vec2(0.5, 0.0));
          cursor.top = 4;
        } else if (cursor.orientation != 0.0) {
          cursor.stack[0] = ShclipSmallPolygonPiece(vec2(0.0, 0.0), vec2(1.0, 0.0), vec2(0.0, 1.0));
          cursor.top = 1;
        }
      }
    } else {
      cursor.top -= 1;
      ShclipSmallPolygonPiece q = cursor.stack[cursor.top];
      vec2 corner[3];
      corner[0] = q.corner0;
      corner[1] = q.corner1;
      corner[2] = q.corner2;
      vec3 direction[3];
      float chord[3];
      int longest = 0, shortest = 0;  // edge k runs from corner k to corner k + 1
      bool thin_level = cursor.level == SHCLIP_THIN_POLYGON_LEVEL;
      for (int k = 0; k < 3; ++k)
        direction[k] = thin_level ? shclip_normalize(cursor.apex + corner[k].x * cursor.edge1 +
                                                     corner[k].y * cursor.edge2)
                                  : vec3(0.0);
      for (int k = 0; k < 3; ++k) {
        chord[k] = shclip_length(direction[(k + 1) % 3] - direction[k]);
        longest = chord[k] > chord[longest] ? k : longest;
        shortest = chord[k] < chord[shortest] ? k : shortest;
      }
      int room = SHCLIP_THIN_POLYGON_MAX_LEAVES - cursor.leaves - cursor.top;
      bool split = thin_level && chord[longest] > cursor.piece_size && room >= 3;
      bool strips = split && chord[shortest] <= cursor.piece_size / 2.0;
      bool bisect = split && !strips && cursor.top + 2 <= SHCLIP_THIN_POLYGON_STACK_SIZE;
      if (strips) {
        // Strips parallel to the short edge a -> b, from the tip c.
        int a = shortest, b = (shortest + 1) % 3, c = (shortest + 2) % 3;
        float far = max(chord[c], chord[b]);  // the edges c -> a and b -> c
        int count = min(int(ceil(far / (cursor.piece_size - chord[shortest]))), (room + 1) / 2);
        cursor.strip_count = count;
        cursor.strip_next = 0;
        cursor.strip_tip = corner[c];
        cursor.strip_a = corner[a];
        cursor.strip_b = corner[b];
        cursor.leaves += 2 * count - 1;
      } else if (bisect) {
        // Split the longest edge (corners a -> b, opposite corner c) at m, (c, a, m) and (c, m, b)
        // tiling q: at the foot of c for a sliver, else at the midpoint.
        int a = longest, b = (longest + 1) % 3, c = (longest + 2) % 3;
        vec3 along = direction[b] - direction[a], to_c = direction[c] - direction[a];
        float height = shclip_length(cross(along, to_c)) / chord[longest];
        float foot = shclip_dot(to_c, along) / (chord[longest] * chord[longest]);
        float f = height <= cursor.piece_size / 2.0 ? min(max(foot, 0.05), 0.95) : 0.5;
        vec2 middle = vec2(corner[a].x + f * (corner[b].x - corner[a].x), corner[a].y + f * (corner[b].y - corner[a].y));
        cursor.stack[cursor.top] = ShclipSmallPolygonPiece(corner[c], corner[a], middle);
        cursor.stack[cursor.top + 1] = ShclipSmallPolygonPiece(corner[c], middle, corner[b]);
        cursor.top += 2;
      } else {
        cursor.piece = q;
        cursor.leaves += 1;
        cursor.has_piece = true;
      }
    }
  }
  ShclipSmallPolygonPiece q = cursor.piece;
  cursor.area_factor = abs((q.corner1.x - q.corner0.x) * (q.corner2.y - q.corner0.y) -
                           (q.corner2.x - q.corner0.x) * (q.corner1.y - q.corner0.y));
  return cursor;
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

// Node node_index (a * 6 + b) of the cursor's current piece.
#ifndef SHCLIP_SMALL_POLYGON_CURSOR_NODE
#define SHCLIP_SMALL_POLYGON_CURSOR_NODE
ShclipCubatureNode shclip_small_polygon_cursor_node(ShclipSmallPolygonCursor cursor, int node_index) {
  int a = node_index / SHCLIP_SMALL_POLYGON_GAUSS_POINTS, b = node_index % SHCLIP_SMALL_POLYGON_GAUSS_POINTS;
  return shclip_small_polygon_node(cursor.apex, cursor.edge1, cursor.edge2, cursor.orientation, cursor.piece,
                                   cursor.area_factor, a, b);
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
  int node_count = shclip_small_polygon_node_count(order);
  ShclipSmallPolygonCursor cursor =
      shclip_next_small_polygon_piece(polygon, shclip_begin_small_polygon_pieces(polygon, order));
  while (cursor.has_piece) {
    for (int node_index = 0; node_index < node_count; ++node_index) {
      ShclipCubatureNode node = shclip_small_polygon_cursor_node(cursor, node_index);
      shclip_evaluate_spherical_harmonics(order, node.direction, values);
      for (int k = 0; k < count; ++k) basis_integrals[k] += node.weight * values[k];
    }
    cursor = shclip_next_small_polygon_piece(polygon, cursor);
  }
}
#endif

// S_l(axis) = integral of P_l(axis . u) for l < order by the rule (0 beyond).
#ifndef SHCLIP_SMALL_POLYGON_ZONAL_INTEGRALS
#define SHCLIP_SMALL_POLYGON_ZONAL_INTEGRALS
void shclip_small_polygon_zonal_integrals(ShclipPolygon polygon, vec3 axis, int order,
                                          out float zonal_integrals[SHCLIP_MAX_ORDER]) {
  for (int l = 0; l < SHCLIP_MAX_ORDER; ++l) zonal_integrals[l] = 0.0;
  int node_count = shclip_small_polygon_node_count(order);
  ShclipSmallPolygonCursor cursor =
      shclip_next_small_polygon_piece(polygon, shclip_begin_small_polygon_pieces(polygon, order));
  while (cursor.has_piece) {
    for (int node_index = 0; node_index < node_count; ++node_index) {
      ShclipCubatureNode node = shclip_small_polygon_cursor_node(cursor, node_index);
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
    cursor = shclip_next_small_polygon_piece(polygon, cursor);
  }
}
#endif
