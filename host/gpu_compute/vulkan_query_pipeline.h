// The Vulkan objects of integrate_queries.comp's interface, shared by the compute backend
// (vulkan_compute.cpp) and the pipeline-creation probe (tools/gpu_compile_probe): one descriptor
// set of three storage buffers (bindings 0..2: queries, coefficients, results), its pipeline
// layout, and the compute pipeline made from a SPIR-V module with specialization constant 0 set.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <span>

#include "vulkan_context.h"

namespace shclip::gpu {

struct VulkanQueryLayout {
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  VkPipelineLayout pipeline_layout = VK_NULL_HANDLE;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VkDescriptorSet set = VK_NULL_HANDLE;
};

constexpr std::uint32_t kQueryStorageBufferCount = 3;

// Creates the layouts and allocates the one descriptor set into `layout`; throws std::runtime_error
// (check_vulkan), leaving what was made in `layout` for destroy().
void create_query_layout(VkDevice device, VulkanQueryLayout& layout);
// Destroys what create_query_layout made (null handles are skipped) and resets `layout`.
void destroy(VkDevice device, VulkanQueryLayout& layout);
// Points bindings 0..2 of the set at the three buffers (whole size).
void bind_query_buffers(VkDevice device, VkDescriptorSet set, const VulkanBuffer (&buffers)[kQueryStorageBufferCount]);
// The compute pipeline of `spirv` (entry point "main") with specialization constant 0 (an int) set
// to `constant_0`; the driver compiles here (lavapipe: part of it at the first dispatch).
VkPipeline create_query_pipeline(VkDevice device, std::span<const std::uint32_t> spirv, VkPipelineLayout layout,
                                 std::int32_t constant_0);

}  // namespace shclip::gpu
