#include "medium_scattering.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include "shclip/errors.h"
#include "shclip/polygon_integrator.h"
#include "shclip/spherical_polygon.h"

namespace shclip::host {
namespace {

ground_truth::Direction to_direction(const glm::dvec3& v) {
  return {static_cast<long double>(v.x), static_cast<long double>(v.y), static_cast<long double>(v.z)};
}

// The 4-point Gauss-Legendre rule on [-1, 1]: nodes +-sqrt(3/7 -+ 2/7 sqrt(6/5)), weights
// (18 +- sqrt(30)) / 36 (exact for polynomials of degree 7).
struct GaussNode {
  double node, weight;
};
std::array<GaussNode, 4> four_point_gauss_legendre() {
  const double inner = std::sqrt(3.0 / 7.0 - 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
  const double outer = std::sqrt(3.0 / 7.0 + 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
  const double inner_weight = (18.0 + std::sqrt(30.0)) / 36.0, outer_weight = (18.0 - std::sqrt(30.0)) / 36.0;
  return {{{-outer, outer_weight}, {-inner, inner_weight}, {inner, inner_weight}, {outer, outer_weight}}};
}

// sum over l in [kReferencePhaseOrder, kReferencePhaseOrder + 20) of |c_l| sqrt((2l+1)/(4 pi)): a
// bound on the phase function's order-40 truncation (|P_l| <= 1) as far as it is resolved.
double truncation_tail(const LobeShape<double>& shape) {
  constexpr int kTailEnd = kReferencePhaseOrder + 20;
  std::vector<double> coefficients(kTailEnd);
  zonal_lobe_coefficients(shape, kTailEnd, coefficients.data());
  double tail = 0.0;
  for (int l = kReferencePhaseOrder; l < kTailEnd; ++l)
    tail += std::fabs(coefficients[static_cast<std::size_t>(l)]) * std::sqrt((2.0 * l + 1.0) / (4.0 * std::numbers::pi));
  return tail;
}

}  // namespace

bool phase_integral_uses_library(const HomogeneousMedium& medium) {
  const LobeShape<double> shape = phase_lobe_shape(medium);
  const double smallest = std::min(evaluate_lobe_profile(shape, 1.0), evaluate_lobe_profile(shape, -1.0));
  return truncation_tail(shape) < 1e-9 * smallest;
}

double light_transmittance_at_centre(const HomogeneousMedium& medium, const PolygonLight& light, const glm::dvec3& point) {
  return std::exp(-medium.extinction * glm::length(point - light.centroid));
}

namespace {

// A polygon as a point in the medium sees it (the sidedness rule of the header): the directions to
// its vertices, counter-clockwise seen from the point (reversed for the back of a two-sided
// polygon), the fan apex (the foot of the perpendicular, -facing) and the point's height over the
// plane; empty `vertices` where the point sees nothing (in the plane, or behind a one-sided one).
struct SeenPolygon {
  std::vector<ground_truth::Direction> vertices;
  ground_truth::Direction apex{};
  double height = 0.0;
};
SeenPolygon seen_polygon(const std::vector<glm::dvec3>& polygon, const glm::dvec3& front_normal, const glm::dvec3& centre,
                         bool two_sided, const glm::dvec3& point) {
  SeenPolygon seen;
  const double side = glm::dot(front_normal, point - centre);
  if (side == 0.0 || (side < 0.0 && !two_sided)) return seen;
  // The normal of the face the point sees, pointing towards the point.
  const glm::dvec3 facing = side > 0.0 ? front_normal : -front_normal;
  seen.height = std::fabs(side);
  for (const glm::dvec3& vertex : polygon) seen.vertices.push_back(to_direction(vertex - point));
  if (side < 0.0) std::reverse(seen.vertices.begin(), seen.vertices.end());
  seen.apex = to_direction(-facing);
  return seen;
}

glm::dvec3 vertex_mean(const std::vector<glm::dvec3>& vertices) {
  glm::dvec3 sum(0.0);
  for (const glm::dvec3& vertex : vertices) sum += vertex;
  return vertices.empty() ? sum : sum / static_cast<double>(vertices.size());
}

}  // namespace

double portal_transmittance_at_centre(const HomogeneousMedium& medium, const PolygonPortal& portal, const glm::dvec3& point) {
  return std::exp(-medium.extinction * glm::length(point - vertex_mean(portal.vertices)));
}

PhaseIntegral light_phase_integral(const HomogeneousMedium& medium, const PolygonLight& light, const glm::dvec3& point,
                                   const glm::dvec3& direction, const MediumQuadratureOptions& options) {
  PhaseIntegral result;
  const SeenPolygon seen = seen_polygon(light.vertices, light.front_normal, light.centroid, light.two_sided, point);
  if (seen.vertices.empty()) return result;
  const LobeShape<double> lobe = phase_lobe_shape(medium);
  if (!options.exact_light_transmittance && phase_integral_uses_library(medium)) {
    std::vector<Vector3<double>> relative;
    for (const ground_truth::Direction& v : seen.vertices)
      relative.push_back({static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z)});
    const SphericalPolygon<double> polygon = make_spherical_polygon<double>(relative);
    result.value = integrate_zonal_lobe_over_polygon(polygon, lobe, Vector3<double>{direction.x, direction.y, direction.z},
                                                     kReferencePhaseOrder);
    return result;
  }
  const LobeShape<long double> shape{lobe.kind, 1.0L, static_cast<long double>(lobe.asymmetry)};
  const long double centre_distance = glm::length(point - light.centroid);
  const long double extinction = medium.extinction;
  const long double height = seen.height;
  const ground_truth::Direction axis = to_direction(direction);
  const ground_truth::Direction toward_plane = seen.apex;
  const bool exact = options.exact_light_transmittance;
  const ground_truth::Integrand integrand = [&](const ground_truth::Direction& u, ground_truth::Real* values) {
    long double value = evaluate_lobe_profile(shape, dot(axis, u));
    if (exact) {
      // The light's point along u lies at distance height / (u . -facing) (> 0 inside the polygon).
      const long double cosine = dot(u, toward_plane);
      value *= cosine > 0.0L ? std::exp(-extinction * (height / cosine - centre_distance)) : 0.0L;
    }
    values[0] = value;
  };
  const ground_truth::QuadratureResult quadrature =
      ground_truth::integrate_over_polygon(seen.vertices, seen.apex, 1, integrand, options.angular);
  result.value = static_cast<double>(quadrature.values[0]);
  result.error_estimate = static_cast<double>(quadrature.error_estimate);
  result.integrand_evaluations = quadrature.integrand_evaluations;
  return result;
}

PortalPhaseIntegral portal_phase_integral(const HomogeneousMedium& medium, const Scene& scene, const PortalLighting& lighting,
                                          int portal, const glm::dvec3& point, const glm::dvec3& direction,
                                          const ground_truth::QuadratureOptions& angular) {
  PortalPhaseIntegral result;
  const PolygonPortal& polygon = scene.portals.at(static_cast<std::size_t>(portal));
  const SeenPolygon seen = seen_polygon(polygon.vertices, polygon.front_normal, vertex_mean(polygon.vertices), false, point);
  if (seen.vertices.empty()) return result;
  const LobeShape<double> lobe = phase_lobe_shape(medium);
  const LobeShape<long double> shape{lobe.kind, 1.0L, static_cast<long double>(lobe.asymmetry)};
  const ground_truth::Direction axis = to_direction(direction);
  const ground_truth::Integrand integrand = [&](const ground_truth::Direction& u, ground_truth::Real* values) {
    const long double phase = evaluate_lobe_profile(shape, dot(axis, u));
    const glm::dvec3 radiance =
        lighting.radiance(portal, glm::dvec3(static_cast<double>(u.x), static_cast<double>(u.y), static_cast<double>(u.z)));
    for (int c = 0; c < 3; ++c) values[c] = phase * static_cast<long double>(radiance[c]);
  };
  const ground_truth::QuadratureResult quadrature =
      ground_truth::integrate_over_polygon(seen.vertices, seen.apex, 3, integrand, angular);
  for (int c = 0; c < 3; ++c) result.value[c] = static_cast<double>(quadrature.values[static_cast<std::size_t>(c)]);
  result.error_estimate = static_cast<double>(quadrature.error_estimate);
  result.integrand_evaluations = quadrature.integrand_evaluations;
  return result;
}

InscatteredRadiance inscattered_radiance(const Scene& scene, const HomogeneousMedium& medium, const glm::dvec3& origin,
                                         const glm::dvec3& direction, const RaySegment& segment,
                                         const MediumQuadratureOptions& options, const PortalLighting* portals) {
  if (options.distance_panels < 1)
    throw InvalidInput("medium quadrature: " + std::to_string(options.distance_panels) + " panels (at least 1)");
  InscatteredRadiance result;
  const double length = segment.exit - segment.enter;
  if (!(length > 0.0)) return result;
  const double panel = length / options.distance_panels;
  const glm::dvec3 scattering = medium.albedo * medium.extinction;
  for (int p = 0; p < options.distance_panels; ++p) {
    for (const GaussNode& gauss : four_point_gauss_legendre()) {
      const double s = (p + 0.5 + 0.5 * gauss.node) * panel;  // distance from the segment's start
      const glm::dvec3 point = origin + (segment.enter + s) * direction;
      const double weight = 0.5 * gauss.weight * panel * std::exp(-medium.extinction * s);
      for (const PolygonLight& light : scene.lights) {
        const PhaseIntegral phase = light_phase_integral(medium, light, point, direction, options);
        const double factor = weight * light_transmittance_at_centre(medium, light, point);
        result.radiance += scattering * light.radiance * (factor * phase.value);
        result.error_estimate += factor * phase.error_estimate * glm::length(scattering * light.radiance);
        result.integrand_evaluations += phase.integrand_evaluations;
      }
      if (portals == nullptr) continue;
      for (std::size_t p = 0; p < scene.portals.size(); ++p) {
        const PortalPhaseIntegral phase = portal_phase_integral(medium, scene, *portals, static_cast<int>(p), point,
                                                                direction, options.portal_angular);
        const double factor = weight * portal_transmittance_at_centre(medium, scene.portals[p], point);
        result.radiance += scattering * phase.value * factor;
        result.error_estimate += factor * phase.error_estimate * glm::length(scattering);
        result.integrand_evaluations += phase.integrand_evaluations;
      }
    }
  }
  return result;
}

}  // namespace shclip::host
