#include "shclip/solid_angle.h"

#include <cmath>
#include <numbers>
#include <type_traits>

namespace shclip {

namespace {

// a x b with each component a difference of two products formed in the next wider type (float:
// double, where a product of floats is exact; double: long double), so that the cross product of
// two nearly antipodal (or nearly parallel) vectors, whose products cancel to ~|a||b| sin(angle),
// keeps its relative precision.
template <typename Real>
Vector3<Real> wide_cross(const Vector3<Real>& a, const Vector3<Real>& b) {
  using Wide = std::conditional_t<(sizeof(Real) < sizeof(double)), double, long double>;
  const auto difference = [](Real p, Real q, Real r, Real s) {
    return static_cast<Real>(static_cast<Wide>(p) * q - static_cast<Wide>(r) * s);
  };
  return {difference(a.y, b.z, a.z, b.y), difference(a.z, b.x, a.x, b.z), difference(a.x, b.y, a.y, b.x)};
}

// Girard's theorem for a triangle with two nearly antipodal vertices: the spherical excess
// A + B + C - pi, the interior angle at p between the arcs to q and r being
//   atan2(|p| |det[p,q,r]|, (p x q) . (p x r))     ((p x q) x (p x r) = det[p,q,r] p),
// with the cross products and det taken from the antipodal pair's wide cross product. Each angle
// is then right to a few ulps in absolute terms, where Van Oosterom-Strackee's denominator
// |a||b||c| + (a.b)|c| + ... cancels to ~|a + b| and loses the digits (an edge of pi - 1e-5 rad
// cost float 4e-3 sr). Signed: det < 0 is positive.
template <typename Real>
Real girard_triangle_solid_angle(const Vector3<Real>& a, const Vector3<Real>& b, const Vector3<Real>& c,
                                 const Vector3<Real>& cross_ab, const Vector3<Real>& cross_bc,
                                 const Vector3<Real>& cross_ca) {
  // det from the cross product of the most nearly antipodal pair (the small one).
  const Real lab = length(cross_ab), lbc = length(cross_bc), lca = length(cross_ca);
  const Real det = lab <= lbc && lab <= lca ? dot(cross_ab, c) : (lbc <= lca ? dot(cross_bc, a) : dot(cross_ca, b));
  const Real magnitude = std::fabs(det);
  // At a: arcs to b and c, normals a x b and a x c = -(c x a); likewise at b and c.
  const Real angle_a = std::atan2(length(a) * magnitude, -dot(cross_ab, cross_ca));
  const Real angle_b = std::atan2(length(b) * magnitude, -dot(cross_bc, cross_ab));
  const Real angle_c = std::atan2(length(c) * magnitude, -dot(cross_ca, cross_bc));
  const Real excess = angle_a + angle_b + angle_c - std::numbers::pi_v<Real>;
  // det = 0: the three on one great circle (e.g. a repeated vertex), area 0.
  return det == 0 ? Real(0) : (det < 0 ? excess : -excess);
}

// Below this cosine between two vertices (an arc above ~154 degrees) the triangle goes to Girard.
template <typename Real>
constexpr Real kNearlyAntipodalCosine = Real(-0.9);

}  // namespace

template <typename Real>
Real triangle_solid_angle(const Vector3<Real>& a, const Vector3<Real>& b, const Vector3<Real>& c) {
  const Real la = length(a), lb = length(b), lc = length(c);
  const Real ab = dot(a, b), bc = dot(b, c), ca = dot(c, a);
  if (ab < kNearlyAntipodalCosine<Real> * la * lb || bc < kNearlyAntipodalCosine<Real> * lb * lc ||
      ca < kNearlyAntipodalCosine<Real> * lc * la)
    return girard_triangle_solid_angle(a, b, c, wide_cross(a, b), wide_cross(b, c), wide_cross(c, a));
  // The library's positive orientation is det < 0, hence the minus sign.
  const Real numerator = -determinant(a, b - a, c - a);
  const Real denominator = la * lb * lc + ab * lc + bc * la + ca * lb;
  return Real(2) * std::atan2(numerator, denominator);
}

template <typename Real>
Real polygon_solid_angle(const SphericalPolygon<Real>& polygon) {
  if (polygon.empty()) return Real(0);
  // A fan of triangles (apex, v_i, v_i+1) measures the region that does not contain -apex. For a
  // polygon in an open hemisphere the apex is v0, and that region is the one inside the hemisphere,
  // as the convention wants. Otherwise the convention is the region enclosed counter-clockwise,
  // whose area is the fan's value modulo 4 pi; there v0 would be a poor apex (for an exact
  // hemisphere, vertices on one great circle, every triangle (v0, v_i, v_i+1) is degenerate and the
  // fan gives 0 instead of 2 pi), so the apex is the direction the polygon's vector area points to
  // (-sum v_i x v_i+1: inside the region of a positive polygon), which no edge passes near.
  const bool in_open_hemisphere = lies_in_open_hemisphere(polygon);
  Vector3<Real> apex = polygon[0];
  int first = 1;
  if (!in_open_hemisphere) {
    Vector3<Real> vector_area;
    for (int i = 0; i < polygon.size; ++i) vector_area += cross(normalize(polygon[i]), normalize(polygon.next(i)));
    if (dot(vector_area, vector_area) > Real(0)) {
      apex = -normalize(vector_area);
      first = 0;
    }
  }
  Real solid_angle = 0;
  for (int i = first; i < polygon.size - first; ++i)  // v0's fan: i = 1 .. n-2; else all n edges
    solid_angle += triangle_solid_angle(apex, polygon[i], polygon.next(i));
  if (solid_angle < 0 && !in_open_hemisphere) solid_angle += Real(4) * std::numbers::pi_v<Real>;
  return solid_angle;
}

#define SHCLIP_INSTANTIATE(Real)                                                  \
  template Real polygon_solid_angle<Real>(const SphericalPolygon<Real>&);         \
  template Real triangle_solid_angle<Real>(const Vector3<Real>&, const Vector3<Real>&, \
                                           const Vector3<Real>&);
SHCLIP_INSTANTIATE(float)
SHCLIP_INSTANTIATE(double)
#undef SHCLIP_INSTANTIATE

}  // namespace shclip
