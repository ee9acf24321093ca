#include "baseline_references.h"

#include <cmath>
#include <numbers>

#include "shclip/ground_truth.h"
#include "shclip/horizon_clipping.h"
#include "shclip/solid_angle.h"
#include "shclip/spherical_polygon.h"

namespace shclip::testing {

namespace {

using V = Vector3<double>;
using Long = ground_truth::Direction;

// The region's vertices as unit long-double directions and a fan apex inside it: the centroid,
// turned round for a clockwise region (the ground truth's sign convention, ground_truth.h).
struct QuadratureRegion {
  std::vector<Long> directions;
  Long apex;
};
QuadratureRegion quadrature_region(const SphericalPolygon<double>& region) {
  QuadratureRegion q{{}, Long(0, 0, 0)};
  for (int i = 0; i < region.size; ++i) {
    q.directions.push_back(normalize(Long(region[i])));
    q.apex += q.directions.back();
  }
  if (polygon_solid_angle(region) < 0) q.apex = -q.apex;
  return q;
}

ground_truth::QuadratureOptions tight_options() {
  ground_truth::QuadratureOptions options;
  options.relative_tolerance = 1e-19L;
  options.max_depth = 24;
  return options;
}

}  // namespace

PhongLobeReference phong_lobe_reference(const std::vector<V>& vertices, const V& normal, const V& axis, int n,
                                        bool apex_at_peak_vertex) {
  SphericalPolygon<double> region = clip_polygon_to_hemisphere(make_spherical_polygon<double>(vertices), normal);
  if (n > 0 && !region.empty()) region = clip_polygon_to_hemisphere(region, axis);
  if (region.empty()) return {};
  QuadratureRegion q = quadrature_region(region);
  const Long w = normalize(Long(axis)), v = normalize(Long(normal));  // unit in long double
  if (apex_at_peak_vertex) {
    int peak = 0;
    for (int i = 1; i < region.size; ++i)
      if (dot(q.directions[i], w) > dot(q.directions[peak], w)) peak = i;
    q.apex = q.directions[peak];
  }
  const auto result = ground_truth::integrate_over_polygon(q.directions, q.apex, 2, [&](const Long& u, long double* out) {
    const Long difference = w - u;
    const long double half_chord_squared = dot(difference, difference) / 2;
    const long double power = n == 0 ? 1.0L
                              : half_chord_squared >= 1 ? 0.0L
                                                        : std::exp(n * std::log1p(-half_chord_squared));
    out[0] = power;
    out[1] = power * dot(v, u);
  }, tight_options());
  return {result.values[0], result.values[1], result.error_estimate};
}

bool lobe_inside_region(double distance_to_boundary, int n) {
  return n > 0 && n * std::log(std::cos(distance_to_boundary)) < -70;
}

PhongLobeReference whole_lobe_phong_reference(const V& normal, const V& axis, int n) {
  const long double two_pi = 2 * std::numbers::pi_v<long double>;
  return {two_pi / (n + 1), dot(normalize(Long(axis)), normalize(Long(normal))) * two_pi / (n + 2), 0};
}

ArvoErrorBound arvo_automatic_error_bound(int n) { return {2e-5 + 2.4e-7 * n, 1e-11 + 1.5e-14 * n}; }

LtcDistributionReference ltc_distribution_reference(const std::vector<V>& vertices,
                                                    const LtcCoefficients<double>& c) {
  // M^-1 (ltc.h): rows (m00, 0, m02), (0, m11, 0), (m20, 0, 1).
  std::vector<V> transformed;
  for (const V& vertex : vertices) {
    const Long l(vertex);
    transformed.push_back(V(Long(c.m00 * l.x + c.m02 * l.z, c.m11 * l.y, c.m20 * l.x + l.z)));
  }
  const SphericalPolygon<double> region =
      clip_polygon_to_hemisphere(make_spherical_polygon<double>(transformed), V(0, 0, 1));
  if (region.empty()) return {};
  const QuadratureRegion q = quadrature_region(region);
  const long double inverse_pi = 1 / std::numbers::pi_v<long double>;
  const auto result = ground_truth::integrate_over_polygon(
      q.directions, q.apex, 1, [&](const Long& u, long double* out) { out[0] = std::fmax(u.z, 0.0L) * inverse_pi; },
      tight_options());
  long double magnitude = 0;
  for (int e = 0; e < region.size; ++e) {
    const Long a = normalize(Long(region[e])), b = normalize(Long(region.next(e)));
    const Long g = cross(b, a);
    if (!(length(g) > 0)) continue;
    magnitude += std::fabs(std::atan2(length(g), dot(a, b)) * g.z / length(g));
  }
  return {result.values[0], result.error_estimate, magnitude * inverse_pi / 2};
}

}  // namespace shclip::testing
