// What the OpenGL renderer uploads for a scene's portals (shaders/portal_lighting.glsl): the
// portals in the std430 layout of `struct RenderPortal`, and the `environment-projection` pass
// (host/features/render_plan.h), run once when the renderer is made: each distinct environment
// map loaded (host/environment/portal_environments.h), projected onto SH of order M and turned into
// its zonal lobe weights (environment_projection.h), packed as vec4s (rgb, 0) per environment.
#pragma once

#include <cstdint>
#include <vector>

#include "portal_environments.h"
#include "scene.h"

namespace shclip::host {

struct alignas(16) PackedRenderPortal {
  float vertices[8][4];
  std::int32_t vertex_count;
  std::int32_t environment;  // index into the environments' lobe weights
  std::int32_t padding[2];
};
static_assert(sizeof(PackedRenderPortal) == 144, "std430 RenderPortal is 144 bytes");

// The portals (at most 8 vertices each), environment indices from environments.map_of_portal; one
// zero portal when there are none (a buffer needs a size).
std::vector<PackedRenderPortal> pack_render_portals(const Scene& scene, const PortalEnvironments& environments);

// The environment-projection pass: order^2 vec4 lobe weights per map, in the maps' order (order
// 1..16; one zero vec4 when there are no maps).
std::vector<float> environment_lobe_weight_texels(const PortalEnvironments& environments, int order);

}  // namespace shclip::host
