#include "vulkan_demo_window.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "glfw_window_support.h"
#include "vulkan_context.h"

namespace shclip::host {
namespace {

using gpu::check_vulkan;
using gpu::image_barrier;

void check_imgui_vulkan_result(VkResult result) { check_vulkan(result, "a call of Dear ImGui's Vulkan backend"); }

const char* format_name(VkFormat format) {
  switch (format) {
    case VK_FORMAT_B8G8R8A8_UNORM: return "B8G8R8A8_UNORM";
    case VK_FORMAT_R8G8B8A8_UNORM: return "R8G8B8A8_UNORM";
    case VK_FORMAT_B8G8R8A8_SRGB: return "B8G8R8A8_SRGB";
    case VK_FORMAT_R8G8B8A8_SRGB: return "R8G8B8A8_SRGB";
    default: return "another format";
  }
}

const char* present_mode_name(VkPresentModeKHR mode) {
  switch (mode) {
    case VK_PRESENT_MODE_IMMEDIATE_KHR: return "immediate";
    case VK_PRESENT_MODE_MAILBOX_KHR: return "mailbox";
    case VK_PRESENT_MODE_FIFO_KHR: return "fifo";
    default: return "another present mode";
  }
}

bool device_has_extension(VkPhysicalDevice device, const char* name) {
  std::uint32_t count = 0;
  vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr);
  std::vector<VkExtensionProperties> extensions(count);
  if (count) vkEnumerateDeviceExtensionProperties(device, nullptr, &count, extensions.data());
  return std::any_of(extensions.begin(), extensions.end(),
                     [&](const VkExtensionProperties& extension) { return std::strcmp(extension.extensionName, name) == 0; });
}


}  // namespace

struct VulkanDemoWindow::Implementation {
  GLFWwindow* window = nullptr;
  std::unique_ptr<gpu::VulkanContext> context;
  VkDevice device = VK_NULL_HANDLE;
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  VkSurfaceFormatKHR surface_format{};
  bool blue_first = true;  // B8G8R8A8 (else R8G8B8A8)
  VkPresentModeKHR present_mode = VK_PRESENT_MODE_FIFO_KHR;
  VkRenderPass render_pass = VK_NULL_HANDLE;
  VkDescriptorPool descriptor_pool = VK_NULL_HANDLE;
  gpu::VulkanCommands commands;
  VkSemaphore image_acquired = VK_NULL_HANDLE;

  // The swapchain and what is made per image.
  VkSwapchainKHR swapchain = VK_NULL_HANDLE;
  VkExtent2D extent{};
  std::uint32_t minimum_image_count = 2;
  std::vector<VkImage> images;
  std::vector<VkImageView> views;
  std::vector<VkFramebuffer> framebuffers;
  std::vector<VkSemaphore> rendered;  // per image: the frame's submission is done, present may go
  std::uint32_t current_image = 0;
  bool image_pending = false;  // acquired and drawn, not yet presented

  gpu::VulkanBuffer upload, readback;
  int image_width = 0, image_height = 0;  // of the pixels in `upload`

  bool imgui_context = false, imgui_glfw = false, imgui_vulkan = false;
  std::string description;

  Implementation(const std::string& title, int width, int height) {
    initialise_glfw();
    try {
      create(title, width, height);
    } catch (...) {
      shut_down();
      throw;
    }
  }
  ~Implementation() { shut_down(); }

  void create(const std::string& title, int width, int height) {
    if (!glfwVulkanSupported())
      throw std::runtime_error("GLFW found no Vulkan loader (glfwVulkanSupported: " + last_glfw_error() +
                               "; Debian: libvulkan1 and mesa-vulkan-drivers)");
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window)
      throw std::runtime_error("cannot create a " + std::to_string(width) + " x " + std::to_string(height) +
                               " window for Vulkan (glfwCreateWindow: " + last_glfw_error() + ")");
    std::uint32_t extension_count = 0;
    const char** required = glfwGetRequiredInstanceExtensions(&extension_count);
    if (!required)
      throw std::runtime_error("no Vulkan surface extensions for this window system (glfwGetRequiredInstanceExtensions "
                               "returned none: " + last_glfw_error() +
                               "; is a Vulkan driver installed? Debian: mesa-vulkan-drivers)");
    const std::vector<const char*> instance_extensions(required, required + extension_count);
    context = std::make_unique<gpu::VulkanContext>(
        "shclip-demo", instance_extensions,
        [](VkInstance instance, VkPhysicalDevice physical_device, std::uint32_t family_index,
           const VkQueueFamilyProperties& family) {
          return (family.queueFlags & VK_QUEUE_GRAPHICS_BIT) &&
                 glfwGetPhysicalDevicePresentationSupport(instance, physical_device, family_index) == GLFW_TRUE &&
                 device_has_extension(physical_device, VK_KHR_SWAPCHAIN_EXTENSION_NAME);
        },
        "a graphics queue that can present to this display (glfwGetPhysicalDevicePresentationSupport) and "
        "VK_KHR_swapchain");
    context->create_device(nullptr, {VK_KHR_SWAPCHAIN_EXTENSION_NAME});
    device = context->device();
    check_vulkan(glfwCreateWindowSurface(context->instance(), window, nullptr, &surface), "glfwCreateWindowSurface");
    VkBool32 supported = VK_FALSE;
    check_vulkan(vkGetPhysicalDeviceSurfaceSupportKHR(context->physical_device(), context->queue_family(), surface,
                                                      &supported),
                 "vkGetPhysicalDeviceSurfaceSupportKHR");
    if (!supported)
      throw std::runtime_error("Vulkan: the device's queue cannot present to the window's surface "
                               "(vkGetPhysicalDeviceSurfaceSupportKHR)");
    choose_surface_format();
    choose_present_mode();
    create_render_pass();
    commands = context->create_commands();
    VkSemaphoreCreateInfo semaphore_info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    check_vulkan(vkCreateSemaphore(device, &semaphore_info, nullptr, &image_acquired), "vkCreateSemaphore");
    create_swapchain();
    description = std::string("Vulkan swapchain ") + format_name(surface_format.format) + ", " +
                  present_mode_name(present_mode) + ", on " + context->physical_device_properties().deviceName;
    set_up_imgui();
  }

  void choose_surface_format() {
    std::uint32_t count = 0;
    check_vulkan(vkGetPhysicalDeviceSurfaceFormatsKHR(context->physical_device(), surface, &count, nullptr),
                 "vkGetPhysicalDeviceSurfaceFormatsKHR");
    std::vector<VkSurfaceFormatKHR> formats(count);
    if (count) vkGetPhysicalDeviceSurfaceFormatsKHR(context->physical_device(), surface, &count, formats.data());
    for (VkFormat wanted : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_B8G8R8A8_SRGB,
                            VK_FORMAT_R8G8B8A8_SRGB})
      for (const VkSurfaceFormatKHR& format : formats)
        if (format.format == wanted) {
          surface_format = format;
          blue_first = wanted == VK_FORMAT_B8G8R8A8_UNORM || wanted == VK_FORMAT_B8G8R8A8_SRGB;
          return;
        }
    throw std::runtime_error("Vulkan: the window's surface offers none of B8G8R8A8_UNORM, R8G8B8A8_UNORM, "
                             "B8G8R8A8_SRGB, R8G8B8A8_SRGB (vkGetPhysicalDeviceSurfaceFormatsKHR, " +
                             std::to_string(count) + " formats)");
  }

  void choose_present_mode() {
    // Not paced by the display (as the GL window's swap interval 0) where the surface allows it.
    std::uint32_t count = 0;
    check_vulkan(vkGetPhysicalDeviceSurfacePresentModesKHR(context->physical_device(), surface, &count, nullptr),
                 "vkGetPhysicalDeviceSurfacePresentModesKHR");
    std::vector<VkPresentModeKHR> modes(count);
    if (count) vkGetPhysicalDeviceSurfacePresentModesKHR(context->physical_device(), surface, &count, modes.data());
    for (VkPresentModeKHR wanted : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR})
      if (std::find(modes.begin(), modes.end(), wanted) != modes.end()) {
        present_mode = wanted;
        return;
      }
    present_mode = VK_PRESENT_MODE_FIFO_KHR;  // always supported
  }

  void create_render_pass() {
    // ImGui's pass: over the copied image (load), left for presentation.
    VkAttachmentDescription attachment{};
    attachment.format = surface_format.format;
    attachment.samples = VK_SAMPLE_COUNT_1_BIT;
    attachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    attachment.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    attachment.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    attachment.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    attachment.finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
    VkAttachmentReference reference{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &reference;
    VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    info.attachmentCount = 1;
    info.pAttachments = &attachment;
    info.subpassCount = 1;
    info.pSubpasses = &subpass;
    check_vulkan(vkCreateRenderPass(device, &info, nullptr, &render_pass), "vkCreateRenderPass");
  }

  void destroy_swapchain_images() {
    for (VkFramebuffer framebuffer : framebuffers) vkDestroyFramebuffer(device, framebuffer, nullptr);
    for (VkImageView view : views) vkDestroyImageView(device, view, nullptr);
    for (VkSemaphore semaphore : rendered) vkDestroySemaphore(device, semaphore, nullptr);
    framebuffers.clear();
    views.clear();
    rendered.clear();
    images.clear();
  }

  void create_swapchain() {
    VkSurfaceCapabilitiesKHR capabilities;
    check_vulkan(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(context->physical_device(), surface, &capabilities),
                 "vkGetPhysicalDeviceSurfaceCapabilitiesKHR");
    const VkImageUsageFlags usage =
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    if ((capabilities.supportedUsageFlags & usage) != usage)
      throw std::runtime_error("Vulkan: the window's swapchain images cannot be transfer destinations, sources and "
                               "colour attachments (vkGetPhysicalDeviceSurfaceCapabilitiesKHR: usage flags " +
                               std::to_string(capabilities.supportedUsageFlags) + ")");
    if (capabilities.currentExtent.width != 0xFFFFFFFFu) {
      extent = capabilities.currentExtent;
    } else {
      int width = 0, height = 0;
      glfwGetFramebufferSize(window, &width, &height);
      extent.width = std::clamp(static_cast<std::uint32_t>(width), capabilities.minImageExtent.width,
                                capabilities.maxImageExtent.width);
      extent.height = std::clamp(static_cast<std::uint32_t>(height), capabilities.minImageExtent.height,
                                 capabilities.maxImageExtent.height);
    }
    minimum_image_count = std::max(capabilities.minImageCount, 2u);
    if (capabilities.maxImageCount > 0) minimum_image_count = std::min(minimum_image_count, capabilities.maxImageCount);
    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface;
    info.minImageCount = minimum_image_count;
    info.imageFormat = surface_format.format;
    info.imageColorSpace = surface_format.colorSpace;
    info.imageExtent = extent;
    info.imageArrayLayers = 1;
    info.imageUsage = usage;
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = capabilities.currentTransform;
    info.compositeAlpha = (capabilities.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                              ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                              : VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR;
    info.presentMode = present_mode;
    info.clipped = VK_TRUE;
    const VkSwapchainKHR old_swapchain = swapchain;
    info.oldSwapchain = old_swapchain;
    check_vulkan(vkCreateSwapchainKHR(device, &info, nullptr, &swapchain), "vkCreateSwapchainKHR");
    if (old_swapchain) vkDestroySwapchainKHR(device, old_swapchain, nullptr);
    std::uint32_t count = 0;
    check_vulkan(vkGetSwapchainImagesKHR(device, swapchain, &count, nullptr), "vkGetSwapchainImagesKHR");
    images.resize(count);
    check_vulkan(vkGetSwapchainImagesKHR(device, swapchain, &count, images.data()), "vkGetSwapchainImagesKHR");
    for (VkImage image : images) {
      VkImageViewCreateInfo view_info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
      view_info.image = image;
      view_info.viewType = VK_IMAGE_VIEW_TYPE_2D;
      view_info.format = surface_format.format;
      view_info.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
      VkImageView view = VK_NULL_HANDLE;
      check_vulkan(vkCreateImageView(device, &view_info, nullptr, &view), "vkCreateImageView");
      views.push_back(view);
      VkFramebufferCreateInfo framebuffer_info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
      framebuffer_info.renderPass = render_pass;
      framebuffer_info.attachmentCount = 1;
      framebuffer_info.pAttachments = &view;
      framebuffer_info.width = extent.width;
      framebuffer_info.height = extent.height;
      framebuffer_info.layers = 1;
      VkFramebuffer framebuffer = VK_NULL_HANDLE;
      check_vulkan(vkCreateFramebuffer(device, &framebuffer_info, nullptr, &framebuffer), "vkCreateFramebuffer");
      framebuffers.push_back(framebuffer);
      VkSemaphoreCreateInfo semaphore_info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
      VkSemaphore semaphore = VK_NULL_HANDLE;
      check_vulkan(vkCreateSemaphore(device, &semaphore_info, nullptr, &semaphore), "vkCreateSemaphore");
      rendered.push_back(semaphore);
    }
    context->destroy(readback);
    readback = context->create_host_visible_buffer(VkDeviceSize{extent.width} * extent.height * 4,
                                                   VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  }

  void recreate_swapchain() {
    vkDeviceWaitIdle(device);
    destroy_swapchain_images();
    create_swapchain();
    if (imgui_vulkan) ImGui_ImplVulkan_SetMinImageCount(minimum_image_count);
    image_pending = false;
  }

  void set_up_imgui() {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    imgui_context = true;
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the working directory
    ImGui::StyleColorsDark();
    imgui_glfw = ImGui_ImplGlfw_InitForVulkan(window, true);
    if (!imgui_glfw) throw std::runtime_error("cannot set up Dear ImGui's GLFW backend (ImGui_ImplGlfw_InitForVulkan)");
    // The backend's font texture: one combined image sampler.
    VkDescriptorPoolSize pool_size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};
    VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pool_info.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    pool_info.maxSets = 1;
    pool_info.poolSizeCount = 1;
    pool_info.pPoolSizes = &pool_size;
    check_vulkan(vkCreateDescriptorPool(device, &pool_info, nullptr, &descriptor_pool), "vkCreateDescriptorPool");
    ImGui_ImplVulkan_InitInfo info{};
    info.Instance = context->instance();
    info.PhysicalDevice = context->physical_device();
    info.Device = device;
    info.QueueFamily = context->queue_family();
    info.Queue = context->queue();
    info.DescriptorPool = descriptor_pool;
    info.Subpass = 0;
    info.MinImageCount = minimum_image_count;
    info.ImageCount = static_cast<std::uint32_t>(images.size());
    info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    info.CheckVkResultFn = check_imgui_vulkan_result;
    imgui_vulkan = ImGui_ImplVulkan_Init(&info, render_pass);
    if (!imgui_vulkan) throw std::runtime_error("cannot set up Dear ImGui's Vulkan backend (ImGui_ImplVulkan_Init)");
    context->begin(commands);
    if (!ImGui_ImplVulkan_CreateFontsTexture(commands.buffer))
      throw std::runtime_error("Dear ImGui's Vulkan backend cannot make its font texture (ImGui_ImplVulkan_CreateFontsTexture)");
    context->submit_and_wait(commands);
    ImGui_ImplVulkan_DestroyFontUploadObjects();
  }

  void shut_down() {
    if (device) vkDeviceWaitIdle(device);
    if (imgui_vulkan) ImGui_ImplVulkan_Shutdown();
    if (imgui_glfw) ImGui_ImplGlfw_Shutdown();
    if (imgui_context) ImGui::DestroyContext();
    imgui_context = imgui_glfw = imgui_vulkan = false;
    if (device) {
      destroy_swapchain_images();
      if (swapchain) vkDestroySwapchainKHR(device, swapchain, nullptr);
      context->destroy(upload);
      context->destroy(readback);
      context->destroy(commands);
      if (image_acquired) vkDestroySemaphore(device, image_acquired, nullptr);
      if (descriptor_pool) vkDestroyDescriptorPool(device, descriptor_pool, nullptr);
      if (render_pass) vkDestroyRenderPass(device, render_pass, nullptr);
      swapchain = VK_NULL_HANDLE;
      image_acquired = VK_NULL_HANDLE;
      descriptor_pool = VK_NULL_HANDLE;
      render_pass = VK_NULL_HANDLE;
    }
    if (surface) vkDestroySurfaceKHR(context->instance(), surface, nullptr);
    surface = VK_NULL_HANDLE;
    context.reset();
    device = VK_NULL_HANDLE;
    if (window) glfwDestroyWindow(window);
    window = nullptr;
    glfwTerminate();
  }

  void show_image(const std::vector<std::uint8_t>& rgb, int width, int height) {
    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    if (rgb.size() != pixels * 3) throw std::invalid_argument("show_image: the pixels are not width x height RGB8");
    if (upload.size < pixels * 4) {
      context->destroy(upload);
      upload = context->create_host_visible_buffer(pixels * 4, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    }
    auto* out = static_cast<std::uint8_t*>(upload.mapped);
    for (std::size_t i = 0; i < pixels; ++i) {
      out[4 * i + 0] = rgb[3 * i + (blue_first ? 2 : 0)];
      out[4 * i + 1] = rgb[3 * i + 1];
      out[4 * i + 2] = rgb[3 * i + (blue_first ? 0 : 2)];
      out[4 * i + 3] = 255;
    }
    image_width = width;
    image_height = height;
  }

  void acquire() {
    for (;;) {
      const VkResult result =
          vkAcquireNextImageKHR(device, swapchain, UINT64_MAX, image_acquired, VK_NULL_HANDLE, &current_image);
      if (result == VK_ERROR_OUT_OF_DATE_KHR) {
        recreate_swapchain();
        continue;
      }
      if (result != VK_SUBOPTIMAL_KHR) check_vulkan(result, "vkAcquireNextImageKHR");
      return;  // VK_SUBOPTIMAL_KHR: usable; present() recreates the swapchain afterwards
    }
  }

  void render_imgui() {
    ImGui::Render();
    acquire();
    const VkImage image = images[current_image];
    const VkCommandBuffer buffer = commands.buffer;
    context->begin(commands);
    image_barrier(buffer, image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0,
                  VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
    const VkClearColorValue black{{0.0f, 0.0f, 0.0f, 1.0f}};
    const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    const std::uint32_t copy_width = std::min(static_cast<std::uint32_t>(image_width), extent.width);
    const std::uint32_t copy_height = std::min(static_cast<std::uint32_t>(image_height), extent.height);
    if (copy_width < extent.width || copy_height < extent.height) {
      vkCmdClearColorImage(buffer, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &black, 1, &range);
      image_barrier(buffer, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                    VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                    VK_PIPELINE_STAGE_TRANSFER_BIT);
    }
    if (copy_width > 0 && copy_height > 0) {
      VkBufferImageCopy region{};
      region.bufferRowLength = static_cast<std::uint32_t>(image_width);
      region.bufferImageHeight = static_cast<std::uint32_t>(image_height);
      region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
      region.imageExtent = {copy_width, copy_height, 1};
      vkCmdCopyBufferToImage(buffer, upload.buffer, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    }
    image_barrier(buffer, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                  VK_ACCESS_TRANSFER_WRITE_BIT,
                  VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
                  VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT);
    VkRenderPassBeginInfo pass{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    pass.renderPass = render_pass;
    pass.framebuffer = framebuffers[current_image];
    pass.renderArea.extent = extent;
    vkCmdBeginRenderPass(buffer, &pass, VK_SUBPASS_CONTENTS_INLINE);
    ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), buffer);
    vkCmdEndRenderPass(buffer);
    context->submit_and_wait(commands, image_acquired, VK_PIPELINE_STAGE_TRANSFER_BIT, rendered[current_image]);
    image_pending = true;
  }

  std::vector<std::uint8_t> read_back() {
    if (!image_pending) throw std::logic_error("read_back_buffer before render_imgui");
    const VkImage image = images[current_image];
    context->begin(commands);
    image_barrier(commands.buffer, image, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                  VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT,
                  VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent.width, extent.height, 1};
    vkCmdCopyImageToBuffer(commands.buffer, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.buffer, 1, &region);
    image_barrier(commands.buffer, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                  VK_ACCESS_TRANSFER_READ_BIT, 0, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
    context->submit_and_wait(commands);
    const std::size_t pixels = std::size_t{extent.width} * extent.height;
    const auto* in = static_cast<const std::uint8_t*>(readback.mapped);
    std::vector<std::uint8_t> rgb(pixels * 3);
    for (std::size_t i = 0; i < pixels; ++i) {
      rgb[3 * i + 0] = in[4 * i + (blue_first ? 2 : 0)];
      rgb[3 * i + 1] = in[4 * i + 1];
      rgb[3 * i + 2] = in[4 * i + (blue_first ? 0 : 2)];
    }
    return rgb;
  }

  void present() {
    if (!image_pending) return;
    image_pending = false;
    VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    info.waitSemaphoreCount = 1;
    info.pWaitSemaphores = &rendered[current_image];
    info.swapchainCount = 1;
    info.pSwapchains = &swapchain;
    info.pImageIndices = &current_image;
    const VkResult result = vkQueuePresentKHR(context->queue(), &info);
    if (result == VK_ERROR_OUT_OF_DATE_KHR || result == VK_SUBOPTIMAL_KHR) {
      recreate_swapchain();
      return;
    }
    check_vulkan(result, "vkQueuePresentKHR");
  }
};

VulkanDemoWindow::VulkanDemoWindow(const std::string& title, int width, int height)
    : implementation_(std::make_unique<Implementation>(title, width, height)) {}

VulkanDemoWindow::~VulkanDemoWindow() = default;

void VulkanDemoWindow::begin_frame(const ScriptedMouse* mouse) {
  glfwPollEvents();
  ImGui_ImplVulkan_NewFrame();
  ImGui_ImplGlfw_NewFrame();  // reads the real mouse into ImGui's IO ...
  override_imgui_mouse(mouse);  // ... which a script overrides before ImGui::NewFrame uses it
  ImGui::NewFrame();
}

void VulkanDemoWindow::show_image(const std::vector<std::uint8_t>& rgb, int width, int height) {
  implementation_->show_image(rgb, width, height);
}

void VulkanDemoWindow::render_imgui() { implementation_->render_imgui(); }

void VulkanDemoWindow::present() { implementation_->present(); }

bool VulkanDemoWindow::should_close() const { return glfwWindowShouldClose(implementation_->window); }

void VulkanDemoWindow::request_close() { glfwSetWindowShouldClose(implementation_->window, GLFW_TRUE); }

std::vector<std::uint8_t> VulkanDemoWindow::read_back_buffer() { return implementation_->read_back(); }

int VulkanDemoWindow::framebuffer_width() const { return static_cast<int>(implementation_->extent.width); }

int VulkanDemoWindow::framebuffer_height() const { return static_cast<int>(implementation_->extent.height); }

const std::string& VulkanDemoWindow::description() const { return implementation_->description; }

}  // namespace shclip::host
