#include "camera_rays.h"

#include <limits>
#include <string>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "shclip/errors.h"

namespace shclip::host {

PrimaryRays::PrimaryRays(const Camera& camera, int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    throw InvalidInput("render size " + std::to_string(width) + " x " + std::to_string(height) +
                       " (both must be positive)");
  }
  view_ = camera.view_matrix();
  projection_ = camera.opengl_projection_matrix(static_cast<double>(width) / height);
  inverse_view_projection_ = glm::inverse(projection_ * view_);
  eye_ = camera.position();
  far_over_near_ = camera.has_infinite_far_plane() ? 0.0 : camera.far_plane / camera.near_plane;
}

Ray PrimaryRays::ray_through_pixel(double x, double y) const {
  const glm::dvec2 ndc = opengl_ndc_of_pixel(x, y, width_, height_);
  // NDC z = -1 is the near plane in the OpenGL convention.
  const glm::dvec4 homogeneous = inverse_view_projection_ * glm::dvec4(ndc.x, ndc.y, -1.0, 1.0);
  const glm::dvec3 near_point = glm::dvec3(homogeneous) / homogeneous.w;
  const glm::dvec3 offset = near_point - eye_;
  const double near_distance = glm::length(offset);
  Ray ray;
  ray.origin = eye_;
  ray.direction = offset / near_distance;
  ray.t_min = near_distance;
  // The near and far planes are parallel, so the far plane lies far / near times further along the ray.
  ray.t_max = far_over_near_ > 0.0 ? near_distance * far_over_near_ : std::numeric_limits<double>::infinity();
  return ray;
}

}  // namespace shclip::host
