#include "gbuffer.h"

#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <gtest/gtest.h>

#include "gltf_scene_loader.h"

namespace shclip::host {
namespace {

using glm::dvec3;

constexpr double kWallDistance = 5.0;
constexpr double kWallRight = 2.0;   // the wall spans x in [-20, 2]: pixels right of that miss
constexpr double kVerticalFieldOfView = 1.2;

// Two rectangles in the plane z = -5 facing the camera (+z): material 0 above y = 0, material 1
// below. The camera sits at the origin looking down -z.
Scene wall_scene(bool double_sided) {
  Scene scene;
  scene.materials.push_back(make_metallic_roughness_material("upper", glm::vec3(0.5f), 0.0f, 0.5f, double_sided));
  scene.materials.push_back(make_metallic_roughness_material("lower", glm::vec3(0.5f), 0.0f, 0.5f, double_sided));
  const auto rectangle = [](float bottom, float top, int material) {
    TriangleMesh mesh;
    const float z = static_cast<float>(-kWallDistance), right = static_cast<float>(kWallRight);
    mesh.positions = {{-20.0f, bottom, z}, {right, bottom, z}, {right, top, z}, {-20.0f, top, z}};
    mesh.normals.assign(4, glm::vec3(0, 0, 1));
    mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    mesh.material_index = material;
    return mesh;
  };
  scene.meshes.push_back(rectangle(0.0f, 20.0f, 0));
  scene.meshes.push_back(rectangle(-20.0f, 0.0f, 1));
  scene.camera = make_perspective_camera("camera", glm::dmat4(1.0), kVerticalFieldOfView, 0.1, 100.0);
  return scene;
}

// The analytic pinhole ray through pixel (x, y): camera space (ndc_x tan(fov/2) aspect,
// ndc_y tan(fov/2), -1), with row 0 at the top.
dvec3 analytic_direction(int x, int y, int width, int height) {
  const double tangent = std::tan(kVerticalFieldOfView / 2), aspect = static_cast<double>(width) / height;
  const double ndc_x = 2.0 * (x + 0.5) / width - 1.0, ndc_y = 1.0 - 2.0 * (y + 0.5) / height;
  return dvec3(ndc_x * tangent * aspect, ndc_y * tangent, -1.0);
}

TEST(GBuffer, MatchesTheAnalyticHitPointOfEveryPixel) {
  const Scene scene = wall_scene(false);
  const int width = 16, height = 10;
  const GBuffer gbuffer = render_gbuffer(scene, width, height);
  int hits = 0, misses = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::size_t pixel = gbuffer.pixel_index(x, y);
      const dvec3 direction = analytic_direction(x, y, width, height);
      const dvec3 expected = direction * kWallDistance;  // where the ray meets z = -5
      EXPECT_NEAR(gbuffer.view_direction[pixel].x, -glm::normalize(direction).x, 1e-6);
      if (expected.x > kWallRight) {
        EXPECT_EQ(gbuffer.hit[pixel], 0) << x << ", " << y;
        EXPECT_EQ(gbuffer.material_index[pixel], -1);
        ++misses;
        continue;
      }
      ++hits;
      ASSERT_EQ(gbuffer.hit[pixel], 1) << x << ", " << y;
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(gbuffer.position[pixel][k], expected[k], 1e-5) << x << ", " << y;
        EXPECT_NEAR(gbuffer.view_direction[pixel][k], -glm::normalize(direction)[k], 1e-6);
      }
      EXPECT_EQ(gbuffer.normal[pixel], glm::vec3(0, 0, 1));
      EXPECT_NEAR(gbuffer.distance[pixel], glm::length(expected), 1e-5);
      // The top half of the image sees the upper rectangle (y up in the world, row 0 at the top).
      EXPECT_EQ(gbuffer.material_index[pixel], y < height / 2 ? 0 : 1) << x << ", " << y;
    }
  }
  EXPECT_GT(hits, 0);
  EXPECT_GT(misses, 0);
}

TEST(GBuffer, SingleSidedBackFacesAreCulledDoubleSidedOnesFaceTheViewer) {
  for (const bool double_sided : {false, true}) {
    Scene scene = wall_scene(double_sided);
    // Turn the camera around and put it behind the wall: it sees the wall's back.
    glm::dmat4 behind(1.0);
    behind[0] = glm::dvec4(-1, 0, 0, 0);
    behind[2] = glm::dvec4(0, 0, -1, 0);
    behind[3] = glm::dvec4(0, 0, -10, 1);
    scene.camera = make_perspective_camera("behind", behind, kVerticalFieldOfView, 0.1, 100.0);
    const GBuffer gbuffer = render_gbuffer(scene, 8, 6);
    const std::size_t centre = gbuffer.pixel_index(4, 3);
    if (!double_sided) {
      EXPECT_EQ(gbuffer.hit[centre], 0);
      continue;
    }
    ASSERT_EQ(gbuffer.hit[centre], 1);
    EXPECT_EQ(gbuffer.normal[centre], glm::vec3(0, 0, -1));  // reversed, towards the camera
    EXPECT_NEAR(gbuffer.position[centre].z, -kWallDistance, 1e-6);
  }
}

TEST(GBuffer, IsDeterministicAndReportsProgressRowByRow) {
  const LoadedScene loaded = load_gltf_scene(std::string(SHCLIP_SCENES_DIRECTORY) + "/room_spheres.gltf");
  const SceneRayCaster caster(loaded.scene);
  const int width = 48, height = 27;
  std::vector<int> reported;
  GBufferOptions two_threads;
  two_threads.thread_count = 2;
  two_threads.progress = [&](int done, int total) {
    EXPECT_EQ(total, height);
    reported.push_back(done);
  };
  const GBuffer parallel = render_gbuffer(loaded.scene, caster, width, height, two_threads);
  GBufferOptions one_thread;
  one_thread.thread_count = 1;
  const GBuffer serial = render_gbuffer(loaded.scene, caster, width, height, one_thread);
  EXPECT_EQ(parallel.hit, serial.hit);
  EXPECT_EQ(parallel.position, serial.position);
  EXPECT_EQ(parallel.normal, serial.normal);
  EXPECT_EQ(parallel.material_index, serial.material_index);
  ASSERT_EQ(reported.size(), static_cast<std::size_t>(height));
  for (int i = 0; i < height; ++i) EXPECT_EQ(reported[static_cast<std::size_t>(i)], i + 1);
  // The room fills the view (floor, wall, spheres), and every sphere is seen.
  int hits = 0;
  std::vector<bool> seen(loaded.scene.materials.size(), false);
  for (std::size_t pixel = 0; pixel < parallel.hit.size(); ++pixel) {
    hits += parallel.hit[pixel];
    if (parallel.hit[pixel]) seen[static_cast<std::size_t>(parallel.material_index[pixel])] = true;
  }
  EXPECT_EQ(hits, width * height);
  for (std::size_t m = 0; m < seen.size(); ++m) EXPECT_TRUE(seen[m]) << loaded.scene.materials[m].name;
}

TEST(GBuffer, ShadingNormalsAreUnitAndFaceTheCamera) {
  const LoadedScene loaded = load_gltf_scene(std::string(SHCLIP_SCENES_DIRECTORY) + "/room_spheres.gltf");
  const GBuffer gbuffer = render_gbuffer(loaded.scene, 32, 18);
  for (std::size_t pixel = 0; pixel < gbuffer.hit.size(); ++pixel) {
    if (!gbuffer.hit[pixel]) continue;
    EXPECT_NEAR(glm::length(gbuffer.normal[pixel]), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::length(gbuffer.view_direction[pixel]), 1.0f, 1e-5f);
    // Front faces only (single-sided materials): the geometric normal faces the viewer, and the
    // interpolated normal of the 32 x 16 spheres leans from it by less than one facet angle
    // (360 / 32 = 11.25 degrees), so n . v > -sin(11.25 degrees) = -0.195.
    EXPECT_GT(glm::dot(gbuffer.normal[pixel], gbuffer.view_direction[pixel]), -std::sin(glm::radians(11.25f)));
  }
}

}  // namespace
}  // namespace shclip::host
