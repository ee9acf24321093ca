#include "demo_renderer.h"

#include "vulkan_deferred_renderer.h"

namespace shclip::host {
namespace {

class GlDemoRenderer final : public DemoRenderer {
 public:
  GlDemoRenderer(const Scene& scene, int width, int height) : renderer_(scene, width, height) {}
  GlRenderResult render(ShadingMethod method, int order) override { return renderer_.render(method, order, 1); }
  void set_monte_carlo_first_frame(int first_frame) override { renderer_.set_monte_carlo_first_frame(first_frame); }
  void update_lights() override { renderer_.update_lights(); }
  const std::string& device_description() const override { return renderer_.device_description(); }
  const char* timer_source() const override { return "GL timer queries"; }

 private:
  GlDeferredRenderer renderer_;
};

class VulkanDemoRenderer final : public DemoRenderer {
 public:
  VulkanDemoRenderer(const Scene& scene, int width, int height)
      : scene_(scene), width_(width), height_(height),
        renderer_(std::make_unique<VulkanDeferredRenderer>(scene, width, height)) {}
  GlRenderResult render(ShadingMethod method, int order) override { return renderer_->render(method, order, 1); }
  void set_monte_carlo_first_frame(int first_frame) override { renderer_->set_monte_carlo_first_frame(first_frame); }
  // The Vulkan renderer uploads the lights when it is made and has no update call: a new renderer
  // (its pipelines are compiled again on first use: seconds on lavapipe).
  void update_lights() override {
    renderer_.reset();
    renderer_ = std::make_unique<VulkanDeferredRenderer>(scene_, width_, height_);
  }
  const std::string& device_description() const override { return renderer_->device_description(); }
  const char* timer_source() const override { return "Vulkan timestamp queries"; }

 private:
  const Scene& scene_;
  int width_, height_;
  std::unique_ptr<VulkanDeferredRenderer> renderer_;
};

}  // namespace

std::unique_ptr<DemoRenderer> make_demo_renderer(DemoBackend backend, const Scene& scene, int width, int height) {
  if (backend == DemoBackend::vulkan) return std::make_unique<VulkanDemoRenderer>(scene, width, height);
  return std::make_unique<GlDemoRenderer>(scene, width, height);
}

}  // namespace shclip::host
