#include "environment_map.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "image_files.h"
#include "shclip/errors.h"
#include "sky_environment.h"

namespace shclip::host {
namespace {

std::string temporary_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("shclip_environment_map_test_" + name)).string();
}

TEST(EnvironmentMap, TextureCoordinatesFollowTheDocumentedConvention) {
  const auto near = [](glm::dvec3 a, glm::dvec3 b) { return glm::length(a - b) < 1e-12; };
  EXPECT_TRUE(near(environment_direction(0.3, 0.0), {0, 1, 0}));    // v = 0: the zenith (+y)
  EXPECT_TRUE(near(environment_direction(0.7, 1.0), {0, -1, 0}));   // v = 1: the nadir
  EXPECT_TRUE(near(environment_direction(0.0, 0.5), {1, 0, 0}));    // u = 0: +x
  EXPECT_TRUE(near(environment_direction(0.25, 0.5), {0, 0, -1}));  // u = 1/4: -z
  EXPECT_TRUE(near(environment_direction(0.5, 0.5), {-1, 0, 0}));
  EXPECT_TRUE(near(environment_direction(0.75, 0.5), {0, 0, 1}));
  for (double u : {0.01, 0.3, 0.62, 0.99})
    for (double v : {0.05, 0.4, 0.93}) {
      const glm::dvec2 back = environment_texture_coordinates(3.0 * environment_direction(u, v));
      EXPECT_NEAR(back.x, u, 1e-12);
      EXPECT_NEAR(back.y, v, 1e-12);
    }
}

TEST(EnvironmentMap, PixelSolidAnglesSumToTheSphere) {
  double sum = 0;
  for (int y = 0; y < 64; ++y) sum += 128 * environment_pixel_solid_angle(y, 128, 64);
  EXPECT_NEAR(sum, 4.0 * std::numbers::pi, 1e-12);
  // A row at the equator is larger than one at a pole, by the sine of the polar angle.
  EXPECT_GT(environment_pixel_solid_angle(31, 128, 64), 20.0 * environment_pixel_solid_angle(0, 128, 64));
}

TEST(EnvironmentMap, BilinearLookupHitsPixelCentresAndWrapsInAzimuth) {
  RgbImage image(8, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x)
      for (int c = 0; c < 3; ++c) image.at(x, y, c) = static_cast<float>(10 * y + x + 100 * c);
  const EnvironmentMap map = make_environment_map(image);
  EXPECT_NEAR(map.radiance(environment_direction(2.5 / 8, 1.5 / 4)).y, 100 + 12, 1e-9);
  // Halfway between the last and the first column (u = 0 = 1): the mean of columns 7 and 0.
  EXPECT_NEAR(map.radiance(environment_direction(0.0, 2.5 / 4)).x, 20 + 3.5, 1e-9);
  // Above the first row's centres: clamped to the first row (mean of columns 3 and 4 at u = 0.5).
  EXPECT_NEAR(map.radiance(environment_direction(0.5, 0.01)).z, 200 + 3.5, 1e-9);
  EXPECT_NEAR(map.radiance(environment_direction(0.5, (1.5 + 0.25) / 4)).x, 10.0 * 1.25 + 3.5, 1e-9);
}

TEST(EnvironmentMap, BadFilesAndImagesAreClearErrors) {
  try {
    load_environment_map("/nonexistent/sky.exr");
    FAIL() << "a missing file loaded";
  } catch (const ImageError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/sky.exr"), std::string::npos) << error.what();
  }
  const std::string square = temporary_path("square.exr");
  write_exr_image(square, RgbImage(16, 16));
  try {
    load_environment_map(square);
    FAIL() << "a square map loaded";
  } catch (const InvalidInput& error) {
    EXPECT_NE(std::string(error.what()).find("twice as wide"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find(square), std::string::npos) << error.what();
  }
  // One channel (a grey 32 x 16 map, binary PGM, which OpenImageIO reads): the channel check.
  const std::string grey = temporary_path("grey.pgm");
  std::ofstream(grey, std::ios::binary) << "P5\n32 16\n255\n" << std::string(32 * 16, '\x80');
  try {
    load_environment_map(grey);
    FAIL() << "a one-channel map loaded";
  } catch (const ImageError& error) {
    EXPECT_NE(std::string(error.what()).find("1 channel"), std::string::npos) << error.what();
  }
  RgbImage negative(8, 4);
  negative.at(3, 2, 1) = -1.0f;
  EXPECT_THROW(make_environment_map(negative), InvalidInput);
  std::filesystem::remove(square);
  std::filesystem::remove(grey);
}

// assets/environments/sky.exr is what sky_environment.h makes now (float EXR: exact).
TEST(EnvironmentMap, TheCommittedSkyIsUpToDate) {
  const EnvironmentMap committed = load_environment_map(std::string(SHCLIP_ENVIRONMENTS_DIRECTORY) + "/sky.exr");
  const RgbImage expected = make_sky_environment_image();
  ASSERT_EQ(committed.image.width, expected.width);
  ASSERT_EQ(committed.image.height, expected.height);
  EXPECT_EQ(committed.image.values, expected.values)
      << "assets/environments/sky.exr differs from sky_environment.h: run shclip-make-environments --output-dir "
         "assets/environments";
}

}  // namespace
}  // namespace shclip::host
