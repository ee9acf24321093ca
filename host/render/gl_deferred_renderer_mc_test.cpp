// The deferred renderer's `mc` method (progressive Monte Carlo, host/monte_carlo) against the exact
// CPU `reference` (host/reference) at 64 x 36: on room_spheres the error falls like
// 1 / sqrt(samples) and the mean over 4096 samples per pixel is unbiased within its own noise;
// on polygon_lights (seven lights: concave, two-sided, across a horizon) emitter and background
// pixels are exact and the surfaces converge. Without an OpenGL context every test FAILS with the
// EGL error (CI has llvmpipe).
//
// Errors are over the pixels that both renderers call surfaces (room_spheres: all of them agree,
// gl_deferred_renderer_test.cpp), per channel. Every render uses fixed random numbers
// (set_monte_carlo_first_frame), so on one driver the figures below are reproduced exactly; the
// spreads quoted were measured with other first frames.
//
// The per-frame estimates are heavy-tailed on the two metal spheres' highlights (roughness 0.3 and
// 0.1 under a 1 m^2 light; e.g. one pixel's 256-sample mean 11% off, about 3 of its standard
// errors), so a single image's RMSE is a noisy estimate of the expected one; the tests average
// squared errors over independent replicates and give both sample counts the same total budget,
// so that both see the tail alike.
//
// Checked to fail on wrong shaders (the resolved lighting.frag edited by hand): the estimate
// scaled by 1.03 fails the first two tests (ratio 2.63; z^2 631, totals ~100 standard errors off),
// seeds without the frame index (all frames alike) fail the first three (ratio 0.99).
#include "gl_deferred_renderer.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gbuffer.h"
#include "reference_renderer.h"
#include "render_test_support.h"
#include "shclip/errors.h"

namespace shclip::host {
namespace {

constexpr int kWidth = kTestWidth, kHeight = kTestHeight;
constexpr std::size_t kPixels = static_cast<std::size_t>(kWidth) * kHeight;

struct SharedState {
  Scene scene;
  ReferenceRender reference;
  std::unique_ptr<GlDeferredRenderer> renderer;
  GpuGBuffer gpu_gbuffer;
  std::string renderer_error;
};

// One state per scene file, built on first use: the reference and a renderer with its G-buffer.
SharedState& shared(const std::string& scene_file = "room_spheres.gltf") {
  static std::map<std::string, std::unique_ptr<SharedState>> states;
  std::unique_ptr<SharedState>& state = states[scene_file];
  if (!state) {
    state = std::make_unique<SharedState>();
    state->scene = load_test_scene(scene_file);
    state->reference = render_reference(state->scene, render_gbuffer(state->scene, kWidth, kHeight));
    state->renderer = make_test_renderer<GlDeferredRenderer>(state->scene, state->renderer_error, &state->gpu_gbuffer);
  }
  return *state;
}

#define SHCLIP_REQUIRE_RENDERER(scene_file)                                                       \
  ASSERT_NE(shared(scene_file).renderer, nullptr) << "no OpenGL deferred renderer: " << shared(scene_file).renderer_error; \
  GlDeferredRenderer& renderer = *shared(scene_file).renderer

bool is_surface(const SharedState& state, std::size_t pixel) {
  return state.reference.pixel_kind[pixel] == PixelKind::surface && state.gpu_gbuffer.kind[pixel] == GpuPixelKind::surface;
}

// Sums over the surface pixels and channels of (image - reference)^2 and of reference^2.
struct SquaredError {
  double error = 0, reference = 0;
  int values = 0;
};
SquaredError squared_error(const SharedState& state, const RgbImage& image) {
  SquaredError sums;
  for (std::size_t pixel = 0; pixel < kPixels; ++pixel) {
    if (!is_surface(state, pixel)) continue;
    for (std::size_t c = 0; c < 3; ++c) {
      const double difference = image.values[pixel * 3 + c] - state.reference.radiance.values[pixel * 3 + c];
      sums.error += difference * difference;
      sums.reference += state.reference.radiance.values[pixel * 3 + c] * state.reference.radiance.values[pixel * 3 + c];
      ++sums.values;
    }
  }
  return sums;
}

// Independent replicates of the mc image: replicate r renders `frames` progressive frames of
// `samples` iterations each, with the random numbers of frames first_frame + r * frames onwards.
struct Replicates {
  std::vector<RgbImage> images;
  double milliseconds_per_frame = 0;  // the mean of the replicates' medians (CPU clock)
};
Replicates render_replicates(const std::string& scene_file, int replicates, int samples, int frames, int first_frame) {
  GlDeferredRenderer& renderer = *shared(scene_file).renderer;
  renderer.set_monte_carlo_samples_per_frame(samples);
  Replicates result;
  for (int r = 0; r < replicates; ++r) {
    renderer.set_monte_carlo_first_frame(first_frame + r * frames);
    const GlRenderResult render = renderer.render(ShadingMethod::mc, 1, frames);
    result.images.push_back(render.radiance);
    result.milliseconds_per_frame += render.median_wall_milliseconds() / replicates;
  }
  renderer.set_monte_carlo_first_frame(0);
  renderer.set_monte_carlo_samples_per_frame(1);
  return result;
}

// sqrt(expected MSE) estimated over the replicates, absolute and relative to the reference's RMS.
struct ReplicateError {
  double rmse = 0, relative_rmse = 0;
};
ReplicateError replicate_error(const std::string& scene_file, const Replicates& replicates) {
  SquaredError total;
  for (const RgbImage& image : replicates.images) {
    const SquaredError sums = squared_error(shared(scene_file), image);
    total.error += sums.error;
    total.reference += sums.reference;
    total.values += sums.values;
  }
  return {std::sqrt(total.error / total.values), std::sqrt(total.error / total.reference)};
}

// Progressive convergence: 16 samples per pixel (4 frames of 4 iterations) against 256 (64 frames
// of 4): the RMSE must fall by sqrt(16) = 4. Equal budgets: 256 replicates of the first, 16 of the
// second (1024 frames each, ~3.2 ms per frame on llvmpipe).
// Measured with these first frames: RMSE 0.0307 and 0.00723 W/(m^2 sr) (relative 8.7% and 2.06%),
// ratio 4.25; with three other sets of first frames the ratio was 3.83, 4.46, 3.52 and the
// 256-sample relative RMSE 2.27%, 1.93%, 2.63%. Allowed: ratio [3, 5.5], 256-sample relative
// RMSE < 3.5%.
// The bias floor: a bias of b (relative, in every pixel) alone gives a relative RMSE of b at every
// sample count, so the RMSE stops falling; b = 3.5% would exceed the second bound by itself, and
// b = 2% already pulls the ratio to ~3 (sqrt((0.02^2 + 0.087^2) / (0.02^2 + 0.0226^2))).
TEST(GlDeferredRendererMonteCarlo, ErrorFallsAsOneOverTheSquareRootOfTheSampleCount) {
  SHCLIP_REQUIRE_RENDERER("room_spheres.gltf");
  const Replicates low = render_replicates("room_spheres.gltf", 256, 4, 4, 0);
  const Replicates high = render_replicates("room_spheres.gltf", 16, 4, 64, 20000);
  const ReplicateError low_error = replicate_error("room_spheres.gltf", low);
  const ReplicateError high_error = replicate_error("room_spheres.gltf", high);
  const double ratio = low_error.rmse / high_error.rmse;
  std::printf("mc RMSE over surface pixels: 16 samples %.5g (relative %.4f, %zu replicates), 256 samples %.5g "
              "(relative %.4f, %zu replicates); ratio %.3f (ideal 4); %.2f ms per frame at 4 samples\n",
              low_error.rmse, low_error.relative_rmse, low.images.size(), high_error.rmse, high_error.relative_rmse,
              high.images.size(), ratio, high.milliseconds_per_frame);
  EXPECT_GT(ratio, 3.0);
  EXPECT_LT(ratio, 5.5);
  EXPECT_LT(high_error.relative_rmse, 0.035);
}

// Unbiasedness: 16 independent replicates of 256 samples per pixel (16 frames of 16), their mean
// (4096 samples) against the reference, each pixel's standard error from the replicates' spread.
//  - per pixel and channel, z = (mean - exact) / standard error follows Student's t with 15
//    degrees of freedom for an unbiased estimator, so the mean of z^2 over the image should be
//    15/13 = 1.15. Measured 1.182 over 6678 values (with three other sets of first frames ~1.05 to
//    1.15). Allowed [0.85, 1.5]. The check's power: against the reference scaled by 1.01 (a 1%
//    bias) it gives 76, and must exceed 1.5 (asserted below).
//  - the image's total per channel (a bias common to all pixels): within 4 standard errors, the
//    pixels being independent. Measured -0.09, -0.22, -0.48 standard errors (relative -2.8e-5,
//    -5.5e-5, -7.9e-5; a standard error is ~3e-4 of the total).
//  - the mean image's relative RMSE: measured 0.0043 at 4096 samples; allowed 0.01.
TEST(GlDeferredRendererMonteCarlo, MeanOverManySamplesIsUnbiased) {
  SHCLIP_REQUIRE_RENDERER("room_spheres.gltf");
  const SharedState& state = shared("room_spheres.gltf");
  const Replicates replicates = render_replicates("room_spheres.gltf", 16, 16, 16, 40000);
  const double n = static_cast<double>(replicates.images.size());
  RgbImage mean_image(kWidth, kHeight);
  double z_squared = 0, z_squared_against_scaled = 0;
  int values = 0;
  double total[3] = {0, 0, 0}, total_variance[3] = {0, 0, 0}, reference_total[3] = {0, 0, 0};
  for (std::size_t pixel = 0; pixel < kPixels; ++pixel) {
    if (!is_surface(state, pixel)) continue;
    for (std::size_t c = 0; c < 3; ++c) {
      const std::size_t i = pixel * 3 + c;
      double mean = 0, squares = 0;
      for (const RgbImage& image : replicates.images) mean += image.values[i];
      mean /= n;
      for (const RgbImage& image : replicates.images) squares += (image.values[i] - mean) * (image.values[i] - mean);
      mean_image.values[i] = static_cast<float>(mean);
      const double variance_of_mean = squares / (n - 1) / n;
      const double exact = state.reference.radiance.values[i];
      if (variance_of_mean > 0) {  // 0 only where every estimate is exactly 0 (an unlit point)
        z_squared += (mean - exact) * (mean - exact) / variance_of_mean;
        z_squared_against_scaled += (mean - 1.01 * exact) * (mean - 1.01 * exact) / variance_of_mean;
        ++values;
      }
      total[c] += mean - exact;
      total_variance[c] += variance_of_mean;
      reference_total[c] += exact;
    }
  }
  const SquaredError mean_error = squared_error(state, mean_image);
  const double relative_rmse = std::sqrt(mean_error.error / mean_error.reference);
  std::printf("mc mean of %d x 256 samples: mean z^2 %.3f over %d values (expected 15/13 = 1.154; against the "
              "reference x 1.01: %.3f); relative RMSE %.5f; %.2f ms per frame at 16 samples\n",
              static_cast<int>(n), z_squared / values, values, z_squared_against_scaled / values, relative_rmse,
              replicates.milliseconds_per_frame);
  EXPECT_GT(z_squared / values, 0.85);
  EXPECT_LT(z_squared / values, 1.5);
  EXPECT_GT(z_squared_against_scaled / values, 1.5);  // the check sees a 1% bias
  for (int c = 0; c < 3; ++c) {
    const double standard_error = std::sqrt(total_variance[c]);
    std::printf("  channel %d: total error %.4g = %.2f standard errors (%.3g of the total)\n", c, total[c],
                total[c] / standard_error, total[c] / reference_total[c]);
    EXPECT_LT(std::abs(total[c]), 4.0 * standard_error) << "channel " << c;
  }
  EXPECT_LT(relative_rmse, 0.01);
}

// polygon_lights: seven lights (two concave, one across the floor's plane, one two-sided seen
// edge-on). Emitter pixels carry the light's float radiance unchanged and background pixels are
// exactly 0, after any number of frames (they bypass the running mean); the surfaces converge.
// Measured relative RMSE at 256 samples per pixel (16 frames of 16): 0.0411 with these random
// numbers, 0.066, 0.042, 0.053, 0.041 with four other sets (16 samples: 0.15 to 0.27); the concave
// lights' signed fans and the floor's grazing highlights are the noisiest (host/monte_carlo/README.md).
// Allowed 0.12: a check that the image converges, not a statistical test (the room_spheres tests
// above are).
TEST(GlDeferredRendererMonteCarlo, PolygonLightsEmittersExactAndSurfacesConverge) {
  SHCLIP_REQUIRE_RENDERER("polygon_lights.gltf");
  const SharedState& state = shared("polygon_lights.gltf");
  renderer.set_monte_carlo_samples_per_frame(16);
  const GlRenderResult result = renderer.render(ShadingMethod::mc, 1, 16);
  renderer.set_monte_carlo_samples_per_frame(1);
  int emitters = 0, backgrounds = 0;
  for (std::size_t pixel = 0; pixel < kPixels; ++pixel) {
    const bool emitter =
        state.reference.pixel_kind[pixel] == PixelKind::emitter && state.gpu_gbuffer.kind[pixel] == GpuPixelKind::emitter;
    const bool background = state.reference.pixel_kind[pixel] == PixelKind::background &&
                            state.gpu_gbuffer.kind[pixel] == GpuPixelKind::background;
    if (!emitter && !background) continue;
    emitters += emitter;
    backgrounds += background;
    for (std::size_t c = 0; c < 3; ++c)
      ASSERT_EQ(result.radiance.values[pixel * 3 + c], state.reference.radiance.values[pixel * 3 + c])
          << "pixel " << pixel % kWidth << ", " << pixel / kWidth << " channel " << c;
  }
  EXPECT_GT(emitters, 10);
  EXPECT_GT(backgrounds, 10);
  const SquaredError error = squared_error(state, result.radiance);
  const double relative_rmse = std::sqrt(error.error / error.reference);
  std::printf("polygon_lights mc, 16 frames of 16 samples: relative RMSE %.4f over the surfaces; %d emitter, %d "
              "background pixels exact; %.2f ms per frame\n",
              relative_rmse, emitters, backgrounds, result.median_wall_milliseconds());
  EXPECT_LT(relative_rmse, 0.12);
}

// The API: a render is reproducible bit for bit, other first frames give other (independent)
// images, every frame is timed, and bad settings are rejected.
TEST(GlDeferredRendererMonteCarlo, IsReproducibleTimesEveryFrameAndRejectsBadSettings) {
  SHCLIP_REQUIRE_RENDERER("room_spheres.gltf");
  const GlRenderResult first = renderer.render(ShadingMethod::mc, 1, 3);
  const GlRenderResult again = renderer.render(ShadingMethod::mc, 8, 3);  // the order is ignored
  ASSERT_EQ(first.frames.size(), 3u);
  for (const GlFrameTimes& frame : first.frames) {
    EXPECT_GT(frame.wall_milliseconds, 0.0);
    EXPECT_GT(frame.lighting_milliseconds, 0.0);
    EXPECT_LE(frame.lighting_milliseconds, frame.frame_milliseconds * 1.01);
  }
  EXPECT_EQ(first.radiance.values, again.radiance.values);
  renderer.set_monte_carlo_first_frame(3);
  const GlRenderResult other = renderer.render(ShadingMethod::mc, 1, 3);
  renderer.set_monte_carlo_first_frame(0);
  EXPECT_NE(first.radiance.values, other.radiance.values);
  EXPECT_EQ(renderer.monte_carlo_samples_per_frame(), 1);
  EXPECT_THROW(renderer.set_monte_carlo_samples_per_frame(0), InvalidInput);
  EXPECT_THROW(renderer.set_monte_carlo_first_frame(-1), InvalidInput);
  EXPECT_THROW(renderer.render(ShadingMethod::mc, 1, 0), InvalidInput);
}

}  // namespace
}  // namespace shclip::host
