#include "lighting_shader_variant.h"

#include "gpu_compute.h"

// shaders/lighting.frag, includes resolved at build time (CMakeLists.txt).
namespace shclip::gpu {
extern const char kRenderLightingFragmentSource[];
extern const char kRenderRayMarchFragmentSource[];
}  // namespace shclip::gpu

namespace shclip::host {

std::string lighting_shader_defines(ShadingMethod method, int order, const std::string& brdf_sh_defines,
                                    const RenderPlan& plan, int emission_order, bool material_orders,
                                    int environment_order) {
  // Emitters and portals: the integrand is a product with an order-M vector (lighting.frag).
  const bool emitters = plan.features.has(SceneFeature::emitters) || plan.features.has(SceneFeature::portals);
  const bool portals = plan.features.has(SceneFeature::portals);
  std::string defines;
  switch (method) {
    case ShadingMethod::sh:
    case ShadingMethod::sh_legendre:
      defines = "#define SHCLIP_RENDER_METHOD_SH\n#define SHCLIP_MAX_ORDER " +
                std::to_string(emitters ? order + emission_order - 1 : order) + "\n" +
                (emitters ? "#define SHCLIP_BRDF_ORDER " + std::to_string(order) + "\n#define SHCLIP_EMISSION_ORDER " +
                                std::to_string(emission_order) + "\n"
                          : std::string()) +
                (portals ? "#define SHCLIP_ENVIRONMENT_ORDER " +
                               std::to_string(environment_order > 0 ? environment_order : emission_order) + "\n"
                         : std::string()) +
                (method == ShadingMethod::sh ? "#define SHCLIP_INTEGRATOR_ZHF\n" : "#define SHCLIP_INTEGRATOR_LEGENDRE\n") +
                (material_orders ? "#define SHCLIP_RENDER_MATERIAL_ORDERS\n" : "") + brdf_sh_defines;
      break;
    case ShadingMethod::ltc: defines = "#define SHCLIP_RENDER_METHOD_LTC\n"; break;
    case ShadingMethod::arvo: defines = "#define SHCLIP_RENDER_METHOD_ARVO\n"; break;
    case ShadingMethod::mc:
      defines = "#define SHCLIP_RENDER_METHOD_MC\n";
      if (portals) {
        // The environment's radiance along each sample (shaders/portal_environment.glsl) at its
        // own order; the library's arrays need no more.
        const std::string environment = std::to_string(environment_order > 0 ? environment_order : emission_order);
        defines += "#define SHCLIP_MAX_ORDER " + environment + "\n#define SHCLIP_EMISSION_ORDER " + environment +
                   "\n#define SHCLIP_ENVIRONMENT_ORDER " + environment + "\n";
      }
      break;
  }
  return defines + plan.shader_define_block();
}

std::string lighting_shader_source(ShadingMethod method, int order, const std::string& brdf_sh_defines,
                                   const RenderPlan& plan, int emission_order, bool material_orders,
                                   int environment_order) {
  return gpu::insert_after_version(
      gpu::kRenderLightingFragmentSource,
      lighting_shader_defines(method, order, brdf_sh_defines, plan, emission_order, material_orders, environment_order));
}

std::string ray_march_shader_source(ShadingMethod method, int order, const std::string& driver_defines,
                                    int environment_order, bool shadows) {
  const std::string integrator =
      method == ShadingMethod::sh ? "#define SHCLIP_INTEGRATOR_ZHF\n" : "#define SHCLIP_INTEGRATOR_LEGENDRE\n";
  if (method == ShadingMethod::mc) order = 1;  // no SH phase lobe (the phase function itself)
  const std::string portals = environment_order > 0 ? "#define SHCLIP_FEATURE_PORTALS\n#define SHCLIP_EMISSION_ORDER " +
                                                          std::to_string(environment_order) + "\n"
                                                    : std::string();
  const int max_order = environment_order > 0 ? order + environment_order - 1 : order;
  return gpu::insert_after_version(gpu::kRenderRayMarchFragmentSource,
                                   "#define SHCLIP_PHASE_ORDER " + std::to_string(order) + "\n#define SHCLIP_MAX_ORDER " +
                                       std::to_string(max_order) + "\n" + portals + integrator +
                                       (shadows ? "#define SHCLIP_FEATURE_SHADOWS\n" : "") +
                                       (method == ShadingMethod::mc ? "#define SHCLIP_RENDER_METHOD_MC\n" : "") +
                                       driver_defines);
}

}  // namespace shclip::host
