// Band-limited emitters on the OpenGL deferred renderer's sh methods against the CPU reference
// (host/reference integrates the profile by quadrature): assets/scenes/emitter_panel.gltf,
// diffuse_quad's light with a forward emission profile, seen from below the light's plane (so the
// light's front is in view). Without an OpenGL context every test FAILS with the EGL error.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <gtest/gtest.h>

#include "gl_deferred_renderer.h"
#include "reference_renderer.h"
#include "render_plan.h"
#include "render_test_support.h"

namespace shclip::host {
namespace {

constexpr int kWidth = kTestWidth, kHeight = kTestHeight;

// The emitter asset scene; `profile`, when given, replaces its light's profile (empty: uniform).
Scene emitter_scene(std::optional<std::vector<double>> profile = std::nullopt) {
  Scene scene = load_test_scene("emitter_panel.gltf");
  if (profile) scene.lights.at(0).emission_profile = *profile;
  return scene;
}

struct Comparison {
  double relative_rmse = 0, max_emitter_error = 0;
  int surface_pixels = 0, emitter_pixels = 0;
};

// The image against the reference on the pixels both call surfaces (relative RMSE) and emitters
// (largest absolute difference).
Comparison compare(const RgbImage& image, const GpuGBuffer& gpu, const ReferenceRender& reference) {
  Comparison result;
  double squared = 0, reference_squared = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const std::size_t pixel = static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x);
      const bool surface = reference.pixel_kind[pixel] == PixelKind::surface && gpu.kind[pixel] == GpuPixelKind::surface;
      const bool emitter = reference.pixel_kind[pixel] == PixelKind::emitter && gpu.kind[pixel] == GpuPixelKind::emitter;
      result.surface_pixels += surface;
      result.emitter_pixels += emitter;
      for (int c = 0; c < 3; ++c) {
        const double difference = image.at(x, y, c) - reference.radiance.at(x, y, c);
        if (surface) {
          squared += difference * difference;
          reference_squared += reference.radiance.at(x, y, c) * reference.radiance.at(x, y, c);
        }
        if (emitter) result.max_emitter_error = std::max(result.max_emitter_error, std::abs(difference));
      }
    }
  result.relative_rmse = std::sqrt(squared / reference_squared);
  return result;
}

// The sh-legendre error of the emitter scene is the error of the uniform scene's (the BRDF's SH
// truncation at the order), not more: the product with the emission is exact. And the profile
// changes the image by far more than that error.
TEST(GlDeferredRendererEmitters, ShMatchesTheReferenceAsWellAsForAUniformLight) {
  const Scene uniform = emitter_scene(std::vector<double>{}), emitter = emitter_scene();
  EXPECT_EQ(emitter.lights.at(0).emission_profile, (std::vector<double>{0.6, 0.9, 0.5}));
  EXPECT_TRUE(derive_scene_features(emitter).has(SceneFeature::emitters));
  std::string error;
  GpuGBuffer gpu;
  const std::unique_ptr<GlDeferredRenderer> emitter_renderer = make_test_renderer<GlDeferredRenderer>(emitter, error, &gpu);
  ASSERT_NE(emitter_renderer, nullptr) << error;
  const std::unique_ptr<GlDeferredRenderer> uniform_renderer = make_test_renderer<GlDeferredRenderer>(uniform, error);
  ASSERT_NE(uniform_renderer, nullptr) << error;
  const ReferenceRender emitter_reference = render_reference(emitter, kWidth, kHeight);
  const ReferenceRender uniform_reference = render_reference(uniform, kWidth, kHeight);
  for (const ShadingMethod method : {ShadingMethod::sh_legendre, ShadingMethod::sh}) {
    const int order = 6;  // the polygon is projected to order 6 + 3 - 1 = 8
    const GlRenderResult emitter_render = emitter_renderer->render(method, order, 1);
    const GlRenderResult uniform_render = uniform_renderer->render(method, order, 1);
    const Comparison emitter_error = compare(emitter_render.radiance, gpu, emitter_reference);
    const Comparison uniform_error = compare(uniform_render.radiance, gpu, uniform_reference);
    const Comparison profile_effect = compare(uniform_reference.radiance, gpu, emitter_reference);
    std::printf("%s order %d: emitter relative RMSE %.3g (uniform light %.3g; the profile changes the image by %.3g), "
                "max emitter-pixel error %.3g over %d pixels, %d surface pixels\n",
                shading_method_name(method), order, emitter_error.relative_rmse, uniform_error.relative_rmse,
                profile_effect.relative_rmse, emitter_error.max_emitter_error, emitter_error.emitter_pixels,
                emitter_error.surface_pixels);
    EXPECT_GT(emitter_error.surface_pixels, 500);
    EXPECT_GT(emitter_error.emitter_pixels, 5);
    EXPECT_LT(emitter_error.relative_rmse, 2.0 * uniform_error.relative_rmse + 1e-4);
    EXPECT_GT(profile_effect.relative_rmse, 20.0 * emitter_error.relative_rmse);
    // Emitter pixels: the radiance times the profile, float against double.
    EXPECT_LT(emitter_error.max_emitter_error, 1e-5 * 5.0 * 2.0);
  }
}

// mc draws band-limited emitters too: each light and BRDF sample carries the profile along its
// direction (lighting.frag, render_emission_factor). 16 independent replicates of 64 samples per
// pixel (16 frames of 4), their mean against the reference: per surface pixel and channel
// z = (mean - exact) / standard error has mean z^2 near 15/13 = 1.15 when unbiased (Student's t,
// 15 degrees of freedom; gl_deferred_renderer_mc_test's check), and far above against the uniform
// light's reference (the profile ignored).
TEST(GlDeferredRendererEmitters, MonteCarloWithTheProfileIsUnbiased) {
  const Scene emitter = emitter_scene(), uniform = emitter_scene(std::vector<double>{});
  std::string error;
  GpuGBuffer gpu;
  const std::unique_ptr<GlDeferredRenderer> renderer = make_test_renderer<GlDeferredRenderer>(emitter, error, &gpu);
  ASSERT_NE(renderer, nullptr) << error;
  const ReferenceRender reference = render_reference(emitter, kWidth, kHeight);
  const ReferenceRender uniform_reference = render_reference(uniform, kWidth, kHeight);
  constexpr int kReplicates = 16, kFrames = 16, kSamples = 4;
  renderer->set_monte_carlo_samples_per_frame(kSamples);
  std::vector<RgbImage> images;
  for (int r = 0; r < kReplicates; ++r) {
    renderer->set_monte_carlo_first_frame(r * kFrames);
    images.push_back(renderer->render(ShadingMethod::mc, 1, kFrames).radiance);
  }
  double z_squared = 0, z_squared_uniform = 0, squared = 0, reference_squared = 0;
  int values = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const std::size_t pixel = static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x);
      if (reference.pixel_kind[pixel] == PixelKind::emitter && gpu.kind[pixel] == GpuPixelKind::emitter)
        for (int c = 0; c < 3; ++c)  // emitter pixels: the profile towards the camera, exactly
          EXPECT_NEAR(images.back().at(x, y, c), reference.radiance.at(x, y, c), 1e-5 * 10.0);
      if (reference.pixel_kind[pixel] != PixelKind::surface || gpu.kind[pixel] != GpuPixelKind::surface) continue;
      for (int c = 0; c < 3; ++c) {
        double mean = 0, squares = 0;
        for (const RgbImage& image : images) mean += image.at(x, y, c);
        mean /= kReplicates;
        for (const RgbImage& image : images) squares += (image.at(x, y, c) - mean) * (image.at(x, y, c) - mean);
        const double variance_of_mean = squares / (kReplicates - 1) / kReplicates;
        const double exact = reference.radiance.at(x, y, c);
        squared += (mean - exact) * (mean - exact);
        reference_squared += exact * exact;
        if (!(variance_of_mean > 0)) continue;
        z_squared += (mean - exact) * (mean - exact) / variance_of_mean;
        const double wrong = uniform_reference.radiance.at(x, y, c);
        z_squared_uniform += (mean - wrong) * (mean - wrong) / variance_of_mean;
        ++values;
      }
    }
  std::printf("mc on emitter_panel, mean of %d x %d samples: mean z^2 %.3f over %d values (against the uniform "
              "light's reference %.1f); relative RMSE %.4f\n",
              kReplicates, kFrames * kSamples, z_squared / values, values, z_squared_uniform / values,
              std::sqrt(squared / reference_squared));
  EXPECT_GT(values, 1500);
  EXPECT_GT(z_squared / values, 0.85);
  EXPECT_LT(z_squared / values, 1.5);
  EXPECT_GT(z_squared_uniform / values, 20.0);
}

TEST(GlDeferredRendererEmitters, OtherMethodsRejectEmittersAsNotImplementedYet) {
  std::string error;
  const std::unique_ptr<GlDeferredRenderer> renderer =
      make_test_renderer<GlDeferredRenderer>(emitter_scene(), error);
  ASSERT_NE(renderer, nullptr) << error;
  for (const ShadingMethod method : {ShadingMethod::ltc, ShadingMethod::arvo}) {
    try {
      renderer->render(method, 2, 1);
      ADD_FAILURE() << shading_method_name(method) << " rendered an emitter scene";
    } catch (const NotImplementedYet& rejection) {
      EXPECT_NE(std::string(rejection.what()).find("not implemented yet"), std::string::npos) << rejection.what();
    }
  }
}

}  // namespace
}  // namespace shclip::host
