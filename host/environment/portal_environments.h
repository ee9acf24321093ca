// The environment maps a scene's portals look onto (Scene::portals, host/scene/scene_effects.h),
// each file read once: the `environment-projection` pass's input (host/features/render_plan.h).
#pragma once

#include <vector>

#include "environment_map.h"
#include "scene.h"

namespace shclip::host {

struct PortalEnvironments {
  std::vector<EnvironmentMap> maps;  // one per distinct file, in the order the portals first name it
  std::vector<int> map_of_portal;    // per portal of the scene, an index into maps
};

// Loads every portal's map (load_environment_map: its errors name the file).
PortalEnvironments load_portal_environments(const Scene& scene);

}  // namespace shclip::host
