// Portals in a medium (Belcour et al. 2018, Sec. 5.1, Eq. 16) on the OpenGL deferred renderer's sh
// methods against the CPU reference (host/reference/medium_scattering.h: the phase lobe times the
// environment integrated over the portal by quadrature at each march node), on the combined scene
// assets/scenes/portal_fog_room.gltf (a quad light and a skylight portal onto
// assets/environments/sky.exr over a floor in fog, a sphere that could shadow the floor), drawn
// unshadowed, as the reference is (its shadows: gl_deferred_renderer_portal_shadow_test.cpp).
// Without an OpenGL context every test FAILS with the EGL error.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "gl_deferred_renderer.h"
#include "reference_renderer.h"
#include "render_plan.h"
#include "render_test_support.h"

namespace shclip::host {
namespace {

constexpr int kWidth = 48, kHeight = 27;
// Small orders keep llvmpipe's compiles short: BRDF and phase lobe at order 4, the environment at
// order 3 (the portal projected to order 6 in both passes).
constexpr int kOrder = 4, kEnvironmentOrder = 3;

// The relative RMSE of `image` against `reference` over the pixels of `kind` in both the reference
// and the GPU G-buffer (and the count of those pixels).
double relative_rmse(const RgbImage& image, const RgbImage& reference, const ReferenceRender& kinds,
                     const GpuGBuffer& gpu, PixelKind kind, int* pixels = nullptr) {
  double squared = 0, reference_squared = 0;
  int count = 0;
  for (std::size_t pixel = 0; pixel < kinds.pixel_kind.size(); ++pixel) {
    if (kinds.pixel_kind[pixel] != kind || static_cast<int>(gpu.kind[pixel]) != static_cast<int>(kind)) continue;
    ++count;
    for (std::size_t c = 0; c < 3; ++c) {
      const double difference = image.values[pixel * 3 + c] - reference.values[pixel * 3 + c];
      squared += difference * difference;
      reference_squared += reference.values[pixel * 3 + c] * reference.values[pixel * 3 + c];
    }
  }
  if (pixels) *pixels = count;
  return std::sqrt(squared / reference_squared);
}

// The references use the order-3 projection of the map (ReferenceRenderOptions::environment_order),
// so that the comparison measures the renderer's own errors: the phase lobe's SH truncation at
// order 4 (HG g = 0.3: the moments g^l, 0.3^4 = 0.008 of the first), the BRDF table's truncation
// at order 4 on the floor, the midpoint march (64 steps) and float rounding. The same references
// without the portal show the portal's share: a renderer that dropped the portal's in-scattering
// or its attenuation would move towards them.
TEST(GlDeferredRendererPortalFog, ShMethodsMatchTheReferenceOfTheProjectedEnvironment) {
  const Scene scene = load_test_scene("portal_fog_room.gltf");
  const SceneFeatureSet features = derive_scene_features(scene);
  ASSERT_TRUE(features.has(SceneFeature::portals) && features.has(SceneFeature::medium) &&
              features.has(SceneFeature::shadows));
  GlDeferredRendererOptions options;
  options.environment_order = kEnvironmentOrder;
  options.shadows = false;
  GlDeferredRenderer renderer(scene, kWidth, kHeight, options);
  const GpuGBuffer gpu = renderer.render_gbuffer();

  ReferenceRenderOptions reference_options;
  reference_options.environment_order = kEnvironmentOrder;
  reference_options.medium.distance_panels = 16;
  const auto start = std::chrono::steady_clock::now();
  const ReferenceRender reference = render_reference(scene, kWidth, kHeight, reference_options);
  const double reference_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Scene without_portal = scene;
  without_portal.portals.clear();
  const ReferenceRender no_portal = render_reference(without_portal, kWidth, kHeight, reference_options);
  int surface = 0, background = 0;
  const double surface_share = relative_rmse(no_portal.radiance, reference.radiance, reference, gpu, PixelKind::surface, &surface);
  const double background_share =
      relative_rmse(no_portal.radiance, reference.radiance, reference, gpu, PixelKind::background, &background);
  std::printf("reference (%.1f s): %d surface and %d background pixels, max relative error estimate %.3g; the portal's "
              "share: %.4g on the surfaces, %.4g on the background\n",
              reference_seconds, surface, background, reference.max_relative_error_estimate, surface_share,
              background_share);
  EXPECT_GT(surface, 500);
  EXPECT_GT(background, 100);
  for (const ShadingMethod method : {ShadingMethod::sh_legendre, ShadingMethod::sh}) {
    const GlRenderResult render = renderer.render(method, kOrder, 1);
    const double surface_error = relative_rmse(render.radiance, reference.radiance, reference, gpu, PixelKind::surface);
    const double background_error =
        relative_rmse(render.radiance, reference.radiance, reference, gpu, PixelKind::background);
    std::printf("%s order %d, environment order %d, %d march steps (compile %.1f s): relative RMSE %.4g on the "
                "surfaces, %.4g on the background\n",
                shading_method_name(method), kOrder, kEnvironmentOrder, renderer.last_medium_march_steps(),
                render.compile_seconds, surface_error, background_error);
    // Measured (llvmpipe): sh-legendre (64 steps) 0.0244 and 0.00231, sh (40 steps, the CPU
    // driver's cap for its ZHF projection) 0.0244 and 0.00252; allowed 0.033 and 0.0038 (set at
    // 1.5x the 0.0219 measured when the quad light was integrated at order 6 = 4 + 3 - 1, the
    // portal product's order, instead of the order asked for). The surfaces' error is the BRDF
    // table's truncation at order 4 (as without the medium); the background's, in-
    // scattering only, the phase lobe's truncation and the march (0.0107 for sh at 16 steps). A
    // missing portal term moves the error to its share, over 20x the allowed error.
    EXPECT_LT(surface_error, 0.033);
    EXPECT_LT(background_error, 0.0038);
    EXPECT_GT(surface_share, 20.0 * 0.033);
    EXPECT_GT(background_share, 20.0 * 0.0038);
  }
}

}  // namespace
}  // namespace shclip::host
