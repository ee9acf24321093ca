// A homogeneous medium on the OpenGL deferred renderer (the ray-march pass, shaders/ray_march.frag)
// against the CPU reference (host/reference/medium_scattering.h): assets/scenes/fog_quad.gltf, a quad
// light over a floor in Henyey-Greenstein fog (g = 0.5), at 64 x 36 (mc at 48 x 27). Without an
// OpenGL context every GL test FAILS with the EGL error.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gl_deferred_renderer.h"
#include "reference_renderer.h"
#include "render_plan.h"
#include "render_test_support.h"

namespace shclip::host {
namespace {

constexpr int kWidth = kTestWidth, kHeight = kTestHeight;

// Relative RMSE of the image against the reference over the pixels of the given kind in both
// G-buffers (every channel), and how many there were.
struct Comparison {
  double relative_rmse = 0;
  int pixels = 0;
};
Comparison compare(const RgbImage& image, const GpuGBuffer& gpu, const ReferenceRender& reference, PixelKind kind) {
  Comparison result;
  double squared = 0, reference_squared = 0;
  for (std::size_t pixel = 0; pixel < gpu.kind.size(); ++pixel) {
    if (reference.pixel_kind[pixel] != kind || static_cast<int>(gpu.kind[pixel]) != static_cast<int>(kind)) continue;
    ++result.pixels;
    for (int c = 0; c < 3; ++c) {
      const double value = reference.radiance.values[pixel * 3 + static_cast<std::size_t>(c)];
      const double difference = image.values[pixel * 3 + static_cast<std::size_t>(c)] - value;
      squared += difference * difference;
      reference_squared += value * value;
    }
  }
  result.relative_rmse = reference_squared > 0 ? std::sqrt(squared / reference_squared) : 0.0;
  return result;
}

TEST(GlDeferredRendererMedium, MarchStepsOnCpuDriversStayWithinTheLoopBudget) {
  EXPECT_EQ(medium_march_steps_for_driver(64, 1, 4, 8, false), 64);
  EXPECT_EQ(medium_march_steps_for_driver(64, 1, 4, 8, true), 64);  // 120 iterations a step: 273 fit
  // 7 lights of 8 vertices at order 16: 7 x (8 x 26 + 64) = 1904 a step, 32767 / 1904 = 17.
  EXPECT_EQ(medium_march_steps_for_driver(64, 7, 8, 16, true), 17);
  EXPECT_EQ(medium_march_steps_for_driver(64, 1000, 8, 16, true), 1);
  EXPECT_EQ(medium_march_steps_for_driver(5000, 0, 8, 16, true), 5000);
  // With portals (their projection at order P = 6, quads): one light and one portal, 96 + 132
  // iterations a step with the Legendre projection (143 steps fit), 96 + 706 with ZHF's (40).
  EXPECT_EQ(medium_march_steps_for_driver(64, 1, 4, 4, true, 1, 6, false), 64);
  EXPECT_EQ(medium_march_steps_for_driver(200, 1, 4, 4, true, 1, 6, false), 143);
  EXPECT_EQ(medium_march_steps_for_driver(64, 1, 4, 4, true, 1, 6, true), 40);
  EXPECT_EQ(medium_march_steps_for_driver(64, 0, 4, 4, true, 1, 6, true), 46);
  EXPECT_EQ(medium_march_steps_for_driver(64, 0, 4, 4, false, 1, 6, true), 64);
}

// sh-legendre at order 8 against the reference: the floor, the background (in-scattering only)
// and the light's pixels. The error's sources: the phase lobe's SH truncation at order 8 (g^8 =
// 0.004 of the HG lobe's first coefficient), the midpoint march (64 steps), float, and on the floor
// the BRDF's SH truncation (as without a medium). Thresholds: 1.5x the relative RMSE measured when
// this was written (printed below; `sh` measured the same to 3 digits).
// Then the zero-extinction limit: extinction 1e-9 / m (the renderer reads the medium at every
// frame) gives the image of the scene without a medium, drawn without the pass.
TEST(GlDeferredRendererMedium, TheFogSceneMatchesTheReferenceAndVanishingExtinctionRemovesTheMedium) {
  Scene scene = load_test_scene("fog_quad.gltf");
  ASSERT_TRUE(derive_scene_features(scene).has(SceneFeature::medium));
  std::string error;
  GpuGBuffer gpu;
  const std::unique_ptr<GlDeferredRenderer> renderer = make_test_renderer<GlDeferredRenderer>(scene, error, &gpu);
  ASSERT_NE(renderer, nullptr) << error;
  const ReferenceRender reference = render_reference(scene, kWidth, kHeight);
  const GlRenderResult render = renderer->render(ShadingMethod::sh_legendre, 8, 1);
  EXPECT_EQ(renderer->last_medium_march_steps(), kDefaultMediumMarchSteps);
  const Comparison surface = compare(render.radiance, gpu, reference, PixelKind::surface);
  const Comparison background = compare(render.radiance, gpu, reference, PixelKind::background);
  const Comparison emitter = compare(render.radiance, gpu, reference, PixelKind::emitter);
  std::printf("sh-legendre order 8, %d steps: relative RMSE surface %.3g (%d px), background %.3g (%d px), light %.3g "
              "(%d px); compile %.1f s\n",
              renderer->last_medium_march_steps(), surface.relative_rmse, surface.pixels, background.relative_rmse,
              background.pixels, emitter.relative_rmse, emitter.pixels, render.compile_seconds);
  EXPECT_GT(surface.pixels, 800);
  EXPECT_GT(background.pixels, 1000);
  EXPECT_GT(emitter.pixels, 10);
  EXPECT_LT(surface.relative_rmse, 1.5 * 0.00443);
  EXPECT_LT(background.relative_rmse, 1.5 * 0.000811);
  EXPECT_LT(emitter.relative_rmse, 1.5 * 0.000107);
  // The medium matters: without it the background would be black and the floor brighter.
  Scene clear = scene;
  clear.medium.reset();
  const std::unique_ptr<GlDeferredRenderer> clear_renderer = make_test_renderer<GlDeferredRenderer>(clear, error);
  ASSERT_NE(clear_renderer, nullptr) << error;
  const RgbImage without = clear_renderer->render(ShadingMethod::sh_legendre, 8, 1).radiance;
  EXPECT_GT(compare(without, gpu, reference, PixelKind::surface).relative_rmse, 20.0 * surface.relative_rmse);

  scene.medium->extinction = 1e-9;
  const RgbImage thin = renderer->render(ShadingMethod::sh_legendre, 8, 1).radiance;
  double largest = 0;
  for (float value : without.values) largest = std::max(largest, static_cast<double>(value));
  ASSERT_GT(largest, 0.0);
  for (std::size_t i = 0; i < without.values.size(); ++i)
    ASSERT_NEAR(thin.values[i], without.values[i], 1e-6 * std::fabs(without.values[i]) + 1e-7 * largest) << i;
}

// mc in the medium: the lighting pass's estimator attenuated from the light's centre, the march's
// in-scattering sampled per step with the exact phase function (ray_march.frag). Over 16
// independent replicates (8 frames of 1 sample each, 48 x 27) the mean converges to the CPU
// reference (the exact phase, Gauss-Legendre in distance): per pixel z = (mean - reference) / se,
// mean z^2 near 1.15 (15 degrees of freedom). The midpoint march's bias at 64 steps (below 1e-3
// relative on this scene, "The medium" in host/render/README.md) is far below the noise. Without
// the march's in-scattering the background would be black: asserted far off.
TEST(GlDeferredRendererMedium, MonteCarloConvergesToTheReference) {
  const Scene scene = load_test_scene("fog_quad.gltf");
  constexpr int kSmallWidth = 48, kSmallHeight = 27, kReplicates = 16, kFrames = 8;
  GlDeferredRenderer renderer(scene, kSmallWidth, kSmallHeight);
  const GpuGBuffer gpu = renderer.render_gbuffer();
  const ReferenceRender reference = render_reference(scene, kSmallWidth, kSmallHeight);
  const std::size_t pixels = static_cast<std::size_t>(kSmallWidth) * kSmallHeight;
  std::vector<double> sum(pixels, 0.0), squares(pixels, 0.0);
  for (int r = 0; r < kReplicates; ++r) {
    renderer.set_monte_carlo_first_frame(r * kFrames);
    const RgbImage image = renderer.render(ShadingMethod::mc, 0, kFrames).radiance;
    for (std::size_t p = 0; p < pixels; ++p) {
      sum[p] += image.values[3 * p];
      squares[p] += image.values[3 * p] * image.values[3 * p];
    }
  }
  const int steps = renderer.last_medium_march_steps();
  double z_squared[2] = {0, 0}, z_squared_unlit = 0;
  int counted[2] = {0, 0};
  for (std::size_t p = 0; p < pixels; ++p) {
    const int kind = static_cast<int>(gpu.kind[p]);
    if (kind == 2 || static_cast<int>(reference.pixel_kind[p]) != kind) continue;  // (emitters: exact)
    const double mean = sum[p] / kReplicates;
    const double variance = std::max(0.0, (squares[p] - kReplicates * mean * mean) / (kReplicates - 1)) / kReplicates;
    if (!(variance > 0.0)) continue;
    const double difference = mean - reference.radiance.values[3 * p];
    z_squared[kind] += difference * difference / variance;
    ++counted[kind];
    if (kind == 0) z_squared_unlit += mean * mean / variance;
  }
  std::printf("fog_quad %d x %d, mc in the medium (%d march steps), %d replicates of %d frames: mean z^2 against the "
              "reference %.3f on %d background pixels (in-scattering only), %.3f on %d surface pixels; against a "
              "black background %.1f\n",
              kSmallWidth, kSmallHeight, steps, kReplicates, kFrames, z_squared[0] / std::max(counted[0], 1), counted[0],
              z_squared[1] / std::max(counted[1], 1), counted[1], z_squared_unlit / std::max(counted[0], 1));
  EXPECT_EQ(steps, kDefaultMediumMarchSteps);
  for (int kind : {0, 1}) {
    EXPECT_GT(counted[kind], 300) << kind;
    EXPECT_GT(z_squared[kind] / counted[kind], 0.7) << kind;
    EXPECT_LT(z_squared[kind] / counted[kind], 1.6) << kind;
  }
  EXPECT_GT(z_squared_unlit / counted[0], 10.0);
}

TEST(GlDeferredRendererMedium, OtherMethodsRejectAMediumAsNotImplementedYet) {
  std::string error;
  const std::unique_ptr<GlDeferredRenderer> renderer =
      make_test_renderer<GlDeferredRenderer>(load_test_scene("fog_quad.gltf"), error);
  ASSERT_NE(renderer, nullptr) << error;
  for (const ShadingMethod method : {ShadingMethod::ltc, ShadingMethod::arvo}) {
    try {
      renderer->render(method, 2, 1);
      ADD_FAILURE() << shading_method_name(method) << " rendered a medium";
    } catch (const NotImplementedYet& rejection) {
      EXPECT_NE(std::string(rejection.what()).find("medium: not implemented yet"), std::string::npos) << rejection.what();
    }
  }
  EXPECT_THROW(renderer->set_medium_march_steps(0), InvalidInput);
}

}  // namespace
}  // namespace shclip::host
