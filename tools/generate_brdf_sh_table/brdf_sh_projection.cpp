// The BRDF SH projection (brdf_sh_projection.h has the method and its formulas).
#include "brdf_sh_projection.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "shclip/errors.h"
#include "shclip/ggx_brdf.h"
#include "shclip/ground_truth.h"
#include "shclip/horizon_clipping.h"
#include "shclip/polygon_integrator.h"
#include "shclip/spherical_harmonics.h"
#include "shclip/zonal_lobes.h"

namespace shclip::brdf_sh {

namespace {

constexpr double kPi = std::numbers::pi;

// Composite-rule geometry (brdf_sh_projection.h): equal panels over the middle of an interval,
// panels halving in width over the graded quarter at each graded end.
constexpr int kEqualPanels = 8;
constexpr int kGradedLevels = 20;
constexpr int kPointsPerPanelPerRefinement = 8;

struct LinePoint {
  double x, weight;
};

// The n-point Gauss-Legendre rule on [-1, 1]: each root of P_n by Newton's method from the
// estimate cos(pi (k - 1/4) / (n + 1/2)) (Abramowitz & Stegun 22.16.6), P_n and P_{n-1} by Bonnet's
// recurrence, weight 2 / ((1 - x^2) P_n'(x)^2) (Abramowitz & Stegun 25.4.29). Symmetric by
// construction: the roots in (0, 1) are computed and mirrored.
std::vector<LinePoint> gauss_legendre_points(int n) {
  std::vector<LinePoint> points(n);
  for (int k = 0; k < (n + 1) / 2; ++k) {
    double root = std::cos(kPi * (k + 0.75) / (n + 0.5));
    double slope = 1;
    for (int newton_step = 0; newton_step < 60; ++newton_step) {
      double value = 1, previous_value = 0;  // P_j(root), P_{j-1}(root)
      for (int degree = 1; degree <= n; ++degree) {
        const double next = ((2 * degree - 1) * root * value - (degree - 1) * previous_value) / degree;
        previous_value = value;
        value = next;
      }
      slope = n * (previous_value - root * value) / (1 - root * root);  // P_n'(root)
      const double correction = value / slope;
      root -= correction;
      if (std::fabs(correction) <= 1e-16) break;
    }
    const double weight = 2 / ((1 - root * root) * slope * slope);
    points[k] = {-root, weight};
    points[n - 1 - k] = {root, weight};
  }
  if (n % 2 == 1) points[n / 2].x = 0;
  return points;
}

// The composite rule on [low, high] (see the constants above), from the base rule on [-1, 1].
std::vector<LinePoint> composite_rule(double low, double high, bool grade_low, bool grade_high,
                                      const std::vector<LinePoint>& base) {
  std::vector<LinePoint> points;
  auto add_panel = [&](double a, double b) {
    for (const LinePoint& p : base) points.push_back({a + (b - a) * 0.5 * (p.x + 1), 0.5 * (b - a) * p.weight});
  };
  const double length = high - low;
  if (!(length > 0)) return points;
  const double quarter = length / 4;
  const double equal_low = grade_low ? low + quarter : low;
  const double equal_high = grade_high ? high - quarter : high;
  if (grade_low) {
    double inner = low + quarter;
    for (int level = 0; level < kGradedLevels; ++level) {
      const double outer = low + quarter * std::ldexp(1.0, -(level + 1));
      add_panel(outer, inner);
      inner = outer;
    }
    add_panel(low, inner);
  }
  for (int panel = 0; panel < kEqualPanels; ++panel)
    add_panel(equal_low + (equal_high - equal_low) * panel / kEqualPanels,
              equal_low + (equal_high - equal_low) * (panel + 1) / kEqualPanels);
  if (grade_high) {
    double inner = high - quarter;
    for (int level = 0; level < kGradedLevels; ++level) {
      const double outer = high - quarter * std::ldexp(1.0, -(level + 1));
      add_panel(inner, outer);
      inner = outer;
    }
    add_panel(inner, high);
  }
  return points;
}

void check_cell(double alpha, double cos_theta_view, int refinement) {
  if (!(alpha > 0 && alpha <= 1))
    throw InvalidInput("alpha must lie in (0, 1], got " + std::to_string(alpha));
  if (!(cos_theta_view > 0 && cos_theta_view <= 1))
    throw InvalidInput("cos theta_view must lie in (0, 1], got " + std::to_string(cos_theta_view));
  if (refinement < 1) throw InvalidInput("refinement must be >= 1, got " + std::to_string(refinement));
}

// Accumulates weight * value * y_i for m >= 0 (the m < 0 integrals of an even function vanish).
void accumulate_even_basis(int order, const double* basis, double weighted_value, double* coefficients) {
  for (int band = 0; band < order; ++band)
    for (int m = 0; m <= band; ++m) {
      const int index = spherical_harmonic_index(band, m);
      coefficients[index] += weighted_value * basis[index];
    }
}

}  // namespace

Vector3<double> view_direction(double cos_theta_view) {
  return {std::sqrt(std::fmax(0.0, 1 - cos_theta_view * cos_theta_view)), 0, cos_theta_view};
}

Vector3<double> mirror_direction(double cos_theta_view) {
  const Vector3<double> v = view_direction(cos_theta_view);
  return {-v.x, 0, v.z};
}

void for_each_lobe_quadrature_node(double alpha, double cos_theta_view, int refinement,
                                   const std::function<void(const LightQuadratureNode&)>& visit) {
  check_cell(alpha, cos_theta_view, refinement);
  const std::vector<LinePoint> base = gauss_legendre_points(kPointsPerPanelPerRefinement * refinement);
  const Vector3<double> view = view_direction(cos_theta_view);
  const double sin_view = view.x, cos_view = view.z;
  const double view_angle = std::atan2(sin_view, cos_view);
  // The stretched angle of a half-vector angle: tan t = tan(theta_h) / alpha.
  auto stretched = [&](double half_angle) { return std::atan2(std::sin(half_angle), alpha * std::cos(half_angle)); };
  const double t1 = stretched(kPi / 4 - view_angle / 2);
  const double t2 = stretched(kPi / 4 + view_angle / 2);
  auto integrate_interval = [&](double low, double high, bool cut) {
    for (const LinePoint& tp : composite_rule(low, high, cut, true, base)) {
      const double sin_t = std::sin(tp.x), cos_t = std::cos(tp.x);
      const double rho = std::sqrt(cos_t * cos_t + alpha * alpha * sin_t * sin_t);
      const double cos_half = cos_t / rho, sin_half = alpha * sin_t / rho;
      double phi_max = kPi;
      if (cut) {
        // cos phi > kappa = -cos(theta_v) cos(2 theta_h) / (sin(theta_v) sin(2 theta_h)); the rho^2 of
        // cos(2 theta_h) = (cos^2 t - alpha^2 sin^2 t) / rho^2 and sin(2 theta_h) = 2 alpha sin t cos t / rho^2 cancels.
        const double kappa = -cos_view * (cos_t * cos_t - alpha * alpha * sin_t * sin_t) /
                             (sin_view * 2 * alpha * sin_t * cos_t);
        phi_max = std::acos(std::clamp(kappa, -1.0, 1.0));
      }
      // dl = 4 (v.h) dh, dh = alpha^2 sin t / rho^3 dt dphi; times 2 for the mirror half phi < 0.
      const double half_vector_jacobian = alpha * alpha * sin_t / (rho * rho * rho);
      for (const LinePoint& pp : composite_rule(0, phi_max, false, true, base)) {
        const Vector3<double> half{sin_half * std::cos(pp.x), sin_half * std::sin(pp.x), cos_half};
        const double view_dot_half = dot(view, half);
        const Vector3<double> light = half * (2 * view_dot_half) - view;
        if (!(light.z > 0) || !(view_dot_half > 0)) continue;  // rounding at the horizon
        visit({light, 2 * tp.weight * pp.weight * half_vector_jacobian * 4 * view_dot_half});
      }
    }
  };
  integrate_interval(0, t1, false);
  if (sin_view > 0) integrate_interval(t1, t2, true);  // at normal incidence t1 = t2
}

SpecularCoefficients project_specular_parts(double alpha, double cos_theta_view, int order, int refinement) {
  validate_order(order);
  SpecularCoefficients result;
  result.order = order;
  result.f0_part.assign(order * order, 0.0);
  result.constant_part.assign(order * order, 0.0);
  std::vector<double> basis(order * order);
  const Vector3<double> view = view_direction(cos_theta_view);
  for_each_lobe_quadrature_node(alpha, cos_theta_view, refinement, [&](const LightQuadratureNode& node) {
    const GgxSpecularParts<double> parts = ggx_cosine_weighted_specular_parts(alpha, view, node.light);
    evaluate_spherical_harmonics(order, node.light, basis.data());
    accumulate_even_basis(order, basis.data(), node.weight * parts.f0_part, result.f0_part.data());
    accumulate_even_basis(order, basis.data(), node.weight * parts.constant_part, result.constant_part.data());
  });
  return result;
}

std::vector<double> project_function_on_lobe_quadrature(double alpha, double cos_theta_view, int order, int refinement,
                                                        const std::function<double(const Vector3<double>&)>& g) {
  validate_order(order);
  std::vector<double> coefficients(order * order, 0.0), basis(order * order);
  for_each_lobe_quadrature_node(alpha, cos_theta_view, refinement, [&](const LightQuadratureNode& node) {
    evaluate_spherical_harmonics(order, node.light, basis.data());
    accumulate_even_basis(order, basis.data(), node.weight * g(node.light), coefficients.data());
  });
  return coefficients;
}

std::vector<double> diffuse_zonal_coefficients(int order) {
  validate_order(order);
  std::vector<double> coefficients(order);
  zonal_lobe_coefficients(LobeShape<double>{LobeKind::clamped_cosine, 1, 0}, order, coefficients.data());
  for (double& c : coefficients) c /= kPi;
  return coefficients;
}

std::vector<float> pack_to_float(std::span<const double> coefficients, int order) {
  if (coefficients.size() != static_cast<std::size_t>(order) * order)
    throw InvalidInput("pack_to_float needs " + std::to_string(order * order) + " coefficients, got " +
                       std::to_string(coefficients.size()));
  std::vector<float> packed(host::brdf_sh_packed_count(order));
  for (int band = 0; band < order; ++band)
    for (int m = 0; m <= band; ++m)
      packed[host::brdf_sh_packed_index(band, m)] = static_cast<float>(coefficients[spherical_harmonic_index(band, m)]);
  return packed;
}

GeneratedCell generate_cell(const host::BrdfShGrid& grid, int roughness_index, int view_index, int order) {
  const double roughness = grid.roughness(roughness_index);
  const double alpha = roughness * roughness;
  const double cos_theta_view = grid.cos_theta_view(view_index);
  const SpecularCoefficients fine = project_specular_parts(alpha, cos_theta_view, order, kTableRefinement);
  const SpecularCoefficients coarse = project_specular_parts(alpha, cos_theta_view, order, kErrorEstimateRefinement);
  GeneratedCell cell;
  cell.f0_part = pack_to_float(fine.f0_part, order);
  cell.constant_part = pack_to_float(fine.constant_part, order);
  auto relative_difference = [](const std::vector<double>& a, const std::vector<double>& b) {
    double largest = 0;
    for (std::size_t k = 0; k < a.size(); ++k) largest = std::max(largest, std::fabs(a[k] - b[k]));
    return largest / std::fabs(a[0]);
  };
  cell.projection_error_estimate = std::max(relative_difference(fine.f0_part, coarse.f0_part),
                                            relative_difference(fine.constant_part, coarse.constant_part));
  return cell;
}

double hemisphere_integral_of_expansion(std::span<const double> coefficients, int order) {
  validate_order(order);
  if (coefficients.size() < static_cast<std::size_t>(order) * order)
    throw InvalidInput("hemisphere_integral_of_expansion needs " + std::to_string(order * order) + " coefficients");
  // The integral of P_l over [0, 1], exact with ceil(order / 2) + 1 Gauss points (degree < order).
  const std::vector<LinePoint> rule = gauss_legendre_points(order / 2 + 1);
  double sum = 0;
  for (int band = 0; band < order; ++band) {
    double legendre_integral = 0;
    for (const LinePoint& p : rule) legendre_integral += 0.5 * p.weight * legendre_polynomial(band, 0.5 * (p.x + 1));
    sum += coefficients[spherical_harmonic_index(band, 0)] * 2 * kPi * std::sqrt((2 * band + 1) / (4 * kPi)) *
           legendre_integral;
  }
  return sum;
}

double polygon_integral_of_expansion(std::span<const Vector3<double>> polygon, std::span<const double> coefficients,
                                     int order) {
  validate_order(order);
  const SphericalPolygon<double> clipped =
      clip_polygon_to_hemisphere(make_spherical_polygon<double>(polygon), Vector3<double>(0, 0, 1));
  std::vector<double> basis(order * order);
  project_polygon_onto_spherical_harmonics(clipped, order, basis.data());
  double sum = 0;
  for (int k = 0; k < order * order; ++k) sum += coefficients[k] * basis[k];
  return sum;
}

GroundTruthIntegral ground_truth_cell_integral(std::span<const Vector3<double>> polygon, const Vector3<double>& apex,
                                               double alpha, double cos_theta_view, const PartWeights& weights) {
  using Long = long double;
  std::vector<Vector3<Long>> vertices;
  for (const Vector3<double>& v : polygon) vertices.push_back({v.x, v.y, v.z});
  const Long c = cos_theta_view;
  const Vector3<Long> view{std::sqrt(std::fmax(Long(0), 1 - c * c)), 0, c};
  const Long long_alpha = alpha;
  const Long inverse_pi = 1 / std::numbers::pi_v<Long>;
  ground_truth::QuadratureOptions options;
  options.relative_tolerance = 1e-13L;
  options.max_depth = 16;
  const ground_truth::QuadratureResult result = ground_truth::integrate_over_polygon(
      vertices, Vector3<Long>(apex.x, apex.y, apex.z), 1,
      [&](const Vector3<Long>& light, Long* values) {
        const GgxSpecularParts<Long> parts = ggx_cosine_weighted_specular_parts(long_alpha, view, light);
        values[0] = weights.f0_part * parts.f0_part + weights.constant_part * parts.constant_part +
                    weights.diffuse_part * std::fmax(Long(0), light.z) * inverse_pi;
      },
      options);
  return {static_cast<double>(result.values[0]), static_cast<double>(result.error_estimate)};
}

std::vector<Vector3<double>> square_light(const Vector3<double>& centre) {
  const Vector3<double> c = normalize(centre);
  // An orthonormal pair spanning the plane perpendicular to c.
  const Vector3<double> helper = std::fabs(c.y) < 0.9 ? Vector3<double>(0, 1, 0) : Vector3<double>(1, 0, 0);
  const Vector3<double> first = normalize(cross(helper, c));
  const Vector3<double> second = cross(c, first);
  const Vector3<double> middle = c * 2.0;
  // (first, second, c) is right-handed, so first -> second turns counter-clockwise seen from
  // outside along c: walking it the other way is counter-clockwise seen from the origin.
  return {middle + first * 0.5 + second * 0.5, middle + first * 0.5 - second * 0.5,
          middle - first * 0.5 - second * 0.5, middle - first * 0.5 + second * 0.5};
}

}  // namespace shclip::brdf_sh
