#include "error_heat_map.h"

#include <gtest/gtest.h>

#include "shclip/errors.h"

namespace shclip::host {
namespace {

TEST(ErrorHeatMap, ScaleIsTheLargestMaxChannelErrorAndTheBarIsBelow) {
  RgbImage image(8, 4), reference(8, 4);
  image.at(2, 1, 1) = 0.5f;   // a green-only error: max channel 0.5
  image.at(5, 3, 0) = 0.25f;
  const ErrorHeatMap map = make_error_heat_map(image, reference);
  EXPECT_DOUBLE_EQ(map.scale, 0.5);
  EXPECT_DOUBLE_EQ(map.max_error, 0.5);
  EXPECT_NEAR(map.mean_error, 0.75 / 32.0, 1e-12);
  EXPECT_GT(map.image.height, 4);
  EXPECT_EQ(map.image.width, 8);
  // The largest error is the top of the ramp, no error is black.
  const glm::vec3 top = heat_map_colour(1.0);
  for (int c = 0; c < 3; ++c) {
    EXPECT_FLOAT_EQ(map.image.at(2, 1, c), top[c]);
    EXPECT_FLOAT_EQ(map.image.at(0, 0, c), 0.0f);
  }
}

TEST(ErrorHeatMap, FixedScaleClampsAndRampRises) {
  RgbImage image(4, 4), reference(4, 4);
  image.at(0, 0, 2) = 3.0f;
  const ErrorHeatMap map = make_error_heat_map(image, reference, 1.0);
  EXPECT_DOUBLE_EQ(map.scale, 1.0);
  EXPECT_DOUBLE_EQ(map.max_error, 3.0);
  double previous = -1;
  for (int k = 0; k <= 16; ++k) {
    const glm::vec3 colour = heat_map_colour(k / 16.0);
    const double brightness = colour.x + colour.y + colour.z;
    EXPECT_GT(brightness, previous);
    previous = brightness;
  }
  EXPECT_EQ(heat_map_scale_label(0.0123456), "0.0123");
}

TEST(ErrorHeatMap, RejectsMismatchedSizes) {
  EXPECT_THROW(make_error_heat_map(RgbImage(4, 4), RgbImage(4, 5)), InvalidInput);
}

}  // namespace
}  // namespace shclip::host
