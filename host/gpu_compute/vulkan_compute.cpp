#include <vulkan/vulkan.h>

#include <chrono>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "gpu_compute.h"
#include "vulkan_context.h"
#include "vulkan_query_backend.h"
#include "vulkan_query_pipeline.h"

namespace shclip::gpu {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

class VulkanComputeBackend final : public VulkanQueryBackend {
 public:
  void run(QueryBatch& batch) override {
    if (batch.empty()) return;
    const VkPipeline pipeline = pipeline_for(shader_tier(batch.max_order(), batch.max_vertex_count()));
    buffers_.upload(*context_, layout_.set, batch);

    context_->begin(commands_);
    record_host_to_shader_barrier(commands_.buffer, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
    vkCmdBindPipeline(commands_.buffer, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
    vkCmdBindDescriptorSets(commands_.buffer, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.pipeline_layout, 0, 1,
                            &layout_.set, 0, nullptr);
    const auto groups = static_cast<std::uint32_t>((batch.size() + kWorkgroupSize - 1) / kWorkgroupSize);
    vkCmdDispatch(commands_.buffer, groups, 1, 1);
    record_shader_to_host_barrier(commands_.buffer, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
    context_->submit_and_wait(commands_);
    buffers_.read_results(batch);
  }

  void initialise(IntegrationMethod method) {
    context_ = std::make_unique<VulkanContext>(
        "shclip", [](const VkQueueFamilyProperties& family) { return (family.queueFlags & VK_QUEUE_COMPUTE_BIT) != 0; },
        "a compute queue");
    context_->create_device();
    device_ = context_->device();
    description_ = context_->description();

    method_ = method;
    create_query_layout(device_, layout_);
    commands_ = context_->create_commands();
  }

 private:
  // The pipeline for one shader tier, created (the driver compiles) on first use.
  VkPipeline pipeline_for(ShaderTier tier) {
    if (const auto found = pipelines_.find(tier); found != pipelines_.end()) return found->second;
    const auto start = std::chrono::steady_clock::now();
    const VkPipeline pipeline = create_query_pipeline(device_, vulkan_integrate_queries_spirv(method_, tier),
                                                      layout_.pipeline_layout, small_polygon_loop_budget());
    compile_seconds_ += seconds_since(start);
    pipelines_.emplace(tier, pipeline);
    return pipeline;
  }
};

}  // namespace

std::unique_ptr<ComputeBackend> make_vulkan_compute_backend(IntegrationMethod method, std::string& error) {
  return VulkanQueryBackend::create<VulkanComputeBackend>(method, error);
}

}  // namespace shclip::gpu
