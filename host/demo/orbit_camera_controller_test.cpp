#include "orbit_camera_controller.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "gltf_scene_loader.h"
#include "shclip/errors.h"

namespace shclip::host {
namespace {

Scene room_spheres() { return load_gltf_scene(std::string(SHCLIP_SCENES_DIRECTORY) + "/room_spheres.gltf").scene; }

double elevation_degrees(const glm::dvec3& direction) {
  return std::asin(glm::normalize(direction).y) * 180.0 / 3.14159265358979323846;
}

void expect_rigid(const Camera& camera) {
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(glm::length(glm::dvec3(camera.camera_to_world[a])), 1.0, 1e-12);
    for (int b = a + 1; b < 3; ++b)
      EXPECT_NEAR(glm::dot(glm::dvec3(camera.camera_to_world[a]), glm::dvec3(camera.camera_to_world[b])), 0.0, 1e-12);
  }
}

TEST(OrbitCameraController, UnmovedAndResetGiveTheScenesCameraExactly) {
  const Scene scene = room_spheres();
  OrbitCameraController controller(scene.camera, scene);
  EXPECT_EQ(controller.camera().camera_to_world, scene.camera.camera_to_world);
  controller.orbit(33.0, -12.0);
  controller.zoom(0.5);
  EXPECT_NE(controller.camera().camera_to_world, scene.camera.camera_to_world);
  controller.reset();
  EXPECT_EQ(controller.camera().camera_to_world, scene.camera.camera_to_world);
}

TEST(OrbitCameraController, PivotLiesOnTheViewAxisInFrontOfTheCamera) {
  const Scene scene = room_spheres();
  const OrbitCameraController controller(scene.camera, scene);
  const glm::dvec3 to_pivot = controller.pivot() - scene.camera.position();
  EXPECT_GE(glm::length(to_pivot), kMinimumPivotDistance);
  EXPECT_NEAR(glm::dot(glm::normalize(to_pivot), glm::normalize(scene.camera.forward())), 1.0, 1e-12);
}

TEST(OrbitCameraController, OrbitKeepsTheDistanceAndLooksAtThePivot) {
  const Scene scene = room_spheres();
  OrbitCameraController controller(scene.camera, scene);
  const double distance = glm::length(controller.pivot() - scene.camera.position());
  controller.orbit(50.0, 20.0);
  const Camera camera = controller.camera();
  expect_rigid(camera);
  EXPECT_NEAR(glm::length(controller.pivot() - camera.position()), distance, 1e-9);
  EXPECT_NEAR(glm::dot(glm::normalize(controller.pivot() - camera.position()), camera.forward()), 1.0, 1e-12);
  EXPECT_EQ(camera.vertical_field_of_view, scene.camera.vertical_field_of_view);
  EXPECT_EQ(camera.near_plane, scene.camera.near_plane);
}

TEST(OrbitCameraController, YawMovesRightAndPitchMovesUp) {
  const Scene scene = room_spheres();
  OrbitCameraController controller(scene.camera, scene);
  controller.orbit(20.0, 0.0);
  const glm::dvec3 moved = controller.camera().position() - scene.camera.position();
  EXPECT_GT(glm::dot(moved, scene.camera.right()), 0.0);
  EXPECT_NEAR(moved.y, 0.0, 1e-9);  // yaw is about the world's up axis
  controller.reset();
  controller.orbit(0.0, 20.0);
  EXPECT_GT(controller.camera().position().y, scene.camera.position().y);
  // Pitch p lowers the view direction's elevation by exactly p degrees.
  EXPECT_NEAR(elevation_degrees(controller.camera().forward()), elevation_degrees(scene.camera.forward()) - 20.0, 1e-9);
}

TEST(OrbitCameraController, FullTurnReturnsAndPitchIsClamped) {
  const Scene scene = room_spheres();
  OrbitCameraController controller(scene.camera, scene);
  for (int step = 0; step < 8; ++step) controller.orbit(45.0, 0.0);
  EXPECT_NEAR(glm::length(controller.camera().position() - scene.camera.position()), 0.0, 1e-9);
  controller.orbit(0.0, 400.0);
  EXPECT_NEAR(elevation_degrees(controller.camera().forward()), -kMaximumElevationDegrees, 1e-9);
  controller.orbit(0.0, -800.0);
  EXPECT_NEAR(elevation_degrees(controller.camera().forward()), kMaximumElevationDegrees, 1e-9);
}

TEST(OrbitCameraController, ZoomScalesTheDistanceWithinItsLimits) {
  const Scene scene = room_spheres();
  OrbitCameraController controller(scene.camera, scene);
  const double distance = glm::length(controller.pivot() - scene.camera.position());
  controller.zoom(0.5);
  EXPECT_NEAR(glm::length(controller.pivot() - controller.camera().position()), 0.5 * distance, 1e-9);
  controller.zoom(1e-6);
  EXPECT_DOUBLE_EQ(controller.zoom_factor(), kMinimumZoom);
  controller.zoom(1e9);
  EXPECT_DOUBLE_EQ(controller.zoom_factor(), kMaximumZoom);
  EXPECT_THROW(controller.zoom(0.0), InvalidInput);
  EXPECT_THROW(controller.zoom(-1.0), InvalidInput);
  EXPECT_THROW(controller.orbit(NAN, 0.0), InvalidInput);
}

}  // namespace
}  // namespace shclip::host
