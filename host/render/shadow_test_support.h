// What the shadow tests of the OpenGL deferred renderer share (gl_deferred_renderer_shadow_test.cpp:
// polygon lights; gl_deferred_renderer_portal_shadow_test.cpp: portals, and shadows in a medium):
// a renderer with shadows beside one without, replicated progressive renders, and the two checks of
// the control variates (Belcour et al. 2018, Sec. 5.2, Eq. 17).
//
// Unbiasedness (check_control_variates_unbiased). The control variate's image converges to
// SH(unoccluded) - occluded, shadowed mc's to exact(unoccluded) - occluded. So per pixel the
// residual of the control variate, D_cv = mean(cv) - sh (the same renderer's sh image without
// shadows), and that of mc, D_mc = mean(mc) - reference (the exact unshadowed CPU image), have the
// same expectation, -occluded, whatever the SH truncation. Over independent replicates (disjoint
// random numbers) the statistic z = (D_cv - D_mc) / sqrt(se_cv^2 + se_mc^2) per surface pixel has
// mean z^2 near 1 when both are unbiased; with visibility ignored (D_cv = 0) it is far above
// (checked: mean z^2 of D_mc alone against 0). The noise of each (per-pixel standard deviation of
// one iteration per source, from the replicates) and their frame times are printed.
//
// Sample by sample (check_residual_identity): with the same random numbers the residual (cv - sh)
// is exactly shadowed minus unshadowed mc: the same samples weighted by V - 1, V and 1.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gl_deferred_renderer.h"
#include "reference_renderer.h"

namespace shclip::host {

// The size, SH order and options of a shadow test's renders. `options` is the unshadowed
// renderer's (the shadowed one has options.shadows set too); `reference` the CPU reference's (a
// portal scene's reference takes the renderer's environment_order, so that both integrate the same
// projected environment).
struct ShadowTestSettings {
  int width = 48, height = 27;
  int order = 4;
  int minimum_surface_pixels = 500;  // lit surface pixels the statistics need (asserted)
  GlDeferredRendererOptions options;
  ReferenceRenderOptions reference;
  std::size_t pixels() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
};

// A renderer with shadows and one without of the same scene; `error` says why they could not be made.
struct ShadowTestRenderers {
  ShadowTestRenderers(const Scene& scene, const ShadowTestSettings& settings) {
    GlDeferredRendererOptions shadowed_options = settings.options;
    shadowed_options.shadows = true;
    GlDeferredRendererOptions plain_options = settings.options;
    plain_options.shadows = false;
    try {
      shadowed = std::make_unique<GlDeferredRenderer>(scene, settings.width, settings.height, shadowed_options);
      plain = std::make_unique<GlDeferredRenderer>(scene, settings.width, settings.height, plain_options);
    } catch (const std::exception& exception) {
      error = exception.what();
    }
  }
  std::unique_ptr<GlDeferredRenderer> shadowed, plain;
  std::string error;
};

struct ShadowTestReplicates {
  std::vector<double> mean, standard_error;  // per pixel, red channel
  double median_frame_milliseconds = 0;
};

// R replicates of `frames` frames of `samples` iterations each, replicate r starting at frame
// first_frame + r * frames; the mean and standard error of the mean over them, per pixel.
inline ShadowTestReplicates render_shadow_test_replicates(GlDeferredRenderer& renderer, ShadingMethod method,
                                                          const ShadowTestSettings& settings, int replicates, int frames,
                                                          int samples, int first_frame) {
  const std::size_t pixels = settings.pixels();
  std::vector<double> sum(pixels, 0.0), sum_squares(pixels, 0.0);
  ShadowTestReplicates result;
  renderer.set_monte_carlo_samples_per_frame(samples);
  for (int r = 0; r < replicates; ++r) {
    renderer.set_monte_carlo_first_frame(first_frame + r * frames);
    const GlRenderResult render = renderer.render(method, settings.order, frames);
    result.median_frame_milliseconds = render.median_frame_milliseconds();
    for (std::size_t p = 0; p < pixels; ++p) {
      const double value = render.radiance.values[3 * p];
      sum[p] += value;
      sum_squares[p] += value * value;
    }
  }
  result.mean.resize(pixels);
  result.standard_error.resize(pixels);
  for (std::size_t p = 0; p < pixels; ++p) {
    result.mean[p] = sum[p] / replicates;
    const double variance = std::max(0.0, (sum_squares[p] - replicates * result.mean[p] * result.mean[p]) / (replicates - 1));
    result.standard_error[p] = std::sqrt(variance / replicates);
  }
  return result;
}

// The control variates' and shadowed mc's noise per sample (RMS over the surface pixels of the
// per-pixel standard deviation, red).
struct ControlVariateFigures {
  double cv_sigma = 0, mc_sigma = 0;
};

// Control variates (sh) against shadowed mc: the header's z statistic, asserted through EXPECTs.
inline ControlVariateFigures check_control_variates_unbiased(const Scene& scene, const char* label,
                                                             const ShadowTestSettings& settings = {}) {
  ControlVariateFigures figures;
  ShadowTestRenderers renderers(scene, settings);
  EXPECT_TRUE(renderers.error.empty()) << "no OpenGL deferred renderer: " << renderers.error;
  if (!renderers.error.empty()) return figures;
  GlDeferredRenderer* shadowed = renderers.shadowed.get();
  GlDeferredRenderer* plain = renderers.plain.get();
  const GpuGBuffer gbuffer = shadowed->render_gbuffer();
  const ReferenceRender reference =
      render_reference(scene, render_gbuffer(scene, settings.width, settings.height), settings.reference);
  const RgbImage sh_unshadowed = plain->render(ShadingMethod::sh, settings.order, 1).radiance;

  // 16 replicates each: control variates 8 frames x 4 samples, mc 32 frames x 4 samples (mc is
  // the noisier; its random numbers are disjoint from the control variates').
  constexpr int kReplicates = 16, kSamples = 4, kCvFrames = 8, kMcFrames = 32;
  const ShadowTestReplicates cv =
      render_shadow_test_replicates(*shadowed, ShadingMethod::sh, settings, kReplicates, kCvFrames, kSamples, 0);
  const ShadowTestReplicates mc =
      render_shadow_test_replicates(*shadowed, ShadingMethod::mc, settings, kReplicates, kMcFrames, kSamples, 1 << 20);

  double z_squared = 0, z_squared_without_visibility = 0, total_cv = 0, total_mc = 0, total_variance = 0;
  double cv_variance = 0, mc_variance = 0, truncation_squared = 0;
  int pixels = 0, shadowed_pixels = 0;
  for (std::size_t p = 0; p < settings.pixels(); ++p) {
    if (gbuffer.kind[p] != GpuPixelKind::surface || reference.pixel_kind[p] != PixelKind::surface) continue;
    const double d_cv = cv.mean[p] - sh_unshadowed.values[3 * p];
    const double d_mc = mc.mean[p] - reference.radiance.values[3 * p];
    const double variance = cv.standard_error[p] * cv.standard_error[p] + mc.standard_error[p] * mc.standard_error[p];
    if (!(mc.standard_error[p] > 0.0)) continue;  // (unlit: both exactly 0)
    ++pixels;
    shadowed_pixels += cv.standard_error[p] > 0.0;
    z_squared += (d_cv - d_mc) * (d_cv - d_mc) / variance;
    z_squared_without_visibility += d_mc * d_mc / (mc.standard_error[p] * mc.standard_error[p]);
    total_cv += d_cv;
    total_mc += d_mc;
    total_variance += variance;
    // One sample's variance: the replicate mean's variance times the samples behind it.
    cv_variance += cv.standard_error[p] * cv.standard_error[p] * kReplicates * kCvFrames * kSamples;
    // The control variates' bias: the SH truncation of the unoccluded part.
    const double truncation = sh_unshadowed.values[3 * p] - reference.radiance.values[3 * p];
    truncation_squared += truncation * truncation;
    mc_variance += mc.standard_error[p] * mc.standard_error[p] * kReplicates * kMcFrames * kSamples;
  }
  EXPECT_GT(pixels, settings.minimum_surface_pixels);
  if (pixels == 0) return figures;
  const double mean_z_squared = z_squared / pixels;
  const double mean_z_squared_without_visibility = z_squared_without_visibility / pixels;
  const double total_z = (total_cv - total_mc) / std::sqrt(total_variance);
  const double cv_sigma = std::sqrt(cv_variance / pixels), mc_sigma = std::sqrt(mc_variance / pixels);
  std::printf("%s %d x %d, sh order %d: %d surface pixels (%d with occlusion noise); mean z^2 of "
              "(D_cv - D_mc) %.3f; mean z^2 of D_mc against 0 (visibility ignored) %.1f; totals: D_cv %.4g, "
              "D_mc %.4g, z %.2f\n",
              label, settings.width, settings.height, settings.order, pixels, shadowed_pixels, mean_z_squared,
              mean_z_squared_without_visibility, total_cv, total_mc, total_z);
  const double time_ratio = cv.median_frame_milliseconds / mc.median_frame_milliseconds;
  std::printf("noise per sample (RMS over the surface pixels of the per-pixel standard deviation, red): control "
              "variates %.5g, shadowed mc %.5g (ratio %.3f: the noise RMSE ratio at equal samples); median frame at "
              "%d samples per source: control variates %.2f ms, mc %.2f ms (ratio %.2f): noise RMSE ratio at equal "
              "time %.3f; the control variates' bias (sh order %d against the reference, unoccluded part) RMS %.4g\n",
              cv_sigma, mc_sigma, cv_sigma / mc_sigma, kSamples, cv.median_frame_milliseconds,
              mc.median_frame_milliseconds, time_ratio, cv_sigma / mc_sigma * std::sqrt(time_ratio), settings.order,
              std::sqrt(truncation_squared / pixels));
  // Unbiased: z^2 of Student-t-like statistics (15 degrees of freedom per side) has mean ~1.15.
  EXPECT_GT(mean_z_squared, 0.7);
  EXPECT_LT(mean_z_squared, 1.6);
  EXPECT_LT(std::abs(total_z), 4.0);
  // The shadow is there: ignoring visibility would be far off.
  EXPECT_GT(mean_z_squared_without_visibility, 10.0);
  EXPECT_LT(total_cv, 0.0);
  figures.cv_sigma = cv_sigma;
  figures.mc_sigma = mc_sigma;
  return figures;
}

// The residual identity (the header), for one scene; the residual's RMS is returned.
inline double check_residual_identity(const Scene& scene, const ShadowTestSettings& settings = {}) {
  ShadowTestRenderers renderers(scene, settings);
  EXPECT_TRUE(renderers.error.empty()) << "no OpenGL deferred renderer: " << renderers.error;
  if (!renderers.error.empty()) return 0;
  GlDeferredRenderer* shadowed = renderers.shadowed.get();
  GlDeferredRenderer* plain = renderers.plain.get();
  for (GlDeferredRenderer* renderer : {shadowed, plain}) {
    renderer->set_monte_carlo_samples_per_frame(4);
    renderer->set_monte_carlo_first_frame(77);
  }
  const RgbImage cv = shadowed->render(ShadingMethod::sh, settings.order, 1).radiance;
  const RgbImage mc_shadowed = shadowed->render(ShadingMethod::mc, settings.order, 1).radiance;
  const RgbImage mc_unshadowed = plain->render(ShadingMethod::mc, settings.order, 1).radiance;
  const RgbImage sh = plain->render(ShadingMethod::sh, settings.order, 1).radiance;
  double worst = 0, largest = 0, residual_squares = 0;
  for (std::size_t i = 0; i < cv.values.size(); ++i) {
    const double residual = cv.values[i] - sh.values[i];
    worst = std::max(worst, std::abs(residual - (mc_shadowed.values[i] - mc_unshadowed.values[i])));
    largest = std::max(largest, static_cast<double>(mc_unshadowed.values[i]));
    residual_squares += residual * residual;
  }
  const double residual_rms = std::sqrt(residual_squares / cv.values.size());
  std::printf("residual against shadowed - unshadowed mc: worst difference %.3g (largest value %.3g), residual RMS "
              "%.4g\n", worst, largest, residual_rms);
  EXPECT_GT(residual_squares, 0.0);
  EXPECT_LT(worst, 1e-6 * largest);
  return residual_rms;
}

}  // namespace shclip::host
