// The SPIR-V modules of the Vulkan deferred renderer, compiled from host/render/shaders/ at build
// time (CMakeLists.txt, SHCLIP_RENDER_VULKAN defined). Names:
//   "gbuffer.vert", "gbuffer.frag", "full_screen_triangle.vert",
//   "lighting.sh.N", "lighting.sh-legendre.N" (N = 1..kMaximumShOrder: SHCLIP_MAX_ORDER N),
//   "lighting.ltc", "lighting.arvo", "lighting.mc".
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace shclip::host {

// The module's words, or an empty span for an unknown name.
std::span<const std::uint32_t> vulkan_render_spirv(const std::string& name);

}  // namespace shclip::host
