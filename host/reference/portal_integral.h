// Portals in the `reference` method (issue 7; Belcour et al. 2018, Eq. 13): the radiance an
// environment map sends off a surface point through each portal of the scene,
//
//   L_out = sum over portals P of the integral over P (seen from the point, clipped to the
//           normal's hemisphere) of L_env(l) f(v, l) cos(theta_l) dl,
//
// by the same clipping and adaptive quadrature as a polygon light (polygon_light_integral.h,
// integrate_directional_radiance_over_polygon), with the environment's radiance along l in place
// of the light's: the map itself, bilinear (host/environment/environment_map.h), or, to measure
// what an SH method's truncation of the map costs, its SH projection of a given order. A portal is
// one-sided: a point behind its plane sees nothing through it. Camera rays do not see portals
// (a pixel looking through one sees what is behind it, or the black background).
#pragma once

#include <vector>

#include "environment_projection.h"
#include "polygon_light_integral.h"
#include "portal_environments.h"
#include "scene.h"

namespace shclip::host {

// The quadrature of a portal: bilinear interpolation makes the map's radiance only continuous, so
// the ground truth's tolerance cannot be met at kinks; a looser tolerance and a lower depth limit
// keep the cost bounded, and the error estimate says what was reached (README.md, "Portals").
inline constexpr long double kPortalRelativeTolerance = 1e-5L;
inline constexpr int kPortalMaximumDepth = 4;
inline ground_truth::QuadratureOptions portal_quadrature_options() {
  return {kPortalRelativeTolerance, kPortalMaximumDepth};
}

// The finer quadrature the portals of a render are checked against (check_against_finer_quadrature):
// 10 times tighter, two levels deeper (on portal_window at 64 x 36: 61 s instead of 2 s).
inline ground_truth::QuadratureOptions finer_portal_quadrature_options() {
  return {kPortalRelativeTolerance / 10, kPortalMaximumDepth + 2};
}

struct PortalLighting {
  PortalEnvironments environments;
  int environment_order = 0;                    // 0: the maps themselves; else their projections'
  std::vector<EnvironmentProjection> projections;  // per map, when environment_order > 0

  // L_env of the portal's map along a world direction (unit).
  glm::dvec3 radiance(int portal, const glm::dvec3& direction) const;
};

// Loads the scene's portal maps (load_portal_environments) and, for environment_order > 0,
// projects each to that order (project_environment_onto_spherical_harmonics).
PortalLighting prepare_portal_lighting(const Scene& scene, int environment_order = 0);

// The sum over the scene's portals, in their order, at the point (see above); in a medium
// (scene.medium) each portal's share attenuated by its transmittance at its centre
// (medium_scattering.h, portal_transmittance_at_centre).
LightIntegral integrate_portals(const Scene& scene, const PortalLighting& lighting, const ShadingPoint& point,
                                const ground_truth::QuadratureOptions& options = portal_quadrature_options());

}  // namespace shclip::host
