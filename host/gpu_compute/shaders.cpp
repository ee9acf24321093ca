#include <algorithm>
#include <stdint.h>

#include <cstdint>
#include <iterator>
#include <stdexcept>

#include "gpu_compute.h"

namespace shclip::gpu {
extern const char kIntegrateQueriesGlslSource[];
extern const char kIntegrateQueriesFragmentGlslSource[];
}

namespace {
#include "spirv_includes.inc"

using shclip::gpu::QueryShaderStage;
struct SpirvModule {
  QueryShaderStage stage;
  shclip::IntegrationMethod method;
  int max_order;
  int max_vertices;
  const std::uint32_t* words;
  std::size_t size;
};
using shclip::IntegrationMethod;
const SpirvModule kSpirvModules[] = {
#include "spirv_table.inc"
};
constexpr int kOrderTiers[] = {SHCLIP_GPU_ORDER_TIERS};
constexpr int kVertexTiers[] = {SHCLIP_GPU_VERTEX_TIERS};
}  // namespace

namespace shclip::gpu {

ShaderTier shader_tier(int order, int vertex_count) {
  ShaderTier tier{kShaderMaxOrder, kVertexTiers[std::size(kVertexTiers) - 1]};
  for (int candidate : kOrderTiers)
    if (order <= candidate) {
      tier.max_order = candidate;
      break;
    }
  for (int candidate : kVertexTiers)
    if (vertex_count <= candidate) {
      tier.max_vertices = candidate;
      break;
    }
  return tier;
}

std::string insert_after_version(const std::string& source, const std::string& defines) {
  std::size_t at = source.find("#version");
  if (at == std::string::npos) return defines + source;
  at = source.find('\n', at);
  if (at == std::string::npos) return source + "\n" + defines;
  ++at;
  // Count the lines before the insertion point, so a #line after the defines keeps the numbering.
  int line = 1;
  for (std::size_t i = 0; i < at; ++i) line += source[i] == '\n';
  return source.substr(0, at) + defines + "#line " + std::to_string(line) + " 0\n" + source.substr(at);
}

namespace {
std::string tier_defines(IntegrationMethod method, ShaderTier tier) {
  std::string defines = "#define SHCLIP_MAX_ORDER " + std::to_string(tier.max_order) + "\n" +
                        "#define SHCLIP_MAX_POLYGON_VERTICES " + std::to_string(tier.max_vertices) + "\n";
  if (method == IntegrationMethod::zonal_harmonic_factorization) defines += "#define SHCLIP_INTEGRATOR_ZHF\n";
  return defines;
}
}  // namespace

std::string gl_integrate_queries_source(IntegrationMethod method, ShaderTier tier, const std::string& driver_defines) {
  return insert_after_version(kIntegrateQueriesGlslSource, tier_defines(method, tier) + driver_defines);
}

std::string gl_integrate_queries_fragment_source(IntegrationMethod method, ShaderTier tier,
                                                 const std::string& driver_defines) {
  return insert_after_version(kIntegrateQueriesFragmentGlslSource, tier_defines(method, tier) + driver_defines);
}

bool is_cpu_driver(const std::string& device_description) {
  for (const char* name : {"llvmpipe", "lavapipe", "softpipe"})
    if (device_description.find(name) != std::string::npos) return true;
  return false;
}

int cpu_driver_loop_budget(int integrations_per_invocation) {
  // gallivm's LP_MAX_TGSI_LOOP_ITERATIONS: one counter for every loop of the shader.
  constexpr int kCpuDriverLoopIterations = 65535;
  return kCpuDriverLoopIterations / (2 * std::max(1, integrations_per_invocation));
}

std::string driver_defines(const std::string& device_description, int integrations_per_invocation) {
  if (!is_cpu_driver(device_description)) return "";
  return "#define SHCLIP_SMALL_POLYGON_LOOP_BUDGET " + std::to_string(cpu_driver_loop_budget(integrations_per_invocation)) +
         "\n";
}

std::span<const std::uint32_t> vulkan_integrate_queries_spirv(IntegrationMethod method, ShaderTier tier,
                                                              QueryShaderStage stage) {
  for (const SpirvModule& module : kSpirvModules)
    if (module.stage == stage && module.method == method && module.max_order == tier.max_order && module.max_vertices == tier.max_vertices)
      return {module.words, module.size};
  throw std::invalid_argument("no built-in SPIR-V for SHCLIP_MAX_ORDER " + std::to_string(tier.max_order) +
                              " and SHCLIP_MAX_POLYGON_VERTICES " + std::to_string(tier.max_vertices));
}

std::span<const std::uint32_t> vulkan_full_screen_triangle_spirv() {
  return {k_full_screen_triangle_vert_spv, std::size(k_full_screen_triangle_vert_spv)};
}

}  // namespace shclip::gpu
