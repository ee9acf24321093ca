#include "vulkan_query_backend.h"

#include "gpu_query_backend.h"

namespace shclip::cli {

std::unique_ptr<QueryBackend> make_vulkan_query_backend(const BackendSettings& settings, std::string& error) {
  error = check_gpu_backend_settings(settings);
  if (!error.empty()) return nullptr;
  std::string why;
  std::unique_ptr<gpu::ComputeBackend> compute = gpu::make_vulkan_backend(settings.method, why);
  if (!compute) {
    error = "the vulkan backend cannot start: " + why;
    return nullptr;
  }
  return std::make_unique<GpuQueryBackend>("vulkan", std::move(compute));
}

}  // namespace shclip::cli
