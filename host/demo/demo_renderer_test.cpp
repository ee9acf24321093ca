// DemoRenderer (demo_renderer.h), both backends: the frame is the backend renderer's own
// (render(method, order, 1)), and update_lights makes an edited radiance show from the next frame
// (OpenGL: GlDeferredRenderer::update_lights; Vulkan: a new VulkanDeferredRenderer of the edited
// scene). The image is linear in the radiance, so doubling every light's radiance doubles every
// pixel. Without an OpenGL context or a Vulkan device the test FAILS with the error (CI has
// llvmpipe and lavapipe).
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "demo_renderer.h"
#include "render_test_support.h"
#include "vulkan_deferred_renderer.h"

namespace shclip::host {
namespace {

void expect_light_edits_take_effect(DemoBackend backend, const std::string& timer_source) {
  Scene scene = load_test_scene("room_spheres.gltf");
  std::unique_ptr<DemoRenderer> renderer;
  try {
    renderer = make_demo_renderer(backend, scene, kTestWidth, kTestHeight);
  } catch (const std::exception& error) {
    FAIL() << "no renderer: " << error.what();
  }
  EXPECT_EQ(renderer->timer_source(), timer_source);
  const GlRenderResult before = renderer->render(ShadingMethod::ltc, 1);
  ASSERT_EQ(before.frames.size(), 1u);
  EXPECT_GT(before.frames[0].frame_milliseconds, 0.0);
  for (PolygonLight& light : scene.lights) light.radiance *= 2.0;
  renderer->update_lights();
  const RgbImage after = renderer->render(ShadingMethod::ltc, 1).radiance;
  EXPECT_LT(largest_deviation_from_double(before.radiance, after), 1e-5);
}

TEST(DemoRenderer, OpenGlFrameAndLightEdits) {
  expect_light_edits_take_effect(DemoBackend::gl, "GL timer queries");
}

TEST(DemoRenderer, VulkanFrameAndLightEdits) {
  expect_light_edits_take_effect(DemoBackend::vulkan, "Vulkan timestamp queries");
}

TEST(DemoRenderer, VulkanFrameIsTheVulkanRenderersImage) {
  const Scene scene = load_test_scene("room_spheres.gltf");
  const RgbImage shown = make_demo_renderer(DemoBackend::vulkan, scene, kTestWidth, kTestHeight)->render(ShadingMethod::ltc, 1).radiance;
  const RgbImage direct = VulkanDeferredRenderer(scene, kTestWidth, kTestHeight).render(ShadingMethod::ltc, 1).radiance;
  EXPECT_EQ(shown.values, direct.values);
}

}  // namespace
}  // namespace shclip::host
