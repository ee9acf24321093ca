#include "portal_render_data.h"

#include "environment_projection.h"

namespace shclip::host {

std::vector<PackedRenderPortal> pack_render_portals(const Scene& scene, const PortalEnvironments& environments) {
  std::vector<PackedRenderPortal> packed_portals;
  for (std::size_t p = 0; p < scene.portals.size(); ++p) {
    const PolygonPortal& portal = scene.portals[p];
    PackedRenderPortal packed{};
    for (std::size_t k = 0; k < portal.vertices.size() && k < 8; ++k)
      for (int c = 0; c < 3; ++c) packed.vertices[k][c] = static_cast<float>(portal.vertices[k][c]);
    packed.vertex_count = static_cast<std::int32_t>(portal.vertices.size());
    packed.environment = environments.map_of_portal.at(p);
    packed_portals.push_back(packed);
  }
  if (packed_portals.empty()) packed_portals.push_back(PackedRenderPortal{});
  return packed_portals;
}

std::vector<float> environment_lobe_weight_texels(const PortalEnvironments& environments, int order) {
  std::vector<float> texels;
  for (const EnvironmentMap& map : environments.maps)
    for (const glm::dvec3& weight : environment_lobe_weights(project_environment_onto_spherical_harmonics(map, order)))
      texels.insert(texels.end(), {static_cast<float>(weight.x), static_cast<float>(weight.y), static_cast<float>(weight.z), 0.0f});
  if (texels.empty()) texels.resize(4, 0.0f);
  return texels;
}

}  // namespace shclip::host
