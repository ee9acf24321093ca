#include "image_comparison.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "shclip/errors.h"

namespace shclip::host {
namespace {

RgbImage gradient(int width, int height) {
  RgbImage image(width, height);
  for (std::size_t i = 0; i < image.values.size(); ++i) image.values[i] = 0.01f * static_cast<float>(i % 97);
  return image;
}

TEST(ImageComparison, IdenticalImagesHaveNoError) {
  const RgbImage image = gradient(6, 4);
  const ImageDifference difference = compare_images(image, image);
  EXPECT_EQ(difference.rmse, 0.0);
  EXPECT_EQ(difference.relative_rmse, 0.0);
  EXPECT_EQ(difference.max_abs_error, 0.0);
}

TEST(ImageComparison, OneWrongChannelGivesTheDocumentedFigures) {
  const RgbImage reference = gradient(6, 4);
  RgbImage image = reference;
  const float error = 0.5f;
  image.at(4, 2, 1) += error;
  const ImageDifference difference = compare_images(image, reference);
  const double sample_count = 3.0 * 6 * 4;
  EXPECT_NEAR(difference.rmse, error / std::sqrt(sample_count), 1e-7);
  EXPECT_NEAR(difference.max_abs_error, error, 1e-7);
  EXPECT_EQ(difference.max_error_x, 4);
  EXPECT_EQ(difference.max_error_y, 2);
  EXPECT_EQ(difference.max_error_channel, 1);
  double reference_squares = 0.0;
  for (const float v : reference.values) reference_squares += static_cast<double>(v) * v;
  EXPECT_NEAR(difference.relative_rmse, difference.rmse / std::sqrt(reference_squares / sample_count), 1e-12);
}

TEST(ImageComparison, BlackReferences) {
  const RgbImage black(3, 3);
  EXPECT_EQ(compare_images(black, black).relative_rmse, 0.0);
  RgbImage lit = black;
  lit.at(1, 1, 2) = 1.0f;
  EXPECT_TRUE(std::isinf(compare_images(lit, black).relative_rmse));
}

TEST(ImageComparison, RejectsMismatchedSizesAndNonFiniteValues) {
  EXPECT_THROW(compare_images(gradient(4, 3), gradient(3, 4)), InvalidInput);
  RgbImage broken = gradient(4, 3);
  broken.at(2, 1, 0) = std::numeric_limits<float>::quiet_NaN();
  try {
    compare_images(broken, gradient(4, 3));
    FAIL() << "a NaN was accepted";
  } catch (const InvalidInput& error) {
    EXPECT_NE(std::string(error.what()).find("image pixel (2, 1) channel 0 is not finite"), std::string::npos);
  }
  EXPECT_THROW(compare_images(gradient(4, 3), broken), InvalidInput);
}

// The masked form: errors outside the mask are ignored, the figures are over the selected pixels.
TEST(ImageComparison, MaskedComparisonCountsOnlyTheSelectedPixels) {
  const RgbImage reference = gradient(6, 4);
  RgbImage image = reference;
  image.at(1, 0, 0) += 2.0f;   // outside the mask: must not count
  image.at(4, 2, 1) += 0.5f;   // inside
  image.at(5, 3, 2) -= 0.25f;  // inside
  std::vector<bool> selected(6 * 4, false);
  for (int x = 2; x < 6; ++x) selected[static_cast<std::size_t>(2 * 6 + x)] = selected[static_cast<std::size_t>(3 * 6 + x)] = true;
  const ImageDifference difference = compare_images(image, reference, selected);
  EXPECT_EQ(difference.pixel_count, 8);
  EXPECT_NEAR(difference.rmse, std::sqrt((0.25 + 0.0625) / (3.0 * 8)), 1e-7);
  EXPECT_NEAR(difference.max_abs_error, 0.5, 1e-7);
  EXPECT_EQ(difference.max_error_x, 4);
  EXPECT_EQ(difference.max_error_y, 2);
  double reference_squares = 0.0;
  for (std::size_t p = 0; p < selected.size(); ++p)
    if (selected[p])
      for (int c = 0; c < 3; ++c) reference_squares += std::pow(static_cast<double>(reference.values[p * 3 + static_cast<std::size_t>(c)]), 2);
  EXPECT_NEAR(difference.relative_rmse, difference.rmse / std::sqrt(reference_squares / (3.0 * 8)), 1e-12);
  // The unmasked comparison sees the error outside the mask.
  EXPECT_NEAR(compare_images(image, reference).max_abs_error, 2.0, 1e-7);
  EXPECT_EQ(compare_images(image, reference).pixel_count, 24);
}

TEST(ImageComparison, MaskedComparisonRejectsAnEmptyOrMisSizedMask) {
  const RgbImage image = gradient(4, 3);
  try {
    compare_images(image, image, std::vector<bool>(12, false));
    FAIL() << "an empty selection was accepted";
  } catch (const InvalidInput& error) {
    EXPECT_NE(std::string(error.what()).find("selects no pixel"), std::string::npos) << error.what();
  }
  EXPECT_THROW(compare_images(image, image, std::vector<bool>(11, true)), InvalidInput);
}

}  // namespace
}  // namespace shclip::host
