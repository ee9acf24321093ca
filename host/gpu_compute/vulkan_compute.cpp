#include <sys/stat.h>
#include <unistd.h>
#include <vulkan/vulkan.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "gpu_compute.h"

namespace shclip::gpu {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string vk_result_text(VkResult result) { return "VkResult " + std::to_string(static_cast<int>(result)); }

// The loader complains on stderr when XDG_RUNTIME_DIR is unset; give it a private directory.
void ensure_runtime_dir() {
  if (std::getenv("XDG_RUNTIME_DIR")) return;
  const std::string dir = "/tmp/shclip-xdg-runtime-" + std::to_string(getuid());
  mkdir(dir.c_str(), 0700);
  setenv("XDG_RUNTIME_DIR", dir.c_str(), 0);
}

int device_rank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;  // lavapipe
    default: return 4;
  }
}

struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  void* mapped = nullptr;
  VkDeviceSize capacity = 0;
};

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
    if (device_) {
      vkDeviceWaitIdle(device_);
      for (Buffer& b : buffers_) release(b);
      if (fence_) vkDestroyFence(device_, fence_, nullptr);
      if (command_pool_) vkDestroyCommandPool(device_, command_pool_, nullptr);
      if (descriptor_pool_) vkDestroyDescriptorPool(device_, descriptor_pool_, nullptr);
      for (const auto& [tier, pipeline] : pipelines_) vkDestroyPipeline(device_, pipeline, nullptr);
      if (pipeline_layout_) vkDestroyPipelineLayout(device_, pipeline_layout_, nullptr);
      if (set_layout_) vkDestroyDescriptorSetLayout(device_, set_layout_, nullptr);
      vkDestroyDevice(device_, nullptr);
    }
    if (instance_) vkDestroyInstance(instance_, nullptr);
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
    if (rebound) update_descriptors();
    std::memcpy(buffers_[0].mapped, queries.data(), queries.size_bytes());
    std::memcpy(buffers_[1].mapped, coefficients.data(), coefficients.size_bytes());

    check(vkResetCommandBuffer(command_buffer_, 0), "vkResetCommandBuffer");
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    check(vkBeginCommandBuffer(command_buffer_, &begin), "vkBeginCommandBuffer");
    VkMemoryBarrier host_to_shader{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    host_to_shader.srcAccessMask = VK_ACCESS_HOST_WRITE_BIT;
    host_to_shader.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
    vkCmdPipelineBarrier(command_buffer_, VK_PIPELINE_STAGE_HOST_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1,
                         &host_to_shader, 0, nullptr, 0, nullptr);
    vkCmdBindPipeline(command_buffer_, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
    vkCmdBindDescriptorSets(command_buffer_, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_layout_, 0, 1,
                            &descriptor_set_, 0, nullptr);
    const auto groups = static_cast<std::uint32_t>((batch.size() + kWorkgroupSize - 1) / kWorkgroupSize);
    vkCmdDispatch(command_buffer_, groups, 1, 1);
    VkMemoryBarrier shader_to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    shader_to_host.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    shader_to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(command_buffer_, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1,
                         &shader_to_host, 0, nullptr, 0, nullptr);
    check(vkEndCommandBuffer(command_buffer_), "vkEndCommandBuffer");
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &command_buffer_;
    check(vkResetFences(device_, 1, &fence_), "vkResetFences");
    check(vkQueueSubmit(queue_, 1, &submit, fence_), "vkQueueSubmit");
    check(vkWaitForFences(device_, 1, &fence_, VK_TRUE, UINT64_MAX), "vkWaitForFences");
    std::memcpy(results.data(), buffers_[2].mapped, results.size_bytes());
  }

 private:
  VulkanComputeBackend() = default;

  static void check(VkResult result, const char* what) {
    if (result != VK_SUCCESS) throw std::runtime_error(std::string("Vulkan: ") + what + " failed (" + vk_result_text(result) + ")");
  }

  void initialise(IntegrationMethod method) {
    ensure_runtime_dir();
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "shclip";
    app.apiVersion = VK_API_VERSION_1_1;
    VkInstanceCreateInfo instance_info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    instance_info.pApplicationInfo = &app;
    VkResult result = vkCreateInstance(&instance_info, nullptr, &instance_);
    if (result != VK_SUCCESS) {
      instance_ = VK_NULL_HANDLE;
      throw std::runtime_error("no Vulkan 1.1 instance (" + vk_result_text(result) +
                               "; is a Vulkan driver installed? Debian: mesa-vulkan-drivers)");
    }
    std::uint32_t count = 0;
    vkEnumeratePhysicalDevices(instance_, &count, nullptr);
    std::vector<VkPhysicalDevice> devices(count);
    if (count) vkEnumeratePhysicalDevices(instance_, &count, devices.data());
    int best_rank = 99;
    for (VkPhysicalDevice device : devices) {
      VkPhysicalDeviceProperties properties;
      vkGetPhysicalDeviceProperties(device, &properties);
      if (properties.apiVersion < VK_API_VERSION_1_1) continue;
      std::uint32_t family_count = 0;
      vkGetPhysicalDeviceQueueFamilyProperties(device, &family_count, nullptr);
      std::vector<VkQueueFamilyProperties> families(family_count);
      vkGetPhysicalDeviceQueueFamilyProperties(device, &family_count, families.data());
      int family = -1;
      for (std::uint32_t f = 0; f < family_count; ++f)
        if (families[f].queueFlags & VK_QUEUE_COMPUTE_BIT) {
          family = static_cast<int>(f);
          break;
        }
      if (family < 0) continue;
      const int rank = device_rank(properties.deviceType);
      if (rank < best_rank) {
        best_rank = rank;
        physical_device_ = device;
        queue_family_ = static_cast<std::uint32_t>(family);
        description_ = std::string("Vulkan ") + std::to_string(VK_API_VERSION_MAJOR(properties.apiVersion)) + "." +
                       std::to_string(VK_API_VERSION_MINOR(properties.apiVersion)) + "." +
                       std::to_string(VK_API_VERSION_PATCH(properties.apiVersion)) + " on " + properties.deviceName;
      }
    }
    if (!physical_device_)
      throw std::runtime_error("no Vulkan 1.1 device with a compute queue (" + std::to_string(count) +
                               " physical devices; lavapipe: Debian mesa-vulkan-drivers)");

    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queue_info.queueFamilyIndex = queue_family_;
    queue_info.queueCount = 1;
    queue_info.pQueuePriorities = &priority;
    VkDeviceCreateInfo device_info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    device_info.queueCreateInfoCount = 1;
    device_info.pQueueCreateInfos = &queue_info;
    check(vkCreateDevice(physical_device_, &device_info, nullptr, &device_), "vkCreateDevice");
    vkGetDeviceQueue(device_, queue_family_, 0, &queue_);

    method_ = method;
    VkDescriptorSetLayoutBinding bindings[3] = {};
    for (std::uint32_t i = 0; i < 3; ++i) {
      bindings[i].binding = i;
      bindings[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
      bindings[i].descriptorCount = 1;
      bindings[i].stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
    }
    VkDescriptorSetLayoutCreateInfo set_layout_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    set_layout_info.bindingCount = 3;
    set_layout_info.pBindings = bindings;
    check(vkCreateDescriptorSetLayout(device_, &set_layout_info, nullptr, &set_layout_), "vkCreateDescriptorSetLayout");
    VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layout_info.setLayoutCount = 1;
    layout_info.pSetLayouts = &set_layout_;
    check(vkCreatePipelineLayout(device_, &layout_info, nullptr, &pipeline_layout_), "vkCreatePipelineLayout");
    VkDescriptorPoolSize pool_size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 3};
    VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pool_info.maxSets = 1;
    pool_info.poolSizeCount = 1;
    pool_info.pPoolSizes = &pool_size;
    check(vkCreateDescriptorPool(device_, &pool_info, nullptr, &descriptor_pool_), "vkCreateDescriptorPool");
    VkDescriptorSetAllocateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    set_info.descriptorPool = descriptor_pool_;
    set_info.descriptorSetCount = 1;
    set_info.pSetLayouts = &set_layout_;
    check(vkAllocateDescriptorSets(device_, &set_info, &descriptor_set_), "vkAllocateDescriptorSets");

    VkCommandPoolCreateInfo command_pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    command_pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    command_pool_info.queueFamilyIndex = queue_family_;
    check(vkCreateCommandPool(device_, &command_pool_info, nullptr, &command_pool_), "vkCreateCommandPool");
    VkCommandBufferAllocateInfo command_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    command_info.commandPool = command_pool_;
    command_info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    command_info.commandBufferCount = 1;
    check(vkAllocateCommandBuffers(device_, &command_info, &command_buffer_), "vkAllocateCommandBuffers");
    VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    check(vkCreateFence(device_, &fence_info, nullptr, &fence_), "vkCreateFence");
  }

  // The pipeline for one shader tier, created (the driver compiles) on first use.
  VkPipeline pipeline_for(ShaderTier tier) {
    if (const auto found = pipelines_.find(tier); found != pipelines_.end()) return found->second;
    const auto start = std::chrono::steady_clock::now();
    const std::span<const std::uint32_t> spirv = vulkan_integrate_queries_spirv(method_, tier);
    VkShaderModuleCreateInfo module_info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    module_info.codeSize = spirv.size_bytes();
    module_info.pCode = spirv.data();
    VkShaderModule shader = VK_NULL_HANDLE;
    check(vkCreateShaderModule(device_, &module_info, nullptr, &shader), "vkCreateShaderModule");
    VkComputePipelineCreateInfo pipeline_info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    pipeline_info.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    pipeline_info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    pipeline_info.stage.module = shader;
    pipeline_info.stage.pName = "main";
    pipeline_info.layout = pipeline_layout_;
    VkPipeline pipeline = VK_NULL_HANDLE;
    const VkResult result = vkCreateComputePipelines(device_, VK_NULL_HANDLE, 1, &pipeline_info, nullptr, &pipeline);
    vkDestroyShaderModule(device_, shader, nullptr);
    check(result, "vkCreateComputePipelines");
    compile_seconds_ += seconds_since(start);
    pipelines_.emplace(tier, pipeline);
    return pipeline;
  }

  std::uint32_t memory_type(std::uint32_t type_bits, VkMemoryPropertyFlags wanted) const {
    VkPhysicalDeviceMemoryProperties properties;
    vkGetPhysicalDeviceMemoryProperties(physical_device_, &properties);
    for (std::uint32_t i = 0; i < properties.memoryTypeCount; ++i)
      if ((type_bits & (1u << i)) && (properties.memoryTypes[i].propertyFlags & wanted) == wanted) return i;
    throw std::runtime_error("Vulkan: no host-visible, host-coherent memory type for storage buffers");
  }

  void release(Buffer& b) {
    if (b.memory) {
      if (b.mapped) vkUnmapMemory(device_, b.memory);
      vkFreeMemory(device_, b.memory, nullptr);
    }
    if (b.buffer) vkDestroyBuffer(device_, b.buffer, nullptr);
    b = Buffer{};
  }

  // Grows a host-visible buffer to hold `bytes`; true when it was (re)created.
  bool ensure(Buffer& b, VkDeviceSize bytes) {
    if (bytes <= b.capacity && b.buffer) return false;
    vkDeviceWaitIdle(device_);
    release(b);
    const VkDeviceSize capacity = bytes + bytes / 4 + 256;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = capacity;
    info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    check(vkCreateBuffer(device_, &info, nullptr, &b.buffer), "vkCreateBuffer");
    VkMemoryRequirements requirements;
    vkGetBufferMemoryRequirements(device_, b.buffer, &requirements);
    VkMemoryAllocateInfo allocate{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    allocate.allocationSize = requirements.size;
    // Prefer cached memory for readback; every implementation offers host-visible coherent memory.
    try {
      allocate.memoryTypeIndex = memory_type(requirements.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                                                              VK_MEMORY_PROPERTY_HOST_COHERENT_BIT |
                                                                              VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
    } catch (const std::runtime_error&) {
      allocate.memoryTypeIndex = memory_type(requirements.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                                                              VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    }
    check(vkAllocateMemory(device_, &allocate, nullptr, &b.memory), "vkAllocateMemory");
    check(vkBindBufferMemory(device_, b.buffer, b.memory, 0), "vkBindBufferMemory");
    check(vkMapMemory(device_, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped), "vkMapMemory");
    b.capacity = capacity;
    return true;
  }

  void update_descriptors() {
    VkDescriptorBufferInfo infos[3];
    VkWriteDescriptorSet writes[3];
    for (int i = 0; i < 3; ++i) {
      infos[i] = {buffers_[i].buffer, 0, VK_WHOLE_SIZE};
      writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
      writes[i].dstSet = descriptor_set_;
      writes[i].dstBinding = static_cast<std::uint32_t>(i);
      writes[i].descriptorCount = 1;
      writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
      writes[i].pBufferInfo = &infos[i];
    }
    vkUpdateDescriptorSets(device_, 3, writes, 0, nullptr);
  }

  VkInstance instance_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device_ = VK_NULL_HANDLE;
  std::uint32_t queue_family_ = 0;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  IntegrationMethod method_ = IntegrationMethod::legendre;
  std::map<ShaderTier, VkPipeline> pipelines_;
  double compile_seconds_ = 0;
  VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
  VkPipelineLayout pipeline_layout_ = VK_NULL_HANDLE;
  VkDescriptorPool descriptor_pool_ = VK_NULL_HANDLE;
  VkDescriptorSet descriptor_set_ = VK_NULL_HANDLE;
  VkCommandPool command_pool_ = VK_NULL_HANDLE;
  VkCommandBuffer command_buffer_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  Buffer buffers_[3];
  std::string description_;
  double setup_seconds_ = 0;
};

}  // namespace

std::unique_ptr<ComputeBackend> make_vulkan_compute_backend(IntegrationMethod method, std::string& error) {
  return VulkanComputeBackend::create(method, error);
}

}  // namespace shclip::gpu
