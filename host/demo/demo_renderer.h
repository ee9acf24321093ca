// The demo's renderer, either backend of host/render behind one interface: the OpenGL deferred
// renderer (gl_deferred_renderer.h, headless EGL) or the Vulkan one (vulkan_deferred_renderer.h),
// both offscreen, both returning the linear image of a frame with their GPU timer figures.
#pragma once

#include <memory>
#include <string>

#include "demo_options.h"
#include "gl_deferred_renderer.h"
#include "scene.h"
#include "shading_method.h"

namespace shclip::host {

class DemoRenderer {
 public:
  virtual ~DemoRenderer() = default;
  // One frame (the renderer's render(method, order, 1)).
  virtual GlRenderResult render(ShadingMethod method, int order) = 0;
  virtual void set_monte_carlo_first_frame(int first_frame) = 0;
  // The scene's light radiance changed: take the new values from the next frame.
  virtual void update_lights() = 0;
  virtual const std::string& device_description() const = 0;
  // Where the GPU times come from, for the summary: "GL timer queries" or "Vulkan timestamp queries".
  virtual const char* timer_source() const = 0;
};

// A renderer of `scene` (kept by reference, read at every frame) at width x height; throws the
// renderer's errors (no context, no device, ...).
std::unique_ptr<DemoRenderer> make_demo_renderer(DemoBackend backend, const Scene& scene, int width, int height);

}  // namespace shclip::host
