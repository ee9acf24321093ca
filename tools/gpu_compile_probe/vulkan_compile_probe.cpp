// shclip-vulkan-compile-probe: how long the Vulkan driver takes to create a compute pipeline from a
// SPIR-V module and to run its first dispatch (lavapipe does part of its LLVM work there), in wall
// and process CPU seconds. The Vulkan counterpart of shclip-gpu-compile-probe (glsl/README.md,
// "Writing GLSL that CPU drivers compile in reasonable time").
//
//   shclip-vulkan-compile-probe SHADER.spv
//
// SHADER.spv is a compute module with the layout of integrate_queries.comp: bindings 0..2 of set 0
// are storage buffers (4 KiB each here, the first int 0: no work) and specialization constant 0,
// if the module has one, gets the CPU-driver loop budget the compute backend gives it.
#include <vulkan/vulkan.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <exception>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "gpu_compute.h"
#include "vulkan_context.h"
#include "vulkan_query_pipeline.h"

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int run(const std::vector<std::uint32_t>& spirv) {
  shclip::gpu::VulkanContext context(
      "shclip-vulkan-compile-probe",
      [](const VkQueueFamilyProperties& family) { return (family.queueFlags & VK_QUEUE_COMPUTE_BIT) != 0; },
      "a compute queue");
  context.create_device();
  const VkDevice device = context.device();

  shclip::gpu::VulkanQueryLayout layout;
  shclip::gpu::create_query_layout(device, layout);
  shclip::gpu::VulkanBuffer buffers[shclip::gpu::kQueryStorageBufferCount];
  for (shclip::gpu::VulkanBuffer& b : buffers) {
    b = context.create_host_visible_buffer(4096, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    std::memset(b.mapped, 0, 4096);
  }
  shclip::gpu::bind_query_buffers(device, layout.set, buffers);
  shclip::gpu::VulkanCommands commands = context.create_commands();

  const auto wall_start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  const VkPipeline pipeline = shclip::gpu::create_query_pipeline(device, spirv, layout.pipeline_layout,
                                                                 shclip::gpu::cpu_driver_loop_budget(1));
  const double create_seconds = seconds_since(wall_start);
  const double create_cpu = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;

  context.begin(commands);
  vkCmdBindPipeline(commands.buffer, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
  vkCmdBindDescriptorSets(commands.buffer, VK_PIPELINE_BIND_POINT_COMPUTE, layout.pipeline_layout, 0, 1, &layout.set, 0,
                          nullptr);
  vkCmdDispatch(commands.buffer, 1, 1, 1);
  context.submit_and_wait(commands);
  const double wall = seconds_since(wall_start);
  const double cpu = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  std::printf("%zu bytes of SPIR-V; pipeline creation %.2f s wall (%.2f s CPU); creation + first dispatch %.2f s "
              "wall, %.2f s CPU (%s)\n",
              spirv.size() * sizeof(std::uint32_t), create_seconds, create_cpu, wall, cpu,
              context.description().c_str());

  vkDestroyPipeline(device, pipeline, nullptr);
  context.destroy(commands);
  for (shclip::gpu::VulkanBuffer& b : buffers) context.destroy(b);
  shclip::gpu::destroy(device, layout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::fprintf(argc != 2 ? stderr : stdout, "usage: shclip-vulkan-compile-probe SHADER.spv\n");
    return argc != 2 ? 2 : 0;
  }
  std::ifstream in(argv[1], std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "shclip-vulkan-compile-probe: cannot read %s\n", argv[1]);
    return 2;
  }
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::uint32_t magic = 0;
  if (bytes.size() >= sizeof magic) std::memcpy(&magic, bytes.data(), sizeof magic);
  if (bytes.size() % 4 != 0 || bytes.size() < 20 || magic != 0x07230203u) {
    std::fprintf(stderr, "shclip-vulkan-compile-probe: %s is not a SPIR-V module (%zu bytes; needs the magic number "
                 "0x07230203 and a whole number of 32-bit words)\n", argv[1], bytes.size());
    return 2;
  }
  std::vector<std::uint32_t> spirv(bytes.size() / 4);
  std::memcpy(spirv.data(), bytes.data(), bytes.size());
  try {
    return run(spirv);
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "shclip-vulkan-compile-probe: %s\n", ex.what());
    return 1;
  }
}
