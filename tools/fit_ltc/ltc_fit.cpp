// The LTC fit (ltc_fit.h has the method and its formulas).
#include "ltc_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

#include "shclip/errors.h"
#include "shclip/ggx_brdf.h"

namespace shclip::ltc_fit {

namespace {

constexpr double kPi = std::numbers::pi;

struct GaussLegendreRule {
  std::vector<double> nodes, weights;  // on [-1, 1]
};

// The n-point Gauss-Legendre rule: Newton's method on P_n from Chebyshev-like starting points
// (cos(pi (k + 3/4) / (n + 1/2)), Abramowitz & Stegun 22.16.6), P_n by its three-term recurrence,
// weights 2 / ((1 - x^2) P_n'(x)^2) (Abramowitz & Stegun 25.4.29).
GaussLegendreRule gauss_legendre_rule(int n) {
  GaussLegendreRule rule;
  for (int k = 0; k < n; ++k) {
    double x = std::cos(kPi * (k + 0.75) / (n + 0.5));
    double derivative = 0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1, p1 = x;
      for (int m = 2; m <= n; ++m) {
        const double p2 = ((2 * m - 1) * x * p1 - (m - 1) * p0) / m;
        p0 = p1;
        p1 = p2;
      }
      // p1 = P_n(x), p0 = P_{n-1}(x); P_n' = n (x P_n - P_{n-1}) / (x^2 - 1).
      derivative = n * (x * p1 - p0) / (x * x - 1);
      const double step = p1 / derivative;
      x -= step;
      if (std::fabs(step) < 1e-16) break;
    }
    rule.nodes.push_back(x);
    rule.weights.push_back(2 / ((1 - x * x) * derivative * derivative));
  }
  return rule;
}

// 12 points on the equal panels, 6 on the geometric ones (each of those sees a smooth piece of the
// integrand at its own scale).
const GaussLegendreRule& uniform_panel_rule() {
  static const GaussLegendreRule rule = gauss_legendre_rule(12);
  return rule;
}
const GaussLegendreRule& graded_panel_rule() {
  static const GaussLegendreRule rule = gauss_legendre_rule(6);
  return rule;
}

// Equal panels away from the ends, and panels halving in width towards each graded end (down to
// 2^-40 of the interval), at refinement 1 (ltc_fit_test checks refinement 2 against it).
constexpr int kUniformPanels = 8;
constexpr int kGradedLevels = 40;

// Calls add(x, w) for the nodes and weights of a composite Gauss-Legendre rule on [low, high]
// whose panels shrink geometrically towards `high` when graded (towards a boundary layer or an
// endpoint singularity of the integrand: Gauss on a geometric mesh keeps converging fast there).
template <typename Add>
void composite_gauss_legendre(double low, double high, bool graded, int refinement, Add&& add) {
  auto panel = [&](double a, double b, const GaussLegendreRule& rule) {
    for (std::size_t k = 0; k < rule.nodes.size(); ++k)
      add(a + (b - a) * 0.5 * (rule.nodes[k] + 1), 0.5 * (b - a) * rule.weights[k]);
  };
  const double length = high - low;
  const double uniform_end = graded ? high - length / 2 : high;
  const int uniform_panels = kUniformPanels * refinement;
  for (int p = 0; p < uniform_panels; ++p)
    panel(low + (uniform_end - low) * p / uniform_panels, low + (uniform_end - low) * (p + 1) / uniform_panels,
          uniform_panel_rule());
  if (!graded) return;
  const int levels = kGradedLevels * refinement;
  for (int level = 1; level <= levels; ++level) {
    // [high - length 2^-level, high - length 2^-(level+1)], the last one closing at high.
    const double a = high - std::ldexp(length, -level);
    const double b = level == levels ? high : high - std::ldexp(length, -level - 1);
    for (int sub = 0; sub < refinement; ++sub)
      panel(a + (b - a) * sub / refinement, a + (b - a) * (sub + 1) / refinement, graded_panel_rule());
  }
}

// The same graded towards both ends.
template <typename Add>
void composite_gauss_legendre_graded_both_ends(double low, double high, int refinement, Add&& add) {
  const double middle = 0.5 * (low + high);
  composite_gauss_legendre(middle, high, true, refinement, add);
  // [low, middle] graded towards low: mirror x -> low + middle - x.
  composite_gauss_legendre(low, middle, true, refinement,
                           [&](double x, double w) { add(low + middle - x, w); });
}

// u of a polar angle theta_h: the inverse of tan^2 theta = alpha^2 u / (1 - u).
double cumulative_of_polar_angle(double alpha, double theta) {
  if (theta >= kPi / 2) return 1;
  const double t = std::tan(theta);
  return t * t / (alpha * alpha + t * t);
}

struct LobeIntegrand {
  double alpha;
  Vector3<double> view;
  int refinement;
  // Adds to sums weight times the phi-integral at one u of G2 (v.h) / (cos_v cos_h) / pi, and of
  // that times the Schlick weight, l_x and l_z, over phi in [0, phi_max].
  void add_phi_integral(double u, double weight, double* sums) const {
    const double denominator = 1 - u + alpha * alpha * u;
    const double cos_h = std::sqrt((1 - u) / denominator), sin_h = alpha * std::sqrt(u / denominator);
    const double sin_v = view.x, cos_v = view.z;
    // The upper end of phi: l_z = 2 cos_h (v.h) - cos_v > 0  <=>  cos phi > kappa.
    double phi_max = kPi;
    if (sin_v > 0 && sin_h > 0) {
      const double kappa = -cos_v * (2 * cos_h * cos_h - 1) / (2 * cos_h * sin_h * sin_v);
      if (kappa >= 1) return;
      if (kappa > -1) phi_max = std::acos(kappa);
    } else if (2 * cos_h * cos_h - 1 <= 0) {
      return;
    }
    // Near phi_max the light grazes the surface: G2 / cos_v has a boundary layer there of width
    // ~cos_v, hence the grading.
    composite_gauss_legendre(0.0, phi_max, phi_max < kPi, refinement, [&](double phi, double phi_weight) {
      const Vector3<double> h(sin_h * std::cos(phi), sin_h * std::sin(phi), cos_h);
      const double view_dot_half = dot(view, h);
      const Vector3<double> light = h * (2 * view_dot_half) - view;
      if (!(light.z > 0)) return;  // rounding at phi_max
      const double value =
          ggx_height_correlated_masking_shadowing(alpha, view, light) * view_dot_half / (cos_v * cos_h);
      const double w = weight * phi_weight / kPi * value;  // g(l) dl
      sums[0] += w;
      sums[1] += w * schlick_fresnel_weight(view_dot_half);
      sums[2] += w * light.x;
      sums[3] += w * light.z;
    });
  }
};

}  // namespace

LobeIntegrals integrate_ggx_lobe(double alpha, double cos_theta_view, int refinement) {
  const double sin_theta_view = std::sqrt((1 - cos_theta_view) * (1 + cos_theta_view));
  const LobeIntegrand integrand{alpha, Vector3<double>(sin_theta_view, 0, cos_theta_view), refinement};
  const double theta_view = std::atan2(sin_theta_view, cos_theta_view);
  const double breaks[3] = {0, cumulative_of_polar_angle(alpha, kPi / 4 - theta_view / 2),
                            cumulative_of_polar_angle(alpha, kPi / 4 + theta_view / 2)};
  double sums[4] = {0, 0, 0, 0};
  for (int interval = 0; interval < 2; ++interval) {
    const double low = breaks[interval], high = breaks[interval + 1];
    if (!(high > low)) continue;
    // Graded towards both ends: the phi range starts shrinking at u1 and vanishes at u2 (square-root
    // endpoint behaviour), and for small alpha theta_h sweeps most of its range just below u1.
    composite_gauss_legendre_graded_both_ends(low, high, refinement, [&](double u, double weight) {
      integrand.add_phi_integral(u, weight, sums);
    });
  }
  LobeIntegrals lobe;
  lobe.magnitude = sums[0];
  lobe.fresnel = sums[1];
  lobe.average_direction = normalize(Vector3<double>(sums[2], 0, sums[3]));
  return lobe;
}

double ltc_distribution(const LtcCoefficients<double>& c, const Vector3<double>& l) {
  const Vector3<double> w(c.m00 * l.x + c.m02 * l.z, c.m11 * l.y, c.m20 * l.x + l.z);
  if (!(w.z > 0)) return 0;
  const double determinant = c.m11 * (c.m00 - c.m02 * c.m20);
  const double length_squared = dot(w, w);
  return w.z * determinant / (kPi * length_squared * length_squared);
}

FitErrors measure_fit_errors(double alpha, double cos_theta_view, const LtcCoefficients<double>& c,
                             int samples_per_axis) {
  validate_ltc_coefficients(c);
  const double sin_theta_view = std::sqrt((1 - cos_theta_view) * (1 + cos_theta_view));
  const Vector3<double> view(sin_theta_view, 0, cos_theta_view);
  // M up to scale (the adjugate of M^-1): [[1, 0, -m02], [0, (m00 - m02 m20) / m11, 0], [-m20, 0, m00]].
  const double m11_forward = (c.m00 - c.m02 * c.m20) / c.m11;
  const double inverse_magnitude = 1 / c.magnitude;
  const int k = samples_per_axis;
  double sum_l3 = 0, sum_l1 = 0, sum_mass = 0;
  // One sample at light: both densities, the difference, the balance-heuristic term.
  auto accumulate = [&](const Vector3<double>& light) {
    const double ltc = ltc_distribution(c, light);
    const double lobe = ggx_specular_brdf(alpha, 1.0, view, light) * std::fmax(light.z, 0.0) * inverse_magnitude;
    Vector3<double> half = view + light;
    if (half.z < 0) half = -half;  // the half-vector sampler draws the upper one of +-h
    const double half_length = length(half);
    if (!(half_length > 0)) return;
    half = half / half_length;
    const double half_pdf = ggx_normal_distribution(alpha, half) * half.z / (4 * std::fabs(dot(view, half)));
    const double pdf_sum = ltc + (std::isfinite(half_pdf) ? half_pdf : 0);
    if (!(pdf_sum > 0)) return;
    const double difference = std::fabs(ltc - lobe);
    sum_l1 += difference / pdf_sum;
    sum_l3 += difference * difference * difference / pdf_sum;
    sum_mass += ltc / pdf_sum;
  };
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j < k; ++j) {
      const double u1 = (i + 0.5) / k, u2 = (j + 0.5) / k;
      const double phi = 2 * kPi * u2;
      // From D: a cosine-distributed direction pushed through M.
      const double r = std::sqrt(u1);
      const Vector3<double> cosine_sample(r * std::cos(phi), r * std::sin(phi), std::sqrt(1 - u1));
      accumulate(normalize(Vector3<double>(cosine_sample.x - c.m02 * cosine_sample.z, m11_forward * cosine_sample.y,
                                           -c.m20 * cosine_sample.x + c.m00 * cosine_sample.z)));
      // From p: h with density D(h) cos theta_h, reflected.
      const double denominator = 1 - u1 + alpha * alpha * u1;
      const double cos_h = std::sqrt((1 - u1) / denominator), sin_h = alpha * std::sqrt(u1 / denominator);
      const Vector3<double> h(sin_h * std::cos(phi), sin_h * std::sin(phi), cos_h);
      accumulate(h * (2 * dot(view, h)) - view);
    }
  }
  return {sum_l3 / (k * k), sum_l1 / (k * k), sum_mass / (k * k)};
}

namespace {

// M = R N as a 2x2 xz block (M00, M02; M20, M22) and M11.
struct XzMatrix {
  double m00, m02, m20, m22, m11;
};

XzMatrix shading_frame_matrix(const FitParameters& n, const Vector3<double>& average) {
  const double ax = average.x, az = average.z;
  return {az * n.a + ax * n.d, az * n.b + ax, -ax * n.a + az * n.d, -ax * n.b + az, n.c};
}

}  // namespace

LtcCoefficients<double> inverse_coefficients(const FitParameters& parameters, const LobeIntegrals& lobe) {
  const XzMatrix m = shading_frame_matrix(parameters, lobe.average_direction);
  LtcCoefficients<double> c;
  c.m00 = m.m22 / m.m00;
  c.m02 = -m.m02 / m.m00;
  c.m20 = -m.m20 / m.m00;
  c.m11 = (m.m00 * m.m22 - m.m02 * m.m20) / (m.m00 * m.m11);
  c.magnitude = lobe.magnitude;
  c.fresnel = lobe.fresnel;
  return c;
}

FitParameters fit_parameters(const LtcCoefficients<double>& c, const LobeIntegrals& lobe) {
  // M up to a positive scale: the adjugate of M^-1, [[1, 0, -m02], [0, (m00 - m02 m20) / m11, 0], [-m20, 0, m00]];
  // then N = R^T M, scaled to N22 = 1.
  const double ax = lobe.average_direction.x, az = lobe.average_direction.z;
  const double m00 = 1, m02 = -c.m02, m20 = -c.m20, m22 = c.m00, m11 = (c.m00 - c.m02 * c.m20) / c.m11;
  // R^T = [[az, 0, -ax], [0, 1, 0], [ax, 0, az]].
  const double n00 = az * m00 - ax * m20, n02 = az * m02 - ax * m22;
  const double n20 = ax * m00 + az * m20, n22 = ax * m02 + az * m22;
  return {n00 / n22, n02 / n22, m11 / n22, n20 / n22};
}

double fit_objective(double alpha, double cos_theta_view, const LobeIntegrals& lobe, const FitParameters& n) {
  const double infinity = std::numeric_limits<double>::infinity();
  if (!(n.a > 0) || !(n.c > 0) || !(n.c * (n.a - n.b * n.d) > 0) || !std::isfinite(n.b) || !std::isfinite(n.d))
    return infinity;
  if (!(shading_frame_matrix(n, lobe.average_direction).m00 > 0)) return infinity;
  const LtcCoefficients<double> coefficients = inverse_coefficients(n, lobe);
  for (const double entry : {coefficients.m00, coefficients.m02, coefficients.m11, coefficients.m20})
    if (!(std::fabs(entry) <= kMaximumInverseEntry)) return infinity;
  FitErrors errors;
  try {
    errors = measure_fit_errors(alpha, cos_theta_view, coefficients, kFitSamplesPerAxis);
  } catch (const InvalidInput&) {
    return infinity;  // overflowed coefficients
  }
  // A nearly singular M makes D a needle that its own samples no longer resolve (D evaluates to 0
  // or overflows at them), and the estimate then ignores D's mass: such an M is rejected.
  if (!(std::fabs(errors.distribution_mass - 1) <= kDistributionMassTolerance)) return infinity;
  return errors.l3;
}

MinimisationResult minimise_nelder_mead(const std::function<double(const std::vector<double>&)>& function,
                                        const std::vector<double>& start, const std::vector<double>& steps,
                                        int max_evaluations, double relative_tolerance) {
  const std::size_t n = start.size();
  std::vector<std::vector<double>> simplex(n + 1, start);
  for (std::size_t k = 0; k < n; ++k) simplex[k + 1][k] += steps[k];
  std::vector<double> values(n + 1);
  int evaluations = 0;
  auto evaluate = [&](const std::vector<double>& x) {
    ++evaluations;
    const double value = function(x);
    return std::isnan(value) ? std::numeric_limits<double>::infinity() : value;
  };
  for (std::size_t k = 0; k <= n; ++k) values[k] = evaluate(simplex[k]);
  std::vector<std::size_t> order(n + 1);
  auto along = [&](const std::vector<double>& centroid, const std::vector<double>& worst, double t) {
    std::vector<double> x(n);
    for (std::size_t k = 0; k < n; ++k) x[k] = centroid[k] + t * (worst[k] - centroid[k]);
    return x;
  };
  while (true) {
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
    const std::size_t best = order.front(), worst = order.back(), second_worst = order[n - 1];
    const double spread = values[worst] - values[best];
    if (evaluations >= max_evaluations ||
        (std::isfinite(spread) && spread <= std::fmax(relative_tolerance * std::fabs(values[best]), 1e-300)))
      break;
    std::vector<double> centroid(n, 0.0);
    for (std::size_t v = 0; v <= n; ++v)
      if (v != worst)
        for (std::size_t k = 0; k < n; ++k) centroid[k] += simplex[v][k] / n;
    const std::vector<double> reflected = along(centroid, simplex[worst], -1);
    const double reflected_value = evaluate(reflected);
    if (reflected_value < values[best]) {
      const std::vector<double> expanded = along(centroid, simplex[worst], -2);
      const double expanded_value = evaluate(expanded);
      if (expanded_value < reflected_value) {
        simplex[worst] = expanded;
        values[worst] = expanded_value;
      } else {
        simplex[worst] = reflected;
        values[worst] = reflected_value;
      }
      continue;
    }
    if (reflected_value < values[second_worst]) {
      simplex[worst] = reflected;
      values[worst] = reflected_value;
      continue;
    }
    // Contraction: outside if the reflection beat the worst point, inside otherwise.
    const bool outside = reflected_value < values[worst];
    const std::vector<double> contracted = along(centroid, simplex[worst], outside ? -0.5 : 0.5);
    const double contracted_value = evaluate(contracted);
    if (contracted_value < (outside ? reflected_value : values[worst])) {
      simplex[worst] = contracted;
      values[worst] = contracted_value;
      continue;
    }
    // Shrink towards the best point.
    for (std::size_t v = 0; v <= n; ++v) {
      if (v == best) continue;
      for (std::size_t k = 0; k < n; ++k) simplex[v][k] = simplex[best][k] + 0.5 * (simplex[v][k] - simplex[best][k]);
      values[v] = evaluate(simplex[v]);
    }
  }
  const std::size_t best =
      static_cast<std::size_t>(std::min_element(values.begin(), values.end()) - values.begin());
  return {simplex[best], values[best], evaluations};
}

CellFit fit_cell(int roughness_index, int view_index, const std::vector<FitParameters>& starts) {
  const double alpha = ltc_grid_alpha(roughness_index);
  const double cos_theta_view = ltc_grid_cos_theta_view(view_index);
  const LobeIntegrals lobe = integrate_ggx_lobe(alpha, cos_theta_view);
  const bool symmetric = view_index == 0;
  auto to_parameters = [&](const std::vector<double>& x) {
    return symmetric ? FitParameters{x[0], 0, x[0], 0} : FitParameters{x[0], x[1], x[2], x[3]};
  };
  auto objective = [&](const std::vector<double>& x) {
    return fit_objective(alpha, cos_theta_view, lobe, to_parameters(x));
  };
  auto to_vector = [&](const FitParameters& n) {
    return symmetric ? std::vector<double>{n.a} : std::vector<double>{n.a, n.b, n.c, n.d};
  };
  CellFit fit;
  std::vector<double> point = to_vector(starts.empty() ? FitParameters{} : starts.front());
  double value = objective(point);
  ++fit.evaluations;
  for (std::size_t k = 1; k < starts.size(); ++k) {
    const std::vector<double> candidate = to_vector(starts[k]);
    const double candidate_value = objective(candidate);
    ++fit.evaluations;
    if (candidate_value < value) {
      point = candidate;
      value = candidate_value;
    }
  }
  for (int run = 0; run < 4; ++run) {
    // Steps of a tenth of each entry, at least a tenth of alpha (the lobe's width in N's units).
    std::vector<double> steps(point.size());
    for (std::size_t k = 0; k < point.size(); ++k) steps[k] = std::fmax(0.1 * std::fabs(point[k]), 0.1 * alpha);
    const MinimisationResult result = minimise_nelder_mead(objective, point, steps, 3000, 1e-9);
    fit.evaluations += result.evaluations;
    const bool gained_enough = result.value < value * (1 - 1e-6);
    if (result.value < value) {
      point = result.point;
      value = result.value;
    }
    if (!gained_enough && run > 0) break;
  }
  fit.parameters = to_parameters(point);
  LtcTableCell& cell = fit.cell;
  cell.roughness_index = roughness_index;
  cell.view_index = view_index;
  cell.roughness = ltc_grid_roughness(roughness_index);
  cell.alpha = alpha;
  cell.view_coordinate = ltc_grid_view_coordinate(view_index);
  cell.cos_theta_view = cos_theta_view;
  cell.coefficients = inverse_coefficients(fit.parameters, lobe);
  const FitErrors errors = measure_fit_errors(alpha, cos_theta_view, cell.coefficients, kReportSamplesPerAxis);
  cell.l3_error = errors.l3;
  cell.l1_error = errors.l1;
  return fit;
}

}  // namespace shclip::ltc_fit
