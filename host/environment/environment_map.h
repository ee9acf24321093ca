// An environment map: the radiance arriving from infinitely far away along every direction, read
// from a latitude-longitude (equirectangular) image through OpenImageIO (EXR, HDR, ...), linear RGB.
//
// Layout and direction convention (host/environment/README.md). World +y is up (glTF). A map is
// W x H pixels with W = 2 H, row 0 at the top. Texture coordinates (u, v) in [0, 1]^2 map to
//   theta = pi v        (the polar angle from +y: v = 0 is the zenith, v = 1 the nadir)
//   phi   = 2 pi u      (the azimuth, right-handed about +y, from +x: u = 1/4 is -z)
//   direction = (sin theta cos phi, cos theta, -sin theta sin phi)
// (the rotation by phi about +y of (sin theta, cos theta, 0)). Pixel (x, y) covers u in
// [x / W, (x + 1) / W] and v in [y / H, (y + 1) / H]; its value is the radiance at its centre.
// Between centres the map is interpolated bilinearly in (u, v), wrapping in u and clamping in v
// (the first and last rows hold the values nearest the poles).
#pragma once

#include <string>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "rgb_image.h"

namespace shclip::host {

struct EnvironmentMap {
  std::string path;  // the file it was read from (for messages); empty for a map made in memory
  RgbImage image;    // W x H, W = 2 H, linear RGB radiance, row 0 at the top

  // The bilinear radiance (see above) along a direction (any non-zero length).
  glm::dvec3 radiance(const glm::dvec3& direction) const;
};

// Reads a lat-long map. Throws ImageError naming the file for a missing or unreadable file or one
// with fewer than 3 channels (the first three are R, G, B; an alpha channel is ignored), and
// InvalidInput (naming the file) for a width that is not twice the height, a map under 4 x 2
// pixels or a negative or non-finite value.
EnvironmentMap load_environment_map(const std::string& path);
// The same checks on an image made in memory (path names it in messages).
EnvironmentMap make_environment_map(RgbImage image, const std::string& path = "");

// The unit direction of texture coordinates (u, v), and back (u in [0, 1), v in [0, 1]).
glm::dvec3 environment_direction(double u, double v);
glm::dvec2 environment_texture_coordinates(const glm::dvec3& direction);

// The solid angle of any pixel of row y of a width x height map: (2 pi / width) (cos theta_top -
// cos theta_bottom), exactly; the rows sum to 4 pi.
double environment_pixel_solid_angle(int y, int width, int height);

}  // namespace shclip::host
