#include "environment_map.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "image_files.h"
#include "shclip/errors.h"

namespace shclip::host {

EnvironmentMap make_environment_map(RgbImage image, const std::string& path) {
  const std::string name = path.empty() ? "environment map" : path;
  if (image.width != 2 * image.height)
    throw InvalidInput(name + ": " + std::to_string(image.width) + " x " + std::to_string(image.height) +
                       " pixels (a latitude-longitude map is twice as wide as it is high)");
  if (image.height < 2) throw InvalidInput(name + ": under 4 x 2 pixels");
  for (const float value : image.values)
    if (!std::isfinite(value) || value < 0.0f)
      throw InvalidInput(name + ": a negative or non-finite value (radiance is finite and >= 0)");
  return EnvironmentMap{path, std::move(image)};
}

EnvironmentMap load_environment_map(const std::string& path) { return make_environment_map(read_exr_image(path), path); }

glm::dvec3 environment_direction(double u, double v) {
  const double theta = std::numbers::pi * v, phi = 2.0 * std::numbers::pi * u;
  return {std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi)};
}

glm::dvec2 environment_texture_coordinates(const glm::dvec3& direction) {
  const glm::dvec3 unit = glm::normalize(direction);
  const double v = std::acos(std::clamp(unit.y, -1.0, 1.0)) / std::numbers::pi;
  double u = std::atan2(-unit.z, unit.x) / (2.0 * std::numbers::pi);
  if (u < 0.0) u += 1.0;
  if (u >= 1.0) u = 0.0;
  return {u, v};
}

double environment_pixel_solid_angle(int y, int width, int height) {
  const double top = std::numbers::pi * y / height, bottom = std::numbers::pi * (y + 1) / height;
  return 2.0 * std::numbers::pi / width * (std::cos(top) - std::cos(bottom));
}

glm::dvec3 EnvironmentMap::radiance(const glm::dvec3& direction) const {
  const glm::dvec2 uv = environment_texture_coordinates(direction);
  // Pixel centres sit at (x + 1/2) / W: continuous pixel coordinates minus 1/2.
  const double x = uv.x * image.width - 0.5, y = std::clamp(uv.y * image.height - 0.5, 0.0, image.height - 1.0);
  const double x_floor = std::floor(x), y_floor = std::floor(y);
  const double fx = x - x_floor, fy = y - y_floor;
  const int x0 = (static_cast<int>(x_floor) % image.width + image.width) % image.width;
  const int x1 = (x0 + 1) % image.width;
  const int y0 = static_cast<int>(y_floor), y1 = std::min(y0 + 1, image.height - 1);
  glm::dvec3 result(0.0);
  for (int c = 0; c < 3; ++c) {
    const double top = (1.0 - fx) * image.at(x0, y0, c) + fx * image.at(x1, y0, c);
    const double bottom = (1.0 - fx) * image.at(x0, y1, c) + fx * image.at(x1, y1, c);
    result[c] = (1.0 - fy) * top + fy * bottom;
  }
  return result;
}

}  // namespace shclip::host
