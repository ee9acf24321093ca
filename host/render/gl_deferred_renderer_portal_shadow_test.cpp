// Portals with mc and with shadows, and shadows in a medium, on the OpenGL deferred renderer
// (issue 7). The environment is projected at order 3 and the BRDF is at order 4, to keep
// llvmpipe's compiles short.
//
// - mc through a portal: each sample carries the radiance of the environment's order-3 projection
//   (shaders/portal_environment.glsl, environment_radiance). So over replicates mc converges to the
//   CPU reference of that projection (ReferenceRenderOptions::environment_order), and not to the
//   constant environment's.
// - Shadows through a portal: the board scene (shadow_board.gltf) with its light replaced by a
//   window onto assets/environments/sky.exr. The control variates' residual is unbiased against
//   shadowed mc, and sample by sample it equals shadowed minus unshadowed mc
//   (shadow_test_support.h).
// - Shadows in a medium: the combined scene (portal_fog_room.gltf) with its quad light turned off.
//   With the same random numbers, the shadowed-minus-unshadowed image in the fog equals that
//   difference without the fog, times the eye ray's transmittance and the portal's transmittance
//   at its centre, pixel by pixel. That is the medium's model for a surface's lit terms
//   (host/reference/README.md, "The medium"). The ray-march pass's in-scattering is the same
//   deterministic sum in both renders, so it cancels: it is unshadowed.
//
// Without an OpenGL context every test FAILS with the EGL error.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gl_deferred_renderer.h"
#include "medium_region.h"
#include "reference_renderer.h"
#include "render_plan.h"
#include "render_test_support.h"
#include "shadow_test_support.h"

namespace shclip::host {
namespace {

constexpr int kOrder = 4, kEnvironmentOrder = 3;

ShadowTestSettings portal_settings() {
  ShadowTestSettings settings;
  settings.order = kOrder;
  settings.options.environment_order = kEnvironmentOrder;
  settings.reference.environment_order = kEnvironmentOrder;
  return settings;
}

// shadow_board.gltf with its light replaced by a one-sided window of the same polygon (facing
// down) onto the sky map: the board shadows the floor from the sky.
Scene board_under_a_window() {
  Scene scene = load_test_scene("shadow_board.gltf");
  PolygonPortal portal;
  portal.name = "window";
  portal.vertices = scene.lights.front().vertices;
  portal.front_normal = scene.lights.front().front_normal;
  portal.environment_path = std::string(SHCLIP_SCENES_DIRECTORY) + "/../environments/sky.exr";
  scene.portals.push_back(portal);
  scene.lights.clear();
  return scene;
}

TEST(GlDeferredRendererPortalShadows, McThroughAPortalConvergesToTheReferenceOfTheProjectedEnvironment) {
  const Scene scene = load_test_scene("portal_window.gltf");
  ShadowTestSettings settings = portal_settings();
  GlDeferredRenderer renderer(scene, settings.width, settings.height, settings.options);
  const GpuGBuffer gbuffer = renderer.render_gbuffer();
  const ReferenceRender reference =
      render_reference(scene, render_gbuffer(scene, settings.width, settings.height), settings.reference);
  ReferenceRenderOptions constant_options = settings.reference;
  constant_options.environment_order = 1;
  const ReferenceRender constant =
      render_reference(scene, render_gbuffer(scene, settings.width, settings.height), constant_options);
  constexpr int kReplicates = 16;
  const ShadowTestReplicates mc =
      render_shadow_test_replicates(renderer, ShadingMethod::mc, settings, kReplicates, 16, 4, 0);
  double z_squared = 0, z_squared_constant = 0, total = 0, total_variance = 0;
  int pixels = 0;
  for (std::size_t p = 0; p < settings.pixels(); ++p) {
    if (gbuffer.kind[p] != GpuPixelKind::surface || reference.pixel_kind[p] != PixelKind::surface) continue;
    if (!(mc.standard_error[p] > 0.0)) continue;
    ++pixels;
    const double variance = mc.standard_error[p] * mc.standard_error[p];
    const double difference = mc.mean[p] - reference.radiance.values[3 * p];
    const double constant_difference = mc.mean[p] - constant.radiance.values[3 * p];
    z_squared += difference * difference / variance;
    z_squared_constant += constant_difference * constant_difference / variance;
    total += difference;
    total_variance += variance;
  }
  const double total_z = total / std::sqrt(total_variance);
  std::printf("portal_window %d x %d, mc through the portal (environment order %d), %d replicates of 64 samples: "
              "%d surface pixels; mean z^2 against the reference of the projection %.3f (total z %.2f), against the "
              "constant environment's %.1f\n",
              settings.width, settings.height, kEnvironmentOrder, kReplicates, pixels, z_squared / pixels, total_z,
              z_squared_constant / pixels);
  EXPECT_GT(pixels, 300);
  // Unbiased: mean z^2 ~ 1.15 (15 degrees of freedom); the reference is exact.
  EXPECT_GT(z_squared / pixels, 0.7);
  EXPECT_LT(z_squared / pixels, 1.6);
  EXPECT_LT(std::abs(total_z), 4.0);
  // Samples without the environment's direction (a constant sky) would be far off.
  EXPECT_GT(z_squared_constant / pixels, 10.0);
}

TEST(GlDeferredRendererPortalShadows, ControlVariatesThroughAPortalAreUnbiased) {
  const Scene scene = board_under_a_window();
  const SceneFeatureSet features = derive_scene_features(scene);
  ASSERT_TRUE(features.has(SceneFeature::portals));
  ASSERT_TRUE(features.has(SceneFeature::shadows));
  check_control_variates_unbiased(scene, "board under a window", portal_settings());
}

TEST(GlDeferredRendererPortalShadows, TheResidualThroughAPortalIsShadowedMinusUnshadowedMonteCarlo) {
  check_residual_identity(board_under_a_window(), portal_settings());
}

// The eye ray's transmittance to a surface point in the medium's region (ray_march.frag's
// ray_segment_in_region, in double), and a point's transmittance to a polygon's vertex mean.
double eye_transmittance(const Scene& scene, const AxisAlignedBox& region, const glm::dvec3& point) {
  const glm::dvec3 eye = scene.camera.position();
  const glm::dvec3 to_point = point - eye;
  const double distance = glm::length(to_point);
  const glm::dvec3 direction = to_point / distance;
  double enter = 0, exit = distance;
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(direction[axis]) < 1e-20) {
      if (eye[axis] < region.lower[axis] || eye[axis] > region.upper[axis]) return 1.0;
      continue;
    }
    const double near = (region.lower[axis] - eye[axis]) / direction[axis];
    const double far = (region.upper[axis] - eye[axis]) / direction[axis];
    enter = std::max(enter, std::min(near, far));
    exit = std::min(exit, std::max(near, far));
  }
  return std::exp(-scene.medium->extinction * std::max(0.0, exit - enter));
}

double centre_transmittance(const Scene& scene, const std::vector<glm::dvec3>& vertices, const glm::dvec3& point) {
  glm::dvec3 centre(0.0);
  for (const glm::dvec3& vertex : vertices) centre += vertex;
  centre /= static_cast<double>(vertices.size());
  return std::exp(-scene.medium->extinction * glm::length(point - centre));
}

TEST(GlDeferredRendererPortalShadows, ShadowsInAMediumAreTheShadowsWithoutItAttenuated) {
  Scene foggy = load_test_scene("portal_fog_room.gltf");
  ASSERT_TRUE(foggy.medium.has_value());
  ASSERT_EQ(foggy.portals.size(), 1u);
  for (PolygonLight& light : foggy.lights) light.radiance = glm::dvec3(0.0);  // the portal's shadows alone
  Scene clear = foggy;
  clear.medium.reset();
  const ShadowTestSettings settings = portal_settings();
  // With the same random numbers (frame 77, 8 samples): cv - sh in the fog and in clear air.
  std::vector<RgbImage> differences;
  GpuGBuffer gbuffer;
  for (const Scene* scene : {&foggy, &clear}) {
    ShadowTestRenderers renderers(*scene, settings);
    ASSERT_TRUE(renderers.error.empty()) << "no OpenGL deferred renderer: " << renderers.error;
    EXPECT_TRUE(renderers.shadowed->draws_shadows(ShadingMethod::sh_legendre));
    for (GlDeferredRenderer* renderer : {renderers.shadowed.get(), renderers.plain.get()}) {
      renderer->set_monte_carlo_samples_per_frame(8);
      renderer->set_monte_carlo_first_frame(77);
    }
    RgbImage cv = renderers.shadowed->render(ShadingMethod::sh_legendre, kOrder, 1).radiance;
    const RgbImage sh = renderers.plain->render(ShadingMethod::sh_legendre, kOrder, 1).radiance;
    for (std::size_t i = 0; i < cv.values.size(); ++i) cv.values[i] -= sh.values[i];
    differences.push_back(cv);
    if (scene == &foggy) gbuffer = renderers.plain->render_gbuffer();
  }
  const AxisAlignedBox region = medium_region(foggy);
  double worst = 0, largest = 0, total_clear = 0;
  int surface = 0, shadowed = 0;
  for (std::size_t p = 0; p < settings.pixels(); ++p) {
    if (gbuffer.kind[p] != GpuPixelKind::surface) continue;
    ++surface;
    const glm::dvec3 point(gbuffer.position[p]);
    const double attenuation =
        eye_transmittance(foggy, region, point) * centre_transmittance(foggy, foggy.portals[0].vertices, point);
    for (std::size_t c = 0; c < 3; ++c) {
      const double fog = differences[0].values[3 * p + c], air = differences[1].values[3 * p + c];
      worst = std::max(worst, std::abs(fog - attenuation * air));
      largest = std::max(largest, std::abs(air));
      total_clear += air;
    }
    shadowed += differences[1].values[3 * p] != 0.0;
  }
  std::printf("portal_fog_room %d x %d, light off, sh-legendre order %d, environment order %d: %d surface pixels, %d "
              "with an occluded residual; (cv - sh) in fog against its clear-air value times the transmittances: "
              "worst difference %.3g (largest |residual| %.3g, total %.4g)\n",
              settings.width, settings.height, kOrder, kEnvironmentOrder, surface, shadowed, worst, largest,
              total_clear);
  EXPECT_GT(surface, 200);
  EXPECT_GT(shadowed, 10);  // the sphere shadows the floor from the sky
  EXPECT_LT(total_clear, 0.0);
  // Float rounding of four renders and of the GPU's transmittances.
  EXPECT_LT(worst, 1e-4 * largest);
}

}  // namespace
}  // namespace shclip::host
