#include "image_files.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <unistd.h>

namespace shclip::host {
namespace {

// A scratch folder per test, removed afterwards.
class ImageFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("shclip_image_files_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }
  std::string path(const std::string& name) const { return (folder_ / name).string(); }

  std::filesystem::path folder_;
};

// Not square (a transposition would show), values from 1e-6 to 1e4 and exact zeros.
RgbImage test_image() {
  RgbImage image(5, 3);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        image.at(x, y, c) = (x + y + c) % 4 == 0 ? 0.0f : std::pow(10.0f, static_cast<float>(x - 2 * y + c) - 1.0f) / 3.0f;
      }
    }
  }
  return image;
}

std::string error_message(const std::function<void()>& action) {
  try {
    action();
  } catch (const ImageError& error) {
    return error.what();
  }
  return "";
}

TEST_F(ImageFiles, ExrRoundTripIsBitExact) {
  const RgbImage image = test_image();
  write_exr_image(path("round_trip.exr"), image);
  const RgbImage back = read_exr_image(path("round_trip.exr"));
  EXPECT_EQ(back.width, image.width);
  EXPECT_EQ(back.height, image.height);
  EXPECT_EQ(back.values, image.values);
}

TEST_F(ImageFiles, PngHoldsTheToneMappedBytes) {
  const RgbImage image = test_image();
  const ToneMapping tone_mapping{2.0f, ToneCurve::aces_fitted};
  write_png_image(path("tone_mapped.png"), image, tone_mapping);
  auto input = OIIO::ImageInput::open(path("tone_mapped.png"));
  ASSERT_TRUE(input);
  ASSERT_EQ(input->spec().width, image.width);
  ASSERT_EQ(input->spec().height, image.height);
  ASSERT_EQ(input->spec().nchannels, 3);
  std::vector<std::uint8_t> bytes(image.values.size());
  ASSERT_TRUE(input->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, bytes.data()));
  EXPECT_EQ(bytes, tone_map_image(image, tone_mapping));
}

TEST_F(ImageFiles, ReadingFailsClearly) {
  EXPECT_NE(error_message([&] { read_exr_image(path("missing.exr")); }).find(path("missing.exr")), std::string::npos);
  std::ofstream(path("text.exr")) << "not an image";
  EXPECT_NE(error_message([&] { read_exr_image(path("text.exr")); }).find("cannot open"), std::string::npos);
  // A one-channel image is not RGB.
  {
    auto output = OIIO::ImageOutput::create(path("grey.exr"));
    ASSERT_TRUE(output);
    const float values[4] = {1, 2, 3, 4};
    ASSERT_TRUE(output->open(path("grey.exr"), OIIO::ImageSpec(2, 2, 1, OIIO::TypeDesc::FLOAT)));
    ASSERT_TRUE(output->write_image(OIIO::TypeDesc::FLOAT, values));
    output->close();
  }
  EXPECT_NE(error_message([&] { read_exr_image(path("grey.exr")); }).find("1 channel(s)"), std::string::npos);
}

TEST_F(ImageFiles, WritingFailsClearly) {
  const RgbImage image = test_image();
  const std::string no_folder = path("no/such/folder/out.exr");
  EXPECT_NE(error_message([&] { write_exr_image(no_folder, image); }).find(no_folder), std::string::npos);
  EXPECT_NE(error_message([&] { write_png_image(path("no/such/folder/out.png"), image); }).find("cannot open"),
            std::string::npos);
  EXPECT_NE(error_message([&] { write_exr_image(path("out.unknown_format"), image); }).find("cannot write this file type"),
            std::string::npos);
  RgbImage inconsistent = image;
  inconsistent.values.pop_back();
  EXPECT_NE(error_message([&] { write_exr_image(path("bad.exr"), inconsistent); }).find("cannot write an image"),
            std::string::npos);
}

TEST_F(ImageFiles, Rgb8PngHoldsTheBytesAsGiven) {
  // 3 x 2, every byte different, row 0 first.
  std::vector<std::uint8_t> bytes(3 * 2 * 3);
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::uint8_t>(13 * i + 7);
  write_rgb8_png_image(path("bytes.png"), 3, 2, bytes);
  auto input = OIIO::ImageInput::open(path("bytes.png"));
  ASSERT_TRUE(input);
  ASSERT_EQ(input->spec().width, 3);
  ASSERT_EQ(input->spec().height, 2);
  std::vector<std::uint8_t> back(bytes.size());
  ASSERT_TRUE(input->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, back.data()));
  EXPECT_EQ(back, bytes);
  bytes.pop_back();
  EXPECT_NE(error_message([&] { write_rgb8_png_image(path("short.png"), 3, 2, bytes); }).find("holding 17 bytes"),
            std::string::npos);
}

}  // namespace
}  // namespace shclip::host
