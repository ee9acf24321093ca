// The small-polygon rule: integrate an SH expansion over a polygon that is small against the
// expansion's wavelength by a product Gauss rule on the polygon's fan triangles, instead of the
// boundary formulas.
//
// Why: boundary formulas sum edge terms of size ~perimeter to a result of size ~area, so a polygon
// of angular size r loses a factor ~1/r of relative precision (in float a 3e-6 sr polygon loses
// ~1e-4). A cubature has no such cancellation: every weight is positive for a convex polygon.
// When it is accurate: on a triangle of angular size r the integrand (degree < N on the sphere,
// times the smooth Jacobian of the central projection) varies on the scale 1/N, and a q x q
// Gauss-Legendre rule on the Duffy-collapsed square integrates polynomials of degree 2q-1 exactly,
// so its error falls like ((N + c) r)^(2q) / (2q)!, where c ~ 4 accounts for the curvature of the
// projection. Measured with q = 6 against a subdivided reference, the error is ~1e-15 (double) for
// (N + 4) r <= 0.8 and ~5e-7 (float rounding) for (N + 4) r <= 4; above those it grows fast. The
// switch (small_polygon_rule_applies) uses exactly these bounds; tests check the error on both sides.
//
// Thin polygons (slivers: a vertex 1e-6 rad from the opposite edge, a light seen from just off its
// plane) have the same cancellation with a long perimeter: edge terms of size ~length L sum to
// ~L w for a width w, and each carries a rounding error ~eps L, so boundary formulas lose a factor
// ~1/w (measured: ~8 eps / w of relative error, 0.2-0.5 in float and 1.5e-9 in double at w = 1e-6),
// however short the polygon is not. The thin-polygon rule (level kThinPolygonLevel) integrates each
// fan triangle with the same 6 x 6 rule on pieces cut (for_each_thin_polygon_node) until every
// piece's longest chord is at most threshold / (N + 4): each piece then meets the small-polygon
// bound above (its radius about any corner is at most its longest edge), so the error is that
// rule's (~1e-15 double, ~5e-7 float), and a thin triangle of length L needs only ~2 L (N + 4) /
// threshold pieces (strips across it, not a grid). It is used when the polygon's width
// w = 4 area / perimeter predicts a boundary-formula error f eps / w above 1e-12 (double) or 1e-5
// (float), f = thin_polygon_error_factor(N) (below), i.e. w below 1.8e-3 rad in double, and in
// float below 0.12 rad up to order 6 and 0.018 N rad above (0.29 rad at order 16), every fan
// triangle spans at most 120 degrees (so its planar triangle stays away from the centre and the
// projection is well conditioned), and the
// pieces it needs number at most kThinPolygonMaxPieces (else the boundary formulas are used, with
// that predicted error).
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "shclip/spherical_polygon.h"

namespace shclip {

// Gauss points per dimension of the product rule.
inline constexpr int kSmallPolygonGaussPoints = 6;

// The polygon's angular radius about its first vertex (max chord |v_i - v_0| of unit vectors).
template <typename Real>
Real polygon_radius_about_first_vertex(const SphericalPolygon<Real>& polygon);

// The bound on (order + 4) * radius below which the rule is used: 0.8 in double, 4 in float.
template <typename Real>
constexpr Real small_polygon_threshold() { return sizeof(Real) >= sizeof(double) ? Real(0.8) : Real(4); }
inline constexpr int kSmallPolygonOrderOffset = 4;
// The largest radius (rad) at which the float rule splits fan triangles (level 1).
inline constexpr double kSmallPolygonSplitMaxRadius = 0.3;

// The subdivision level of the thin-polygon rule, and the most pieces it may use per polygon.
inline constexpr int kThinPolygonLevel = 2;
inline constexpr int kThinPolygonMaxPieces = 256;
// The longest chord a fan triangle may have for the rule (sqrt 3: 120 degrees).
inline constexpr double kThinPolygonMaxChord = 1.7320508075688772;
// The boundary formulas' relative error predicted from the width w at order N:
// thin_polygon_error_factor(N) * eps / w. The factor is 8 in double. In float it is max(10, 1.5 N):
// the float error grows with the order and depends on whether the kernels fuse multiply-adds
// (max of error * w / eps over 24,000 random polygons that levels 0 and 1 do not take, without FMA
// (Clang, or the "default" clone on a CPU without AVX2 + FMA; zonal_integrals.h): 8.1 up to order
// 6, 12 at order 14, 15 at 16, 20 at 20; with FMA (GCC's x86-64-v3 clone): at most 7.3 up to order
// 6, 8.7 up to 15, 15 at 16 and 18, 26 at 20; small_polygon_cubature_test's
// FloatRouteLeavesRoomForTheDriversRounding prints it and checks the factor against it, in both
// test trees), and the GPU drivers' float rounding of the same expressions adds up to 1.5x (query
// 7246 of the GPU parity set, order 15: 7.4e-6 in C++, 1.13e-5 on llvmpipe and lavapipe).
inline constexpr double kThinPolygonErrorFactor = 8;
inline constexpr double kThinPolygonErrorFactorFloatMinimum = 10;
inline constexpr double kThinPolygonErrorFactorPerOrder = 1.5;
template <typename Real>
constexpr Real thin_polygon_error_factor(int order) {
  if (sizeof(Real) >= sizeof(double)) return Real(kThinPolygonErrorFactor);
  return Real(std::max(kThinPolygonErrorFactorFloatMinimum, kThinPolygonErrorFactorPerOrder * order));
}
// The predicted boundary-formula error above which a thin polygon uses the rule: 1e-12 in double
// (the stability target is 1e-10), 1e-5 in float (the target is 1e-4).
template <typename Real>
constexpr Real thin_polygon_error_limit() { return sizeof(Real) >= sizeof(double) ? Real(1e-12) : Real(1e-5); }

// -1 when the rule does not apply; 0 for one 6 x 6 rule per fan triangle ((N + 4) r within the
// bound); 1 for four rules per fan triangle, halving the size seen by each (in float only, for
// bound < (N + 4) r <= 2 x bound and r <= kSmallPolygonSplitMaxRadius, where float boundary
// formulas still lose ~1e-5); kThinPolygonLevel for the thin-polygon rule (above).
template <typename Real>
int small_polygon_subdivision_level(const SphericalPolygon<Real>& polygon, int order);

// True when the thin-polygon rule applies (the polygon is thin enough and needs at most
// kThinPolygonMaxPieces pieces); small_polygon_subdivision_level checks it after levels 0 and 1.
template <typename Real>
bool thin_polygon_rule_applies(const SphericalPolygon<Real>& polygon, int order);

template <typename Real>
bool small_polygon_rule_applies(const SphericalPolygon<Real>& polygon, int order) {
  return small_polygon_subdivision_level(polygon, order) >= 0;
}

// Calls visit(direction, weight) for every cubature node: the unit direction and its signed solid
// angle weight (the library's orientation), over the fan (v0, v_i, v_i+1), at the given
// subdivision level (0 or 1, from small_polygon_subdivision_level).
template <typename Real, typename Visitor>
void for_each_small_polygon_node(const SphericalPolygon<Real>& polygon, int level, Visitor&& visit);

// The same for the thin-polygon rule at `order`: every fan triangle cut into pieces of longest
// chord <= small_polygon_threshold / (order + 4) by longest-edge bisection.
template <typename Real, typename Visitor>
void for_each_thin_polygon_node(const SphericalPolygon<Real>& polygon, int order, Visitor&& visit);

// The nodes of the rule small_polygon_subdivision_level(polygon, order) picks (level 0 if none).
template <typename Real, typename Visitor>
void for_each_small_polygon_rule_node(const SphericalPolygon<Real>& polygon, int order, Visitor&& visit);

// All order^2 SH basis integrals by the rule (at the level small_polygon_subdivision_level picks,
// or 0 if the rule does not apply).
template <typename Real>
void project_small_polygon(const SphericalPolygon<Real>& polygon, int order, Real* basis_integrals);

// Gauss-Legendre nodes and weights on [0, 1] for kSmallPolygonGaussPoints points.
template <typename Real>
void gauss_legendre_unit_interval(const Real*& nodes, const Real*& weights);

// The orientation -det[apex, b - apex, c - apex] of a fan triangle (the library's: det < 0 is
// positive), to a few ulps of the result even for a thin triangle. The differences b - apex and
// c - apex keep a tiny triangle's relative precision; but for a sliver of length L and width w the
// products of the triple product are ~L^2 against a result ~L w, so in Real it would lose a factor
// L / w (in float a 1e-6 rad sliver lost 1e-3 of its area). The differences and the triple product
// are therefore formed in the next wider type (float: double, exact differences and products;
// double: long double), where that loss is below Real's rounding. (The GLSL port, without a
// wider type, uses an error-free compensated evaluation in float.)
template <typename Real>
Real fan_triangle_orientation(const Vector3<Real>& apex, const Vector3<Real>& b, const Vector3<Real>& c) {
  using Wide = std::conditional_t<(sizeof(Real) < sizeof(double)), double, long double>;
  const Vector3<Wide> a(apex);
  return Real(-determinant(a, Vector3<Wide>(b) - a, Vector3<Wide>(c) - a));
}

// A triangle in the (s, t) parameter plane of a fan triangle (apex A, A + edge1, A + edge2).
template <typename Real>
struct SmallPolygonParameterTriangle {
  Real s0, t0, s1, t1, s2, t2;
};

// The 6 x 6 rule on one parameter triangle q of the fan triangle (apex, apex + edge1, apex + edge2)
// whose orientation is -det[apex, edge1, edge2]; area_factor is q's area over the whole one's.
// The planar triangle (A, B, C) through the three vertices maps onto the spherical triangle by
// central projection; at p = A + s (B - A) + t (C - A) the solid-angle element is
// det[A, B, C] / |p|^3 ds dt (the plane's normal . p is constant and equal to det[A, B, C]).
template <typename Real, typename Visitor>
void visit_small_polygon_piece_nodes(const Vector3<Real>& apex, const Vector3<Real>& edge1, const Vector3<Real>& edge2,
                                     Real orientation, const SmallPolygonParameterTriangle<Real>& q, Real area_factor,
                                     Visitor& visit) {
  const Real *nodes, *weights;
  gauss_legendre_unit_interval<Real>(nodes, weights);
  for (int a = 0; a < kSmallPolygonGaussPoints; ++a) {
    // Duffy collapse of the unit square onto the unit triangle: (u, v) = (xi, (1 - xi) eta),
    // du dv = (1 - xi) dxi deta; then the affine map onto the piece (Jacobian: its area ratio).
    const Real xi = nodes[a];
    for (int b = 0; b < kSmallPolygonGaussPoints; ++b) {
      const Real u = xi, v = (Real(1) - xi) * nodes[b];
      const Real s = q.s0 + u * (q.s1 - q.s0) + v * (q.s2 - q.s0);
      const Real t = q.t0 + u * (q.t1 - q.t0) + v * (q.t2 - q.t0);
      const Vector3<Real> p = apex + s * edge1 + t * edge2;
      const Real distance = length(p);
      const Real weight =
          weights[a] * weights[b] * (Real(1) - xi) * area_factor * orientation / (distance * distance * distance);
      visit(p / distance, weight);
    }
  }
}

template <typename Real, typename Visitor>
void for_each_small_polygon_node(const SphericalPolygon<Real>& polygon, int level, Visitor&& visit) {
  // Level 1 splits each fan triangle into 4 at the midpoints of the parameter plane (an exact
  // tiling), which divides the rule's error by ~2^(2q).
  using ParameterTriangle = SmallPolygonParameterTriangle<Real>;
  ParameterTriangle pieces[4] = {{0, 0, 1, 0, 0, 1}};
  int piece_count = 1;
  if (level == 1) {
    const Real h = Real(0.5);
    pieces[0] = {0, 0, h, 0, 0, h};
    pieces[1] = {h, 0, 1, 0, h, h};
    pieces[2] = {0, h, h, h, 0, 1};
    pieces[3] = {h, h, 0, h, h, 0};  // the middle one, reversed; its area is still 1/8
    piece_count = 4;
  }
  const Real piece_area_factor = level == 1 ? Real(0.25) : Real(1);
  const Vector3<Real>& apex = polygon[0];
  for (int i = 1; i + 1 < polygon.size; ++i) {
    const Vector3<Real> edge1 = polygon[i] - apex, edge2 = polygon[i + 1] - apex;
    const Real orientation = fan_triangle_orientation(apex, polygon[i], polygon[i + 1]);
    if (orientation == 0) continue;
    for (int piece = 0; piece < piece_count; ++piece)
      visit_small_polygon_piece_nodes(apex, edge1, edge2, orientation, pieces[piece], piece_area_factor, visit);
  }
}

// Depth-first bisection needs a stack of one entry per level (plus one). A piece still too long
// when the stack is full, or when its fan triangle already has kThinPolygonMaxLeaves pieces, is
// integrated as it is: a bound on the cost whatever the input (thin_polygon_rule_applies admits
// only polygons that need fewer).
inline constexpr int kThinPolygonStackSize = 48;
inline constexpr int kThinPolygonMaxLeaves = 2 * kThinPolygonMaxPieces;

// The thin-polygon rule's pieces, fan triangle by fan triangle. A piece longer than the piece
// size is cut in one of two ways. A needle (its shortest edge at most half the piece size) is cut
// into strips parallel to that edge, k = ceil(far / (size - shortest)) of them for a far edge of
// length `far`: one triangle at the tip and k - 1 trapezoids of two triangles, each of longest
// chord <= far / k + shortest <= size, 2k - 1 pieces in all. (Longest-edge bisection alone would
// need ~(L / size)^1.58 pieces on a needle: each halving leaves a needle and a sliver of the
// original length.) A sliver (its height over the longest edge at most half the piece size) is cut
// at the foot of its third vertex on the longest edge, into two needles. Any other (fat) piece is
// bisected at its longest edge and shrinks in both directions.
template <typename Real, typename Visitor>
void for_each_thin_polygon_node(const SphericalPolygon<Real>& polygon, int order, Visitor&& visit) {
  using ParameterTriangle = SmallPolygonParameterTriangle<Real>;
  const Real piece_size = small_polygon_threshold<Real>() / Real(order + kSmallPolygonOrderOffset);
  const Vector3<Real>& apex = polygon[0];
  for (int i = 1; i + 1 < polygon.size; ++i) {
    const Vector3<Real> edge1 = polygon[i] - apex, edge2 = polygon[i + 1] - apex;
    const Real orientation = fan_triangle_orientation(apex, polygon[i], polygon[i + 1]);
    if (orientation == 0) continue;
    int leaves = 0;  // pieces integrated so far
    const auto leaf = [&](Real s0, Real t0, Real s1, Real t1, Real s2, Real t2) {
      const Real area_factor = std::fabs((s1 - s0) * (t2 - t0) - (s2 - s0) * (t1 - t0));
      visit_small_polygon_piece_nodes(apex, edge1, edge2, orientation, ParameterTriangle{s0, t0, s1, t1, s2, t2},
                                      area_factor, visit);
      ++leaves;
    };
    ParameterTriangle stack[kThinPolygonStackSize];
    int top = 0;
    stack[top++] = ParameterTriangle{0, 0, 1, 0, 0, 1};
    while (top > 0) {
      const ParameterTriangle q = stack[--top];
      // The corners' directions and the chords of the edges (edge k from corner k to corner k + 1).
      const Real s[3] = {q.s0, q.s1, q.s2}, t[3] = {q.t0, q.t1, q.t2};
      Vector3<Real> corner[3];
      for (int k = 0; k < 3; ++k) corner[k] = normalize(apex + s[k] * edge1 + t[k] * edge2);
      Real chord[3];
      int longest = 0, shortest = 0;
      for (int k = 0; k < 3; ++k) {
        chord[k] = length(corner[(k + 1) % 3] - corner[k]);
        if (chord[k] > chord[longest]) longest = k;
        if (chord[k] < chord[shortest]) shortest = k;
      }
      const int room = kThinPolygonMaxLeaves - leaves - top;  // pieces this one may still become
      if (!(chord[longest] > piece_size) || room < 3) {
        leaf(q.s0, q.t0, q.s1, q.t1, q.s2, q.t2);
        continue;
      }
      if (chord[shortest] <= piece_size / 2) {
        // Strips parallel to the short edge a -> b, from the tip c.
        const int a = shortest, b = (shortest + 1) % 3, c = (shortest + 2) % 3;
        const Real far = std::fmax(chord[c], chord[b]);  // the edges c -> a and b -> c
        const int strips = std::min(int(std::ceil(far / (piece_size - chord[shortest]))), (room + 1) / 2);
        Real previous_s_a = s[c], previous_t_a = t[c], previous_s_b = s[c], previous_t_b = t[c];
        for (int m = 1; m <= strips; ++m) {
          const Real u = Real(m) / Real(strips);
          const Real sa = s[c] + u * (s[a] - s[c]), ta = t[c] + u * (t[a] - t[c]);
          const Real sb = s[c] + u * (s[b] - s[c]), tb = t[c] + u * (t[b] - t[c]);
          leaf(previous_s_a, previous_t_a, sa, ta, sb, tb);
          if (m > 1) leaf(previous_s_a, previous_t_a, sb, tb, previous_s_b, previous_t_b);
          previous_s_a = sa, previous_t_a = ta, previous_s_b = sb, previous_t_b = tb;
        }
        continue;
      }
      if (top + 2 > kThinPolygonStackSize) {
        leaf(q.s0, q.t0, q.s1, q.t1, q.s2, q.t2);
        continue;
      }
      // Split the longest edge (corners a -> b, opposite corner c) at m, (c, a, m) and (c, m, b)
      // tiling q: at the foot of c for a sliver, else at the midpoint.
      const int a = longest, b = (longest + 1) % 3, c = (longest + 2) % 3;
      const Vector3<Real> along = corner[b] - corner[a], to_c = corner[c] - corner[a];
      const Real height = length(cross(along, to_c)) / chord[longest];
      const Real foot = dot(to_c, along) / (chord[longest] * chord[longest]);
      const Real f = height <= piece_size / 2 ? std::fmin(std::fmax(foot, Real(0.05)), Real(0.95)) : Real(0.5);
      const Real ms = s[a] + f * (s[b] - s[a]), mt = t[a] + f * (t[b] - t[a]);
      stack[top++] = ParameterTriangle{s[c], t[c], s[a], t[a], ms, mt};
      stack[top++] = ParameterTriangle{s[c], t[c], ms, mt, s[b], t[b]};
    }
  }
}

template <typename Real, typename Visitor>
void for_each_small_polygon_rule_node(const SphericalPolygon<Real>& polygon, int order, Visitor&& visit) {
  const int level = small_polygon_subdivision_level(polygon, order);
  if (level == kThinPolygonLevel)
    for_each_thin_polygon_node(polygon, order, visit);
  else
    for_each_small_polygon_node(polygon, level < 0 ? 0 : level, visit);
}

}  // namespace shclip
