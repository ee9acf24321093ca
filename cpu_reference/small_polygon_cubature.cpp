#include "shclip/small_polygon_cubature.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "shclip/spherical_harmonics.h"

namespace shclip {

namespace {
template <typename Real>
struct GaussLegendreRule {
  std::array<Real, kSmallPolygonGaussPoints> nodes{}, weights{};
  GaussLegendreRule() {
    // Roots of P_q by Newton's method from Tricomi's initial guess, in long double, mapped to [0,1].
    constexpr int q = kSmallPolygonGaussPoints;
    for (int i = 0; i < q; ++i) {
      long double x = std::cos(std::numbers::pi_v<long double> * (i + 0.75L) / (q + 0.5L));
      long double derivative = 1;
      for (int iteration = 0; iteration < 100; ++iteration) {
        long double p0 = 1, p1 = x;
        for (int k = 2; k <= q; ++k) {
          const long double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        derivative = q * (x * p1 - p0) / (x * x - 1);
        const long double step = p1 / derivative;
        x -= step;
        if (std::fabs(step) < 1e-19L) break;
      }
      nodes[i] = static_cast<Real>((1 - x) / 2);
      weights[i] = static_cast<Real>(1 / ((1 - x * x) * derivative * derivative));  // 2/(..)/2
    }
  }
};
}  // namespace

template <typename Real>
void gauss_legendre_unit_interval(const Real*& nodes, const Real*& weights) {
  static const GaussLegendreRule<Real> rule;
  nodes = rule.nodes.data();
  weights = rule.weights.data();
}

template <typename Real>
Real polygon_radius_about_first_vertex(const SphericalPolygon<Real>& polygon) {
  const Vector3<Real> apex = normalize(polygon[0]);
  Real radius = 0;
  for (int i = 1; i < polygon.size; ++i)
    radius = std::fmax(radius, length(normalize(polygon[i]) - apex));
  return radius;
}

template <typename Real>
bool thin_polygon_rule_applies(const SphericalPolygon<Real>& polygon, int order) {
  if (polygon.empty()) return false;
  const Real piece_size = small_polygon_threshold<Real>() / Real(order + kSmallPolygonOrderOffset);
  // The width w = 4 |Omega| / perimeter (chords). Omega is summed over the fan triangles (apex, b,
  // c) as 2 det / (1 + apex.b + b.c + c.apex), the first-order Van Oosterom-Strackee value, exact
  // enough here: a thin triangle has det / den << 1, and one with den <= 0 (pi or more) is not
  // thin. det is det[apex, b - apex, c - apex] (solid_angle.h), so a sliver's area ~L w / 2 is
  // found to ~eps L and a polygon too thin for the estimate still shows as thin. Per fan triangle,
  // the pieces its bisection needs: ~2 (L / size) (h / size), h = 2 area / L its height.
  const Vector3<Real> apex = normalize(polygon[0]);
  Real perimeter = 0;
  for (int i = 0; i < polygon.size; ++i) perimeter += length(normalize(polygon.next(i)) - normalize(polygon[i]));
  Real solid_angle = 0, pieces = 0;
  for (int i = 1; i + 1 < polygon.size; ++i) {
    const Vector3<Real> b = normalize(polygon[i]), c = normalize(polygon[i + 1]);
    const Real denominator = 1 + dot(apex, b) + dot(b, c) + dot(c, apex);
    const Real longest = std::fmax(length(b - apex), std::fmax(length(c - apex), length(c - b)));
    // A fan triangle of pi or more (den <= 0), or one spanning more than 120 degrees (chord sqrt 3),
    // whose planar triangle may pass near the centre: not for this rule.
    if (!(denominator > 0) || !(longest <= Real(kThinPolygonMaxChord))) return false;
    const Real area = 2 * determinant(apex, b - apex, c - apex) / denominator;
    solid_angle += area;
    if (!(longest > 0)) continue;
    const Real height = 2 * std::fabs(area) / longest;
    pieces += 2 * std::ceil(longest / piece_size) * std::fmax(Real(1), std::ceil(height / piece_size));
  }
  if (!(perimeter > 0)) return false;
  const Real width = 4 * std::fabs(solid_angle) / perimeter;
  const Real predicted_error = thin_polygon_error_factor<Real>(order) * std::numeric_limits<Real>::epsilon() / width;
  return predicted_error > thin_polygon_error_limit<Real>() && pieces <= Real(kThinPolygonMaxPieces);
}

template <typename Real>
int small_polygon_subdivision_level(const SphericalPolygon<Real>& polygon, int order) {
  if (polygon.empty()) return -1;
  const Real size = Real(order + kSmallPolygonOrderOffset) * polygon_radius_about_first_vertex(polygon);
  if (size <= small_polygon_threshold<Real>()) return 0;
  // The split serves the band where float boundary formulas lose ~1e-5 (radius ~0.1-0.3 rad at high
  // order); larger polygons at low order are accurate by the boundary route and cheaper there.
  if (sizeof(Real) < sizeof(double) && size <= 2 * small_polygon_threshold<Real>() &&
      polygon_radius_about_first_vertex(polygon) <= Real(kSmallPolygonSplitMaxRadius))
    return 1;
  if (thin_polygon_rule_applies(polygon, order)) return kThinPolygonLevel;
  return -1;
}

template <typename Real>
void project_small_polygon(const SphericalPolygon<Real>& polygon, int order, Real* basis_integrals) {
  const int count = spherical_harmonic_count(order);
  for (int i = 0; i < count; ++i) basis_integrals[i] = 0;
  Real values[spherical_harmonic_count(kMaxOrder)];
  for_each_small_polygon_rule_node(polygon, order, [&](const Vector3<Real>& direction, Real weight) {
    evaluate_spherical_harmonics(order, direction, values);
    for (int i = 0; i < count; ++i) basis_integrals[i] += weight * values[i];
  });
}

#define SHCLIP_INSTANTIATE(Real)                                                               \
  template void gauss_legendre_unit_interval<Real>(const Real*&, const Real*&);                \
  template Real polygon_radius_about_first_vertex<Real>(const SphericalPolygon<Real>&);        \
  template int small_polygon_subdivision_level<Real>(const SphericalPolygon<Real>&, int);       \
  template bool thin_polygon_rule_applies<Real>(const SphericalPolygon<Real>&, int);          \
  template void project_small_polygon<Real>(const SphericalPolygon<Real>&, int, Real*);
SHCLIP_INSTANTIATE(float)
SHCLIP_INSTANTIATE(double)
#undef SHCLIP_INSTANTIATE

}  // namespace shclip
