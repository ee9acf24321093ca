// Primary rays through pixel centres, derived from the camera's view and OpenGL projection
// matrices (host/scene/camera.h) so that they see exactly what a rasteriser using those matrices
// draws: image pixel (x, y), row 0 at the top, has NDC (2 (x + 0.5) / W - 1, 1 - 2 (y + 0.5) / H);
// the ray starts at the camera position, its unit direction points at the pixel's unprojected
// point on the near plane, and t runs from that near-plane point (t_min, a rasteriser's near clip)
// to the far plane (t_max; infinite for an infinite projection).
#pragma once

#include <glm/mat4x4.hpp>

#include "camera.h"
#include "ray.h"

namespace shclip::host {

class PrimaryRays {
 public:
  PrimaryRays(const Camera& camera, int width, int height);  // throws InvalidInput for a bad size

  // x, y may be fractional: (x, y) = (3, 5) is the centre of pixel (3, 5) (its corner is (2.5, 4.5)).
  Ray ray_through_pixel(double x, double y) const;

  const glm::dmat4& view_matrix() const { return view_; }
  const glm::dmat4& projection_matrix() const { return projection_; }  // OpenGL convention
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  glm::dmat4 view_;
  glm::dmat4 projection_;
  glm::dmat4 inverse_view_projection_;
  glm::dvec3 eye_;
  double far_over_near_ = 0.0;  // 0 for an infinite far plane
  int width_;
  int height_;
};

}  // namespace shclip::host
