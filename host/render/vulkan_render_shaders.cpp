// The SPIR-V of shclip-render's shaders for Vulkan (CMakeLists.txt: glslangValidator -V with
// SHCLIP_RENDER_VULKAN, one module per lighting variant), looked up by name.
#include "vulkan_render_shaders.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace {
#include "vulkan_render_spirv_includes.inc"

struct SpirvModule {
  const char* name;
  const std::uint32_t* words;
  std::size_t word_count;
};
const SpirvModule kSpirvModules[] = {
#include "vulkan_render_spirv_table.inc"
};
}  // namespace

namespace shclip::host {

std::span<const std::uint32_t> vulkan_render_spirv(const std::string& name) {
  for (const SpirvModule& module : kSpirvModules)
    if (name == module.name) return {module.words, module.word_count};
  return {};
}

}  // namespace shclip::host
