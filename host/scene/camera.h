// A pinhole camera (glTF perspective camera) and the view and projection matrices a rasteriser
// uses with it; the CPU ray caster (host/raycast/camera_rays.h) derives its rays from the same
// matrices, so a ray-cast G-buffer and a rasterised one agree pixel for pixel.
//
// Conventions:
//   - world: right-handed, y up (glTF). The camera looks down its local -Z axis, +Y is up, +X
//     right (glTF 2.0, "Cameras"). camera_to_world is rigid: the node's world transform with its
//     scale removed and its axes re-orthonormalised.
//   - image pixels: (x, y) with x to the right and y DOWN from the top row; pixel centres at
//     (x + 0.5, y + 0.5); aspect = width / height of the render (the file's aspectRatio is ignored).
//   - opengl_projection_matrix: OpenGL clip space (NDC x, y, z in [-1, 1], y up). Image pixel
//     (x, y) has NDC (2 (x + 0.5) / W - 1, 1 - 2 (y + 0.5) / H); OpenGL window row 0 is the bottom
//     row, so image row y is window row H - 1 - y (flip the rows of glReadPixels).
//   - vulkan_projection_matrix: Vulkan clip space (NDC z in [0, 1], y down, framebuffer row 0 at
//     the top). Image pixel (x, y) has NDC (2 (x + 0.5) / W - 1, 2 (y + 0.5) / H - 1): framebuffer
//     row y is image row y, with a positive-height viewport.
//   Both are the glTF specification's perspective matrices (finite zfar, or infinite when the
//   file gives none), the Vulkan one with y negated and depth remapped to [0, 1].
#pragma once

#include <string>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace shclip::host {

struct Camera {
  std::string name;
  glm::dmat4 camera_to_world{1.0};     // rigid: columns right (+X), up (+Y), backward (+Z), position
  double vertical_field_of_view = 0.8;  // yfov, radians, in (0, pi)
  double near_plane = 0.01;             // znear > 0
  double far_plane = 0.0;               // zfar > znear, or 0 for an infinite projection

  glm::dvec3 position() const { return glm::dvec3(camera_to_world[3]); }
  glm::dvec3 forward() const { return -glm::dvec3(camera_to_world[2]); }
  glm::dvec3 up() const { return glm::dvec3(camera_to_world[1]); }
  glm::dvec3 right() const { return glm::dvec3(camera_to_world[0]); }
  bool has_infinite_far_plane() const { return far_plane == 0.0; }

  glm::dmat4 view_matrix() const;  // world to camera: the inverse of camera_to_world
  glm::dmat4 opengl_projection_matrix(double aspect) const;
  glm::dmat4 vulkan_projection_matrix(double aspect) const;
};

// A camera from a world transform (any affine transform with a non-singular 3x3 part; scale and
// shear are removed) and glTF perspective parameters. Throws shclip::InvalidInput naming the bad
// parameter: yfov outside (0, pi), znear <= 0, zfar <= znear (zfar = 0 means infinite), or a
// singular or non-finite transform.
Camera make_perspective_camera(std::string name, const glm::dmat4& node_to_world,
                               double vertical_field_of_view, double near_plane, double far_plane);

// Normalised device coordinates (OpenGL convention, y up) of image pixel centre (x + 0.5, y + 0.5)
// in a width x height image whose row 0 is the top row. Fractional pixel positions are allowed.
glm::dvec2 opengl_ndc_of_pixel(double x, double y, int width, int height);

}  // namespace shclip::host
