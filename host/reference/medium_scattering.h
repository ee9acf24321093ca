// Single scattering in a homogeneous medium from polygon lights, without shadows: the CPU
// reference's computation (README.md, "The medium"; Belcour et al. 2018, Sec. 5.1, Eq. 15).
//
// Along the part [a, b] of an eye ray x(t) = o + t d (d unit) inside the medium's region
// (host/scene/medium_region.h), the radiance reaching the camera from in-scattering is
//
//   L_s = integral_a^b sigma_s T(t - a) sum_lights L_e T_light(x(t)) Phi(x(t)) dt,
//   Phi(x) = integral over the light's polygon seen from x of p(w . d) dw,
//
// T(s) = exp(-sigma_t s), sigma_s = albedo sigma_t (per RGB channel), p the phase function
// (medium_region.h: w . d is the cosine of the scattering angle). Eq. 15 has the transmittance of
// each direction, T(|x - x_w|) with x_w the point of the light seen along w, inside the integral;
// the paper's approximation, which this reference keeps by default, takes it at the polygon centre
// c (the vertex mean, PolygonLight::centroid): T_light(x) = T(|x - c|), so that Phi is exactly the
// integral of a zonal lobe over the polygon. With exact_light_transmittance the quadrature carries
// T(|x - x_w|) / T(|x - c|) in the integrand instead (for measuring what the approximation costs).
// Sidedness as for surfaces: a point behind a one-sided light gets nothing from it, one behind a
// two-sided light the polygon facing it.
//
// Quadrature: in t, composite Gauss-Legendre (distance_panels equal panels of 4 nodes). Phi, with
// the transmittance at the centre, by the library's integral of the phase lobe's order-40
// truncation in double (shclip::integrate_zonal_lobe_over_polygon, the Legendre route: 1e-9 to
// order 40) where that truncation is negligible (phase_integral_uses_library: the coefficients'
// tail from order 40 on below 1e-9 of the phase function's smallest value, so Henyey-Greenstein
// up to |g| ~ 0.5); otherwise, and with exact_light_transmittance, by the ground truth's adaptive
// quadrature of the exact integrand (shclip/ground_truth.h: no SH, no truncation), fan apex the
// foot of the perpendicular on the light's plane. The two agree to 1e-9 (medium_scattering_test).
//
// Portals in the medium (Belcour et al. 2018, Sec. 5.1, Eq. 16): a portal P adds to the sum over
// the lights T(|x - c_P|) Phi_P(x) with Phi_P(x) = integral over P seen from x of p(w . d) L_env(w)
// dw, L_env the portal's environment (portal_integral.h: the map, bilinear, or its projection),
// c_P the portal's vertex mean; the same centre approximation as for the lights (the environment
// is the radiance arriving at the portal, attenuated from there to x). A portal is one-sided: a
// point behind its plane sees nothing through it. Phi_P by the ground truth's adaptive quadrature
// of the exact phase function times L_env (MediumQuadratureOptions::portal_angular: the portals'
// tolerance, as the map's bilinear radiance is only continuous), fan apex the foot of the
// perpendicular on the portal's plane.
#pragma once

#include <glm/vec3.hpp>

#include "medium_region.h"
#include "polygon_light.h"
#include "portal_integral.h"
#include "scene.h"
#include "shclip/ground_truth.h"

namespace shclip::host {

// The order of the phase lobe's SH truncation the reference integrates with the library.
inline constexpr int kReferencePhaseOrder = 40;

// True where the reference integrates Phi with the library (above), false where by quadrature.
bool phase_integral_uses_library(const HomogeneousMedium& medium);

struct MediumQuadratureOptions {
  int distance_panels = 48;  // Gauss-Legendre panels along the segment (4 nodes each)
  ground_truth::QuadratureOptions angular{1e-8L, 10};
  bool exact_light_transmittance = false;  // true: T(|x - x_w|) per direction (Eq. 15 as written)
  ground_truth::QuadratureOptions portal_angular = portal_quadrature_options();  // Phi_P's
};

// exp(-sigma_t |point - light.centroid|): the light's transmittance at the polygon centre.
double light_transmittance_at_centre(const HomogeneousMedium& medium, const PolygonLight& light, const glm::dvec3& point);
// exp(-sigma_t |point - c_P|), c_P the portal's vertex mean: the portal's transmittance at its centre.
double portal_transmittance_at_centre(const HomogeneousMedium& medium, const PolygonPortal& portal, const glm::dvec3& point);

struct PhaseIntegral {
  double value = 0.0;            // Phi(point) (times the transmittance ratio when exact)
  double error_estimate = 0.0;   // the angular quadrature's
  long long integrand_evaluations = 0;
};
// Phi at `point` for the eye ray direction `direction` (unit), with the sidedness rule above.
PhaseIntegral light_phase_integral(const HomogeneousMedium& medium, const PolygonLight& light, const glm::dvec3& point,
                                   const glm::dvec3& direction, const MediumQuadratureOptions& options = {});

struct PortalPhaseIntegral {
  glm::dvec3 value{0.0};         // Phi_P(point) per RGB channel (without the transmittance)
  double error_estimate = 0.0;   // the angular quadrature's (max over the channels)
  long long integrand_evaluations = 0;
};
// Phi_P at `point` for the eye ray direction `direction` (unit) through portal `portal` of the
// scene (index into scene.portals and lighting), one-sided (above).
PortalPhaseIntegral portal_phase_integral(const HomogeneousMedium& medium, const Scene& scene, const PortalLighting& lighting,
                                          int portal, const glm::dvec3& point, const glm::dvec3& direction,
                                          const ground_truth::QuadratureOptions& angular = portal_quadrature_options());

struct InscatteredRadiance {
  glm::dvec3 radiance{0.0};      // L_s, W / (m^2 sr) per RGB channel
  double error_estimate = 0.0;   // the angular quadratures' estimates, weighted as their nodes
  long long integrand_evaluations = 0;
};
// L_s over [segment.enter, segment.exit] of the ray origin + t direction (direction unit), from the
// scene's lights and, given `portals` (prepare_portal_lighting of the scene), its portals.
InscatteredRadiance inscattered_radiance(const Scene& scene, const HomogeneousMedium& medium, const glm::dvec3& origin,
                                         const glm::dvec3& direction, const RaySegment& segment,
                                         const MediumQuadratureOptions& options = {},
                                         const PortalLighting* portals = nullptr);

}  // namespace shclip::host
