// A linear RGB image in float: width x height pixels, three interleaved channels, row 0 at the
// top (the host's image convention: host/scene/camera.h).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "shclip/errors.h"

namespace shclip::host {

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<float> values;  // (y * width + x) * 3 + channel

  RgbImage() = default;
  // A black image; throws shclip::InvalidInput unless width and height are positive.
  RgbImage(int width_, int height_) : width(width_), height(height_) {
    if (width_ <= 0 || height_ <= 0) {
      throw InvalidInput("image size " + std::to_string(width_) + " x " + std::to_string(height_) +
                         " (both must be positive)");
    }
    values.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 3, 0.0f);
  }

  std::size_t index(int x, int y, int channel) const {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3 +
           static_cast<std::size_t>(channel);
  }
  float& at(int x, int y, int channel) { return values[index(x, y, channel)]; }
  float at(int x, int y, int channel) const { return values[index(x, y, channel)]; }
};

}  // namespace shclip::host
