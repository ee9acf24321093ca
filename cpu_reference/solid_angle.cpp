#include "shclip/solid_angle.h"

#include <cmath>
#include <numbers>

namespace shclip {

template <typename Real>
Real triangle_solid_angle(const Vector3<Real>& a, const Vector3<Real>& b, const Vector3<Real>& c) {
  // The library's positive orientation is det < 0, hence the minus sign.
  const Real numerator = -determinant(a, b - a, c - a);
  const Real la = length(a), lb = length(b), lc = length(c);
  const Real denominator = la * lb * lc + dot(a, b) * lc + dot(b, c) * la + dot(c, a) * lb;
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
