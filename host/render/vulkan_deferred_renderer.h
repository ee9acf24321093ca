// The Vulkan deferred renderer of shclip-render (`--backend vulkan`): the OpenGL renderer's two
// passes (gl_deferred_renderer.h) with the same shaders, offscreen on any Vulkan 1.1 device
// (lavapipe on a machine without a GPU):
//   1. a G-buffer render pass: shaders/gbuffer.vert + gbuffer.frag into four RGBA32F targets and a
//      D32 depth buffer, back faces of single-sided materials and one-sided lights culled;
//   2. a lighting render pass: shaders/full_screen_triangle.vert + lighting.frag (one pipeline per
//      (method, order) variant) into an RGBA32F target (two for mc's progressive running mean),
//      copied to a host-visible buffer and read back as an RgbImage, row 0 at the top.
// The shaders are compiled to SPIR-V at build time by glslangValidator with SHCLIP_RENDER_VULKAN
// defined (their resource declarations become push constants and one descriptor set) and
// embedded; each variant's pipeline is created on first use and cached.
//
// Matching OpenGL: the camera's OpenGL matrices unchanged, with VK_EXT_depth_clip_control's
// [-1, 1] depth range where the device has it (else the projection's z row is remapped to
// [0, 1] on the host; x, y and w are the OpenGL ones either way), and the same viewport
// transform, so every vertex lands on OpenGL's framebuffer coordinates and memory row r is
// OpenGL's row r (the bottom first): gl_FragCoord is OpenGL's in both passes (mc seeds with it),
// front faces are VK_FRONT_FACE_CLOCKWISE (Vulkan reads the same coordinates as y-down), and the
// readback flips the rows as OpenGL's does.
//
// Times: vkCmdWriteTimestamp at the frame's start, after the G-buffer pass and after the lighting
// pass (GlFrameTimes::frame_milliseconds and lighting_milliseconds), and the CPU clock from
// recording to the fence (wall_milliseconds).
#pragma once

#include <memory>
#include <string>

#include "gl_deferred_renderer.h"  // GlDeferredRendererOptions, GlRenderResult, GpuGBuffer (backend-neutral)
#include "rgb_image.h"
#include "scene.h"
#include "shading_method.h"

namespace shclip::host {

class VulkanDeferredRenderer {
 public:
  // A renderer of the scene at width x height on the first Vulkan 1.1 device with a graphics queue
  // (discrete before integrated before CPU). Throws std::runtime_error naming the failing Vulkan
  // call when there is no instance or device (no fallback), InvalidInput for a bad size, a light
  // that cannot be triangulated or a BRDF table whose grid differs from the one the SPIR-V was
  // compiled for, and the table loaders' errors for a missing table file.
  VulkanDeferredRenderer(const Scene& scene, int width, int height, const GlDeferredRendererOptions& options = {});
  ~VulkanDeferredRenderer();
  VulkanDeferredRenderer(const VulkanDeferredRenderer&) = delete;
  VulkanDeferredRenderer& operator=(const VulkanDeferredRenderer&) = delete;

  // "Vulkan <api version> on <device name>", e.g. "Vulkan 1.3.230 on llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& device_description() const;

  // As GlDeferredRenderer::render: `frames` frames (>= 1), the image of the last one (for mc the
  // mean of the `frames` progressive frames, the running mean ping-ponging between two targets);
  // the order is used by sh and sh-legendre (kMinimumShOrder..kMaximumShOrder, else
  // InvalidInput). A new variant's compile_seconds covers the pipeline creation and one untimed
  // frame.
  GlRenderResult render(ShadingMethod method, int order, int frames = 1);

  // mc, as GlDeferredRenderer's: iterations per pixel, per light, per frame (>= 1, default 1), and
  // the random numbers' frame index of a render's first frame (>= 0, default 0).
  void set_monte_carlo_samples_per_frame(int samples);
  int monte_carlo_samples_per_frame() const;
  void set_monte_carlo_first_frame(int first_frame);

  // Runs the G-buffer pass alone and reads it back.
  GpuGBuffer render_gbuffer();

 private:
  struct Implementation;
  std::unique_ptr<Implementation> implementation_;
};

}  // namespace shclip::host
