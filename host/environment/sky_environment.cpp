#include "sky_environment.h"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "environment_map.h"

namespace shclip::host {
namespace {

const glm::dvec3 kNadir(0.30, 0.25, 0.20), kHorizon(0.80, 0.85, 0.90), kZenith(0.25, 0.45, 1.00);
const glm::dvec3 kSunPeak(6.0, 5.0, 3.5);
constexpr double kSunElevationDegrees = 50.0, kSunAzimuthDegrees = 60.0;

}  // namespace

glm::dvec3 sky_sun_direction() {
  const double elevation = kSunElevationDegrees * std::numbers::pi / 180.0;
  const double azimuth = kSunAzimuthDegrees * std::numbers::pi / 180.0;
  // environment_direction(u, v) with theta = pi/2 - elevation, phi = azimuth.
  return {std::cos(elevation) * std::cos(azimuth), std::sin(elevation), -std::cos(elevation) * std::sin(azimuth)};
}

glm::dvec3 sky_radiance(const glm::dvec3& direction) {
  const glm::dvec3 w = glm::normalize(direction);
  // The quadratic through the nadir, horizon and zenith colours.
  const glm::dvec3 linear = 0.5 * (kZenith - kNadir), quadratic = 0.5 * (kZenith + kNadir) - kHorizon;
  const glm::dvec3 sky = kHorizon + linear * w.y + quadratic * (w.y * w.y);
  const double sun = std::pow(0.5 * (1.0 + glm::dot(w, sky_sun_direction())), kSkySunExponent);
  return sky + kSunPeak * sun;
}

RgbImage make_sky_environment_image(int width, int height) {
  RgbImage image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const glm::dvec3 value = sky_radiance(environment_direction((x + 0.5) / width, (y + 0.5) / height));
      for (int c = 0; c < 3; ++c) image.at(x, y, c) = static_cast<float>(value[c]);
    }
  return image;
}

}  // namespace shclip::host
