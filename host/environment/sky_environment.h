// The project's test environment, assets/environments/sky.exr (written by
// `shclip-make-environments --output-dir assets/environments`, tools/make_environments): a sky
// gradient with a soft sun, both polynomials in the direction, so the map is band-limited:
//   sky(w) = A + B w_y + C w_y^2           (order 3), through the colours at the nadir (w_y = -1),
//                                           the horizon (0) and the zenith (1);
//   sun(w) = S ((1 + w . s) / 2)^6          (order 7: a polynomial of degree 6 in w . s; half
//                                           its peak 38.6 degrees from s),
// with s at 50 degrees elevation and 60 degrees azimuth (environment_map.h's phi). At order M its
// SH expansion drops the sun's bands l >= M; at the default M = 5 those hold 1.3% of the sun's
// Legendre coefficient sum (a_5 = 0.0119, a_6 = 0.0011 of a_0 + ... + a_6 = 1).
#pragma once

#include <glm/vec3.hpp>

#include "rgb_image.h"

namespace shclip::host {

inline constexpr int kSkyEnvironmentWidth = 128;
inline constexpr int kSkyEnvironmentHeight = 64;
inline constexpr int kSkySunExponent = 6;

// The unit direction towards the sun's centre.
glm::dvec3 sky_sun_direction();
// sky(w) + sun(w) at a direction (any non-zero length).
glm::dvec3 sky_radiance(const glm::dvec3& direction);
// The lat-long image (environment_map.h's layout): sky_radiance at each pixel centre, in float.
RgbImage make_sky_environment_image(int width = kSkyEnvironmentWidth, int height = kSkyEnvironmentHeight);

}  // namespace shclip::host
