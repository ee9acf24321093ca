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
// - Shadows in a medium, on the combined scene (portal_fog_room.gltf) with its quad light turned
//   off (the portal's shadows) or its portal removed (the light's). With the same random numbers,
//   the shadowed-minus-unshadowed image D_fog in the fog is
//     D_fog = T_eye T_source D_clear + R_vol,
//   D_clear the same difference without the fog (the surfaces' occluded residual), T_eye the eye
//   ray's transmittance and T_source the source's at its centre (the medium's model for a
//   surface's lit terms, host/reference/README.md, "The medium"), and R_vol the ray march's
//   estimate of the in-scattering's occluded residual (ray_march.frag, SHCLIP_FEATURE_SHADOWS).
//   The deterministic in-scattering is the same sum in both renders and cancels.
//   1. Where no eye ray meets a shadow (R_vol exactly 0 in every frame) the first term is all:
//      checked to float rounding.
//   2. R_vol over independent replicates against a CPU Monte Carlo estimate of its expectation at
//      the same march nodes (the midpoint rule of the renderer's steps): sigma_s sum_i ds
//      T(s_i) T_source(x_i) integral over the source of p_N(w . d) L(w) (V(x_i, w) - 1) dw,
//      sampled uniformly in area, with shadow rays against host/raycast's CPU BVH of the same
//      triangles, p_N the phase lobe's order-N truncation and L the light's radiance or the
//      environment's order-3 projection: mean z^2 near 1, and far from 1 against R_vol = 0
//      (in-scattering left unshadowed).
// - The combined scene as it is, shadowed: the control variates against mc run long (shadowed
//   against unshadowed mc), the reference of shadows and media (the last test).
//
// Without an OpenGL context every test FAILS with the EGL error.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <random>

#include <glm/geometric.hpp>

#include "environment_projection.h"
#include "gl_deferred_renderer.h"
#include "medium_region.h"
#include "medium_scattering.h"
#include "portal_environments.h"
#include "shclip/zonal_lobes.h"
#include "triangle_bvh.h"
#include "triangle_bvh_gpu_layout.h"
#include "reference_renderer.h"
#include "render_plan.h"
#include "render_test_support.h"
#include "shadow_rays.h"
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
// ray_segment_in_region, in double).
double eye_transmittance(const Scene& scene, const AxisAlignedBox& region, const glm::dvec3& point) {
  const glm::dvec3 eye = scene.camera.position();
  const double distance = glm::length(point - eye);
  const std::optional<RaySegment> segment = ray_segment_in_box(region, eye, (point - eye) / distance, distance);
  return segment ? std::exp(-scene.medium->extinction * (segment->exit - segment->enter)) : 1.0;
}

// P_l(x) for l < count (Bonnet's recurrence), weighted: sum_l weights[l] P_l(x).
double legendre_sum(const std::vector<double>& weights, double x) {
  double sum = 0, legendre = 1, previous = 0;
  for (std::size_t l = 0; l < weights.size(); ++l) {
    sum += weights[l] * legendre;
    const double next = ((2.0 * l + 1.0) * x * legendre - static_cast<double>(l) * previous) / (l + 1.0);
    previous = legendre;
    legendre = next;
  }
  return sum;
}

// One source (a light or a portal) as the CPU estimate sees it: its polygon (a fan of triangles
// for area sampling), sidedness and radiance along a direction (red channel).
struct VolumeSource {
  std::vector<glm::dvec3> vertices;
  glm::dvec3 front_normal{0.0};
  bool two_sided = false;
  double red_radiance = 0;                  // a light's
  const EnvironmentProjection* environment = nullptr;  // a portal's (then red_radiance is unused)
  const PolygonLight* light = nullptr;                 // the source itself: one of the two is set
  const PolygonPortal* portal = nullptr;
  double radiance(const glm::dvec3& direction) const {
    return environment ? environment->radiance(direction).r : red_radiance;
  }
  // The transmittance at the polygon's centre, as the renderer applies it (medium_scattering.h).
  double transmittance_at_centre(const HomogeneousMedium& medium, const glm::dvec3& point) const {
    return light ? light_transmittance_at_centre(medium, *light, point)
                 : portal_transmittance_at_centre(medium, *portal, point);
  }
};

// The header's CPU estimate of R_vol (red) for the eye ray from the camera to `end` with the
// renderer's `steps`, `samples` area samples per node; its standard error in *standard_error.
double cpu_occluded_inscattering(const Scene& scene, const VolumeSource& source, const TriangleBvh& bvh,
                                 const std::vector<double>& phase_weights, const glm::dvec3& end, int steps, int samples,
                                 double epsilon, std::mt19937_64& random, double* standard_error) {
  const HomogeneousMedium& medium = *scene.medium;
  const glm::dvec3 eye = scene.camera.position();
  const double distance = glm::length(end - eye);
  const glm::dvec3 direction = (end - eye) / distance;
  *standard_error = 0;
  const std::optional<RaySegment> segment = ray_segment_in_box(medium_region(scene), eye, direction, distance);
  if (!segment) return 0;
  const double step_length = (segment->exit - segment->enter) / steps;
  glm::dvec3 centre(0.0);
  for (const glm::dvec3& vertex : source.vertices) centre += vertex;
  centre /= static_cast<double>(source.vertices.size());
  std::vector<double> fan_areas;
  double area = 0;
  for (std::size_t t = 1; t + 1 < source.vertices.size(); ++t) {
    fan_areas.push_back(0.5 * glm::length(glm::cross(source.vertices[t] - source.vertices[0],
                                                     source.vertices[t + 1] - source.vertices[0])));
    area += fan_areas.back();
  }
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double scattering = medium.albedo.r * medium.extinction;
  double sum = 0, variance = 0;
  for (int i = 0; i < steps; ++i) {
    const double s = (i + 0.5) * step_length;
    const glm::dvec3 x = eye + (segment->enter + s) * direction;
    const double facing = glm::dot(source.front_normal, x - centre);
    if (!(facing > 0.0 || (source.two_sided && facing < 0.0))) continue;
    const double node_weight = scattering * step_length * std::exp(-medium.extinction * s) *
                               source.transmittance_at_centre(medium, x);
    double node_sum = 0, node_squares = 0;
    for (int k = 0; k < samples; ++k) {
      double pick = uniform(random) * area;
      std::size_t t = 0;
      while (t + 1 < fan_areas.size() && pick >= fan_areas[t]) pick -= fan_areas[t++];
      double u = uniform(random), v = uniform(random);
      if (u + v > 1.0) {
        u = 1.0 - u;
        v = 1.0 - v;
      }
      const glm::dvec3 y = source.vertices[0] + u * (source.vertices[t + 1] - source.vertices[0]) +
                           v * (source.vertices[t + 2] - source.vertices[0]);
      const double length = glm::length(y - x);
      const glm::dvec3 w = (y - x) / length;
      Ray ray;
      ray.origin = x;
      ray.direction = w;
      ray.t_min = epsilon;
      ray.t_max = length - epsilon;
      const double visibility = bvh.intersect(ray) ? 0.0 : 1.0;
      // Uniform area sampling has the solid-angle density length^2 / (area |n . w|).
      const double value = legendre_sum(phase_weights, glm::dot(w, direction)) * source.radiance(w) *
                           (visibility - 1.0) * area * std::abs(glm::dot(source.front_normal, w)) / (length * length);
      node_sum += value;
      node_squares += value * value;
    }
    const double mean = node_sum / samples;
    sum += node_weight * mean;
    variance += node_weight * node_weight * std::max(0.0, node_squares / samples - mean * mean) / (samples - 1);
  }
  *standard_error = std::sqrt(variance);
  return sum;
}

// The header's two checks of shadows in a medium, for `fog` (portal_fog_room with one source).
void check_shadows_in_a_medium(const Scene& fog, const VolumeSource& source, const char* label) {
  Scene clear = fog;
  clear.medium.reset();
  const ShadowTestSettings settings = portal_settings();
  ShadowTestRenderers in_fog(fog, settings), in_air(clear, settings);
  ASSERT_TRUE(in_fog.error.empty() && in_air.error.empty()) << "no OpenGL deferred renderer: " << in_fog.error
                                                           << in_air.error;
  // The same march nodes with and without shadows (the driver's caps differ: below both).
  constexpr int kSteps = 16;
  for (GlDeferredRenderer* renderer : {in_fog.shadowed.get(), in_fog.plain.get()}) renderer->set_medium_march_steps(kSteps);
  const ShadingMethod method = ShadingMethod::sh_legendre;
  const RgbImage sh_fog = in_fog.plain->render(method, kOrder, 1).radiance;
  ASSERT_EQ(in_fog.plain->last_medium_march_steps(), kSteps);
  const RgbImage sh_air = in_air.plain->render(method, kOrder, 1).radiance;
  const GpuGBuffer gbuffer = in_fog.plain->render_gbuffer();
  const AxisAlignedBox region = medium_region(fog);
  std::vector<double> attenuation(settings.pixels(), 0.0);
  for (std::size_t p = 0; p < settings.pixels(); ++p)
    if (gbuffer.kind[p] == GpuPixelKind::surface) {
      const glm::dvec3 point(gbuffer.position[p]);
      attenuation[p] = eye_transmittance(fog, region, point) * source.transmittance_at_centre(*fog.medium, point);
    }
  // R_vol over replicates (red), 8 frames of 1 sample each.
  constexpr int kReplicates = 12, kFrames = 8;
  std::vector<double> sum(settings.pixels(), 0.0), squares(settings.pixels(), 0.0);
  double largest_surface_residual = 0;
  for (int r = 0; r < kReplicates; ++r) {
    for (GlDeferredRenderer* renderer : {in_fog.shadowed.get(), in_air.shadowed.get()}) {
      renderer->set_monte_carlo_samples_per_frame(1);
      renderer->set_monte_carlo_first_frame(r * kFrames);
    }
    const RgbImage cv_fog = in_fog.shadowed->render(method, kOrder, kFrames).radiance;
    ASSERT_EQ(in_fog.shadowed->last_medium_march_steps(), kSteps);
    const RgbImage cv_air = in_air.shadowed->render(method, kOrder, kFrames).radiance;
    for (std::size_t p = 0; p < settings.pixels(); ++p) {
      if (gbuffer.kind[p] != GpuPixelKind::surface) continue;
      const double d_air = cv_air.values[3 * p] - sh_air.values[3 * p];
      largest_surface_residual = std::max(largest_surface_residual, std::abs(d_air));
      const double volume = (cv_fog.values[3 * p] - sh_fog.values[3 * p]) - attenuation[p] * d_air;
      sum[p] += volume;
      squares[p] += volume * volume;
    }
  }
  // The CPU estimate at the same nodes.
  const TriangleBvh bvh(scene_occluder_triangles(fog));
  std::vector<double> lobe(kOrder), phase_weights(kOrder);
  zonal_lobe_coefficients(phase_lobe_shape(*fog.medium), kOrder, lobe.data());
  for (int l = 0; l < kOrder; ++l) phase_weights[l] = lobe[l] * std::sqrt((2.0 * l + 1.0) / (4.0 * 3.14159265358979323846));
  std::mt19937_64 random(20261221);
  const double epsilon = shadow_ray_epsilon(fog);
  double z_squared = 0, z_squared_unshadowed = 0, worst_exact = 0, total_gpu = 0, total_cpu = 0, total_variance = 0;
  int noisy = 0, exact = 0;
  for (std::size_t p = 0; p < settings.pixels(); ++p) {
    if (gbuffer.kind[p] != GpuPixelKind::surface) continue;
    double cpu_error = 0;
    const double cpu = cpu_occluded_inscattering(fog, source, bvh, phase_weights, glm::dvec3(gbuffer.position[p]),
                                                 kSteps, 128, epsilon, random, &cpu_error);
    const double mean = sum[p] / kReplicates;
    const double gpu_variance = std::max(0.0, (squares[p] - kReplicates * mean * mean) / (kReplicates - 1)) / kReplicates;
    const double variance = gpu_variance + cpu_error * cpu_error;
    // A volumetric shadow: the CPU's samples met one, or the GPU's estimate is beyond the float
    // rounding of the subtraction (1e-5 of the surfaces' residual).
    if (cpu_error > 0.0 || std::abs(mean) > 1e-5 * largest_surface_residual) {
      ++noisy;
      z_squared += (mean - cpu) * (mean - cpu) / variance;
      z_squared_unshadowed += mean * mean / variance;
      total_gpu += mean;
      total_cpu += cpu;
      total_variance += variance;
    } else {
      ++exact;
      worst_exact = std::max(worst_exact, std::abs(mean - cpu));
    }
  }
  const double total_z = (total_gpu - total_cpu) / std::sqrt(total_variance);
  std::printf("%s, %d x %d, sh-legendre order %d, %d march steps: %d surface pixels with a volumetric shadow, mean "
              "z^2 of R_vol against the CPU estimate %.3f (totals %.4g and %.4g, z %.2f), against 0 (in-scattering "
              "unshadowed) %.1f; %d pixels without: largest |R_vol| %.3g (largest surface residual %.3g)\n",
              label, settings.width, settings.height, kOrder, kSteps, noisy, z_squared / std::max(noisy, 1), total_gpu,
              total_cpu, total_z, z_squared_unshadowed / std::max(noisy, 1), exact, worst_exact,
              largest_surface_residual);
  EXPECT_GT(noisy, 30);
  EXPECT_GT(exact, 30);
  EXPECT_GT(largest_surface_residual, 0.0);
  // Unbiased: mean z^2 ~ 1.2 (11 degrees of freedom on the GPU side).
  EXPECT_GT(z_squared / noisy, 0.7);
  EXPECT_LT(z_squared / noisy, 1.7);
  EXPECT_LT(std::abs(total_z), 4.0);
  EXPECT_LT(total_gpu, 0.0);
  EXPECT_GT(z_squared_unshadowed / noisy, 10.0);
  // Where no eye ray meets a shadow: the surfaces' residual attenuated, to float rounding.
  EXPECT_LT(worst_exact, 1e-5 * largest_surface_residual);
}

TEST(GlDeferredRendererPortalShadows, ShadowsOfAPortalInAMedium) {
  Scene fog = load_test_scene("portal_fog_room.gltf");
  ASSERT_TRUE(fog.medium.has_value());
  ASSERT_EQ(fog.portals.size(), 1u);
  for (PolygonLight& light : fog.lights) light.radiance = glm::dvec3(0.0);  // the portal's shadows alone
  const PortalEnvironments environments = load_portal_environments(fog);
  const EnvironmentProjection projection =
      project_environment_onto_spherical_harmonics(environments.maps.at(0), kEnvironmentOrder);
  VolumeSource source;
  source.vertices = fog.portals[0].vertices;
  source.front_normal = fog.portals[0].front_normal;
  source.environment = &projection;
  source.portal = &fog.portals[0];
  check_shadows_in_a_medium(fog, source, "portal_fog_room, light off");
}

TEST(GlDeferredRendererPortalShadows, ShadowsOfALightInAMedium) {
  Scene fog = load_test_scene("portal_fog_room.gltf");
  ASSERT_EQ(fog.lights.size(), 1u);
  fog.portals.clear();  // the light's shadows alone
  VolumeSource source;
  source.vertices = fog.lights[0].vertices;
  source.front_normal = fog.lights[0].front_normal;
  source.two_sided = fog.lights[0].two_sided;
  source.red_radiance = fog.lights[0].radiance.r;
  source.light = &fog.lights[0];
  check_shadows_in_a_medium(fog, source, "portal_fog_room, portal removed");
}

// The combined scene as it is (the quad light and the portal, the sphere, the fog), shadowed,
// against mc run long, the Monte Carlo reference of shadows and media: D_cv = mean(cv) - sh (the
// control variates on the surfaces and in the fog, sh-legendre) and D_mc = mean(shadowed mc) -
// mean(unshadowed mc) over independent replicates have the same expectation, minus the occluded
// part at the same march nodes (12 steps for every render, below each variant's cap), up to the
// phase lobe's order-4 truncation of the occluded in-scattering (the residual integrates p_N, mc
// the phase function itself). z = (D_cv - D_mc) / sqrt(se_cv^2 + se_mc^2 + se_mc,unshadowed^2).
TEST(GlDeferredRendererPortalShadows, TheCombinedSceneAgreesWithShadowedMonteCarlo) {
  const Scene scene = load_test_scene("portal_fog_room.gltf");
  ShadowTestSettings settings = portal_settings();
  settings.width = 32;
  settings.height = 18;
  ShadowTestRenderers renderers(scene, settings);
  ASSERT_TRUE(renderers.error.empty()) << "no OpenGL deferred renderer: " << renderers.error;
  constexpr int kSteps = 12, kReplicates = 12, kFrames = 12;
  for (GlDeferredRenderer* renderer : {renderers.shadowed.get(), renderers.plain.get()})
    renderer->set_medium_march_steps(kSteps);
  const GpuGBuffer gbuffer = renderers.plain->render_gbuffer();
  const RgbImage sh = renderers.plain->render(ShadingMethod::sh_legendre, kOrder, 1).radiance;
  EXPECT_EQ(renderers.plain->last_medium_march_steps(), kSteps);
  const ShadowTestReplicates cv = render_shadow_test_replicates(*renderers.shadowed, ShadingMethod::sh_legendre,
                                                                settings, kReplicates, kFrames, 1, 0);
  EXPECT_EQ(renderers.shadowed->last_medium_march_steps(), kSteps);
  const ShadowTestReplicates mc =
      render_shadow_test_replicates(*renderers.shadowed, ShadingMethod::mc, settings, kReplicates, kFrames, 1, 1 << 20);
  EXPECT_EQ(renderers.shadowed->last_medium_march_steps(), kSteps);
  const ShadowTestReplicates mc_unshadowed =
      render_shadow_test_replicates(*renderers.plain, ShadingMethod::mc, settings, kReplicates, kFrames, 1, 1 << 21);
  EXPECT_EQ(renderers.plain->last_medium_march_steps(), kSteps);
  double z_squared = 0, z_squared_unshadowed = 0, total_cv = 0, total_mc = 0, total_variance = 0;
  int pixels[3] = {0, 0, 0};  // per kind: background, surface, emitter
  for (std::size_t p = 0; p < settings.pixels(); ++p) {
    const int kind = static_cast<int>(gbuffer.kind[p]);
    const double variance = cv.standard_error[p] * cv.standard_error[p] + mc.standard_error[p] * mc.standard_error[p] +
                            mc_unshadowed.standard_error[p] * mc_unshadowed.standard_error[p];
    if (kind == 2 || !(variance > 0.0)) continue;
    const double d_cv = cv.mean[p] - sh.values[3 * p];
    const double d_mc = mc.mean[p] - mc_unshadowed.mean[p];
    ++pixels[kind];
    z_squared += (d_cv - d_mc) * (d_cv - d_mc) / variance;
    z_squared_unshadowed += d_mc * d_mc / variance;
    total_cv += d_cv;
    total_mc += d_mc;
    total_variance += variance;
  }
  const int counted = pixels[0] + pixels[1];
  const double total_z = (total_cv - total_mc) / std::sqrt(total_variance);
  const double total_z_unshadowed = total_mc / std::sqrt(total_variance);
  std::printf("portal_fog_room %d x %d shadowed, %d march steps, %d replicates of %d frames: %d background and %d "
              "surface pixels; mean z^2 of (D_cv - D_mc) %.3f, totals D_cv %.4g and D_mc %.4g (z %.2f); against 0 "
              "(shadows ignored): mean z^2 %.2f, total z %.1f\n",
              settings.width, settings.height, kSteps, kReplicates, kFrames, pixels[0], pixels[1],
              z_squared / std::max(counted, 1), total_cv, total_mc, total_z, z_squared_unshadowed / std::max(counted, 1),
              total_z_unshadowed);
  EXPECT_GT(pixels[0], 50);
  EXPECT_GT(pixels[1], 150);
  EXPECT_GT(z_squared / counted, 0.7);
  EXPECT_LT(z_squared / counted, 1.6);
  EXPECT_LT(std::abs(total_z), 4.0);
  EXPECT_LT(total_cv, 0.0);
  // The shadows are there: control variates without them would be off in total by more than 5
  // standard errors (per pixel mc's noise, the whole in-scattering sampled, hides most of them).
  EXPECT_LT(total_z_unshadowed, -5.0);
}

}  // namespace
}  // namespace shclip::host
