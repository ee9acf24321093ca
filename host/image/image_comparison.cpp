#include "image_comparison.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "shclip/errors.h"

namespace shclip::host {
namespace {

void require_finite(const RgbImage& image, const char* which) {
  for (std::size_t i = 0; i < image.values.size(); ++i) {
    if (!std::isfinite(image.values[i])) {
      const std::size_t pixel = i / 3;
      throw InvalidInput(std::string(which) + " pixel (" + std::to_string(pixel % static_cast<std::size_t>(image.width)) +
                         ", " + std::to_string(pixel / static_cast<std::size_t>(image.width)) + ") channel " +
                         std::to_string(i % 3) + " is not finite");
    }
  }
}

}  // namespace

ImageDifference compare_images(const RgbImage& image, const RgbImage& reference) {
  return compare_images(image, reference,
                        std::vector<bool>(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height), true));
}

ImageDifference compare_images(const RgbImage& image, const RgbImage& reference, const std::vector<bool>& selected) {
  if (image.width != reference.width || image.height != reference.height ||
      image.values.size() != reference.values.size()) {
    throw InvalidInput("image sizes differ: " + std::to_string(image.width) + " x " + std::to_string(image.height) +
                       " against the reference's " + std::to_string(reference.width) + " x " +
                       std::to_string(reference.height));
  }
  if (image.values.empty()) throw InvalidInput("the images are empty");
  if (selected.size() != image.values.size() / 3)
    throw InvalidInput("the pixel mask has " + std::to_string(selected.size()) + " entries for " +
                       std::to_string(image.values.size() / 3) + " pixels");
  require_finite(image, "image");
  require_finite(reference, "reference");
  ImageDifference difference;
  double squared_error_sum = 0.0;
  double squared_reference_sum = 0.0;
  std::size_t max_index = 0;
  bool none_selected = true;
  for (std::size_t i = 0; i < image.values.size(); ++i) {
    if (!selected[i / 3]) continue;
    const double error = static_cast<double>(image.values[i]) - static_cast<double>(reference.values[i]);
    squared_error_sum += error * error;
    squared_reference_sum += static_cast<double>(reference.values[i]) * static_cast<double>(reference.values[i]);
    if (none_selected || std::abs(error) > difference.max_abs_error) {
      difference.max_abs_error = std::abs(error);
      max_index = i;
      none_selected = false;
    }
  }
  if (none_selected) throw InvalidInput("the pixel mask selects no pixel");
  const double count = static_cast<double>(std::count(selected.begin(), selected.end(), true)) * 3.0;
  difference.pixel_count = static_cast<long long>(count / 3.0);
  difference.rmse = std::sqrt(squared_error_sum / count);
  const double reference_rms = std::sqrt(squared_reference_sum / count);
  difference.relative_rmse = reference_rms > 0.0 ? difference.rmse / reference_rms
                             : difference.rmse > 0.0 ? std::numeric_limits<double>::infinity()
                                                     : 0.0;
  const std::size_t pixel = max_index / 3;
  difference.max_error_x = static_cast<int>(pixel % static_cast<std::size_t>(image.width));
  difference.max_error_y = static_cast<int>(pixel / static_cast<std::size_t>(image.width));
  difference.max_error_channel = static_cast<int>(max_index % 3);
  return difference;
}

}  // namespace shclip::host
