#include "portal_environments.h"

#include <algorithm>

namespace shclip::host {

PortalEnvironments load_portal_environments(const Scene& scene) {
  PortalEnvironments environments;
  for (const PolygonPortal& portal : scene.portals) {
    const auto found = std::find_if(environments.maps.begin(), environments.maps.end(),
                                    [&](const EnvironmentMap& map) { return map.path == portal.environment_path; });
    environments.map_of_portal.push_back(static_cast<int>(found - environments.maps.begin()));
    if (found == environments.maps.end()) environments.maps.push_back(load_environment_map(portal.environment_path));
  }
  return environments;
}

}  // namespace shclip::host
