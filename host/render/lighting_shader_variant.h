// The lighting shader's compile-time variant: the #defines of the method and order
// (shaders/lighting.frag's header) followed by the scene's feature #defines from its render plan
// (host/features/render_plan.h), and the OpenGL source they make. The Vulkan SPIR-V is compiled
// at build time with the method defines and SHCLIP_FEATURE_POLYGON_LIGHTS (CMakeLists.txt).
#pragma once

#include <string>

#include "render_plan.h"
#include "shading_method.h"

namespace shclip::host {

// brdf_sh_defines: brdf_sh_table.glsl's grid macros (used by sh and sh-legendre). order is used
// by the methods that take one (shading_method_uses_order). With the emitters feature, the sh
// methods get SHCLIP_BRDF_ORDER order, SHCLIP_EMISSION_ORDER emission_order and SHCLIP_MAX_ORDER
// order + emission_order - 1 (lighting.frag); with portals the same, emission_order then being at
// least environment_order, the environment's own order (SHCLIP_ENVIRONMENT_ORDER,
// shaders/portal_environment.glsl; 0 or less: emission_order). material_orders (sh methods only):
// SHCLIP_RENDER_MATERIAL_ORDERS, each material at its own order up to `order` (lighting.frag).
// mc with portals: SHCLIP_MAX_ORDER, SHCLIP_EMISSION_ORDER and SHCLIP_ENVIRONMENT_ORDER all
// environment_order (or emission_order), the order of the environment its samples evaluate.
std::string lighting_shader_defines(ShadingMethod method, int order, const std::string& brdf_sh_defines,
                                    const RenderPlan& plan, int emission_order = 1, bool material_orders = false,
                                    int environment_order = 0);

// shaders/lighting.frag (includes resolved) with lighting_shader_defines after its #version line:
// the exact text GlDeferredRenderer compiles.
std::string lighting_shader_source(ShadingMethod method, int order, const std::string& brdf_sh_defines,
                                   const RenderPlan& plan, int emission_order = 1, bool material_orders = false,
                                   int environment_order = 0);

// The ray-march pass's fragment shader (shaders/ray_march.frag, a scene with a medium) for an SH
// method: the phase lobe integrated at `order` (SHCLIP_PHASE_ORDER), with sh's integrator (ZHF) or
// sh-legendre's (Legendre), then driver_defines (a CPU driver's loop budget); for mc
// (SHCLIP_RENDER_METHOD_MC, order ignored) the in-scattering sampled with the exact phase function. environment_order
// M > 0: a scene with portals (SHCLIP_FEATURE_PORTALS, SHCLIP_EMISSION_ORDER M, the portals
// projected at SHCLIP_MAX_ORDER = order + M - 1); 0: none (SHCLIP_MAX_ORDER = order). shadows:
// SHCLIP_FEATURE_SHADOWS, the in-scattering's occluded residual (control variates, ray_march.frag).
std::string ray_march_shader_source(ShadingMethod method, int order, const std::string& driver_defines,
                                    int environment_order = 0, bool shadows = false);

}  // namespace shclip::host
