// Portals (portal-masked environment light, issue 7) on the OpenGL deferred renderer's sh methods
// against the CPU reference (host/reference/portal_integral.h: the map itself by quadrature):
// assets/scenes/portal_window.gltf, the floor lit by assets/environments/sky.exr through a
// skylight. Without an OpenGL context every test FAILS with the EGL error.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <unistd.h>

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

// A scene with both portals and a band-limited emitter whose profile's order (3) exceeds the
// environments' (2): the lighting pass's product is then of order 3, and each environment's
// weights keep their own order-2 stride (SHCLIP_ENVIRONMENT_ORDER, shaders/portal_environment.glsl).
// Light adds up, so the image of the whole scene is the image with the portals alone plus the
// image with the emitter alone. Two portals onto two environments (the same map under two paths),
// so that weights read at the wrong stride come from the other environment (before the fix the
// whole scene's band 2 read the second environment's bands 0 and 1: relative RMS 0.428; after it
// 5.0e-8, llvmpipe).
TEST(GlDeferredRendererPortals, EmittersOfHigherOrderThanTheEnvironmentAddUp) {
  const Scene portal_scene = load_test_scene("portal_window.gltf");
  const Scene emitter_scene = load_test_scene("emitter_panel.gltf");
  ASSERT_EQ(portal_scene.portals.size(), 1u);
  ASSERT_EQ(emitter_scene.lights.at(0).emission_profile.size(), 3u);
  const std::filesystem::path directory =
      std::filesystem::temp_directory_path() / ("shclip_portal_emitter_" + std::to_string(::getpid()));
  std::filesystem::create_directories(directory);
  const std::filesystem::path copy = directory / "sky_copy.exr";
  std::filesystem::copy_file(portal_scene.portals[0].environment_path, copy,
                             std::filesystem::copy_options::overwrite_existing);
  Scene portals = portal_scene;
  PolygonPortal second = portals.portals[0];
  second.name = "second_portal";
  for (glm::dvec3& v : second.vertices) v.x += 1.5;
  second.environment_path = copy.string();
  portals.portals.push_back(second);
  Scene emitter = portals;
  emitter.portals.clear();
  emitter.lights = emitter_scene.lights;
  Scene both = portals;
  both.lights = emitter_scene.lights;

  GlDeferredRendererOptions options;
  options.environment_order = 2;
  constexpr int kOrder = 2;
  std::vector<RgbImage> images;
  GpuGBuffer gpu;
  for (const Scene* scene : {&both, &portals, &emitter}) {
    GlDeferredRenderer renderer(*scene, kWidth, kHeight, options);
    if (scene == &both) gpu = renderer.render_gbuffer();
    images.push_back(renderer.render(ShadingMethod::sh_legendre, kOrder, 1).radiance);
  }
  std::filesystem::remove_all(directory);
  double squared = 0, sum_squared = 0, portal_squared = 0, emitter_squared = 0;
  int pixels = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      if (gpu.kind[static_cast<std::size_t>(y) * kWidth + x] != GpuPixelKind::surface) continue;
      ++pixels;
      for (int c = 0; c < 3; ++c) {
        const double sum = images[1].at(x, y, c) + images[2].at(x, y, c);
        squared += (images[0].at(x, y, c) - sum) * (images[0].at(x, y, c) - sum);
        sum_squared += sum * sum;
        portal_squared += images[1].at(x, y, c) * images[1].at(x, y, c);
        emitter_squared += images[2].at(x, y, c) * images[2].at(x, y, c);
      }
    }
  const double deviation = std::sqrt(squared / sum_squared);
  std::printf("%d surface pixels: the whole scene against portals + emitter, relative RMS %.3g (the portals' share "
              "of the energy %.3g, the emitter's %.3g)\n",
              pixels, deviation, portal_squared / sum_squared, emitter_squared / sum_squared);
  EXPECT_GT(pixels, 1000);
  EXPECT_GT(portal_squared / sum_squared, 0.05);
  EXPECT_GT(emitter_squared / sum_squared, 0.05);
  // Float rounding of three renders.
  EXPECT_LT(deviation, 1e-5);
}

TEST(GlDeferredRendererPortals, OtherMethodsRejectPortalsAsNotImplementedYet) {
  const Scene scene = load_test_scene("portal_window.gltf");
  std::string error;
  const std::unique_ptr<GlDeferredRenderer> renderer = make_test_renderer<GlDeferredRenderer>(scene, error);
  ASSERT_NE(renderer, nullptr) << error;
  // (mc draws portals: gl_deferred_renderer_portal_shadow_test.cpp.)
  for (const ShadingMethod method : {ShadingMethod::ltc, ShadingMethod::arvo}) {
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
