// Tests of the reference renderer: a diffuse plane under a quad light against Lambert's closed
// form at every pixel and the light's own pixels, room_spheres pixels against a finer quadrature,
// identical images for 1 and 2 threads, progress, and materials it cannot integrate.
#include "reference_renderer.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "camera_rays.h"
#include "gltf_scene_loader.h"
#include "reference_test_support.h"
#include "shclip/errors.h"

namespace shclip::host {
namespace {

using glm::dvec3;

const std::string kScenes = SHCLIP_SCENES_DIRECTORY;
constexpr int kWidth = 32, kHeight = 18;
// float's relative rounding: the image stores float radiance.
constexpr double kFloatRounding = 1.0 / (1 << 24);

// The light of the plane scene: 2 m x 1.5 m at y = 2 over x in [-1, 1], z in [-2, -0.5], facing down.
constexpr double kLightHeight = 2.0, kLightLeft = -1.0, kLightRight = 1.0, kLightBack = -2.0, kLightFront = -0.5;

// A 20 m floor (y = 0, facing up) with the material, under the light; the camera, 0.5 m up and
// looking slightly upwards, sees the floor in the lower half of the image and the light's front
// in the upper half.
Scene plane_scene(const Material& floor_material) {
  Scene scene;
  scene.materials.push_back(floor_material);
  TriangleMesh floor;
  floor.name = "floor";
  floor.positions = {{-10, 0, -10}, {-10, 0, 10}, {10, 0, 10}, {10, 0, -10}};
  floor.normals.assign(4, glm::vec3(0, 1, 0));
  floor.triangles = {{0, 1, 2}, {0, 2, 3}};
  scene.meshes.push_back(floor);
  scene.lights.push_back(make_polygon_light("ceiling",
                                            {{kLightLeft, kLightHeight, kLightBack},
                                             {kLightRight, kLightHeight, kLightBack},
                                             {kLightRight, kLightHeight, kLightFront},
                                             {kLightLeft, kLightHeight, kLightFront}},
                                            dvec3(10.0, 9.5, 9.0), false));
  const glm::dmat4 camera_to_world = glm::inverse(glm::lookAt(dvec3(0.3, 0.5, 2.5), dvec3(0.0, 0.8, -1.0), dvec3(0, 1, 0)));
  scene.camera = make_perspective_camera("camera", camera_to_world, 1.2, 0.05, 100.0);
  return scene;
}

double largest_channel(const RgbImage& image, int x, int y) {
  return std::max({image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2)});
}

TEST(ReferenceRenderer, DiffusePlaneUnderAQuadLightMatchesLambertsFormulaAndShowsTheLight) {
  const float albedo = 0.8f;
  const Scene grey = plane_scene(testing::grey_dielectric(albedo, 0.6f));
  const Scene black = plane_scene(testing::grey_dielectric(0.0f, 0.6f));
  const GBuffer gbuffer = render_gbuffer(grey, kWidth, kHeight);
  const ReferenceRender grey_render = render_reference(grey, gbuffer);
  const ReferenceRender black_render = render_reference(black, gbuffer);
  const PolygonLight& light = grey.lights[0];
  const PrimaryRays rays(grey.camera, kWidth, kHeight);
  int checked_surface = 0, checked_emitter = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const std::size_t pixel = gbuffer.pixel_index(x, y);
      // Where the pixel's ray meets the light's plane, computed here from the ray alone.
      const Ray ray = rays.ray_through_pixel(x, y);
      const double t = (kLightHeight - ray.origin.y) / ray.direction.y;
      const dvec3 on_plane = ray.origin + ray.direction * t;
      if (t > 0 && on_plane.x > kLightLeft && on_plane.x < kLightRight && on_plane.z > kLightBack &&
          on_plane.z < kLightFront) {
        for (int c = 0; c < 3; ++c) EXPECT_EQ(grey_render.radiance.at(x, y, c), static_cast<float>(light.radiance[c]));
        EXPECT_EQ(grey_render.error_estimate[pixel], 0.0f);
        ++checked_emitter;
        continue;
      }
      if (!gbuffer.hit[pixel]) {
        for (int c = 0; c < 3; ++c) EXPECT_EQ(grey_render.radiance.at(x, y, c), 0.0f) << "background " << x << ", " << y;
        continue;
      }
      const dvec3 position(gbuffer.position[pixel]), normal(gbuffer.normal[pixel]);
      const double form_factor = testing::projected_solid_angle(light.vertices, position, normal);
      for (int c = 0; c < 3; ++c) {
        const double expected = albedo / std::numbers::pi * light.radiance[c] * form_factor;
        const double difference = grey_render.radiance.at(x, y, c) - black_render.radiance.at(x, y, c);
        const double tolerance = grey_render.error_estimate[pixel] + black_render.error_estimate[pixel] +
                                 2 * kFloatRounding * grey_render.radiance.at(x, y, c);
        EXPECT_NEAR(difference, expected, tolerance) << "pixel " << x << ", " << y << ", channel " << c;
      }
      ++checked_surface;
    }
  }
  EXPECT_GT(checked_surface, kWidth * kHeight / 4);
  EXPECT_GT(checked_emitter, 0);
  EXPECT_EQ(grey_render.emitter_pixels, checked_emitter);
  EXPECT_EQ(grey_render.surface_pixels, checked_surface);
  EXPECT_LE(grey_render.max_relative_error_estimate, testing::kLargestRelativeErrorEstimate);
}

// A few room_spheres pixels (the first of each material in raster order, and the image centre)
// recomputed with a 1000 times tighter tolerance and a deeper subdivision limit: they agree within
// the stated accuracy and within the error estimates.
TEST(ReferenceRenderer, RoomSpheresPixelsAgreeWithAFinerQuadrature) {
  const Scene scene = load_gltf_scene(kScenes + "/room_spheres.gltf").scene;
  const GBuffer gbuffer = render_gbuffer(scene, kWidth, kHeight);
  const ReferenceRender render = render_reference(scene, gbuffer);
  std::vector<std::size_t> pixels = {gbuffer.pixel_index(kWidth / 2, kHeight / 2)};
  std::vector<bool> material_seen(scene.materials.size(), false);
  for (std::size_t pixel = 0; pixel < gbuffer.hit.size(); ++pixel) {
    if (!gbuffer.hit[pixel] || material_seen[static_cast<std::size_t>(gbuffer.material_index[pixel])]) continue;
    material_seen[static_cast<std::size_t>(gbuffer.material_index[pixel])] = true;
    pixels.push_back(pixel);
  }
  ASSERT_GE(pixels.size(), 6u);  // floor, wall and at least four of the five spheres are in view
  const ground_truth::QuadratureOptions finer = finer_quadrature_options();
  for (const std::size_t pixel : pixels) {
    ASSERT_TRUE(gbuffer.hit[pixel]);
    const Material& material = scene.materials[static_cast<std::size_t>(gbuffer.material_index[pixel])];
    const ShadingPoint point{dvec3(gbuffer.position[pixel]), dvec3(gbuffer.normal[pixel]),
                             dvec3(gbuffer.view_direction[pixel]), reference_brdf_material(material)};
    dvec3 fine(0.0);
    double fine_error = 0.0;
    for (const PolygonLight& light : scene.lights) {
      const LightIntegral integral = integrate_polygon_light(light, point, finer);
      fine += integral.radiance;
      fine_error += integral.error_estimate;
    }
    const int x = static_cast<int>(pixel % kWidth), y = static_cast<int>(pixel / kWidth);
    const double largest = largest_channel(render.radiance, x, y);
    EXPECT_GT(largest, 0.0) << material.name;
    for (int c = 0; c < 3; ++c) {
      const double estimates = render.error_estimate[pixel] + fine_error + kFloatRounding * fine[c];
      EXPECT_NEAR(render.radiance.at(x, y, c), fine[c], estimates) << material.name << ", channel " << c;
      EXPECT_NEAR(render.radiance.at(x, y, c), fine[c], testing::kStatedRelativeAccuracy * largest) << material.name;
    }
    EXPECT_LE(render.error_estimate[pixel], testing::kLargestRelativeErrorEstimate * largest) << material.name;
  }
}

// The library's own check (what `shclip-render-reference --check` prints) on the glossy plane.
TEST(ReferenceRenderer, FinerQuadratureCheckFindsTheDifferencesWithinTheEstimates) {
  const Scene scene = load_gltf_scene(kScenes + "/glossy_plane.gltf").scene;
  const GBuffer gbuffer = render_gbuffer(scene, kWidth, kHeight);
  const ReferenceRender render = render_reference(scene, gbuffer);
  const FinerQuadratureCheck check = check_against_finer_quadrature(scene, gbuffer, render, 6);
  EXPECT_EQ(check.pixels_checked, 6);
  EXPECT_EQ(check.pixels_outside_estimates, 0);
  EXPECT_GT(check.max_difference, 0.0);  // the two quadratures are not the same computation
  EXPECT_LE(check.max_difference_over_estimates, 1.0);
  EXPECT_LE(check.max_relative_difference, testing::kStatedRelativeAccuracy);
}

TEST(ReferenceRenderer, IsIdenticalForOneAndTwoThreadsAndReportsProgressRowByRow) {
  const Scene scene = load_gltf_scene(kScenes + "/polygon_lights.gltf").scene;
  const GBuffer gbuffer = render_gbuffer(scene, kWidth, kHeight);
  ReferenceRenderOptions one_thread;
  one_thread.thread_count = 1;
  ReferenceRenderOptions two_threads;
  two_threads.thread_count = 2;
  std::vector<int> reported;
  two_threads.progress = [&](int done, int total) {
    EXPECT_EQ(total, kHeight);
    reported.push_back(done);
  };
  const ReferenceRender first = render_reference(scene, gbuffer, one_thread);
  const ReferenceRender second = render_reference(scene, gbuffer, two_threads);
  EXPECT_EQ(first.radiance.values, second.radiance.values);
  EXPECT_EQ(first.error_estimate, second.error_estimate);
  EXPECT_EQ(first.total_integrand_evaluations, second.total_integrand_evaluations);
  EXPECT_GT(first.surface_pixels, 0);
  EXPECT_GT(first.emitter_pixels, 0);  // several of the seven lights are in view
  ASSERT_EQ(reported.size(), static_cast<std::size_t>(kHeight));
  for (int i = 0; i < kHeight; ++i) EXPECT_EQ(reported[static_cast<std::size_t>(i)], i + 1);
}

TEST(ReferenceRenderer, RejectsAMirrorMaterialOnlyWhereAPixelUsesIt) {
  const Material mirror = make_metallic_roughness_material("mirror", glm::vec3(1.0f), 1.0f, 0.0f, false);
  Scene scene = plane_scene(mirror);
  try {
    render_reference(scene, 8, 6);
    FAIL() << "the mirror floor was rendered";
  } catch (const InvalidInput& error) {
    EXPECT_NE(std::string(error.what()).find("material 'mirror'"), std::string::npos) << error.what();
  }
  // The same material in the scene but on no visible surface is fine.
  scene.materials.push_back(mirror);
  scene.materials[0] = testing::grey_dielectric(0.5f, 0.5f);
  EXPECT_GT(render_reference(scene, 8, 6).surface_pixels, 0);
}

TEST(ReferenceRenderer, ErrorImageHoldsTheAbsoluteAndRelativeEstimates) {
  const Scene scene = plane_scene(testing::grey_dielectric(0.8f, 0.6f));
  const ReferenceRender render = render_reference(scene, 8, 6);
  const RgbImage errors = error_estimate_image(render);
  bool any_nonzero = false;
  for (int y = 0; y < 6; ++y) {
    for (int x = 0; x < 8; ++x) {
      const std::size_t pixel = static_cast<std::size_t>(y * 8 + x);
      EXPECT_EQ(errors.at(x, y, 0), render.error_estimate[pixel]);
      const double largest = largest_channel(render.radiance, x, y);
      if (largest > 0) EXPECT_FLOAT_EQ(errors.at(x, y, 1), static_cast<float>(render.error_estimate[pixel] / largest));
      EXPECT_EQ(errors.at(x, y, 2), render.integrand_evaluations[pixel]);
      any_nonzero = any_nonzero || errors.at(x, y, 0) > 0;
    }
  }
  EXPECT_TRUE(any_nonzero);
}

}  // namespace
}  // namespace shclip::host

namespace shclip::host {
namespace {

// A band-limited emitter seen from below its plane: each emitter pixel is the radiance times the
// profile of the cosine between the light's normal and the direction to the camera; surfaces get
// the profile too (a forward-peaked profile brightens the floor under the light less than the
// uniform light, by at most its range). (Media: medium_scattering_test.cpp; portals:
// portal_integral_test.cpp; portals in a medium: medium_portal_test.cpp.)
TEST(ReferenceRenderer, DrawsBandLimitedEmitters) {
  Scene scene = load_gltf_scene(kScenes + "/diffuse_quad.gltf").scene;
  glm::dmat4 camera_to_world(1.0);
  camera_to_world[3] = glm::dvec4(0.0, 0.8, 3.5, 1.0);
  scene.camera = make_perspective_camera("low camera", camera_to_world, 0.9, 0.05, 0.0);
  const int width = 32, height = 18;
  const ReferenceRender uniform = render_reference(scene, width, height);
  const std::vector<double> profile = {0.5, 0.5};  // (1 + cos) / 2, in [0.5, 1] on the front
  scene.lights.at(0).emission_profile = profile;
  const ReferenceRender emitter = render_reference(scene, width, height);
  const PrimaryRays rays(scene.camera, width, height);
  int emitter_pixels = 0, surface_pixels = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::size_t pixel = static_cast<std::size_t>(y) * width + static_cast<std::size_t>(x);
      ASSERT_EQ(emitter.pixel_kind[pixel], uniform.pixel_kind[pixel]);
      if (emitter.pixel_kind[pixel] == PixelKind::emitter) {
        ++emitter_pixels;
        const double cosine = -glm::dot(glm::normalize(rays.ray_through_pixel(x, y).direction), scene.lights[0].front_normal);
        ASSERT_GT(cosine, 0.0);
        EXPECT_FLOAT_EQ(emitter.radiance.at(x, y, 0), static_cast<float>(scene.lights[0].radiance.x * 0.5 * (1.0 + cosine)));
      } else if (emitter.pixel_kind[pixel] == PixelKind::surface && uniform.radiance.at(x, y, 0) > 0.0f) {
        ++surface_pixels;
        const double ratio = emitter.radiance.at(x, y, 0) / uniform.radiance.at(x, y, 0);
        EXPECT_GE(ratio, 0.5 - 1e-6);
        EXPECT_LE(ratio, 1.0 + 1e-6);
      }
    }
  EXPECT_GT(emitter_pixels, 0);
  EXPECT_GT(surface_pixels, 100);

}

}  // namespace
}  // namespace shclip::host
