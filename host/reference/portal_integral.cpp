#include "portal_integral.h"

#include "medium_scattering.h"

namespace shclip::host {

glm::dvec3 PortalLighting::radiance(int portal, const glm::dvec3& direction) const {
  const std::size_t map = static_cast<std::size_t>(environments.map_of_portal[static_cast<std::size_t>(portal)]);
  return environment_order > 0 ? projections[map].radiance(direction) : environments.maps[map].radiance(direction);
}

PortalLighting prepare_portal_lighting(const Scene& scene, int environment_order) {
  PortalLighting lighting{load_portal_environments(scene), environment_order, {}};
  if (environment_order > 0)
    for (const EnvironmentMap& map : lighting.environments.maps)
      lighting.projections.push_back(project_environment_onto_spherical_harmonics(map, environment_order));
  return lighting;
}

LightIntegral integrate_portals(const Scene& scene, const PortalLighting& lighting, const ShadingPoint& point,
                                const ground_truth::QuadratureOptions& options) {
  LightIntegral sum;
  for (std::size_t p = 0; p < scene.portals.size(); ++p) {
    const PolygonPortal& portal = scene.portals[p];
    const LightIntegral integral = integrate_directional_radiance_over_polygon(
        portal.vertices, portal.front_normal, point,
        [&](const glm::dvec3& direction) { return lighting.radiance(static_cast<int>(p), direction); }, options);
    // In a medium, the environment reaching the point is attenuated as at the portal's centre
    // (medium_scattering.h, as for a light).
    const double transmittance = scene.medium ? portal_transmittance_at_centre(*scene.medium, portal, point.position) : 1.0;
    sum.radiance += transmittance * integral.radiance;
    sum.error_estimate += transmittance * integral.error_estimate;
    sum.integrand_evaluations += integral.integrand_evaluations;
  }
  return sum;
}

}  // namespace shclip::host
