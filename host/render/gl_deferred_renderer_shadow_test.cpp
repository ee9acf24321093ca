// Shadows in the OpenGL deferred renderer (GlDeferredRendererOptions::shadows): the control
// variates of the sh methods (Belcour et al. 2018, Sec. 5.2, Eq. 17: the SH integral plus a Monte
// Carlo estimate of the occluded residual) and shadowed mc, on the diffuse quad scene with a board
// added between its light and its floor, at 48 x 27.
//
// Unbiasedness. The control variate's image converges to SH(unoccluded) - occluded, shadowed mc's
// to exact(unoccluded) - occluded. So per pixel the residual of the control variate,
// D_cv = mean(cv) - sh (the same renderer's sh image without shadows), and that of mc,
// D_mc = mean(mc) - reference (the exact unshadowed CPU reference), have the same expectation,
// -occluded, whatever the SH truncation. Over independent replicates (disjoint random numbers) the
// statistic z = (D_cv - D_mc) / sqrt(se_cv^2 + se_mc^2) per surface pixel has mean z^2 near 1 when
// both are unbiased; with visibility ignored (D_cv = 0) it is far above (checked below: mean z^2 of
// D_mc alone against 0).
//
// Variance: the noise (per-pixel standard deviation of one iteration per light, from the
// replicates) of the control variates against shadowed mc at equal samples; printed with the frame
// times for the equal-time figure (host/features/README.md, "Shadows", has the figures).
//
// And sample by sample: with the same random numbers the residual is shadowed minus unshadowed mc.
#include "gl_deferred_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gbuffer.h"
#include "gltf_scene_loader.h"
#include "reference_renderer.h"
#include "render_plan.h"
#include "scene_features.h"
#include "shadow_rays.h"
#include "shclip/errors.h"

#ifndef SHCLIP_SCENES_DIRECTORY
#error "SHCLIP_SCENES_DIRECTORY must name the repository's assets/scenes folder"
#endif

namespace shclip::host {
namespace {

constexpr int kWidth = 48, kHeight = 27;
constexpr std::size_t kPixels = static_cast<std::size_t>(kWidth) * kHeight;
constexpr int kOrder = 4;

// assets/scenes/shadow_board.gltf: diffuse_quad (a 1 m^2 light 1.5 m above a matte floor) with a
// 0.5 m square board at 0.75 m, facing up, of the floor's material: its shadow and penumbra cover
// the floor's middle.
Scene board_scene() { return load_gltf_scene(std::string(SHCLIP_SCENES_DIRECTORY) + "/shadow_board.gltf").scene; }

// A renderer with shadows and one without of the same scene; `error` says why they could not be made.
struct Renderers {
  Renderers(const Scene& scene, int width, int height) {
    GlDeferredRendererOptions options;
    options.shadows = true;
    try {
      shadowed = std::make_unique<GlDeferredRenderer>(scene, width, height, options);
      plain = std::make_unique<GlDeferredRenderer>(scene, width, height);
    } catch (const std::exception& exception) {
      error = exception.what();
    }
  }
  std::unique_ptr<GlDeferredRenderer> shadowed, plain;
  std::string error;
};

struct Replicates {
  std::vector<double> mean, standard_error;  // per pixel, red channel
  double median_frame_milliseconds = 0;
};

// R replicates of `frames` frames of `samples` iterations each, replicate r starting at frame
// first_frame + r * frames; the mean and standard error of the mean over them, per pixel.
Replicates render_replicates(GlDeferredRenderer& renderer, ShadingMethod method, int replicates, int frames, int samples,
                             int first_frame) {
  std::vector<double> sum(kPixels, 0.0), sum_squares(kPixels, 0.0);
  Replicates result;
  renderer.set_monte_carlo_samples_per_frame(samples);
  for (int r = 0; r < replicates; ++r) {
    renderer.set_monte_carlo_first_frame(first_frame + r * frames);
    const GlRenderResult render = renderer.render(method, kOrder, frames);
    result.median_frame_milliseconds = render.median_frame_milliseconds();
    for (std::size_t p = 0; p < kPixels; ++p) {
      const double value = render.radiance.values[3 * p];
      sum[p] += value;
      sum_squares[p] += value * value;
    }
  }
  result.mean.resize(kPixels);
  result.standard_error.resize(kPixels);
  for (std::size_t p = 0; p < kPixels; ++p) {
    result.mean[p] = sum[p] / replicates;
    const double variance = std::max(0.0, (sum_squares[p] - replicates * result.mean[p] * result.mean[p]) / (replicates - 1));
    result.standard_error[p] = std::sqrt(variance / replicates);
  }
  return result;
}

TEST(GlDeferredRendererShadows, TheBoardSceneHasShadowsAndTheRendererDrawsThemForShAndMcOnly) {
  const Scene scene = board_scene();
  ASSERT_TRUE(derive_scene_features(scene).has(SceneFeature::shadows));
  Renderers renderers(scene, 16, 9);
  ASSERT_TRUE(renderers.error.empty()) << "no OpenGL deferred renderer: " << renderers.error;
  GlDeferredRenderer* shadowed = renderers.shadowed.get();
  GlDeferredRenderer* plain = renderers.plain.get();
  EXPECT_TRUE(shadowed->draws_shadows(ShadingMethod::sh));
  EXPECT_TRUE(shadowed->draws_shadows(ShadingMethod::sh_legendre));
  EXPECT_TRUE(shadowed->draws_shadows(ShadingMethod::mc));
  EXPECT_FALSE(shadowed->draws_shadows(ShadingMethod::ltc));
  EXPECT_FALSE(shadowed->draws_shadows(ShadingMethod::arvo));
  EXPECT_FALSE(plain->draws_shadows(ShadingMethod::sh));
  // ltc keeps today's unshadowed image, bit for bit.
  const RgbImage ltc_shadowed = shadowed->render(ShadingMethod::ltc, 0, 1).radiance;
  const RgbImage ltc_plain = plain->render(ShadingMethod::ltc, 0, 1).radiance;
  EXPECT_EQ(ltc_shadowed.values, ltc_plain.values);
  // The same random numbers give the same shadowed image (reproducible), other ones another.
  shadowed->set_monte_carlo_samples_per_frame(2);
  const RgbImage first = shadowed->render(ShadingMethod::sh, kOrder, 2).radiance;
  const RgbImage again = shadowed->render(ShadingMethod::sh, kOrder, 2).radiance;
  EXPECT_EQ(first.values, again.values);
  shadowed->set_monte_carlo_first_frame(100);
  EXPECT_NE(shadowed->render(ShadingMethod::sh, kOrder, 2).radiance.values, first.values);
}

// The board scene's light with the band-limited profile of emitter_panel.gltf (0.6 + 0.9 P1 + 0.5
// P2, mostly forward): the estimator's samples carry the profile, in shadowed mc and in the
// control variates' residual alike, and the SH part is the emitters' SH product.
Scene board_scene_with_emitter() {
  Scene scene = board_scene();
  scene.lights.at(0).emission_profile = {0.6, 0.9, 0.5};
  return scene;
}

// Control variates against shadowed mc (the header comment's z statistic), and their noise; true
// when the statistics pass (the caller's test fails through the EXPECTs otherwise).
struct ControlVariateFigures {
  double cv_sigma = 0, mc_sigma = 0;
};
ControlVariateFigures check_control_variates_unbiased(const Scene& scene, const char* label) {
  ControlVariateFigures figures;
  Renderers renderers(scene, kWidth, kHeight);
  EXPECT_TRUE(renderers.error.empty()) << "no OpenGL deferred renderer: " << renderers.error;
  if (!renderers.error.empty()) return figures;
  GlDeferredRenderer* shadowed = renderers.shadowed.get();
  GlDeferredRenderer* plain = renderers.plain.get();
  const GpuGBuffer gbuffer = shadowed->render_gbuffer();
  const ReferenceRender reference = render_reference(scene, render_gbuffer(scene, kWidth, kHeight));
  const RgbImage sh_unshadowed = plain->render(ShadingMethod::sh, kOrder, 1).radiance;

  // 16 replicates each: control variates 8 frames x 4 samples, mc 32 frames x 4 samples (mc is
  // the noisier; its random numbers are disjoint from the control variates').
  constexpr int kReplicates = 16, kSamples = 4, kCvFrames = 8, kMcFrames = 32;
  const Replicates cv = render_replicates(*shadowed, ShadingMethod::sh, kReplicates, kCvFrames, kSamples, 0);
  const Replicates mc = render_replicates(*shadowed, ShadingMethod::mc, kReplicates, kMcFrames, kSamples, 1 << 20);

  double z_squared = 0, z_squared_without_visibility = 0, total_cv = 0, total_mc = 0, total_variance = 0;
  double cv_variance = 0, mc_variance = 0, truncation_squared = 0;
  int pixels = 0, shadowed_pixels = 0;
  for (std::size_t p = 0; p < kPixels; ++p) {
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
  EXPECT_GT(pixels, 500);
  if (pixels == 0) return figures;
  const double mean_z_squared = z_squared / pixels;
  const double mean_z_squared_without_visibility = z_squared_without_visibility / pixels;
  const double total_z = (total_cv - total_mc) / std::sqrt(total_variance);
  const double cv_sigma = std::sqrt(cv_variance / pixels), mc_sigma = std::sqrt(mc_variance / pixels);
  std::printf("%s %d x %d, sh order %d: %d surface pixels (%d with occlusion noise); mean z^2 of "
              "(D_cv - D_mc) %.3f; mean z^2 of D_mc against 0 (visibility ignored) %.1f; totals: D_cv %.4g, "
              "D_mc %.4g, z %.2f\n",
              label, kWidth, kHeight, kOrder, pixels, shadowed_pixels, mean_z_squared, mean_z_squared_without_visibility,
              total_cv, total_mc, total_z);
  const double time_ratio = cv.median_frame_milliseconds / mc.median_frame_milliseconds;
  std::printf("noise per sample (RMS over the surface pixels of the per-pixel standard deviation, red): control "
              "variates %.5g, shadowed mc %.5g (ratio %.3f: the noise RMSE ratio at equal samples); median frame at "
              "%d samples per light: control variates %.2f ms, mc %.2f ms (ratio %.2f): noise RMSE ratio at equal "
              "time %.3f; the control variates' bias (sh order %d against the reference, unoccluded part) RMS %.4g\n",
              cv_sigma, mc_sigma, cv_sigma / mc_sigma, kSamples, cv.median_frame_milliseconds,
              mc.median_frame_milliseconds, time_ratio, cv_sigma / mc_sigma * std::sqrt(time_ratio), kOrder,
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

TEST(GlDeferredRendererShadows, ControlVariatesAreUnbiasedAgainstShadowedMonteCarloAndReduceTheNoise) {
  const ControlVariateFigures figures = check_control_variates_unbiased(board_scene(), "board scene");
  // Less noise at equal samples: none where the light is unoccluded (measured ratio 0.878; 0.87
  // with other random numbers). In the penumbra the residual is the noisier of the two (the light's
  // occluded part, overhead, has the larger integrand), so the ratio depends on the scene.
  EXPECT_LT(figures.cv_sigma, 0.95 * figures.mc_sigma);
}

// Shadows of a band-limited emitter: D_mc is shadowed mc of the emitter against the CPU reference
// of the emitter (which integrates the profile by quadrature), so a wrong profile in mc's samples
// biases every lit pixel, and D_cv is the residual with the profile.
TEST(GlDeferredRendererShadows, ControlVariatesOfABandLimitedEmitterAreUnbiased) {
  const Scene scene = board_scene_with_emitter();
  const SceneFeatureSet features = derive_scene_features(scene);
  EXPECT_TRUE(features.has(SceneFeature::emitters));
  EXPECT_TRUE(features.has(SceneFeature::shadows));
  check_control_variates_unbiased(scene, "board scene, band-limited emitter");
}

TEST(GlDeferredRendererShadows, ShadowRayStepBoundsAndRejections) {
  EXPECT_EQ(shadow_ray_max_steps(1, 1, false), kShadowRayMaximumSteps);
  EXPECT_EQ(shadow_ray_max_steps(1, 1, true), kShadowRayMaximumSteps);
  EXPECT_EQ(shadow_ray_max_steps(7, 4, true), 16383 / 56);
  try {
    shadow_ray_max_steps(1, 200, true);
    ADD_FAILURE() << "200 samples per frame accepted";
  } catch (const InvalidInput& error) {
    EXPECT_NE(std::string(error.what()).find("at most 127 samples per frame"), std::string::npos) << error.what();
  }
  // The epsilon: 1e-4 of the scene's diagonal (a 3 x 4 triangle: 5).
  Scene triangle;
  TriangleMesh mesh;
  mesh.positions = {{0.0f, 0.0f, 0.0f}, {3.0f, 0.0f, 0.0f}, {0.0f, 4.0f, 0.0f}};
  mesh.normals.assign(3, glm::vec3(0.0f, 0.0f, 1.0f));
  mesh.triangles = {glm::uvec3(0, 1, 2)};
  triangle.meshes.push_back(mesh);
  EXPECT_NEAR(shadow_ray_epsilon(triangle), 5e-4, 1e-12);
  // Shadows together with a medium are not drawn yet: rejected, never drawn without.
  Scene foggy = board_scene();
  foggy.medium = HomogeneousMedium{};
  GlDeferredRendererOptions options;
  options.shadows = true;
  try {
    GlDeferredRenderer renderer(foggy, 8, 4, options);
    ADD_FAILURE() << "shadows with a medium accepted";
  } catch (const NotImplementedYet& error) {
    EXPECT_NE(std::string(error.what()).find("shadows and medium: not implemented yet"), std::string::npos)
        << error.what();
  }
  // Likewise with a portal (the residual has no environment): a window where the light is.
  Scene windowed = board_scene();
  PolygonPortal portal;
  portal.name = "window";
  portal.vertices = windowed.lights.front().vertices;
  portal.front_normal = windowed.lights.front().front_normal;
  portal.environment_path = "sky.exr";  // never read: the plan is rejected first
  windowed.portals.push_back(portal);
  try {
    GlDeferredRenderer renderer(windowed, 8, 4, options);
    ADD_FAILURE() << "shadows with a portal accepted";
  } catch (const NotImplementedYet& error) {
    EXPECT_NE(std::string(error.what()).find("shadows and portals: not implemented yet"), std::string::npos)
        << error.what();
  }
}

// With the same random numbers, the control variates' residual (cv - sh, sh from a renderer without
// shadows) is exactly shadowed mc minus unshadowed mc: the same samples weighted by V - 1, V and 1
// (Eq. 17's residual, sample by sample; only float rounding apart).
// With the same random numbers (the comment above), for one scene.
void check_residual_identity(const Scene& scene) {
  Renderers renderers(scene, kWidth, kHeight);
  ASSERT_TRUE(renderers.error.empty()) << "no OpenGL deferred renderer: " << renderers.error;
  GlDeferredRenderer* shadowed = renderers.shadowed.get();
  GlDeferredRenderer* plain = renderers.plain.get();
  for (GlDeferredRenderer* renderer : {shadowed, plain}) {
    renderer->set_monte_carlo_samples_per_frame(4);
    renderer->set_monte_carlo_first_frame(77);
  }
  const RgbImage cv = shadowed->render(ShadingMethod::sh, kOrder, 1).radiance;
  const RgbImage mc_shadowed = shadowed->render(ShadingMethod::mc, kOrder, 1).radiance;
  const RgbImage mc_unshadowed = plain->render(ShadingMethod::mc, kOrder, 1).radiance;
  const RgbImage sh = plain->render(ShadingMethod::sh, kOrder, 1).radiance;
  double worst = 0, largest = 0, residual_squares = 0;
  for (std::size_t i = 0; i < cv.values.size(); ++i) {
    const double residual = cv.values[i] - sh.values[i];
    worst = std::max(worst, std::abs(residual - (mc_shadowed.values[i] - mc_unshadowed.values[i])));
    largest = std::max(largest, static_cast<double>(mc_unshadowed.values[i]));
    residual_squares += residual * residual;
  }
  std::printf("residual against shadowed - unshadowed mc: worst difference %.3g (largest value %.3g), residual RMS "
              "%.4g\n", worst, largest, std::sqrt(residual_squares / cv.values.size()));
  EXPECT_GT(residual_squares, 0.0);
  EXPECT_LT(worst, 1e-6 * largest);
}

TEST(GlDeferredRendererShadows, TheResidualIsShadowedMinusUnshadowedMonteCarloWithTheSameSamples) {
  {
    SCOPED_TRACE("uniform light");
    check_residual_identity(board_scene());
  }
  SCOPED_TRACE("band-limited emitter");
  check_residual_identity(board_scene_with_emitter());
}

}  // namespace
}  // namespace shclip::host
