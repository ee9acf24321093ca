// Portals (portal-masked environment light, issue 7) on the OpenGL deferred renderer's sh methods
// against the CPU reference (host/reference/portal_integral.h: the map itself by quadrature):
// assets/scenes/portal_window.gltf, the floor lit by assets/environments/sky.exr through a
// skylight. Without an OpenGL context every test FAILS with the EGL error.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "gl_deferred_renderer.h"
#include "reference_renderer.h"
#include "render_plan.h"
#include "render_test_support.h"

namespace shclip::host {
namespace {

constexpr int kWidth = kTestWidth, kHeight = kTestHeight;

// The relative RMSE of `image` against `reference` over the pixels both call surfaces (and the
// count of those pixels).
double relative_rmse(const RgbImage& image, const RgbImage& reference, const ReferenceRender& kinds,
                     const GpuGBuffer& gpu, int* pixels = nullptr) {
  double squared = 0, reference_squared = 0;
  int count = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const std::size_t pixel = static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x);
      if (kinds.pixel_kind[pixel] != PixelKind::surface || gpu.kind[pixel] != GpuPixelKind::surface) continue;
      ++count;
      for (int c = 0; c < 3; ++c) {
        const double difference = image.at(x, y, c) - reference.at(x, y, c);
        squared += difference * difference;
        reference_squared += reference.at(x, y, c) * reference.at(x, y, c);
      }
    }
  if (pixels) *pixels = count;
  return std::sqrt(squared / reference_squared);
}

// Against the reference of the map itself, the error of sh and sh-legendre at BRDF order 6 and
// environment order 5 (the polygon projected to order 10) is the map's SH truncation (the
// reference of the order-5 projection against that of the map) plus the BRDF table's truncation
// and float rounding (the renders against the reference of the order-5 projection). A wrong
// rotation of the environment or a missing one moves or removes its directional part, which
// changes the image by what the constant (order-1) environment's reference differs from the map's.
TEST(GlDeferredRendererPortals, ShMatchesTheReferenceUpToTheTruncations) {
  const Scene scene = load_test_scene("portal_window.gltf");
  ASSERT_TRUE(derive_scene_features(scene).has(SceneFeature::portals));
  std::string error;
  GpuGBuffer gpu;
  const std::unique_ptr<GlDeferredRenderer> renderer = make_test_renderer<GlDeferredRenderer>(scene, error, &gpu);
  ASSERT_NE(renderer, nullptr) << error;
  const ReferenceRender reference = render_reference(scene, kWidth, kHeight);
  ReferenceRenderOptions projected_options;
  projected_options.environment_order = kDefaultEnvironmentOrder;
  const ReferenceRender projected = render_reference(scene, kWidth, kHeight, projected_options);
  projected_options.environment_order = 1;
  const ReferenceRender constant = render_reference(scene, kWidth, kHeight, projected_options);
  int pixels = 0;
  const double truncation = relative_rmse(projected.radiance, reference.radiance, reference, gpu, &pixels);
  const double directional = relative_rmse(constant.radiance, reference.radiance, reference, gpu);
  std::printf("reference: %d surface pixels, max relative error estimate %.3g, %lld integrand evaluations; the "
              "order-%d environment's truncation %.4g, the constant environment's difference %.4g\n",
              pixels, reference.max_relative_error_estimate, reference.total_integrand_evaluations,
              kDefaultEnvironmentOrder, truncation, directional);
  EXPECT_GT(pixels, 1000);
  // Measured: 0.00446 (the sun's bands 5 and 6, sky_environment.h) and 0.63.
  EXPECT_LT(truncation, 0.006);
  EXPECT_GT(directional, 0.5);
  for (const ShadingMethod method : {ShadingMethod::sh_legendre, ShadingMethod::sh}) {
    const int order = 6;
    const GlRenderResult render = renderer->render(method, order, 1);
    const double against_map = relative_rmse(render.radiance, reference.radiance, reference, gpu);
    const double against_projection = relative_rmse(render.radiance, projected.radiance, reference, gpu);
    std::printf("%s order %d, environment order %d: relative RMSE %.4g against the map's reference, %.4g against the "
                "order-%d projection's\n",
                shading_method_name(method), order, kDefaultEnvironmentOrder, against_map, against_projection,
                kDefaultEnvironmentOrder);
    // Measured (llvmpipe, both methods): 0.00904 and 0.0104; allowed 1.3x. A rotation error or a
    // missing environment moves the error towards the constant environment's 0.63.
    EXPECT_LT(against_map, 0.0118);
    EXPECT_LT(against_projection, 0.0135);
    EXPECT_GT(directional, 30.0 * against_map);
  }
}

TEST(GlDeferredRendererPortals, OtherMethodsRejectPortalsAsNotImplementedYet) {
  const Scene scene = load_test_scene("portal_window.gltf");
  std::string error;
  const std::unique_ptr<GlDeferredRenderer> renderer = make_test_renderer<GlDeferredRenderer>(scene, error);
  ASSERT_NE(renderer, nullptr) << error;
  for (const ShadingMethod method : {ShadingMethod::ltc, ShadingMethod::arvo, ShadingMethod::mc}) {
    try {
      renderer->render(method, 2, 1);
      ADD_FAILURE() << shading_method_name(method) << " rendered a portal scene";
    } catch (const NotImplementedYet& rejection) {
      EXPECT_NE(std::string(rejection.what()).find("portals: not implemented yet"), std::string::npos)
          << rejection.what();
    }
  }
}

}  // namespace
}  // namespace shclip::host
