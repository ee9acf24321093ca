#include "tone_mapping.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace shclip::host {
namespace {

TEST(ToneMapping, AcesCurveStartsAtZeroRisesAndSaturates) {
  EXPECT_EQ(aces_fitted_tone_curve(0.0f), 0.0f);
  float previous = 0.0f;
  for (float x = 0.01f; x < 20.0f; x *= 1.1f) {
    const float y = aces_fitted_tone_curve(x);
    EXPECT_GE(y, previous) << x;
    EXPECT_LE(y, 1.0f);
    previous = y;
  }
  EXPECT_EQ(aces_fitted_tone_curve(1e6f), 1.0f);  // the fit exceeds 1 there: clamped
  // Narkowicz's rational function itself, at x = 1.
  EXPECT_FLOAT_EQ(aces_fitted_tone_curve(1.0f), (2.51f + 0.03f) / (2.43f + 0.59f + 0.14f));
}

TEST(ToneMapping, SrgbEncodingIsContinuousAtItsBreakpoint) {
  const float breakpoint = 0.0031308f;
  EXPECT_NEAR(srgb_encode(breakpoint), srgb_encode(std::nextafter(breakpoint, 1.0f)), 1e-6f);
  EXPECT_FLOAT_EQ(srgb_encode(0.001f), 12.92f * 0.001f);
  EXPECT_NEAR(srgb_encode(1.0f), 1.0f, 1e-6f);
  EXPECT_NEAR(srgb_encode(0.5f), 1.055f * std::pow(0.5f, 1 / 2.4f) - 0.055f, 1e-7f);
}

TEST(ToneMapping, ChannelsQuantiseTheEncodedCurve) {
  const ToneMapping aces{};
  EXPECT_EQ(tone_map_channel(0.0f, aces), 0);
  EXPECT_EQ(tone_map_channel(-1.0f, aces), 0);
  EXPECT_EQ(tone_map_channel(std::numeric_limits<float>::quiet_NaN(), aces), 0);
  EXPECT_EQ(tone_map_channel(std::numeric_limits<float>::infinity(), aces), 255);
  EXPECT_EQ(tone_map_channel(0.3f, aces), std::lround(255.0f * srgb_encode(aces_fitted_tone_curve(0.3f))));
  // One stop of exposure doubles the input.
  const ToneMapping brighter{1.0f, ToneCurve::aces_fitted};
  EXPECT_EQ(tone_map_channel(0.15f, brighter), tone_map_channel(0.3f, aces));
  const ToneMapping clamp{0.0f, ToneCurve::clamp};
  EXPECT_EQ(tone_map_channel(0.5f, clamp), std::lround(255.0f * srgb_encode(0.5f)));
  EXPECT_EQ(tone_map_channel(1.0f, clamp), 255);
  EXPECT_EQ(tone_map_channel(7.0f, clamp), 255);
}

TEST(ToneMapping, ImagesKeepTheirLayout) {
  RgbImage image(3, 2);
  image.at(2, 1, 0) = 1.0f;
  const std::vector<std::uint8_t> bytes = tone_map_image(image, {0.0f, ToneCurve::clamp});
  ASSERT_EQ(bytes.size(), image.values.size());
  EXPECT_EQ(bytes[image.index(2, 1, 0)], 255);
  EXPECT_EQ(bytes[image.index(2, 1, 1)], 0);
}

}  // namespace
}  // namespace shclip::host
