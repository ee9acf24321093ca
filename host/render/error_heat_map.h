// A heat map of the error of a render against a reference, with a colour bar and its scale.
//
// Per pixel the error is the largest channel of |image - reference| (linear radiance, W/(m^2 sr);
// the max channel rather than luminance, so an error in one channel alone is never hidden). It is
// divided by the scale (by default the image's largest error, so the map always spans the full
// ramp) and coloured by heat_map_colour: black (0), blue, magenta, orange, pale yellow (>= scale).
// Below the map: a gap row, a colour bar from 0 (left) to the scale (right), and under it the
// labels "0" and the scale (printf %.3g) drawn in a 3 x 5 pixel font (scaled up with the width),
// so the image documents its own scale. The image is display-referred: write it to PNG with
// ToneCurve::clamp (already in [0, 1]).
#pragma once

#include <string>

#include <glm/vec3.hpp>

#include "rgb_image.h"

namespace shclip::host {

struct ErrorHeatMap {
  RgbImage image;          // the map, then the colour bar and its labels below (taller than the input)
  double scale = 0;        // the error at the bar's right end
  double max_error = 0;    // the largest per-pixel error
  double mean_error = 0;   // the mean per-pixel error
};

// Throws InvalidInput when the sizes differ, a value is not finite, or scale < 0 (0 = automatic).
ErrorHeatMap make_error_heat_map(const RgbImage& image, const RgbImage& reference, double scale = 0);

// The ramp at t (clamped to [0, 1]).
glm::vec3 heat_map_colour(double t);

// The label text of a scale, as drawn under the bar: printf "%.3g".
std::string heat_map_scale_label(double scale);

}  // namespace shclip::host
