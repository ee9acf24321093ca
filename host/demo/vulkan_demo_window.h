// The demo's Vulkan window (`shclip-demo --backend vulkan`): GLFW (3.3, GLFW_CLIENT_API =
// GLFW_NO_API) with a Vulkan surface (glfwCreateWindowSurface, the instance extensions of
// glfwGetRequiredInstanceExtensions) and a swapchain, and Dear ImGui (1.86, Debian's libimgui-dev:
// its GLFW backend initialised for Vulkan and its Vulkan backend) drawing the panel.
//
// Each frame (render_imgui): the swapchain image is acquired; a host-visible staging buffer holds
// the frame's tone-mapped pixels (show_image: RGB8 expanded to the surface's 4-byte order), which
// vkCmdCopyBufferToImage copies into the image (layouts UNDEFINED -> TRANSFER_DST_OPTIMAL ->
// COLOR_ATTACHMENT_OPTIMAL); a render pass (load, store; final layout PRESENT_SRC_KHR) draws
// ImGui's frame over it; the submission waits for the acquisition and signals the image's
// semaphore, which vkQueuePresentKHR waits for (present). The copy is a raw copy of bytes, so the
// surface format is chosen UNORM (B8G8R8A8_UNORM, else R8G8B8A8_UNORM; an *_SRGB format only when
// neither exists): the pixels are already sRGB-encoded by the CPU tone map (host/image/
// tone_mapping.h, the GL window's and shclip-render's PNGs), and ImGui's colours are written
// without a second encoding, as in the GL window's default framebuffer.
//
// VK_ERROR_OUT_OF_DATE_KHR (acquire or present) and VK_SUBOPTIMAL_KHR (present) recreate the
// swapchain at the window's current framebuffer size; the window is not resizable (the renderer
// draws at the window's size, as in the GL window), and an image smaller or larger than the
// swapchain is copied into its top-left corner over black.
//
// The device is the first Vulkan 1.1 device (discrete before integrated before CPU) with a
// graphics queue family that can present to the display (glfwGetPhysicalDevicePresentationSupport)
// and VK_KHR_swapchain; it is a VulkanContext of its own (host/gpu_compute/vulkan_context.h),
// separate from the renderer's, so the renderer's frame reaches the window through host memory.
#pragma once

#include <memory>
#include <string>

#include "presenting_window.h"

namespace shclip::host {

class VulkanDemoWindow final : public PresentingWindow {
 public:
  // A width x height window (not resizable) with its surface, swapchain and ImGui set up. Throws
  // std::runtime_error naming the failing call (no display, no Vulkan loader, no instance, no
  // device that can present to the display, no usable surface format, ...).
  VulkanDemoWindow(const std::string& title, int width, int height);
  ~VulkanDemoWindow() override;
  VulkanDemoWindow(const VulkanDemoWindow&) = delete;
  VulkanDemoWindow& operator=(const VulkanDemoWindow&) = delete;

  void begin_frame(const ScriptedMouse* mouse = nullptr) override;
  void show_image(const std::vector<std::uint8_t>& rgb, int width, int height) override;
  // Acquires a swapchain image, copies the image into it, draws ImGui over it and submits (waiting
  // for the submission's fence).
  void render_imgui() override;
  void present() override;
  bool should_close() const override;
  void request_close() override;
  // The acquired swapchain image after render_imgui, copied back (vkCmdCopyImageToBuffer): the
  // very pixels present() shows, RGB8.
  std::vector<std::uint8_t> read_back_buffer() override;
  int framebuffer_width() const override;
  int framebuffer_height() const override;
  // "Vulkan swapchain <format>, <present mode>, on <device>".
  const std::string& description() const override;

 private:
  struct Implementation;
  std::unique_ptr<Implementation> implementation_;
};

}  // namespace shclip::host
