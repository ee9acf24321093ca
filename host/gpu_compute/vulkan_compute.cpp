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
#include "vulkan_query_pipeline.h"

namespace shclip::gpu {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

class VulkanComputeBackend final : public ComputeBackend {
 public:
  static std::unique_ptr<VulkanComputeBackend> create(IntegrationMethod method, std::string& error) {
    const auto start = std::chrono::steady_clock::now();
    std::unique_ptr<VulkanComputeBackend> backend(new VulkanComputeBackend());
    try {
      backend->initialise(method);
    } catch (const std::exception& ex) {
      error = ex.what();
      return nullptr;
    }
    backend->setup_seconds_ = seconds_since(start);
    return backend;
  }

  ~VulkanComputeBackend() override {
    if (context_ && context_->device()) {
      vkDeviceWaitIdle(device_);
      for (VulkanBuffer& b : buffers_) context_->destroy(b);
      context_->destroy(commands_);
      for (const auto& [tier, pipeline] : pipelines_) vkDestroyPipeline(device_, pipeline, nullptr);
      destroy(device_, layout_);
    }
  }

  const std::string& device_description() const override { return description_; }
  double setup_seconds() const override { return setup_seconds_; }
  double compile_seconds() const override { return compile_seconds_; }

  void run(QueryBatch& batch) override {
    if (batch.empty()) return;
    const VkPipeline pipeline = pipeline_for(shader_tier(batch.max_order(), batch.max_vertex_count()));
    const std::span<const std::byte> queries = batch.query_buffer();
    const std::span<const float> coefficients = batch.coefficient_buffer();
    const std::span<float> results = batch.result_buffer();
    bool rebound = ensure(buffers_[0], queries.size_bytes());
    rebound |= ensure(buffers_[1], coefficients.size_bytes());
    rebound |= ensure(buffers_[2], results.size_bytes());
    if (rebound) bind_query_buffers(device_, layout_.set, buffers_);
    std::memcpy(buffers_[0].mapped, queries.data(), queries.size_bytes());
    std::memcpy(buffers_[1].mapped, coefficients.data(), coefficients.size_bytes());

    context_->begin(commands_);
    VkMemoryBarrier host_to_shader{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    host_to_shader.srcAccessMask = VK_ACCESS_HOST_WRITE_BIT;
    host_to_shader.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
    vkCmdPipelineBarrier(commands_.buffer, VK_PIPELINE_STAGE_HOST_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1,
                         &host_to_shader, 0, nullptr, 0, nullptr);
    vkCmdBindPipeline(commands_.buffer, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
    vkCmdBindDescriptorSets(commands_.buffer, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.pipeline_layout, 0, 1,
                            &layout_.set, 0, nullptr);
    const auto groups = static_cast<std::uint32_t>((batch.size() + kWorkgroupSize - 1) / kWorkgroupSize);
    vkCmdDispatch(commands_.buffer, groups, 1, 1);
    VkMemoryBarrier shader_to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    shader_to_host.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    shader_to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(commands_.buffer, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1,
                         &shader_to_host, 0, nullptr, 0, nullptr);
    context_->submit_and_wait(commands_);
    std::memcpy(results.data(), buffers_[2].mapped, results.size_bytes());
  }

 private:
  VulkanComputeBackend() = default;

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

  // The pipeline for one shader tier, created (the driver compiles) on first use.
  VkPipeline pipeline_for(ShaderTier tier) {
    if (const auto found = pipelines_.find(tier); found != pipelines_.end()) return found->second;
    const auto start = std::chrono::steady_clock::now();
    // integrate_query.glsl's specialization constant 0: the small-polygon loop budget (CPU drivers).
    const std::int32_t budget = is_cpu_driver(description_) ? cpu_driver_loop_budget(1)
                                                            : std::numeric_limits<std::int32_t>::max();
    const VkPipeline pipeline =
        create_query_pipeline(device_, vulkan_integrate_queries_spirv(method_, tier), layout_.pipeline_layout, budget);
    compile_seconds_ += seconds_since(start);
    pipelines_.emplace(tier, pipeline);
    return pipeline;
  }

  // Grows a host-visible buffer to hold `bytes`; true when it was (re)created.
  bool ensure(VulkanBuffer& b, VkDeviceSize bytes) {
    if (bytes <= b.size && b.buffer) return false;
    vkDeviceWaitIdle(device_);
    context_->destroy(b);
    b = context_->create_host_visible_buffer(bytes + bytes / 4 + 256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    return true;
  }

  std::unique_ptr<VulkanContext> context_;
  VkDevice device_ = VK_NULL_HANDLE;  // context_->device()
  IntegrationMethod method_ = IntegrationMethod::legendre;
  std::map<ShaderTier, VkPipeline> pipelines_;
  double compile_seconds_ = 0;
  VulkanQueryLayout layout_;
  VulkanCommands commands_;
  VulkanBuffer buffers_[kQueryStorageBufferCount];
  std::string description_;
  double setup_seconds_ = 0;
};

}  // namespace

std::unique_ptr<ComputeBackend> make_vulkan_compute_backend(IntegrationMethod method, std::string& error) {
  return VulkanComputeBackend::create(method, error);
}

}  // namespace shclip::gpu
