#include "vulkan_context.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>

namespace shclip::gpu {
namespace {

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

}  // namespace

std::string vulkan_result_text(VkResult result) { return "VkResult " + std::to_string(static_cast<int>(result)); }

void check_vulkan(VkResult result, const char* what) {
  if (result != VK_SUCCESS)
    throw std::runtime_error(std::string("Vulkan: ") + what + " failed (" + vulkan_result_text(result) + ")");
}

void image_barrier(VkCommandBuffer commands, VkImage image, VkImageLayout from, VkImageLayout to,
                   VkAccessFlags source_access, VkAccessFlags destination_access, VkPipelineStageFlags source_stage,
                   VkPipelineStageFlags destination_stage) {
  VkImageMemoryBarrier barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  barrier.srcAccessMask = source_access;
  barrier.dstAccessMask = destination_access;
  barrier.oldLayout = from;
  barrier.newLayout = to;
  barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = image;
  barrier.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdPipelineBarrier(commands, source_stage, destination_stage, 0, 0, nullptr, 0, nullptr, 1, &barrier);
}

VulkanContext::VulkanContext(const char* application_name, const QueueFamilyFilter& accepts_family,
                             const std::string& requirement)
    : VulkanContext(
          application_name, {},
          [&accepts_family](VkInstance, VkPhysicalDevice, std::uint32_t, const VkQueueFamilyProperties& family) {
            return accepts_family(family);
          },
          requirement) {}

VulkanContext::VulkanContext(const char* application_name, const std::vector<const char*>& instance_extensions,
                             const DeviceQueueFamilyFilter& accepts_family, const std::string& requirement) {
  ensure_runtime_dir();
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = application_name;
  app.apiVersion = VK_API_VERSION_1_1;
  VkInstanceCreateInfo instance_info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  instance_info.pApplicationInfo = &app;
  instance_info.enabledExtensionCount = static_cast<std::uint32_t>(instance_extensions.size());
  instance_info.ppEnabledExtensionNames = instance_extensions.empty() ? nullptr : instance_extensions.data();
  const VkResult result = vkCreateInstance(&instance_info, nullptr, &instance_);
  if (result != VK_SUCCESS) {
    instance_ = VK_NULL_HANDLE;
    throw std::runtime_error("no Vulkan 1.1 instance (vkCreateInstance: " + vulkan_result_text(result) +
                             "; is a Vulkan driver installed? Debian: mesa-vulkan-drivers)");
  }
  std::uint32_t count = 0;
  vkEnumeratePhysicalDevices(instance_, &count, nullptr);
  std::vector<VkPhysicalDevice> devices(count);
  if (count) vkEnumeratePhysicalDevices(instance_, &count, devices.data());
  int best_rank = 99;
  for (VkPhysicalDevice candidate : devices) {
    VkPhysicalDeviceProperties properties;
    vkGetPhysicalDeviceProperties(candidate, &properties);
    if (properties.apiVersion < VK_API_VERSION_1_1) continue;
    std::uint32_t family_count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(candidate, &family_count, nullptr);
    std::vector<VkQueueFamilyProperties> families(family_count);
    vkGetPhysicalDeviceQueueFamilyProperties(candidate, &family_count, families.data());
    int family = -1;
    for (std::uint32_t f = 0; f < family_count; ++f)
      if (accepts_family(instance_, candidate, f, families[f])) {
        family = static_cast<int>(f);
        break;
      }
    if (family < 0) continue;
    const int rank = device_rank(properties.deviceType);
    if (rank >= best_rank) continue;
    best_rank = rank;
    physical_device_ = candidate;
    properties_ = properties;
    queue_family_ = static_cast<std::uint32_t>(family);
    description_ = "Vulkan " + std::to_string(VK_API_VERSION_MAJOR(properties.apiVersion)) + "." +
                   std::to_string(VK_API_VERSION_MINOR(properties.apiVersion)) + "." +
                   std::to_string(VK_API_VERSION_PATCH(properties.apiVersion)) + " on " + properties.deviceName;
  }
  if (!physical_device_) {
    vkDestroyInstance(instance_, nullptr);
    throw std::runtime_error("no Vulkan 1.1 device with " + requirement + " (" + std::to_string(count) +
                             " physical devices; lavapipe: Debian mesa-vulkan-drivers)");
  }
}

VulkanContext::~VulkanContext() {
  if (device_) vkDestroyDevice(device_, nullptr);
  if (instance_) vkDestroyInstance(instance_, nullptr);
}

void VulkanContext::create_device(const void* next, const std::vector<const char*>& extensions) {
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue_info.queueFamilyIndex = queue_family_;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;
  VkDeviceCreateInfo device_info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  device_info.pNext = next;
  device_info.queueCreateInfoCount = 1;
  device_info.pQueueCreateInfos = &queue_info;
  device_info.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
  device_info.ppEnabledExtensionNames = extensions.empty() ? nullptr : extensions.data();
  check_vulkan(vkCreateDevice(physical_device_, &device_info, nullptr, &device_), "vkCreateDevice");
  vkGetDeviceQueue(device_, queue_family_, 0, &queue_);
}

std::uint32_t VulkanContext::memory_type(std::uint32_t type_bits, VkMemoryPropertyFlags wanted) const {
  VkPhysicalDeviceMemoryProperties properties;
  vkGetPhysicalDeviceMemoryProperties(physical_device_, &properties);
  for (std::uint32_t i = 0; i < properties.memoryTypeCount; ++i)
    if ((type_bits & (1u << i)) && (properties.memoryTypes[i].propertyFlags & wanted) == wanted) return i;
  throw std::runtime_error("Vulkan: no memory type with properties " + std::to_string(wanted));
}

VkDeviceMemory VulkanContext::allocate_memory(const VkMemoryRequirements& requirements,
                                              VkMemoryPropertyFlags preferred, VkMemoryPropertyFlags required) const {
  VkMemoryAllocateInfo allocate{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  allocate.allocationSize = requirements.size;
  try {
    allocate.memoryTypeIndex = memory_type(requirements.memoryTypeBits, preferred);
  } catch (const std::runtime_error&) {
    allocate.memoryTypeIndex = memory_type(requirements.memoryTypeBits, required);
  }
  VkDeviceMemory memory = VK_NULL_HANDLE;
  check_vulkan(vkAllocateMemory(device_, &allocate, nullptr, &memory), "vkAllocateMemory");
  return memory;
}

VulkanBuffer VulkanContext::create_host_visible_buffer(VkDeviceSize size, VkBufferUsageFlags usage) const {
  VulkanBuffer b;
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  check_vulkan(vkCreateBuffer(device_, &info, nullptr, &b.buffer), "vkCreateBuffer");
  VkMemoryRequirements requirements;
  vkGetBufferMemoryRequirements(device_, b.buffer, &requirements);
  // Cached memory reads back faster; every implementation has visible + coherent.
  const VkMemoryPropertyFlags visible = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  b.memory = allocate_memory(requirements, visible | VK_MEMORY_PROPERTY_HOST_CACHED_BIT, visible);
  check_vulkan(vkBindBufferMemory(device_, b.buffer, b.memory, 0), "vkBindBufferMemory");
  check_vulkan(vkMapMemory(device_, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped), "vkMapMemory");
  b.size = size;
  return b;
}

void VulkanContext::destroy(VulkanBuffer& b) const {
  if (b.memory) {
    if (b.mapped) vkUnmapMemory(device_, b.memory);
    vkFreeMemory(device_, b.memory, nullptr);
  }
  if (b.buffer) vkDestroyBuffer(device_, b.buffer, nullptr);
  b = VulkanBuffer{};
}

VulkanCommands VulkanContext::create_commands() const {
  VulkanCommands commands;
  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool_info.queueFamilyIndex = queue_family_;
  check_vulkan(vkCreateCommandPool(device_, &pool_info, nullptr, &commands.pool), "vkCreateCommandPool");
  VkCommandBufferAllocateInfo command_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  command_info.commandPool = commands.pool;
  command_info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  command_info.commandBufferCount = 1;
  check_vulkan(vkAllocateCommandBuffers(device_, &command_info, &commands.buffer), "vkAllocateCommandBuffers");
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  check_vulkan(vkCreateFence(device_, &fence_info, nullptr, &commands.fence), "vkCreateFence");
  return commands;
}

void VulkanContext::destroy(VulkanCommands& commands) const {
  if (commands.fence) vkDestroyFence(device_, commands.fence, nullptr);
  if (commands.pool) vkDestroyCommandPool(device_, commands.pool, nullptr);  // frees the buffer
  commands = VulkanCommands{};
}

void VulkanContext::begin(const VulkanCommands& commands) const {
  check_vulkan(vkResetCommandBuffer(commands.buffer, 0), "vkResetCommandBuffer");
  VkCommandBufferBeginInfo begin_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin_info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  check_vulkan(vkBeginCommandBuffer(commands.buffer, &begin_info), "vkBeginCommandBuffer");
}

void VulkanContext::submit_and_wait(const VulkanCommands& commands, VkSemaphore wait, VkPipelineStageFlags wait_stage,
                                    VkSemaphore signal) const {
  check_vulkan(vkEndCommandBuffer(commands.buffer), "vkEndCommandBuffer");
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &commands.buffer;
  if (wait) {
    submit.waitSemaphoreCount = 1;
    submit.pWaitSemaphores = &wait;
    submit.pWaitDstStageMask = &wait_stage;
  }
  if (signal) {
    submit.signalSemaphoreCount = 1;
    submit.pSignalSemaphores = &signal;
  }
  check_vulkan(vkResetFences(device_, 1, &commands.fence), "vkResetFences");
  check_vulkan(vkQueueSubmit(queue_, 1, &submit, commands.fence), "vkQueueSubmit");
  check_vulkan(vkWaitForFences(device_, 1, &commands.fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
}

}  // namespace shclip::gpu
