#include "camera.h"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <gtest/gtest.h>

#include "shclip/errors.h"

namespace shclip::host {
namespace {

using glm::dvec3;
using glm::dvec4;

glm::dvec3 project(const glm::dmat4& projection, const glm::dmat4& view, const dvec3& point) {
  const dvec4 clip = projection * view * dvec4(point, 1.0);
  return dvec3(clip) / clip.w;
}

// A camera node translated and rotated, with a non-uniform scale the camera must drop.
glm::dmat4 awkward_node_transform() {
  glm::dmat4 transform = glm::translate(glm::dmat4(1.0), dvec3(1.0, 2.0, 3.0));
  transform = glm::rotate(transform, 0.7, glm::normalize(dvec3(1.0, -2.0, 0.5)));
  return glm::scale(transform, dvec3(2.0, 0.5, 3.0));
}

TEST(Camera, IdentityNodeLooksDownMinusZWithYUp) {
  const Camera camera = make_perspective_camera("c", glm::dmat4(1.0), 1.0, 0.1, 100.0);
  EXPECT_EQ(camera.forward(), dvec3(0, 0, -1));
  EXPECT_EQ(camera.up(), dvec3(0, 1, 0));
  EXPECT_EQ(camera.right(), dvec3(1, 0, 0));
  EXPECT_EQ(camera.position(), dvec3(0, 0, 0));
}

TEST(Camera, ViewMatrixIsTheInverseOfTheRigidCameraFrame) {
  const glm::dmat4 node = awkward_node_transform();
  const Camera camera = make_perspective_camera("c", node, 1.0, 0.1, 0.0);
  EXPECT_NEAR(glm::length(camera.right()), 1.0, 1e-15);
  EXPECT_NEAR(glm::dot(camera.right(), camera.up()), 0.0, 1e-15);
  EXPECT_NEAR(glm::dot(camera.up(), camera.forward()), 0.0, 1e-15);
  // The viewing axis is the node's -Z, whatever the scale.
  const dvec3 node_forward = -glm::normalize(dvec3(node[2]));
  EXPECT_NEAR(glm::length(camera.forward() - node_forward), 0.0, 1e-15);
  const glm::dmat4 product = camera.view_matrix() * camera.camera_to_world;
  for (int column = 0; column < 4; ++column) {
    for (int row = 0; row < 4; ++row) EXPECT_NEAR(product[column][row], column == row ? 1.0 : 0.0, 1e-14);
  }
  EXPECT_NEAR(glm::length(dvec3(camera.view_matrix() * dvec4(camera.position(), 1.0))), 0.0, 1e-14);
}

TEST(Camera, OpenGlProjectionMapsTheFrustumToTheNdcCube) {
  const double yfov = 0.9, aspect = 16.0 / 9.0, near = 0.1, far = 50.0;
  const Camera camera = make_perspective_camera("c", awkward_node_transform(), yfov, near, far);
  const glm::dmat4 projection = camera.opengl_projection_matrix(aspect);
  const glm::dmat4 view = camera.view_matrix();
  const double half_height = std::tan(yfov / 2);
  const auto point_at = [&](double x_ndc, double y_ndc, double depth) {
    return camera.position() + depth * (camera.forward() + y_ndc * half_height * camera.up() +
                                        x_ndc * half_height * aspect * camera.right());
  };
  // Top right corner on the near plane, bottom left on the far plane, the centre in between.
  const dvec3 top_right = project(projection, view, point_at(1, 1, near));
  EXPECT_NEAR(top_right.x, 1.0, 1e-12);
  EXPECT_NEAR(top_right.y, 1.0, 1e-12);
  EXPECT_NEAR(top_right.z, -1.0, 1e-12);
  const dvec3 bottom_left = project(projection, view, point_at(-1, -1, far));
  EXPECT_NEAR(bottom_left.x, -1.0, 1e-12);
  EXPECT_NEAR(bottom_left.y, -1.0, 1e-12);
  EXPECT_NEAR(bottom_left.z, 1.0, 1e-10);
  const dvec3 centre = project(projection, view, point_at(0.25, -0.5, 3.0));
  EXPECT_NEAR(centre.x, 0.25, 1e-12);
  EXPECT_NEAR(centre.y, -0.5, 1e-12);
}

TEST(Camera, VulkanProjectionFlipsYAndMapsDepthToZeroOne) {
  const double aspect = 1.5, near = 0.2, far = 20.0;
  const Camera camera = make_perspective_camera("c", awkward_node_transform(), 1.1, near, far);
  const glm::dmat4 view = camera.view_matrix();
  for (const double depth : {near, 1.0, far}) {
    const dvec3 point = camera.position() + depth * camera.forward() + 0.1 * depth * camera.up();
    const dvec3 gl = project(camera.opengl_projection_matrix(aspect), view, point);
    const dvec3 vulkan = project(camera.vulkan_projection_matrix(aspect), view, point);
    EXPECT_NEAR(vulkan.x, gl.x, 1e-14);
    EXPECT_NEAR(vulkan.y, -gl.y, 1e-14);
    EXPECT_NEAR(vulkan.z, (gl.z + 1.0) / 2.0, 1e-12);
  }
  const dvec3 on_near = project(camera.vulkan_projection_matrix(aspect), view, camera.position() + near * camera.forward());
  EXPECT_NEAR(on_near.z, 0.0, 1e-12);
}

TEST(Camera, InfiniteProjectionApproachesTheFarEndOfTheDepthRange) {
  const Camera camera = make_perspective_camera("c", glm::dmat4(1.0), 1.0, 0.5, 0.0);
  ASSERT_TRUE(camera.has_infinite_far_plane());
  const glm::dmat4 gl = camera.opengl_projection_matrix(1.0);
  const glm::dmat4 vulkan = camera.vulkan_projection_matrix(1.0);
  EXPECT_NEAR(project(gl, camera.view_matrix(), {0, 0, -0.5}).z, -1.0, 1e-14);
  EXPECT_NEAR(project(vulkan, camera.view_matrix(), {0, 0, -0.5}).z, 0.0, 1e-14);
  // z_ndc = 1 - 2 near / depth (OpenGL) and 1 - near / depth (Vulkan).
  EXPECT_NEAR(project(gl, camera.view_matrix(), {0, 0, -5e5}).z, 1.0 - 2 * 0.5 / 5e5, 1e-12);
  EXPECT_NEAR(project(vulkan, camera.view_matrix(), {0, 0, -5e5}).z, 1.0 - 0.5 / 5e5, 1e-12);
}

TEST(Camera, PixelZeroZeroIsTheTopLeftPixel) {
  const glm::dvec2 top_left = opengl_ndc_of_pixel(0, 0, 4, 2);
  EXPECT_DOUBLE_EQ(top_left.x, -0.75);
  EXPECT_DOUBLE_EQ(top_left.y, 0.5);
  const glm::dvec2 bottom_right = opengl_ndc_of_pixel(3, 1, 4, 2);
  EXPECT_DOUBLE_EQ(bottom_right.x, 0.75);
  EXPECT_DOUBLE_EQ(bottom_right.y, -0.5);
}

TEST(Camera, RejectsBadParameters) {
  const glm::dmat4 identity(1.0);
  EXPECT_THROW(make_perspective_camera("c", identity, 0.0, 0.1, 0.0), InvalidInput);
  EXPECT_THROW(make_perspective_camera("c", identity, std::numbers::pi, 0.1, 0.0), InvalidInput);
  EXPECT_THROW(make_perspective_camera("c", identity, 1.0, 0.0, 0.0), InvalidInput);
  EXPECT_THROW(make_perspective_camera("c", identity, 1.0, 1.0, 0.5), InvalidInput);
  EXPECT_THROW(make_perspective_camera("c", glm::dmat4(0.0), 1.0, 0.1, 0.0), InvalidInput);
  glm::dmat4 flat(1.0);
  flat[1] = flat[2];  // +Y along +Z: no up direction left
  EXPECT_THROW(make_perspective_camera("c", flat, 1.0, 0.1, 0.0), InvalidInput);
}

}  // namespace
}  // namespace shclip::host
