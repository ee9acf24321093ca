// The Vulkan 1.1 set-up that the compute backend (vulkan_compute.cpp) and the deferred renderer
// (host/render/vulkan_deferred_renderer.cpp) share: the instance, the choice of physical device
// (discrete, then integrated, virtual, CPU - lavapipe - GPU), the logical device with one queue,
// host-visible buffers, and the error text of a failed call.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace shclip::gpu {

// "VkResult <number>".
std::string vulkan_result_text(VkResult result);

// Throws std::runtime_error "Vulkan: <what> failed (VkResult <number>)" unless result is VK_SUCCESS.
void check_vulkan(VkResult result, const char* what);

// Records a pipeline barrier on the colour aspect (mip 0, layer 0) of `image`: the layout
// transition from -> to, making source_access at source_stage visible to destination_access at
// destination_stage.
void image_barrier(VkCommandBuffer commands, VkImage image, VkImageLayout from, VkImageLayout to,
                   VkAccessFlags source_access, VkAccessFlags destination_access, VkPipelineStageFlags source_stage,
                   VkPipelineStageFlags destination_stage);

// A buffer bound to host-visible, host-coherent memory, mapped for its lifetime.
struct VulkanBuffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  void* mapped = nullptr;
  VkDeviceSize size = 0;
};

// A resettable primary command buffer, its pool, and the fence its submission signals.
struct VulkanCommands {
  VkCommandPool pool = VK_NULL_HANDLE;
  VkCommandBuffer buffer = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;
};

// Owns the instance and the device; the objects made from the device must be destroyed (after
// wait_idle()) before the context is.
class VulkanContext {
 public:
  // Whether a queue family of a device (with its properties) can serve the caller.
  using QueueFamilyFilter = std::function<bool(const VkQueueFamilyProperties&)>;

  // Creates a Vulkan 1.1 instance and chooses the best-ranked 1.1 device that has a queue family
  // accepted by `accepts_family` (its first such family). Throws std::runtime_error when there is
  // no instance, or no such device ("no Vulkan 1.1 device with <requirement> (...)").
  VulkanContext(const char* application_name, const QueueFamilyFilter& accepts_family, const std::string& requirement);
  // The same with instance extensions enabled (e.g. a window system's surface extensions) and a
  // filter that also sees the instance, the device and the family's index (e.g. to ask whether the
  // family can present to a display).
  using DeviceQueueFamilyFilter =
      std::function<bool(VkInstance, VkPhysicalDevice, std::uint32_t family_index, const VkQueueFamilyProperties&)>;
  VulkanContext(const char* application_name, const std::vector<const char*>& instance_extensions,
                const DeviceQueueFamilyFilter& accepts_family, const std::string& requirement);
  ~VulkanContext();
  VulkanContext(const VulkanContext&) = delete;
  VulkanContext& operator=(const VulkanContext&) = delete;

  // Creates the device with one queue of the chosen family; `next` (the pNext chain of
  // VkDeviceCreateInfo) and `extensions` are enabled as given.
  void create_device(const void* next = nullptr, const std::vector<const char*>& extensions = {});

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_device_; }
  const VkPhysicalDeviceProperties& physical_device_properties() const { return properties_; }
  std::uint32_t queue_family() const { return queue_family_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  // "Vulkan <major>.<minor>.<patch> on <device name>".
  const std::string& description() const { return description_; }

  // The first memory type among type_bits with all the `wanted` properties; throws
  // std::runtime_error when there is none.
  std::uint32_t memory_type(std::uint32_t type_bits, VkMemoryPropertyFlags wanted) const;

  // Memory for `requirements` of a memory type with the `preferred` properties, else of one with
  // the `required` ones.
  VkDeviceMemory allocate_memory(const VkMemoryRequirements& requirements, VkMemoryPropertyFlags preferred,
                                 VkMemoryPropertyFlags required) const;
  // A buffer of `size` bytes in host-visible, host-coherent memory (cached where offered: it reads
  // back faster), mapped.
  VulkanBuffer create_host_visible_buffer(VkDeviceSize size, VkBufferUsageFlags usage) const;
  // Unmaps and frees the buffer and resets it to empty (an empty one is left as it is).
  void destroy(VulkanBuffer& buffer) const;

  // A command buffer of the queue's family, with its pool and an unsignalled fence.
  VulkanCommands create_commands() const;
  void destroy(VulkanCommands& commands) const;
  // Resets the command buffer and begins recording it (to be submitted once).
  void begin(const VulkanCommands& commands) const;
  // Ends the recording, submits it to the queue and waits for the fence; the submission waits for
  // `wait` (at `wait_stage`) and signals `signal` where they are given.
  void submit_and_wait(const VulkanCommands& commands, VkSemaphore wait = VK_NULL_HANDLE,
                       VkPipelineStageFlags wait_stage = 0, VkSemaphore signal = VK_NULL_HANDLE) const;

 private:
  VkInstance instance_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties_{};
  std::uint32_t queue_family_ = 0;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  std::string description_;
};

}  // namespace shclip::gpu
