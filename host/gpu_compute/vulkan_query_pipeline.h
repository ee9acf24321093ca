// The Vulkan objects of integrate_queries.comp's interface, shared by the compute backend
// (vulkan_compute.cpp) and the pipeline-creation probe (tools/gpu_compile_probe): one descriptor
// set of three storage buffers (bindings 0..2: queries, coefficients, results), its pipeline
// layout, and the compute pipeline made from a SPIR-V module with specialization constant 0 set.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <span>

#include "gpu_compute.h"
#include "vulkan_context.h"

namespace shclip::gpu {

struct VulkanQueryLayout {
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  VkPipelineLayout pipeline_layout = VK_NULL_HANDLE;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VkDescriptorSet set = VK_NULL_HANDLE;
};

constexpr std::uint32_t kQueryStorageBufferCount = 3;

// Creates the layouts (the buffers visible to `stages`) and allocates the one descriptor set into
// `layout`; throws std::runtime_error (check_vulkan), leaving what was made in `layout` for destroy().
void create_query_layout(VkDevice device, VulkanQueryLayout& layout,
                         VkShaderStageFlags stages = VK_SHADER_STAGE_COMPUTE_BIT);
// Destroys what create_query_layout made (null handles are skipped) and resets `layout`.
void destroy(VkDevice device, VulkanQueryLayout& layout);
// Points bindings 0..2 of the set at the three buffers (whole size).
void bind_query_buffers(VkDevice device, VkDescriptorSet set, const VulkanBuffer (&buffers)[kQueryStorageBufferCount]);
// The three storage buffers a batch's queries, coefficients and results live in (host-visible,
// host-coherent), shared by the compute and fragment backends.
class VulkanQueryBuffers {
 public:
  // Grows the buffers to the batch (re-pointing the set's bindings 0..2 when one was re-created)
  // and copies the batch's queries and coefficients in. Waits for the device only to re-create.
  void upload(const VulkanContext& context, VkDescriptorSet set, const QueryBatch& batch);
  // Copies the results of the last submission into the batch's result buffer.
  void read_results(QueryBatch& batch) const;
  void destroy(const VulkanContext& context);

 private:
  bool ensure(const VulkanContext& context, VulkanBuffer& buffer, VkDeviceSize bytes);
  VulkanBuffer buffers_[kQueryStorageBufferCount];
};

// Records the barrier that makes host writes visible to the shaders of `stage`, and the one that
// makes that stage's shader writes visible to the host.
void record_host_to_shader_barrier(VkCommandBuffer commands, VkPipelineStageFlags stage);
void record_shader_to_host_barrier(VkCommandBuffer commands, VkPipelineStageFlags stage);

// The compute pipeline of `spirv` (entry point "main") with specialization constant 0 (an int) set
// to `constant_0`; the driver compiles here (lavapipe: part of it at the first dispatch).
VkPipeline create_query_pipeline(VkDevice device, std::span<const std::uint32_t> spirv, VkPipelineLayout layout,
                                 std::int32_t constant_0);

}  // namespace shclip::gpu
