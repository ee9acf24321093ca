#include "camera_rays.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "shclip/errors.h"

namespace shclip::host {
namespace {

using glm::dvec3;
using glm::dvec4;

Camera tilted_camera(double far_plane) {
  glm::dmat4 node = glm::translate(glm::dmat4(1.0), dvec3(0.5, 1.5, 4.0));
  node = glm::rotate(node, -0.3, dvec3(1, 0, 0));
  node = glm::rotate(node, 0.2, dvec3(0, 1, 0));
  return make_perspective_camera("c", node, 0.9, 0.05, far_plane);
}

// Where a rasteriser with these matrices puts a world point: window coordinates with y down from
// the top row (OpenGL: y_window = (ndc_y + 1) / 2 * H from the bottom; the image flips rows).
glm::dvec2 rasterised_image_position(const glm::dmat4& projection, const glm::dmat4& view, dvec3 point, int width,
                                     int height) {
  const dvec4 clip = projection * view * dvec4(point, 1.0);
  const double ndc_x = clip.x / clip.w, ndc_y = clip.y / clip.w;
  const double window_x = (ndc_x + 1.0) / 2.0 * width;
  const double window_y_from_bottom = (ndc_y + 1.0) / 2.0 * height;
  return {window_x, height - window_y_from_bottom};
}

TEST(CameraRays, EveryRayProjectsBackToItsPixelCentre) {
  const int width = 7, height = 5;
  for (const double far_plane : {0.0, 30.0}) {
    const Camera camera = tilted_camera(far_plane);
    const PrimaryRays rays(camera, width, height);
    const glm::dmat4 vulkan = camera.vulkan_projection_matrix(static_cast<double>(width) / height);
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const Ray ray = rays.ray_through_pixel(x, y);
        EXPECT_NEAR(glm::length(ray.direction), 1.0, 1e-15);
        for (const double t : {ray.t_min, 1.0, 12.0}) {
          const dvec3 point = ray.origin + t * ray.direction;
          const glm::dvec2 image = rasterised_image_position(rays.projection_matrix(), rays.view_matrix(), point, width, height);
          EXPECT_NEAR(image.x, x + 0.5, 1e-9);
          EXPECT_NEAR(image.y, y + 0.5, 1e-9);
          // Vulkan: NDC y points down, framebuffer row 0 at the top: no flip.
          const dvec4 clip = vulkan * rays.view_matrix() * dvec4(point, 1.0);
          EXPECT_NEAR((clip.y / clip.w + 1.0) / 2.0 * height, y + 0.5, 1e-9);
        }
      }
    }
  }
}

TEST(CameraRays, RaysStartAtTheNearPlaneAndEndAtTheFarPlane) {
  const Camera camera = tilted_camera(30.0);
  const PrimaryRays rays(camera, 6, 4);
  for (const auto& [x, y] : {std::pair{0.0, 0.0}, std::pair{5.0, 3.0}, std::pair{2.5, 1.5}}) {
    const Ray ray = rays.ray_through_pixel(x, y);
    EXPECT_EQ(ray.origin, camera.position());
    const dvec3 near_point = dvec3(rays.view_matrix() * dvec4(ray.origin + ray.t_min * ray.direction, 1.0));
    const dvec3 far_point = dvec3(rays.view_matrix() * dvec4(ray.origin + ray.t_max * ray.direction, 1.0));
    EXPECT_NEAR(near_point.z, -camera.near_plane, 1e-12);
    EXPECT_NEAR(far_point.z, -camera.far_plane, 1e-9);
  }
  // The exact centre of the image (between the middle pixels) looks straight ahead.
  const Ray centre = rays.ray_through_pixel(2.5, 1.5);
  EXPECT_NEAR(glm::dot(centre.direction, camera.forward()), 1.0, 1e-14);
  EXPECT_TRUE(std::isinf(PrimaryRays(tilted_camera(0.0), 6, 4).ray_through_pixel(0, 0).t_max));
}

TEST(CameraRays, TopLeftPixelLooksUpAndLeft) {
  const Camera camera = make_perspective_camera("c", glm::dmat4(1.0), 1.0, 0.1, 0.0);
  const Ray ray = PrimaryRays(camera, 4, 4).ray_through_pixel(0, 0);
  EXPECT_LT(ray.direction.x, 0.0);
  EXPECT_GT(ray.direction.y, 0.0);
  EXPECT_LT(ray.direction.z, 0.0);
}

TEST(CameraRays, RejectsAnEmptyImage) {
  const Camera camera = make_perspective_camera("c", glm::dmat4(1.0), 1.0, 0.1, 0.0);
  EXPECT_THROW(PrimaryRays(camera, 0, 4), InvalidInput);
  EXPECT_THROW(PrimaryRays(camera, 4, -1), InvalidInput);
}

}  // namespace
}  // namespace shclip::host
