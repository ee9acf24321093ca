#include "baseline_stability.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <thread>

#include "baseline_references.h"
#include "shclip/arvo_phong.h"
#include "shclip/horizon_clipping.h"
#include "shclip/ltc.h"
#include "shclip/spherical_polygon.h"
#include "test_geometry.h"

namespace shclip::testing {

namespace {

using V = Vector3<double>;
constexpr double kPi = std::numbers::pi;
constexpr int kArvoExponents[] = {1, 10, 100, 1000, 10000};
constexpr double kLtcRoughnesses[] = {0.01, 0.1, 0.5, 1.0};
constexpr double kLtcCosThetaViews[] = {1.0, 0.5, 1e-3};
// ltc.h's documented accuracy: relative error <= kLtcErrorPerCancellation eps cancellation.
constexpr double kLtcErrorPerCancellation = 512;

std::vector<V> rounded(const std::vector<V>& vertices) {
  std::vector<V> result;
  for (const V& v : vertices) result.push_back(float_exact(v));
  return result;
}

// An equilateral triangle of circumradius rho has solid angle ~ (3 sqrt(3) / 4) rho^2.
double triangle_radius_for(double solid_angle) { return std::sqrt(solid_angle / (0.75 * std::sqrt(3.0))); }

// A triangle 0.5 rad long through the frame's centre, its third vertex `width` rad off that edge.
std::vector<V> sliver(const DirectionFrame& frame, double width) {
  return counter_clockwise({frame.at(0.25, 0.3), frame.at(0.25, 0.3 + kPi), frame.at(width, 0.3 + kPi / 2)});
}

// A quad spanning 0.4 rad in azimuth, between elevations 1e-3 and 3e-3 rad above the horizon of
// +z, towards `side` (+1: +x, -1: -x).
std::vector<V> quad_above_horizon(double side) {
  return counter_clockwise({V(side, -0.2, 1e-3), V(side, 0.2, 1e-3), V(side, 0.2, 3e-3), V(side, -0.2, 3e-3)});
}

// ------------------------------------------------------------------------------------------------
// Arvo cases.

constexpr const char* kArvoNearHorizonLimit =
    "arvo_phong.h, known limits: a region whose N . u is small everywhere (a light just above the horizon)";
constexpr const char* kArvoThinRegionLimit = "arvo_phong.h, known limits: a thin region (a sliver)";
constexpr const char* kArvoLobeHorizonLimit =
    "arvo_phong.h, known limits: a small region cut by the lobe's horizon (t small everywhere)";

struct ArvoGeometry {
  std::string name;
  std::vector<V> vertices;  // float-exact
  V normal;                 // float-exact
  std::string documented_limit;
};

std::vector<ArvoGeometry> arvo_geometries() {
  const DirectionFrame frame(V(0.2, 0.3, 1));
  const V normal = float_exact(frame.at(0.3, 2.0));
  return {
      {"triangle_0.4_rad", rounded(regular_polygon(frame, 0.4, 3)), normal, ""},
      {"octagon_0.4_rad_across_horizon", rounded(regular_polygon(frame, 0.4, 8)),
       float_exact(frame.at(kPi / 2 - 0.2, 1.0)), ""},
      {"tiny_triangle_1e-8_sr", rounded(regular_polygon(frame, triangle_radius_for(1e-8), 3)), normal, ""},
      {"sliver_1e-5_rad", rounded(sliver(frame, 1e-5)), normal, kArvoThinRegionLimit},
      {"quad_1e-3_above_horizon", rounded(quad_above_horizon(1)), V(0, 0, 1), kArvoNearHorizonLimit},
  };
}

// The lobe placements: the axis at a polar angle from the polygon's centre (towards its first
// vertex), `radius` the polygon's angular radius about its centre.
struct LobePlacement {
  const char* name;
  double polar(double radius, int n) const {
    const std::string kind = name;
    if (kind == "toward") return 0;                                          // axis inside
    if (kind == "just-outside") return radius + 1.5 / std::sqrt(n + 1.0);  // a lobe width or two out
    if (kind == "4-widths-outside") return std::fmin(radius + 4 / std::sqrt(n + 1.0), kPi / 2 - 0.05);
    if (kind == "far-outside") return std::fmin(radius + 0.6, kPi / 2 - 0.05);
    if (kind == "sideways") return kPi / 2;                                 // lobe horizon through the centre
    return kPi / 2 + radius + 0.05;                                         // "behind": nothing (exactly 0)
  }
};
constexpr LobePlacement kLobePlacements[] = {
    {"toward"}, {"just-outside"}, {"4-widths-outside"}, {"far-outside"}, {"sideways"}, {"behind"}};

// The known limits of arvo_phong.h that cases fall under.
std::string arvo_documented_limit(const ArvoGeometry& geometry, const LobePlacement& placement) {
  if (!geometry.documented_limit.empty()) return geometry.documented_limit;
  if (geometry.name.starts_with("tiny") && std::string(placement.name) == "sideways") return kArvoLobeHorizonLimit;
  return "";
}

void add_arvo_cases(std::vector<BaselineCase>& cases) {
  for (const ArvoGeometry& geometry : arvo_geometries()) {
    const V centre = centroid_direction(geometry.vertices);
    const DirectionFrame frame(centre);
    const V& first = geometry.vertices[0];
    const double azimuth = std::atan2(dot(first, frame.e2), dot(first, frame.e1));
    double radius = 0;
    for (const V& v : geometry.vertices) radius = std::fmax(radius, std::acos(std::fmin(1.0, dot(normalize(v), centre))));
    for (const LobePlacement& placement : kLobePlacements) {
      for (int n : kArvoExponents) {
        BaselineCase c;
        c.kind = BaselineKind::arvo_phong;
        c.geometry = geometry.name;
        c.configuration = placement.name;
        c.parameter = "n=" + std::to_string(n);
        c.vertices = geometry.vertices;
        c.normal = geometry.normal;
        c.axis = float_exact(frame.at(placement.polar(radius, n), azimuth));
        c.exponent = n;
        c.documented_limit = arvo_documented_limit(geometry, placement);
        cases.push_back(c);
      }
    }
  }
}

BaselineReference arvo_reference(const BaselineCase& c) {
  // The axis's distance from the boundary, bounded below by the distance to the edges' great
  // circles and to the horizon (for the axis inside a convex region).
  const V w = normalize(c.axis);
  double distance = std::asin(std::fabs(dot(w, normalize(c.normal))));
  bool inside = dot(w, normalize(c.normal)) > 0;
  for (std::size_t i = 0; i < c.vertices.size(); ++i) {
    const V g = cross(c.vertices[i], c.vertices[(i + 1) % c.vertices.size()]);
    if (!(length(g) > 0)) continue;
    const double side = dot(w, g / length(g));  // < 0: on the inner side of a counter-clockwise edge
    inside = inside && side < 0;
    distance = std::fmin(distance, std::asin(std::fmin(1.0, std::fabs(side))));
  }
  const PhongLobeReference moments = inside && lobe_inside_region(distance, c.exponent)
                                         ? whole_lobe_phong_reference(c.normal, c.axis, c.exponent)
                                         : phong_lobe_reference(c.vertices, c.normal, c.axis, c.exponent, !inside);
  const long double normalization = (c.exponent + 2) / (2 * std::numbers::pi_v<long double>);
  const long double value = normalization * moments.times_cosine;
  // The condition: the cancellation the double automatic route reports for the light above the
  // horizon (arvo_phong.h), as the renderer calls it.
  const SphericalPolygon<double> region =
      clip_polygon_to_hemisphere(make_spherical_polygon<double>(c.vertices), c.normal);
  const double cancellation =
      region.empty() ? 1.0 : double(clamped_axial_moments(region, c.axis, c.exponent, c.normal).cancellation);
  return {value, static_cast<double>(normalization * moments.error / std::fmax(std::fabs(value), 1e-300L)),
          std::fmax(1.0, cancellation)};
}

template <typename Real>
double arvo_value(const BaselineCase& c, AxialMomentMethod method) {
  std::vector<Vector3<Real>> vertices;
  for (const V& v : c.vertices) vertices.push_back(Vector3<Real>(v));
  return integrate_phong_over_polygon_light(make_spherical_polygon<Real>(vertices), Vector3<Real>(c.normal),
                                            Vector3<Real>(c.axis), c.exponent, LightSidedness::one_sided, method)
      .brdf_times_cosine;
}

// ------------------------------------------------------------------------------------------------
// LTC cases.

void add_ltc_cases(std::vector<BaselineCase>& cases, const LtcTable& table) {
  for (double cos_theta : kLtcCosThetaViews) {
    const double sin_theta = std::sqrt(1 - cos_theta * cos_theta);
    const V mirror(-sin_theta, 0, cos_theta);  // the view (sin, 0, cos) mirrored about +z
    const DirectionFrame at_mirror(mirror);
    char view[64];
    std::snprintf(view, sizeof view, "cos theta_view = %g", cos_theta);
    const std::vector<std::pair<std::string, std::vector<V>>> geometries = {
        {"quad_0.4_rad_around_mirror", regular_polygon(at_mirror, 0.4, 4)},
        {"tiny_triangle_1e-8_sr_at_mirror", regular_polygon(at_mirror, triangle_radius_for(1e-8), 3)},
        {"quad_1e-3_above_horizon", quad_above_horizon(-1)},
        {"8-gon_1e-3_inside_hemisphere", regular_polygon(DirectionFrame(V(0, 0, 1)), kPi / 2 - 1e-3, 8)},
        {"sliver_1e-5_rad_at_mirror", sliver(at_mirror, 1e-5)},
        {"quad_0.3_rad_on_the_view_side", regular_polygon(DirectionFrame(V(std::sin(0.8), 0, std::cos(0.8))), 0.3, 4)},
    };
    for (const auto& [name, vertices] : geometries) {
      for (double roughness : kLtcRoughnesses) {
        BaselineCase c;
        c.kind = BaselineKind::ltc;
        c.geometry = name;
        c.configuration = view;
        char parameter[32];
        std::snprintf(parameter, sizeof parameter, "r=%g", roughness);
        c.parameter = parameter;
        c.vertices = rounded(vertices);
        c.roughness = roughness;
        c.cos_theta_view = cos_theta;
        const LtcCoefficients<float> looked_up = table.lookup<float>(float(roughness), float(cos_theta));
        c.coefficients = {looked_up.m00, looked_up.m02, looked_up.m11, looked_up.m20, looked_up.magnitude,
                          looked_up.fresnel};
        cases.push_back(c);
      }
    }
  }
}

BaselineReference ltc_reference(const BaselineCase& c) {
  const LtcDistributionReference reference = ltc_distribution_reference(c.vertices, c.coefficients);
  const long double magnitude = std::fabs(reference.value);
  return {reference.value, static_cast<double>(reference.error / std::fmax(magnitude, 1e-300L)),
          magnitude > 0 ? static_cast<double>(std::fmax(1.0L, reference.edge_term_magnitude / magnitude)) : 1.0};
}

template <typename Real>
double ltc_value(const BaselineCase& c) {
  std::vector<Vector3<Real>> vertices;
  for (const V& v : c.vertices) vertices.push_back(Vector3<Real>(v));
  const LtcCoefficients<Real> coefficients{Real(c.coefficients.m00),       Real(c.coefficients.m02),
                                           Real(c.coefficients.m11),       Real(c.coefficients.m20),
                                           Real(c.coefficients.magnitude), Real(c.coefficients.fresnel)};
  return integrate_ltc_distribution_over_polygon(make_spherical_polygon<Real>(vertices), coefficients);
}

BaselineMeasurement measure(const BaselineIntegrator& integrator, const BaselineCase& c,
                            const BaselineReference& reference) {
  BaselineMeasurement m;
  try {
    m.value = integrator.evaluate(c);
  } catch (const std::exception& error) {
    m.rejected = error.what();
    m.error = std::numeric_limits<double>::infinity();
    return m;
  }
  m.non_finite = !std::isfinite(m.value);
  m.error = m.non_finite ? std::numeric_limits<double>::infinity()
                         : static_cast<double>(std::fabs(m.value - reference.value) /
                                               std::fmax(std::fabs(reference.value),
                                                         (long double)baseline_error_floor(integrator.precision)));
  return m;
}

}  // namespace

std::vector<BaselineCase> baseline_cases(const LtcTable& ltc_table) {
  std::vector<BaselineCase> cases;
  add_arvo_cases(cases);
  add_ltc_cases(cases, ltc_table);
  return cases;
}

BaselineReference compute_baseline_reference(const BaselineCase& c) {
  return c.kind == BaselineKind::arvo_phong ? arvo_reference(c) : ltc_reference(c);
}

std::vector<BaselineIntegrator> cpu_baseline_integrators() {
  std::vector<BaselineIntegrator> integrators;
  for (const char* precision : {"double", "float"}) {
    const bool in_double = std::string(precision) == "double";
    for (const AxialMomentMethod method : {AxialMomentMethod::forward_recurrence, AxialMomentMethod::automatic}) {
      BaselineIntegrator arvo;
      arvo.kind = BaselineKind::arvo_phong;
      arvo.precision = precision;
      arvo.guarded = method == AxialMomentMethod::automatic;
      arvo.name = arvo.guarded ? "arvo (automatic, guarded)" : "arvo, forward recurrence (unguarded)";
      arvo.evaluate = [in_double, method](const BaselineCase& c) {
        return in_double ? arvo_value<double>(c, method) : arvo_value<float>(c, method);
      };
      integrators.push_back(arvo);
    }
    BaselineIntegrator ltc;
    ltc.kind = BaselineKind::ltc;
    ltc.precision = precision;
    ltc.guarded = true;
    ltc.name = "ltc";
    ltc.evaluate = [in_double](const BaselineCase& c) { return in_double ? ltc_value<double>(c) : ltc_value<float>(c); };
    integrators.push_back(ltc);
  }
  return integrators;
}

double baseline_error_floor(const std::string& precision) { return precision == "float" ? 1e-30 : 1e-300; }

double baseline_error_bound(const BaselineIntegrator& integrator, const BaselineCaseResult& result) {
  const BaselineCase& c = *result.baseline_case;
  const bool in_float = integrator.precision == "float";
  double bound = 0;
  if (c.kind == BaselineKind::arvo_phong) {
    const ArvoErrorBound arvo = arvo_automatic_error_bound(c.exponent);
    bound = in_float ? arvo.float_error : arvo.double_error;
  } else {
    const double epsilon = in_float ? std::numeric_limits<float>::epsilon() : std::numeric_limits<double>::epsilon();
    bound = kLtcErrorPerCancellation * epsilon * result.reference.cancellation;
  }
  return bound + 10 * result.reference.relative_error_estimate;
}

BaselineSuite run_baseline_suite(std::vector<BaselineCase> cases, std::vector<BaselineIntegrator> integrators,
                                 int threads) {
  const auto start = std::chrono::steady_clock::now();
  BaselineSuite suite;
  suite.cases = std::move(cases);
  suite.integrators = std::move(integrators);
  suite.results.resize(suite.cases.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i; (i = next++) < suite.cases.size();) {
      BaselineCaseResult& result = suite.results[i];
      result.baseline_case = &suite.cases[i];
      result.reference = compute_baseline_reference(suite.cases[i]);
      result.measurements.resize(suite.integrators.size());
      for (std::size_t k = 0; k < suite.integrators.size(); ++k)
        if (suite.integrators[k].kind == suite.cases[i].kind)
          result.measurements[k] = measure(suite.integrators[k], suite.cases[i], result.reference);
    }
  };
  const int count = threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (int t = 0; t < count; ++t) pool.emplace_back(work);
  for (std::thread& thread : pool) thread.join();
  suite.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return suite;
}

}  // namespace shclip::testing
