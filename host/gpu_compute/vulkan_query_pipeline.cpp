#include "vulkan_query_pipeline.h"

#include <cstring>
#include <limits>

#include "vulkan_query_backend.h"

namespace shclip::gpu {

void create_query_layout(VkDevice device, VulkanQueryLayout& layout, VkShaderStageFlags stages) {
  VkDescriptorSetLayoutBinding bindings[kQueryStorageBufferCount] = {};
  for (std::uint32_t i = 0; i < kQueryStorageBufferCount; ++i) {
    bindings[i].binding = i;
    bindings[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    bindings[i].descriptorCount = 1;
    bindings[i].stageFlags = stages;
  }
  VkDescriptorSetLayoutCreateInfo set_layout_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  set_layout_info.bindingCount = kQueryStorageBufferCount;
  set_layout_info.pBindings = bindings;
  check_vulkan(vkCreateDescriptorSetLayout(device, &set_layout_info, nullptr, &layout.set_layout),
               "vkCreateDescriptorSetLayout");
  VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout_info.setLayoutCount = 1;
  layout_info.pSetLayouts = &layout.set_layout;
  check_vulkan(vkCreatePipelineLayout(device, &layout_info, nullptr, &layout.pipeline_layout), "vkCreatePipelineLayout");
  VkDescriptorPoolSize pool_size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kQueryStorageBufferCount};
  VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool_info.maxSets = 1;
  pool_info.poolSizeCount = 1;
  pool_info.pPoolSizes = &pool_size;
  check_vulkan(vkCreateDescriptorPool(device, &pool_info, nullptr, &layout.pool), "vkCreateDescriptorPool");
  VkDescriptorSetAllocateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  set_info.descriptorPool = layout.pool;
  set_info.descriptorSetCount = 1;
  set_info.pSetLayouts = &layout.set_layout;
  check_vulkan(vkAllocateDescriptorSets(device, &set_info, &layout.set), "vkAllocateDescriptorSets");
}

void destroy(VkDevice device, VulkanQueryLayout& layout) {
  if (layout.pool) vkDestroyDescriptorPool(device, layout.pool, nullptr);
  if (layout.pipeline_layout) vkDestroyPipelineLayout(device, layout.pipeline_layout, nullptr);
  if (layout.set_layout) vkDestroyDescriptorSetLayout(device, layout.set_layout, nullptr);
  layout = {};
}

void bind_query_buffers(VkDevice device, VkDescriptorSet set, const VulkanBuffer (&buffers)[kQueryStorageBufferCount]) {
  VkDescriptorBufferInfo infos[kQueryStorageBufferCount];
  VkWriteDescriptorSet writes[kQueryStorageBufferCount];
  for (std::uint32_t i = 0; i < kQueryStorageBufferCount; ++i) {
    infos[i] = {buffers[i].buffer, 0, VK_WHOLE_SIZE};
    writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[i].dstSet = set;
    writes[i].dstBinding = i;
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[i].pBufferInfo = &infos[i];
  }
  vkUpdateDescriptorSets(device, kQueryStorageBufferCount, writes, 0, nullptr);
}

void VulkanQueryBuffers::upload(const VulkanContext& context, VkDescriptorSet set, const QueryBatch& batch) {
  const std::span<const std::byte> queries = batch.query_buffer();
  const std::span<const float> coefficients = batch.coefficient_buffer();
  bool rebound = ensure(context, buffers_[0], queries.size_bytes());
  rebound |= ensure(context, buffers_[1], coefficients.size_bytes());
  rebound |= ensure(context, buffers_[2], batch.result_buffer().size_bytes());
  if (rebound) bind_query_buffers(context.device(), set, buffers_);
  std::memcpy(buffers_[0].mapped, queries.data(), queries.size_bytes());
  std::memcpy(buffers_[1].mapped, coefficients.data(), coefficients.size_bytes());
}

void VulkanQueryBuffers::read_results(QueryBatch& batch) const {
  const std::span<float> results = batch.result_buffer();
  std::memcpy(results.data(), buffers_[2].mapped, results.size_bytes());
}

void VulkanQueryBuffers::destroy(const VulkanContext& context) {
  for (VulkanBuffer& b : buffers_) context.destroy(b);
}

// Grows a host-visible buffer to hold `bytes` (with a quarter to spare); true when it was
// (re)created.
bool VulkanQueryBuffers::ensure(const VulkanContext& context, VulkanBuffer& buffer, VkDeviceSize bytes) {
  if (bytes <= buffer.size && buffer.buffer) return false;
  vkDeviceWaitIdle(context.device());
  context.destroy(buffer);
  buffer = context.create_host_visible_buffer(bytes + bytes / 4 + 256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  return true;
}

void record_host_to_shader_barrier(VkCommandBuffer commands, VkPipelineStageFlags stage) {
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = VK_ACCESS_HOST_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
  vkCmdPipelineBarrier(commands, VK_PIPELINE_STAGE_HOST_BIT, stage, 0, 1, &barrier, 0, nullptr, 0, nullptr);
}

void record_shader_to_host_barrier(VkCommandBuffer commands, VkPipelineStageFlags stage) {
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(commands, stage, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &barrier, 0, nullptr, 0, nullptr);
}

VulkanQueryBackend::~VulkanQueryBackend() {
  if (!context_ || !context_->device()) return;
  vkDeviceWaitIdle(device_);
  buffers_.destroy(*context_);
  context_->destroy(commands_);
  for (const auto& [tier, pipeline] : pipelines_) vkDestroyPipeline(device_, pipeline, nullptr);
  destroy(device_, layout_);
}

std::int32_t VulkanQueryBackend::small_polygon_loop_budget() const {
  return is_cpu_driver(description_) ? cpu_driver_loop_budget(1) : std::numeric_limits<std::int32_t>::max();
}

VkPipeline create_query_pipeline(VkDevice device, std::span<const std::uint32_t> spirv, VkPipelineLayout layout,
                                 std::int32_t constant_0) {
  VkShaderModuleCreateInfo module_info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  module_info.codeSize = spirv.size_bytes();
  module_info.pCode = spirv.data();
  VkShaderModule shader = VK_NULL_HANDLE;
  check_vulkan(vkCreateShaderModule(device, &module_info, nullptr, &shader), "vkCreateShaderModule");
  VkComputePipelineCreateInfo pipeline_info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  pipeline_info.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  pipeline_info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  pipeline_info.stage.module = shader;
  pipeline_info.stage.pName = "main";
  const VkSpecializationMapEntry entry{0, 0, sizeof constant_0};
  const VkSpecializationInfo specialization{1, &entry, sizeof constant_0, &constant_0};
  pipeline_info.stage.pSpecializationInfo = &specialization;
  pipeline_info.layout = layout;
  VkPipeline pipeline = VK_NULL_HANDLE;
  const VkResult result = vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &pipeline_info, nullptr, &pipeline);
  vkDestroyShaderModule(device, shader, nullptr);
  check_vulkan(result, "vkCreateComputePipelines");
  return pipeline;
}

}  // namespace shclip::gpu
