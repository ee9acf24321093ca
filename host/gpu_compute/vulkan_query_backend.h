// What the Vulkan compute backend (vulkan_compute.cpp) and fragment backend (vulkan_fragment.cpp)
// share: the context and its device, the query buffers' layout and the buffers, one command buffer,
// the pipelines per shader tier, and the timings ComputeBackend reports.
#pragma once

#include <vulkan/vulkan.h>

#include <chrono>
#include <cstdint>
#include <exception>
#include <map>
#include <memory>
#include <string>

#include "gpu_compute.h"
#include "vulkan_context.h"
#include "vulkan_query_pipeline.h"

namespace shclip::gpu {

class VulkanQueryBackend : public ComputeBackend {
 public:
  // Waits for the device, then destroys the pipelines, buffers, commands and layout (a derived
  // backend destroys its own objects first, in its destructor, after waiting too).
  ~VulkanQueryBackend() override;

  const std::string& device_description() const override { return description_; }
  double setup_seconds() const override { return setup_seconds_; }
  double compile_seconds() const override { return compile_seconds_; }

  // A Backend (default-constructed, then its initialise(method), timed as the setup); nullptr with
  // the exception's text in `error` when that throws (no driver, no device, a missing feature).
  template <typename Backend>
  static std::unique_ptr<Backend> create(IntegrationMethod method, std::string& error) {
    const auto start = std::chrono::steady_clock::now();
    auto backend = std::make_unique<Backend>();
    try {
      backend->initialise(method);
    } catch (const std::exception& ex) {
      error = ex.what();
      return nullptr;
    }
    backend->setup_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return backend;
  }

 protected:
  // integrate_query.glsl's specialization constant 0: the small-polygon loop budget, which only
  // Mesa's CPU drivers need (gpu::cpu_driver_loop_budget).
  std::int32_t small_polygon_loop_budget() const;

  std::unique_ptr<VulkanContext> context_;
  VkDevice device_ = VK_NULL_HANDLE;  // context_->device()
  IntegrationMethod method_ = IntegrationMethod::legendre;
  std::map<ShaderTier, VkPipeline> pipelines_;
  VulkanQueryLayout layout_;
  VulkanCommands commands_;
  VulkanQueryBuffers buffers_;
  std::string description_;
  double setup_seconds_ = 0;
  double compile_seconds_ = 0;
};

}  // namespace shclip::gpu
