// The Arvo (1995) baseline: axial and double-axis moments of a polygon, and the normalised Phong
// lobe times the receiver's cosine over a polygon light (see arvo_phong.h for the formulas, the
// evaluation routes and their measured limits).
#include "shclip/arvo_phong.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "shclip/errors.h"
#include "shclip/horizon_clipping.h"
#include "shclip/small_polygon_cubature.h"
#include "shclip/solid_angle.h"
#include "shclip/zonal_integrals.h"

namespace shclip {

const char* axial_moment_method_name(AxialMomentMethod method) {
  switch (method) {
    case AxialMomentMethod::automatic: return "automatic";
    case AxialMomentMethod::forward_recurrence: return "forward_recurrence";
    case AxialMomentMethod::tail_series: return "tail_series";
    case AxialMomentMethod::small_polygon_cubature: return "small_polygon_cubature";
  }
  return "unknown";
}

namespace {

// Neumaier's (1974) compensated summation: the rounding error of every addition is carried along.
template <typename Real>
class CompensatedSum {
 public:
  void add(Real term) {
    const Real next = sum_ + term;
    compensation_ += std::fabs(sum_) >= std::fabs(term) ? (sum_ - next) + term : (term - next) + sum_;
    sum_ = next;
  }
  Real value() const { return sum_ + compensation_; }

 private:
  Real sum_ = 0, compensation_ = 0;
};

// A requested tail series longer than this many terms per unit of (n + 16) is not affordable (a
// lobe axis just outside the region at low n): the forward recurrence is used instead.
constexpr int kTailTermsPerExponent = 64;

// The route thresholds, as logarithms (see arvo_phong.h, "Numerical stability").
template <typename Real>
Real log_epsilon() {
  return std::log(std::numeric_limits<Real>::epsilon());
}
// automatic: the tail series when the whole region lies where t^n < epsilon^(1/8).
template <typename Real>
Real log_tail_threshold() {
  return log_epsilon<Real>() / 8;
}
// In the tail series, an edge whose great circle rises above the region's peak by more than this
// factor (after the n-th power) is summed downwards instead of upwards.
template <typename Real>
Real log_upward_growth_limit() {
  return -log_epsilon<Real>() / 8;
}

// One edge seen from the lobe axis w. Along the edge u(phi) = cos(phi) v_i + sin(phi) g',
// phi in [0, x], the cosine to the axis is t(phi) = w . u(phi) = a cos(phi) + b sin(phi)
// = c cos(phi - phi0), so t(0) = a, t'(0) = b, t(x) = a cos x + b sin x, t'(x) = -s with
// s = a sin x - b cos x, and c^2 = a^2 + b^2 = 1 - (w . g)^2 is the great circle's peak squared.
template <typename Real>
struct EdgeAlongAxis {
  Real arc = 0, sin_arc = 0, one_minus_cos_arc = 0;
  Real a = 0, b = 0, s = 0, end = 0, c_squared = 0;
  Real great_circle_peak = 0;  // c
  Real peak = 0;               // the largest |t| on the arc itself
  Real inward_axis = 0;        // w . m_e, m_e = -g the inward edge normal (library orientation)
  Real inward_second_axis = 0; // (v - (w . v) w) . m_e
};

template <typename Real>
EdgeAlongAxis<Real> edge_along_axis(const typename PolygonEdges<Real>::Edge& edge, const Vector3<Real>& axis,
                                    const Vector3<Real>& perpendicular_second_axis) {
  EdgeAlongAxis<Real> result;
  result.arc = edge.arc;
  result.sin_arc = edge.sin_arc;
  result.one_minus_cos_arc = edge.one_minus_cos_arc;
  result.a = dot(axis, edge.start);
  result.b = dot(axis, edge.tangent);
  result.s = result.a * edge.sin_arc - result.b * edge.cos_arc;
  result.end = result.a * edge.cos_arc + result.b * edge.sin_arc;
  result.c_squared = result.a * result.a + result.b * result.b;
  result.great_circle_peak = std::sqrt(result.c_squared);
  // t rises at the start (t'(0) = b > 0) and falls at the end (t'(x) = -s < 0): the great circle's
  // peak lies inside the arc. Otherwise |t| is largest at an end.
  const bool peak_inside = result.b > 0 && result.s > 0;
  result.peak = peak_inside ? result.great_circle_peak
                            : std::fmin(std::fmax(std::fabs(result.a), std::fabs(result.end)),
                                        result.great_circle_peak);
  result.inward_axis = -dot(axis, edge.normal);
  result.inward_second_axis = -dot(perpendicular_second_axis, edge.normal);
  return result;
}

// The edge integrals E_j = integral over [0, x] of t(phi)^j dphi (Arvo 1995, the edge terms of the
// axial moments), for one edge: E_n and two sums by the parity of j (which sums: see the callers).
template <typename Real>
struct EdgePowerSums {
  Real at_exponent = 0;            // E_n
  Real by_parity[2] = {0, 0};      // [j % 2]
};

// Upwards (Arvo's direction): E_0 = x, E_1 = a sin x + b (1 - cos x), and
//   E_j = (a^{j-1} b + t(x)^{j-1} s + (j-1) c^2 E_{j-2}) / j
// (integration by parts of t^{j-1} t; math-notes.md). by_parity sums E_j for j <= n; with
// tail_series set, it sums E_j for j > n instead, going on until both parities have converged:
// E_{j+2} <= peak^2 E_j for t >= 0, so what is left after E_j is at most E_j r / (1 - r), r = peak^2.
template <typename Real>
EdgePowerSums<Real> upward_edge_power_sums(const EdgeAlongAxis<Real>& edge, int n, bool tail_series,
                                           int last_index) {
  CompensatedSum<Real> sums[2];
  Real before_previous[2] = {0, 0};  // E_{j-2} by parity
  Real start_power = 1, end_power = 1;  // a^{j-1}, t(x)^{j-1}
  const Real ratio = edge.peak * edge.peak;
  const Real epsilon = std::numeric_limits<Real>::epsilon();
  bool converged[2] = {false, false};
  EdgePowerSums<Real> result;
  const int last = tail_series ? last_index : n;
  for (int j = 0; j <= last; ++j) {
    Real value;
    if (j == 0) {
      value = edge.arc;
    } else if (j == 1) {
      value = edge.a * edge.sin_arc + edge.b * edge.one_minus_cos_arc;
    } else {
      start_power *= edge.a;
      end_power *= edge.end;
      value = (start_power * edge.b + end_power * edge.s + Real(j - 1) * edge.c_squared * before_previous[j & 1]) /
              Real(j);
    }
    before_previous[j & 1] = value;
    if (j == n) result.at_exponent = value;
    if (!tail_series) {
      sums[j & 1].add(value);
    } else if (j > n) {
      sums[j & 1].add(value);
      converged[j & 1] = std::fabs(value) * ratio <= (1 - ratio) * epsilon * std::fabs(sums[j & 1].value());
      if (converged[0] && converged[1]) break;
    }
  }
  result.by_parity[0] = sums[0].value();
  result.by_parity[1] = sums[1].value();
  return result;
}

// base^k for k = first, first - 1, ..., by one division per step (base in (0, 1]); starts from
// 0 while base^k is below the smallest normal number and switches to pow() where it rises above.
template <typename Real>
class DescendingPower {
 public:
  DescendingPower(Real base, int first) : base_(std::fmin(base, Real(1))), exponent_(first) {
    if (!(base_ > 0)) return;  // 0^k = 0 for every k >= 1
    if (base_ == 1) {
      value_ = 1;
      return;
    }
    const Real normal_exponent = std::log(std::numeric_limits<Real>::min()) / std::log(base_);
    normal_from_ = normal_exponent < Real(first) ? static_cast<int>(normal_exponent) : first;
    if (exponent_ <= normal_from_) value_ = std::pow(base_, Real(exponent_));
  }
  Real value() const { return value_; }
  void step_down() {
    --exponent_;
    if (value_ > 0)
      value_ /= base_;
    else if (base_ > 0 && exponent_ <= normal_from_)
      value_ = std::pow(base_, Real(exponent_));
  }

 private:
  Real base_;
  int exponent_;
  int normal_from_ = 0;
  Real value_ = 0;
};

// Downwards, for an edge whose peak p lies at an end, strictly below the great circle's peak c
// (rho = p / c < 1). In the variables Ê_j = E_j / p^j the recurrence above reads
//   Ê_j = ((j+2) Ê_{j+2} - ((a/p)^{j+1} b + (t(x)/p)^{j+1} s) / p) / ((j+1) c^2 / p^2),
// whose homogeneous solution decays by rho^2 per step downwards: started from Ê_{J+1} = Ê_{J+2} = 0
// at J = n + 2 + L with rho^L <= epsilon, the values reached at j <= n + 2 are exact to rounding
// (Miller's backward recurrence). by_parity sums E_j for j > n (the tail series), by Horner's rule
// in p^2 as the recurrence comes down. Nothing underflows on the way: a/p and t(x)/p are <= 1 and
// one of them is 1.
template <typename Real>
EdgePowerSums<Real> downward_edge_power_sums(const EdgeAlongAxis<Real>& edge, int n) {
  const Real peak = edge.peak;
  const Real rho = peak / edge.great_circle_peak;
  const Real scaled_c_squared = edge.c_squared / (peak * peak);  // 1 / rho^2
  const Real ratio = peak * peak;
  const int extra = static_cast<int>(std::ceil(log_epsilon<Real>() / std::log(rho)));
  const int top = n + 2 + extra;
  DescendingPower<Real> start_power(edge.a / peak, top + 1), end_power(edge.end / peak, top + 1);
  Real after_next[2] = {0, 0};  // Ê_{j+2} by parity
  Real tail[2] = {0, 0};
  Real value = 0;
  for (int j = top; j >= n; --j) {
    const Real boundary = (start_power.value() * edge.b + end_power.value() * edge.s) / peak;
    value = (Real(j + 2) * after_next[j & 1] - boundary) / (Real(j + 1) * scaled_c_squared);
    after_next[j & 1] = value;
    if (j > n) tail[j & 1] = tail[j & 1] * ratio + value;
    start_power.step_down();
    end_power.step_down();
  }
  const Real scale = std::pow(peak, Real(n));  // p^n
  EdgePowerSums<Real> result;
  result.at_exponent = scale * value;
  result.by_parity[(n + 1) & 1] = scale * peak * tail[(n + 1) & 1];
  result.by_parity[n & 1] = scale * ratio * tail[n & 1];
  return result;
}

// True if the region of the polygon contains the direction w: the winding number of its boundary
// around w, from the azimuths of its vertices about w (every edge is a minor arc that does not pass
// through w or -w, so each azimuth step is below pi in size).
template <typename Real>
bool region_contains_direction(const SphericalPolygon<Real>& polygon, const Vector3<Real>& w) {
  const Vector3<Real> helper = std::fabs(w.x) < Real(0.6) ? Vector3<Real>(1, 0, 0) : Vector3<Real>(0, 1, 0);
  const Vector3<Real> e1 = normalize(cross(helper, w)), e2 = cross(w, e1);
  const auto azimuth = [&](const Vector3<Real>& v) { return std::atan2(dot(v, e2), dot(v, e1)); };
  Real total = 0, previous = azimuth(polygon[polygon.size - 1]);
  for (int i = 0; i < polygon.size; ++i) {
    const Real current = azimuth(polygon[i]);
    Real step = current - previous;
    if (step > std::numbers::pi_v<Real>) step -= 2 * std::numbers::pi_v<Real>;
    if (step < -std::numbers::pi_v<Real>) step += 2 * std::numbers::pi_v<Real>;
    total += step;
    previous = current;
  }
  return std::fabs(total) > std::numbers::pi_v<Real>;
}

// The small-polygon rule for t^n (v . u) on the region (t = w . u): each fan triangle is cut into
// parts^2 pieces (parts per side, in the plane of the triangle, which the central projection maps
// exactly onto the spherical fan triangle) and each piece gets the 6 x 6 rule of
// small_polygon_cubature.h, whose error bound is (N + 4) r <= small_polygon_threshold() (0.8
// double, 4 float) for a polynomial of degree < N on a piece of radius r.
// The integrand's effective degree: t^n (v . u) is a polynomial of degree n + 1, but the rule's
// error bound is relative to its largest value on the sphere, 1, not to its size on the region,
// which can be far smaller. What matters for relative accuracy is how fast t^n = exp(n ln t)
// varies over the region: |grad n ln t| = n tan(theta) <= n tan(theta_max) (theta the angle to w;
// largest at the vertex of smallest t, since t has no minimum inside a minor arc), plus sqrt(n)
// for the curvature at the lobe's peak: N = n tan(theta_max) + sqrt(n) + 2. A region that reaches
// the lobe's horizon (t = 0) has no such bound; there the rule is used only while the integrand is
// a polynomial the q x q rule integrates exactly in the collapsed variables (degree n + 2 <= 2q - 1,
// the + 1 being the Duffy factor), with N = n + 2.
// Returns the smallest parts in 1, 2, 4, 8 with (N + 4) r / parts within the bound (more than 1
// only for r <= kSmallPolygonSplitMaxRadius, where boundary formulas lose ~1/r), or 0 when none.
constexpr int kMaxSmallPolygonParts = 8;

template <typename Real>
int small_polygon_parts(const SphericalPolygon<Real>& region, const Vector3<Real>& w, int n) {
  const Real radius = polygon_radius_about_first_vertex(region);
  Real smallest_cosine = 1;
  for (int i = 0; i < region.size; ++i) smallest_cosine = std::fmin(smallest_cosine, dot(w, normalize(region[i])));
  Real degree = Real(n);
  if (smallest_cosine > 0) {
    const Real tangent = std::sqrt(std::fmax(Real(1) - smallest_cosine * smallest_cosine, Real(0))) / smallest_cosine;
    degree = std::fmin(Real(n) * tangent + std::sqrt(Real(n)), std::numeric_limits<Real>::max());
  } else if (n + 2 > 2 * kSmallPolygonGaussPoints - 1) {
    return 0;
  }
  const Real size = (degree + Real(2 + kSmallPolygonOrderOffset)) * radius;
  for (int parts = 1; parts <= kMaxSmallPolygonParts; parts *= 2)
    if (size <= small_polygon_threshold<Real>() * Real(parts))
      return parts == 1 || radius <= Real(kSmallPolygonSplitMaxRadius) ? parts : 0;
  return 0;
}

// Calls visit(piece) for the parts^2 triangles (as 3-vertex polygons, same orientation) that tile
// each fan triangle (v0, v_i, v_i+1) of the polygon in its own plane.
template <typename Real, typename Visitor>
void for_each_small_polygon_piece(const SphericalPolygon<Real>& polygon, int parts, Visitor&& visit) {
  SphericalPolygon<Real> piece;
  piece.size = 3;
  const Real step = Real(1) / Real(parts);
  for (int i = 1; i + 1 < polygon.size; ++i) {
    const Vector3<Real>& apex = polygon[0];
    const Vector3<Real> edge1 = polygon[i] - apex, edge2 = polygon[i + 1] - apex;
    const auto point = [&](int a, int b) { return apex + (Real(a) * step) * edge1 + (Real(b) * step) * edge2; };
    for (int a = 0; a < parts; ++a)
      for (int b = 0; a + b < parts; ++b) {
        piece.vertices[0] = point(a, b);
        piece.vertices[1] = point(a + 1, b);
        piece.vertices[2] = point(a, b + 1);
        visit(piece);
        if (a + b + 1 < parts) {  // the reversed neighbour, same orientation in the plane
          piece.vertices[0] = point(a + 1, b);
          piece.vertices[1] = point(a + 1, b + 1);
          piece.vertices[2] = point(a, b + 1);
          visit(piece);
        }
      }
  }
}

template <typename Real>
struct BoundaryMoments {
  Real cosine_power = 0, cosine_power_times_cosine = 0;
  // The largest ratio of the summed magnitudes of the terms to the magnitude of the result, over
  // tau_n, tau_{n+1} and the double-axis moment.
  Real cancellation = 1;
};

// The magnitude of the terms over that of the sum (1 for a sum of zeros).
template <typename Real>
Real cancellation_ratio(Real magnitude, Real value) {
  if (magnitude == 0) return 1;
  return std::fabs(value) > 0 ? magnitude / std::fabs(value) : std::numeric_limits<Real>::infinity();
}

// Both moments from the edges, by Arvo's forward recurrence or by the tail series.
//   forward (Arvo 1995): (k+1) tau_k = Omega [k even] + sum_e (w . m_e) sum_{j <= k-1, j = k-1 mod 2} E_e,j
//   tail:                (k+1) tau_k = - sum_e (w . m_e) sum_{j >= k+1, j = k+1 mod 2} E_e,j
// for k = n and n + 1; then the double-axis moment from v = (w . v) w + v_perp: the integral of
// t^n (w . u) is tau_{n+1}, and the divergence theorem on the sphere gives
// (n+2) integral of t^n (v_perp . u) = sum_e (v_perp . m_e) E_e,n   (v_perp . w = 0).
template <typename Real>
BoundaryMoments<Real> boundary_moments(const EdgeAlongAxis<Real>* along, int edge_count, Real solid_angle, int n,
                                       Real axis_dot_second, Real region_peak, bool tail, int tail_last_index) {
  CompensatedSum<Real> power_sum, next_power_sum, second_sum;  // (n+1) tau_n, (n+2) tau_{n+1}, (n+2) v_perp part
  Real power_magnitude = 0, next_power_magnitude = 0, second_magnitude = 0;
  const auto add = [](CompensatedSum<Real>& sum, Real& magnitude, Real term) {
    sum.add(term);
    magnitude += std::fabs(term);
  };
  if (!tail) add(n % 2 == 0 ? power_sum : next_power_sum, n % 2 == 0 ? power_magnitude : next_power_magnitude, solid_angle);
  for (int e = 0; e < edge_count; ++e) {
    const EdgeAlongAxis<Real>& edge = along[e];
    EdgePowerSums<Real> sums;
    Real sign = 1;
    if (!tail) {
      sums = upward_edge_power_sums(edge, n, false, n);
    } else {
      if (!(edge.peak > 0)) continue;  // t = 0 along the whole edge: E_j = 0 for j >= 1
      const bool downward = edge.peak < edge.great_circle_peak &&
                            Real(n) * std::log(edge.great_circle_peak / region_peak) > log_upward_growth_limit<Real>();
      sums = downward ? downward_edge_power_sums(edge, n) : upward_edge_power_sums(edge, n, true, tail_last_index);
      sign = -1;
    }
    add(power_sum, power_magnitude, sign * edge.inward_axis * sums.by_parity[(n + 1) & 1]);
    add(next_power_sum, next_power_magnitude, sign * edge.inward_axis * sums.by_parity[n & 1]);
    add(second_sum, second_magnitude, edge.inward_second_axis * sums.at_exponent);
  }
  BoundaryMoments<Real> result;
  result.cosine_power = power_sum.value() / Real(n + 1);
  result.cosine_power_times_cosine = (axis_dot_second * next_power_sum.value() + second_sum.value()) / Real(n + 2);
  result.cancellation = std::fmax(
      std::fmax(cancellation_ratio(power_magnitude, power_sum.value()),
                cancellation_ratio(next_power_magnitude, next_power_sum.value())),
      cancellation_ratio(std::fabs(axis_dot_second) * next_power_magnitude + second_magnitude,
                         Real(n + 2) * result.cosine_power_times_cosine));
  return result;
}

template <typename Real>
void validate_polygon(const SphericalPolygon<Real>& polygon) {
  if (polygon.size < 0 || polygon.size > kMaxClippedPolygonVertices)
    throw InvalidInput("a polygon holds 0 to " + std::to_string(kMaxClippedPolygonVertices) +
                       " vertices, got " + std::to_string(polygon.size));
  for (int i = 0; i < polygon.size; ++i) {
    if (!is_finite(polygon[i])) throw InvalidInput("vertex " + std::to_string(i) + " is not finite");
    if (polygon[i].x == 0 && polygon[i].y == 0 && polygon[i].z == 0)
      throw InvalidInput("vertex " + std::to_string(i) + " is zero (a direction is needed)");
  }
}

template <typename Real>
void validate_direction(const Vector3<Real>& direction, const char* what) {
  if (!is_finite(direction) || (direction.x == 0 && direction.y == 0 && direction.z == 0))
    throw InvalidInput(std::string(what) + " must be finite and non-zero");
}

void validate_exponent(int exponent) {
  if (exponent < 0 || exponent > kMaxPhongExponent)
    throw InvalidInput("the Phong exponent must be an integer in 0.." + std::to_string(kMaxPhongExponent) +
                       ", got " + std::to_string(exponent));
}

}  // namespace

template <typename Real>
ClampedAxialMoments<Real> clamped_axial_moments(const SphericalPolygon<Real>& polygon, const Vector3<Real>& axis,
                                                int exponent, const Vector3<Real>& second_axis,
                                                AxialMomentMethod method) {
  validate_exponent(exponent);
  validate_direction(axis, "the lobe axis");
  validate_direction(second_axis, "the second axis");
  validate_polygon(polygon);
  const int n = exponent;
  const Vector3<Real> w = normalize(axis), v = normalize(second_axis);
  ClampedAxialMoments<Real> result;
  // max(0, t)^n is t^n on the lobe's hemisphere (n >= 1); n = 0 is the constant 1 everywhere.
  const SphericalPolygon<Real> region = n == 0 ? polygon : clip_polygon_to_hemisphere(polygon, w);
  if (region.empty()) return result;

  // Small against the lobe: the small-polygon rule (see small_polygon_parts).
  const int parts = small_polygon_parts(region, w, n);
  if (method == AxialMomentMethod::small_polygon_cubature ||
      (method == AxialMomentMethod::automatic && parts > 0)) {
    CompensatedSum<Real> power_sum, times_cosine_sum;
    for_each_small_polygon_piece(region, std::max(parts, 1), [&](const SphericalPolygon<Real>& piece) {
      for_each_small_polygon_node(piece, 0, [&](const Vector3<Real>& u, Real weight) {
        const Real t = std::fmax(dot(w, u), Real(0));
        const Real power = n == 0 ? weight : weight * std::pow(t, Real(n));
        power_sum.add(power);
        times_cosine_sum.add(power * dot(v, u));
      });
    });
    result.cosine_power = power_sum.value();
    result.cosine_power_times_cosine = times_cosine_sum.value();
    result.method_used = AxialMomentMethod::small_polygon_cubature;
    return result;
  }

  const Real axis_dot_second = dot(w, v);
  const Vector3<Real> perpendicular = v - axis_dot_second * w;
  const PolygonEdges<Real> edges = prepare_polygon_edges(region);
  std::array<EdgeAlongAxis<Real>, kMaxClippedPolygonVertices> along;
  Real region_peak = 0;  // t_max over the boundary (and over the region unless it contains w)
  for (int e = 0; e < edges.count; ++e) {
    along[e] = edge_along_axis(edges.edges[e], w, perpendicular);
    region_peak = std::fmax(region_peak, along[e].peak);
  }
  region_peak = std::fmin(region_peak, Real(1));
  result.method_used = AxialMomentMethod::forward_recurrence;
  if (n > 0 && !(region_peak > 0)) return result;  // the region lies on the lobe's horizon: t^n = 0

  // The tail series: when asked for, or automatically when the whole region lies where
  // t^n < epsilon^(1/8); it needs t_max < 1 and w outside the region, and is used only when its
  // length is affordable: on an edge summed upwards, the terms j = n+1 .. n+2M with
  // r^M <= epsilon (1 - r) / r, r = t_max^2 (see upward_edge_power_sums).
  bool tail = false;
  int tail_last_index = n;
  if (n > 0 && region_peak < 1 && method != AxialMomentMethod::forward_recurrence &&
      (method == AxialMomentMethod::tail_series || Real(n) * std::log(region_peak) < log_tail_threshold<Real>())) {
    const Real ratio = region_peak * region_peak;
    const Real terms = std::fmax(
        std::log(std::numeric_limits<Real>::epsilon() * (1 - ratio) / ratio) / std::log(ratio), Real(0));
    if (terms <= Real(kTailTermsPerExponent) * Real(n + 16) && !region_contains_direction(region, w)) {
      tail = true;
      tail_last_index = n + 4 + 2 * static_cast<int>(std::ceil(terms));
    }
  }
  const Real solid_angle = tail ? Real(0) : polygon_solid_angle(region);
  const BoundaryMoments<Real> moments =
      boundary_moments(along.data(), edges.count, solid_angle, n, axis_dot_second, region_peak, tail, tail_last_index);
  result.method_used = tail ? AxialMomentMethod::tail_series : AxialMomentMethod::forward_recurrence;
  result.cosine_power = moments.cosine_power;
  result.cosine_power_times_cosine = moments.cosine_power_times_cosine;
  result.cancellation = moments.cancellation;
  return result;
}

template <typename Real>
Real normalized_phong_brdf(int exponent, Real cos_angle_to_reflected_direction) {
  validate_exponent(exponent);
  const Real normalization = Real(exponent + 2) / (2 * std::numbers::pi_v<Real>);
  if (exponent == 0) return normalization;
  const Real t = std::fmin(cos_angle_to_reflected_direction, Real(1));
  return t > 0 ? normalization * std::pow(t, Real(exponent)) : Real(0);
}

template <typename Real>
PhongPolygonLightIntegrals<Real> integrate_phong_over_polygon_light(const SphericalPolygon<Real>& light,
                                                                   const Vector3<Real>& normal,
                                                                   const Vector3<Real>& reflected_direction,
                                                                   int exponent, LightSidedness sidedness,
                                                                   AxialMomentMethod method) {
  validate_exponent(exponent);
  validate_direction(normal, "the normal");
  validate_direction(reflected_direction, "the reflected direction");
  validate_polygon(light);
  PhongPolygonLightIntegrals<Real> result;
  if (light.empty()) return result;
  const Real facing = polygon_solid_angle(light);
  const SphericalPolygon<Real> above_horizon = clip_polygon_to_hemisphere(light, normal);
  const ClampedAxialMoments<Real> moments =
      clamped_axial_moments(above_horizon, reflected_direction, exponent, normal, method);
  const Real normalization = Real(exponent + 2) / (2 * std::numbers::pi_v<Real>);
  result.brdf_times_cosine = apply_light_sidedness(normalization * moments.cosine_power_times_cosine, facing, sidedness);
  result.cosine_power = apply_light_sidedness(moments.cosine_power, facing, sidedness);
  result.method_used = moments.method_used;
  return result;
}

#define SHCLIP_INSTANTIATE(Real)                                                                       \
  template ClampedAxialMoments<Real> clamped_axial_moments<Real>(const SphericalPolygon<Real>&,         \
                                                                 const Vector3<Real>&, int,             \
                                                                 const Vector3<Real>&, AxialMomentMethod); \
  template Real normalized_phong_brdf<Real>(int, Real);                                                 \
  template PhongPolygonLightIntegrals<Real> integrate_phong_over_polygon_light<Real>(                   \
      const SphericalPolygon<Real>&, const Vector3<Real>&, const Vector3<Real>&, int, LightSidedness,   \
      AxialMomentMethod);
SHCLIP_INSTANTIATE(float)
SHCLIP_INSTANTIATE(double)
#undef SHCLIP_INSTANTIATE

}  // namespace shclip
