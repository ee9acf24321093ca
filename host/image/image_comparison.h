// Error metrics between a rendered image and a reference of the same size, on LINEAR values, per
// channel (each of R, G, B counts as one sample; no luminance weighting, no tone mapping):
//   rmse            sqrt( sum over pixels p and channels c of (image - reference)^2 / (3 W H) )
//   relative_rmse   rmse / sqrt( sum of reference^2 / (3 W H) )  (infinity when the reference is
//                   black and the image is not; 0 when both are black)
//   max_abs_error   max |image - reference| over pixels and channels, and where it occurs.
// Throws shclip::InvalidInput when the sizes differ or a value is not finite (naming the pixel),
// so a NaN from a renderer is never averaged away.
// The masked form takes the same figures over the selected pixels only (selected[y * W + x]; W H
// above becomes the number of selected pixels); it throws InvalidInput when the mask's size is not
// W H or it selects no pixel (an empty selection has no error to report, and 0 would be a lie).
#pragma once

#include <vector>

#include "rgb_image.h"

namespace shclip::host {

struct ImageDifference {
  double rmse = 0.0;
  double relative_rmse = 0.0;
  double max_abs_error = 0.0;
  int max_error_x = 0;  // the pixel and channel of max_abs_error (the first one, in row order)
  int max_error_y = 0;
  int max_error_channel = 0;
  long long pixel_count = 0;  // the pixels compared (all of them, or the mask's selection)
};

ImageDifference compare_images(const RgbImage& image, const RgbImage& reference);
ImageDifference compare_images(const RgbImage& image, const RgbImage& reference, const std::vector<bool>& selected);

}  // namespace shclip::host
