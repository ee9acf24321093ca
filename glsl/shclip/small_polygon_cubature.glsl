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
// w = 4 area / perimeter predicts a boundary-formula error max(10, 1.5 N) eps / w above 1e-5 (the
// C++ float error grows with the order, and the drivers' rounding adds up to 1.5x: C++
// thin_polygon_error_factor) and at most 256 pieces are needed. The fan triangles' orientation is evaluated error-free (the C++ reference
// uses a wider type): a sliver's triple product would otherwise lose a factor length / width.
#include "error_free_arithmetic.glsl"
#include "polygon.glsl"
#include "spherical_harmonics.glsl"
#include "generated/quadrature_tables.glsl"

#define SHCLIP_SMALL_POLYGON_ORDER_OFFSET 4
#define SHCLIP_SMALL_POLYGON_THRESHOLD 4.0
// A piece's 6 x 6 nodes are integrated four at a time (spherical_harmonics.glsl's sum for four
// directions): 9 groups.
#define SHCLIP_SMALL_POLYGON_NODES_PER_GROUP 4
#if (SHCLIP_SMALL_POLYGON_GAUSS_POINTS * SHCLIP_SMALL_POLYGON_GAUSS_POINTS) % SHCLIP_SMALL_POLYGON_NODES_PER_GROUP != 0
#error "the small-polygon rule's node count must be a multiple of SHCLIP_SMALL_POLYGON_NODES_PER_GROUP"
#endif
#define SHCLIP_SMALL_POLYGON_NODE_GROUPS \
  (SHCLIP_SMALL_POLYGON_GAUSS_POINTS * SHCLIP_SMALL_POLYGON_GAUSS_POINTS / SHCLIP_SMALL_POLYGON_NODES_PER_GROUP)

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
#define SHCLIP_THIN_POLYGON_ERROR_FACTOR 10.0
#define SHCLIP_THIN_POLYGON_ERROR_FACTOR_PER_ORDER 1.5
#define SHCLIP_THIN_POLYGON_ERROR_LIMIT 1e-5
// A piece still too long when two more pending halves would not fit (see the cursor below), or
// when its fan triangle already has 512 pieces, is integrated as it is (a bound on the cost
// whatever the input).

// True when the thin-polygon rule applies (C++: thin_polygon_rule_applies, float). The width
// w = 4 |Omega| / perimeter (chords), Omega summed over the fan triangles as 2 det / den (first-order
// Van Oosterom-Strackee); a fan triangle of pi or more (den <= 0) or spanning more than 120 degrees
// (its planar triangle may pass near the centre) rules it out; per fan triangle the pieces its
// bisection needs, ~2 (L / size) (h / size).
// shclip_thin_polygon_pieces returns that estimate of the pieces where the rule applies, else -1.
#ifndef SHCLIP_THIN_POLYGON_RULE_APPLIES
#define SHCLIP_THIN_POLYGON_RULE_APPLIES
float shclip_thin_polygon_pieces(ShclipPolygon polygon, int order) {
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
  float error_factor = max(SHCLIP_THIN_POLYGON_ERROR_FACTOR, SHCLIP_THIN_POLYGON_ERROR_FACTOR_PER_ORDER * float(order));
  float predicted_error = error_factor * SHCLIP_FLOAT_EPSILON / width;
  bool applies = !fat && perimeter > 0.0 && predicted_error > SHCLIP_THIN_POLYGON_ERROR_LIMIT &&
                 pieces <= SHCLIP_THIN_POLYGON_MAX_PIECES;
  return applies ? pieces : -1.0;
}

bool shclip_thin_polygon_rule_applies(ShclipPolygon polygon, int order) {
  return shclip_thin_polygon_pieces(polygon, order) >= 0.0;
}
#endif

// SHCLIP_SMALL_POLYGON_LOOP_BUDGET (not defined by default): the most loop iterations one call of
// the rule may take. For CPU drivers: Mesa's llvmpipe and lavapipe end every loop of a shader
// invocation once all its loops together have iterated 65535 times (gallivm's
// LP_MAX_TGSI_LOOP_ITERATIONS, one counter for the whole shader, counted per SIMD group of
// invocations), and the whole group then computes wrong results without any error. Where it is
// defined, a polygon whose rule would take more iterations uses the boundary formulas instead (in
// float they lose ~eps / r on a polygon of angular size r). host/gpu_compute sets it for CPU drivers.
// Loop iterations of one piece: 36 nodes, four per iteration of the node loop, each group summing
// the SH basis in place (spherical_harmonics.glsl, four directions at once: N iterations of its m
// loop; for each m, bands m + 2 .. N - 1 four per iteration, sum over k = 1 .. N - 2 of
// ceil(k / 4) = (q + 1)(2 q + r) with N - 2 = 4 q + r), one more for the node loop, plus the walk
// to the next piece. (The zonal integrals take fewer: N - 1 per group.)
#ifndef SHCLIP_SMALL_POLYGON_LOOP_ITERATIONS
#define SHCLIP_SMALL_POLYGON_LOOP_ITERATIONS
float shclip_small_polygon_piece_loop_iterations(int order) {
  int bands = max(order - 2, 0);
  int q = bands / SHCLIP_SPHERICAL_HARMONIC_STEPS_PER_LOOP_ITERATION;
  int r = bands % SHCLIP_SPHERICAL_HARMONIC_STEPS_PER_LOOP_ITERATION;
  float group = float(order + (q + 1) * (SHCLIP_SPHERICAL_HARMONIC_STEPS_PER_LOOP_ITERATION * q / 2 + r) + 1);
  return float(SHCLIP_SMALL_POLYGON_NODE_GROUPS) * group + 64.0;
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
  int level = -1;
  float pieces = float(polygon.size - 2);  // fan triangles
  if (size <= SHCLIP_SMALL_POLYGON_THRESHOLD) {
    level = 0;
  } else if (size <= 2.0 * SHCLIP_SMALL_POLYGON_THRESHOLD && radius <= SHCLIP_SMALL_POLYGON_SPLIT_MAX_RADIUS) {
    level = 1;
    pieces *= 4.0;
  } else {
    float thin_pieces = shclip_thin_polygon_pieces(polygon, order);
    level = thin_pieces >= 0.0 ? SHCLIP_THIN_POLYGON_LEVEL : -1;
    pieces = 2.0 * thin_pieces;  // the walk may cut up to twice the estimate
  }
#if defined(SHCLIP_SMALL_POLYGON_LOOP_BUDGET)
  if (pieces * shclip_small_polygon_piece_loop_iterations(order) > float(SHCLIP_SMALL_POLYGON_LOOP_BUDGET)) level = -1;
#endif
  return level;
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
// vertex, a fat piece at the midpoint of its longest edge, depth first, in the C++ order.
// shclip_next_small_polygon_piece returns the cursor moved to the next piece (has_piece false at
// the end): structs are passed by value, as everywhere in the library.
//
// The depth-first walk keeps no stack of pieces (the C++ reference does). The piece being visited
// is named by its path from the fan triangle: bit d of `path` is 0 for the second half (c, m, b)
// of the split at depth d, which the C++ stack hands out first, and 1 for the first half
// (c, a, m). The piece is recomputed by replaying the splits along the path: a split depends on
// its piece alone, so the replay is exact, and it costs `depth` splits against a piece's 36 SH
// evaluations. `pending` counts the 0 bits: the halves still to visit, the C++ stack's height.
// Why no stack: the cursor is passed and returned by value once per piece, and a stack as deep as
// the C++ one (48 pieces of 6 floats) would be copied with it; without it the cursor is ~30 scalars.
#ifndef SHCLIP_SMALL_POLYGON_CURSOR
#define SHCLIP_SMALL_POLYGON_CURSOR
#define SHCLIP_THIN_POLYGON_MAX_LEAVES 512  // pieces per fan triangle at most (2 x the limit above)
// A split needs room for two pending halves, as in the C++ reference's 48-entry stack; and the
// path fits in 30 bits of an int (no C++ counterpart: its pieces shrink long before).
#define SHCLIP_THIN_POLYGON_MAX_PENDING 48
#define SHCLIP_THIN_POLYGON_MAX_DEPTH 30
struct ShclipSmallPolygonCursor {
  int level;
  float piece_size;
  int fan;  // the fan triangle (apex, v_fan, v_fan+1)
  vec3 apex, edge1, edge2;
  float orientation;
  int quarter;  // level 1: the next of the four quarters (4: none left)
  // The depth-first walk (levels 0 and 2): the visited piece's path and depth, the halves pending;
  // node_open: the visited piece is still to be integrated or cut; walking: a walk is under way.
  int path, depth, pending;
  bool node_open, walking;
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
  cursor.quarter = 4;
  cursor.path = 0;
  cursor.depth = 0;
  cursor.pending = 0;
  cursor.node_open = false;
  cursor.walking = false;
  cursor.leaves = 0;
  cursor.strip_count = 0;
  cursor.strip_next = 0;
  cursor.strip_tip = vec2(0.0, 0.0);
  cursor.strip_a = vec2(0.0, 0.0);
  cursor.strip_b = vec2(0.0, 0.0);
  cursor.has_piece = false;
  cursor.piece = ShclipSmallPolygonPiece(vec2(0.0, 0.0), vec2(0.0, 0.0), vec2(0.0, 0.0));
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

// Quarter k of the parameter triangle at level 1 (an exact tiling by its edges' midpoints), in the
// C++ reference's order.
ShclipSmallPolygonPiece shclip_small_polygon_quarter(int k) {
  if (k == 0) return ShclipSmallPolygonPiece(vec2(0.0, 0.0), vec2(0.5, 0.0), vec2(0.0, 0.5));
  if (k == 1) return ShclipSmallPolygonPiece(vec2(0.5, 0.0), vec2(1.0, 0.0), vec2(0.5, 0.5));
  if (k == 2) return ShclipSmallPolygonPiece(vec2(0.0, 0.5), vec2(0.5, 0.5), vec2(0.0, 1.0));
  return ShclipSmallPolygonPiece(vec2(0.5, 0.5), vec2(0.0, 0.5), vec2(0.5, 0.0));
}

// The piece with its corners renumbered from corner k: (k, k + 1, k + 2).
ShclipSmallPolygonPiece shclip_rotate_piece(ShclipSmallPolygonPiece q, int k) {
  if (k == 1) return ShclipSmallPolygonPiece(q.corner1, q.corner2, q.corner0);
  if (k == 2) return ShclipSmallPolygonPiece(q.corner2, q.corner0, q.corner1);
  return q;
}

// A piece's corners on the sphere, its edges' chords (edge k from corner k to corner k + 1) and
// its first longest and first shortest edge, as the C++ reference picks them.
struct ShclipThinPieceShape {
  vec3 direction0, direction1, direction2;
  float chord0, chord1, chord2;
  int longest, shortest;
};

ShclipThinPieceShape shclip_thin_piece_shape(ShclipSmallPolygonCursor cursor, ShclipSmallPolygonPiece q) {
  ShclipThinPieceShape shape;
  shape.direction0 = shclip_normalize(cursor.apex + q.corner0.x * cursor.edge1 + q.corner0.y * cursor.edge2);
  shape.direction1 = shclip_normalize(cursor.apex + q.corner1.x * cursor.edge1 + q.corner1.y * cursor.edge2);
  shape.direction2 = shclip_normalize(cursor.apex + q.corner2.x * cursor.edge1 + q.corner2.y * cursor.edge2);
  shape.chord0 = shclip_length(shape.direction1 - shape.direction0);
  shape.chord1 = shclip_length(shape.direction2 - shape.direction1);
  shape.chord2 = shclip_length(shape.direction0 - shape.direction2);
  shape.longest = 0;
  if (shape.chord1 > shape.chord0) shape.longest = 1;
  if (shape.chord2 > (shape.longest == 1 ? shape.chord1 : shape.chord0)) shape.longest = 2;
  shape.shortest = 0;
  if (shape.chord1 < shape.chord0) shape.shortest = 1;
  if (shape.chord2 < (shape.shortest == 1 ? shape.chord1 : shape.chord0)) shape.shortest = 2;
  return shape;
}

vec3 shclip_thin_piece_direction(ShclipThinPieceShape shape, int k) {
  return k == 0 ? shape.direction0 : (k == 1 ? shape.direction1 : shape.direction2);
}

float shclip_thin_piece_chord(ShclipThinPieceShape shape, int k) {
  return k == 0 ? shape.chord0 : (k == 1 ? shape.chord1 : shape.chord2);
}

// A half of q split at its longest edge (corners a -> b, opposite corner c) at m: the first half
// (c, a, m) or the second (c, m, b); m is at the foot of c for a sliver, else the midpoint.
ShclipSmallPolygonPiece shclip_thin_piece_half(ShclipSmallPolygonCursor cursor, ShclipSmallPolygonPiece q,
                                               ShclipThinPieceShape shape, bool first) {
  int a = shape.longest, b = (a + 1) % 3, c = (a + 2) % 3;
  ShclipSmallPolygonPiece r = shclip_rotate_piece(q, a);  // corners a, b, c
  float longest_chord = shclip_thin_piece_chord(shape, a);
  vec3 along = shclip_thin_piece_direction(shape, b) - shclip_thin_piece_direction(shape, a);
  vec3 to_c = shclip_thin_piece_direction(shape, c) - shclip_thin_piece_direction(shape, a);
  float height = shclip_length(cross(along, to_c)) / longest_chord;
  float foot = shclip_dot(to_c, along) / (longest_chord * longest_chord);
  float f = height <= cursor.piece_size / 2.0 ? min(max(foot, 0.05), 0.95) : 0.5;
  vec2 middle = vec2(r.corner0.x + f * (r.corner1.x - r.corner0.x), r.corner0.y + f * (r.corner1.y - r.corner0.y));
  return first ? ShclipSmallPolygonPiece(r.corner2, r.corner0, middle)
               : ShclipSmallPolygonPiece(r.corner2, middle, r.corner1);
}

// The visited piece: the fan triangle's parameter triangle, split along the path.
ShclipSmallPolygonPiece shclip_thin_piece_on_path(ShclipSmallPolygonCursor cursor) {
  ShclipSmallPolygonPiece q = ShclipSmallPolygonPiece(vec2(0.0, 0.0), vec2(1.0, 0.0), vec2(0.0, 1.0));
  for (int d = 0; d < cursor.depth; ++d)
    q = shclip_thin_piece_half(cursor, q, shclip_thin_piece_shape(cursor, q), ((cursor.path >> d) & 1) == 1);
  return q;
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
    } else if (cursor.quarter < 4) {
      cursor.piece = shclip_small_polygon_quarter(cursor.quarter);
      cursor.quarter += 1;
      cursor.has_piece = true;
    } else if (cursor.node_open) {
      // Integrate the visited piece, cut it into strips, or split it and visit its second half.
      cursor.node_open = false;
      ShclipSmallPolygonPiece q = shclip_thin_piece_on_path(cursor);
      bool strips = false, bisect = false;
      if (cursor.level == SHCLIP_THIN_POLYGON_LEVEL) {
        ShclipThinPieceShape shape = shclip_thin_piece_shape(cursor, q);
        float shortest_chord = shclip_thin_piece_chord(shape, shape.shortest);
        int room = SHCLIP_THIN_POLYGON_MAX_LEAVES - cursor.leaves - cursor.pending;
        bool split = shclip_thin_piece_chord(shape, shape.longest) > cursor.piece_size && room >= 3;
        strips = split && shortest_chord <= cursor.piece_size / 2.0;
        bisect = split && !strips && cursor.pending + 2 <= SHCLIP_THIN_POLYGON_MAX_PENDING &&
                 cursor.depth < SHCLIP_THIN_POLYGON_MAX_DEPTH;
        if (strips) {
          // Strips parallel to the short edge a -> b, from the tip c.
          int a = shape.shortest, b = (a + 1) % 3, c = (a + 2) % 3;
          ShclipSmallPolygonPiece r = shclip_rotate_piece(q, a);  // corners a, b, c
          float far = max(shclip_thin_piece_chord(shape, c), shclip_thin_piece_chord(shape, b));  // c -> a, b -> c
          int count = min(int(ceil(far / (cursor.piece_size - shortest_chord))), (room + 1) / 2);
          cursor.strip_count = count;
          cursor.strip_next = 0;
          cursor.strip_tip = r.corner2;
          cursor.strip_a = r.corner0;
          cursor.strip_b = r.corner1;
          cursor.leaves += 2 * count - 1;
        } else if (bisect) {
          cursor.path &= ~(1 << cursor.depth);  // the second half first; the first one pends
          cursor.depth += 1;
          cursor.pending += 1;
          cursor.node_open = true;
        }
      }
      if (!strips && !bisect) {
        cursor.piece = q;
        cursor.leaves += 1;
        cursor.has_piece = true;
      }
    } else if (cursor.walking) {
      // The visited piece is done: up the path to the nearest pending first half, if any.
      while (cursor.depth > 0 && ((cursor.path >> (cursor.depth - 1)) & 1) == 1) cursor.depth -= 1;
      if (cursor.depth == 0) {
        cursor.walking = false;
      } else {
        cursor.path |= 1 << (cursor.depth - 1);
        cursor.pending -= 1;
        cursor.node_open = true;
      }
    } else {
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
          cursor.quarter = 0;
        } else if (cursor.orientation != 0.0) {
          cursor.path = 0;
          cursor.depth = 0;
          cursor.pending = 0;
          cursor.node_open = true;
          cursor.walking = true;
        }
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

// All order^2 SH basis integrals by the rule (0 beyond order^2), the nodes four at a time.
#ifndef SHCLIP_PROJECT_SMALL_POLYGON
#define SHCLIP_PROJECT_SMALL_POLYGON
void shclip_project_small_polygon(ShclipPolygon polygon, int order,
                                  out float basis_integrals[SHCLIP_MAX_COEFFICIENT_COUNT]) {
  for (int i = 0; i < SHCLIP_MAX_COEFFICIENT_COUNT; ++i) basis_integrals[i] = 0.0;
  int node_count = shclip_small_polygon_node_count(order);
  ShclipSmallPolygonCursor cursor =
      shclip_next_small_polygon_piece(polygon, shclip_begin_small_polygon_pieces(polygon, order));
  while (cursor.has_piece) {
    for (int node_index = 0; node_index < node_count; node_index += SHCLIP_SMALL_POLYGON_NODES_PER_GROUP) {
      ShclipCubatureNode node0 = shclip_small_polygon_cursor_node(cursor, node_index);
      ShclipCubatureNode node1 = shclip_small_polygon_cursor_node(cursor, node_index + 1);
      ShclipCubatureNode node2 = shclip_small_polygon_cursor_node(cursor, node_index + 2);
      ShclipCubatureNode node3 = shclip_small_polygon_cursor_node(cursor, node_index + 3);
      shclip_add_weighted_spherical_harmonics_of_four(order, node0.direction, node1.direction, node2.direction,
                                                      node3.direction,
                                                      vec4(node0.weight, node1.weight, node2.weight, node3.weight),
                                                      basis_integrals);
    }
    cursor = shclip_next_small_polygon_piece(polygon, cursor);
  }
}
#endif

// S_l(axis) = integral of P_l(axis . u) for l < order by the rule (0 beyond), the nodes four at a
// time (each sum receives its nodes' terms in the nodes' order: shclip_add_weighted).
#ifndef SHCLIP_SMALL_POLYGON_ZONAL_INTEGRALS
#define SHCLIP_SMALL_POLYGON_ZONAL_INTEGRALS
void shclip_small_polygon_zonal_integrals(ShclipPolygon polygon, vec3 axis, int order,
                                          out float zonal_integrals[SHCLIP_MAX_ORDER]) {
  for (int l = 0; l < SHCLIP_MAX_ORDER; ++l) zonal_integrals[l] = 0.0;
  int node_count = shclip_small_polygon_node_count(order);
  ShclipSmallPolygonCursor cursor =
      shclip_next_small_polygon_piece(polygon, shclip_begin_small_polygon_pieces(polygon, order));
  while (cursor.has_piece) {
    for (int node_index = 0; node_index < node_count; node_index += SHCLIP_SMALL_POLYGON_NODES_PER_GROUP) {
      ShclipCubatureNode node0 = shclip_small_polygon_cursor_node(cursor, node_index);
      ShclipCubatureNode node1 = shclip_small_polygon_cursor_node(cursor, node_index + 1);
      ShclipCubatureNode node2 = shclip_small_polygon_cursor_node(cursor, node_index + 2);
      ShclipCubatureNode node3 = shclip_small_polygon_cursor_node(cursor, node_index + 3);
      vec4 weight = vec4(node0.weight, node1.weight, node2.weight, node3.weight);
      vec4 t = vec4(shclip_dot(axis, node0.direction), shclip_dot(axis, node1.direction),
                    shclip_dot(axis, node2.direction), shclip_dot(axis, node3.direction));
      vec4 previous = vec4(1.0), current = t;  // P_0, P_1
      zonal_integrals[0] = shclip_add_weighted(zonal_integrals[0], weight, vec4(1.0));
#if SHCLIP_MAX_ORDER > 1
      if (order > 1) zonal_integrals[1] = shclip_add_weighted(zonal_integrals[1], weight, t);
#endif
      for (int l = 2; l < order; ++l) {
        vec4 next = (float(2 * l - 1) * t * current - float(l - 1) * previous) / float(l);
        previous = current;
        current = next;
        zonal_integrals[l] = shclip_add_weighted(zonal_integrals[l], weight, current);
      }
    }
    cursor = shclip_next_small_polygon_piece(polygon, cursor);
  }
}
#endif
