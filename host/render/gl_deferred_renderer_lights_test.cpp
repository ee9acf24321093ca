// GlDeferredRenderer::update_lights (the interactive demo's light edits, host/demo): the lighting
// pass reads the lights from a buffer uploaded at construction, so an edited radiance shows on
// surfaces only after update_lights; the image is linear in the radiance, so doubling every
// light's radiance doubles every pixel (emitter pixels too: the G-buffer pass reads the scene at
// every frame). Without an OpenGL context the test FAILS with the EGL error (CI has llvmpipe).
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "gl_deferred_renderer.h"
#include "render_test_support.h"
#include "shclip/errors.h"

namespace shclip::host {
namespace {

TEST(GlDeferredRendererLights, UpdateLightsUploadsTheEditedRadiance) {
  Scene scene = load_test_scene("room_spheres.gltf");
  std::string error;
  const std::unique_ptr<GlDeferredRenderer> renderer = make_test_renderer<GlDeferredRenderer>(scene, error);
  ASSERT_NE(renderer, nullptr) << "no OpenGL deferred renderer: " << error;
  const RgbImage before = renderer->render(ShadingMethod::ltc, 1).radiance;
  for (PolygonLight& light : scene.lights) light.radiance *= 2.0;
  const RgbImage not_uploaded = renderer->render(ShadingMethod::ltc, 1).radiance;
  renderer->update_lights();
  const RgbImage after = renderer->render(ShadingMethod::ltc, 1).radiance;
  // Before the upload the surfaces keep the old lighting (only emitter pixels double) ...
  EXPECT_GT(largest_deviation_from_double(before, not_uploaded), 0.4);
  // ... after it every value is twice the old one (up to float rounding of the sums).
  EXPECT_LT(largest_deviation_from_double(before, after), 1e-5);
  scene.lights.pop_back();
  EXPECT_THROW(renderer->update_lights(), InvalidInput);
}

}  // namespace
}  // namespace shclip::host
