#include "camera.h"

#include <cmath>
#include <numbers>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "shclip/errors.h"

namespace shclip::host {
namespace {

bool is_finite(const glm::dmat4& matrix) {
  for (int column = 0; column < 4; ++column) {
    for (int row = 0; row < 4; ++row) {
      if (!std::isfinite(matrix[column][row])) return false;
    }
  }
  return true;
}

}  // namespace

Camera make_perspective_camera(std::string name, const glm::dmat4& node_to_world,
                               double vertical_field_of_view, double near_plane, double far_plane) {
  if (!(vertical_field_of_view > 0.0 && vertical_field_of_view < std::numbers::pi)) {
    throw InvalidInput("yfov is " + std::to_string(vertical_field_of_view) + " (must be in (0, pi))");
  }
  if (!(near_plane > 0.0) || !std::isfinite(near_plane)) {
    throw InvalidInput("znear is " + std::to_string(near_plane) + " (must be > 0)");
  }
  if (!(far_plane == 0.0 || (far_plane > near_plane && std::isfinite(far_plane)))) {
    throw InvalidInput("zfar is " + std::to_string(far_plane) + " (must exceed znear " +
                       std::to_string(near_plane) + ")");
  }
  if (!is_finite(node_to_world)) throw InvalidInput("the camera's world transform is not finite");
  // Gram-Schmidt from the viewing axis: keep -Z (where the camera looks) exactly, then +Y.
  const glm::dvec3 backward_axis(node_to_world[2]);
  const glm::dvec3 up_axis(node_to_world[1]);
  const double backward_length = glm::length(backward_axis);
  const glm::dvec3 backward = backward_axis / backward_length;
  const glm::dvec3 up_rejected = up_axis - glm::dot(up_axis, backward) * backward;
  const double up_length = glm::length(up_rejected);
  if (!(backward_length > 0.0) || !(up_length > 1e-12 * glm::length(up_axis))) {
    throw InvalidInput("the camera's world transform is singular");
  }
  const glm::dvec3 up = up_rejected / up_length;
  const glm::dvec3 right = glm::cross(up, backward);

  Camera camera;
  camera.name = std::move(name);
  camera.camera_to_world = glm::dmat4(glm::dvec4(right, 0.0), glm::dvec4(up, 0.0),
                                      glm::dvec4(backward, 0.0), node_to_world[3]);
  camera.camera_to_world[3].w = 1.0;
  camera.vertical_field_of_view = vertical_field_of_view;
  camera.near_plane = near_plane;
  camera.far_plane = far_plane;
  return camera;
}

glm::dmat4 Camera::view_matrix() const {
  // The inverse of a rigid transform [R | p] is [R^T | -R^T p].
  const glm::dmat3 rotation(camera_to_world);
  const glm::dmat3 inverse_rotation = glm::transpose(rotation);
  glm::dmat4 view(inverse_rotation);
  view[3] = glm::dvec4(-(inverse_rotation * position()), 1.0);
  return view;
}

// glTF 2.0 specification, Sec. 3.10.3 "Projection Matrices" (column-major: m[column][row]).
glm::dmat4 Camera::opengl_projection_matrix(double aspect) const {
  const double focal = 1.0 / std::tan(0.5 * vertical_field_of_view);
  glm::dmat4 projection(0.0);
  projection[0][0] = focal / aspect;
  projection[1][1] = focal;
  projection[2][3] = -1.0;
  if (has_infinite_far_plane()) {
    projection[2][2] = -1.0;
    projection[3][2] = -2.0 * near_plane;
  } else {
    projection[2][2] = (far_plane + near_plane) / (near_plane - far_plane);
    projection[3][2] = 2.0 * far_plane * near_plane / (near_plane - far_plane);
  }
  return projection;
}

// The OpenGL matrix with clip y negated (Vulkan's NDC y points down) and clip z mapped from
// [-w, w] to [0, w]: z' = (z + w) / 2.
glm::dmat4 Camera::vulkan_projection_matrix(double aspect) const {
  glm::dmat4 projection = opengl_projection_matrix(aspect);
  for (int column = 0; column < 4; ++column) {
    projection[column][1] = -projection[column][1];
    projection[column][2] = 0.5 * (projection[column][2] + projection[column][3]);
  }
  return projection;
}

glm::dvec2 opengl_ndc_of_pixel(double x, double y, int width, int height) {
  return glm::dvec2(2.0 * (x + 0.5) / width - 1.0, 1.0 - 2.0 * (y + 0.5) / height);
}

}  // namespace shclip::host
