// Shadows in the OpenGL deferred renderer (GlDeferredRendererOptions::shadows): the control
// variates of the sh methods (Belcour et al. 2018, Sec. 5.2, Eq. 17: the SH integral plus a Monte
// Carlo estimate of the occluded residual) and shadowed mc, on the diffuse quad scene with a board
// added between its light and its floor, at 48 x 27: unbiasedness against shadowed mc, the noise at
// equal samples, and the residual sample by sample (shadow_test_support.h has the statistics;
// host/features/README.md, "Shadows", the figures). Portals and media:
// gl_deferred_renderer_portal_shadow_test.cpp.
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
#include "shadow_test_support.h"
#include "shclip/errors.h"

#ifndef SHCLIP_SCENES_DIRECTORY
#error "SHCLIP_SCENES_DIRECTORY must name the repository's assets/scenes folder"
#endif

namespace shclip::host {
namespace {

constexpr int kOrder = 4;

// assets/scenes/shadow_board.gltf: diffuse_quad (a 1 m^2 light 1.5 m above a matte floor) with a
// 0.5 m square board at 0.75 m, facing up, of the floor's material: its shadow and penumbra cover
// the floor's middle.
Scene board_scene() { return load_gltf_scene(std::string(SHCLIP_SCENES_DIRECTORY) + "/shadow_board.gltf").scene; }

TEST(GlDeferredRendererShadows, TheBoardSceneHasShadowsAndTheRendererDrawsThemForShAndMcOnly) {
  const Scene scene = board_scene();
  ASSERT_TRUE(derive_scene_features(scene).has(SceneFeature::shadows));
  ShadowTestSettings settings;
  settings.width = 16;
  settings.height = 9;
  ShadowTestRenderers renderers(scene, settings);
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

TEST(GlDeferredRendererShadows, ShadowRayStepBoundsAndEpsilon) {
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
  // Shadows with a medium and with portals: gl_deferred_renderer_portal_shadow_test.cpp.
}

// With the same random numbers, the control variates' residual (cv - sh, sh from a renderer without
// shadows) is exactly shadowed mc minus unshadowed mc (shadow_test_support.h).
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
