#include "tone_mapping.h"

#include <algorithm>
#include <cmath>

namespace shclip::host {

float aces_fitted_tone_curve(float x) {
  // Narkowicz 2015, "ACES Filmic Tone Mapping Curve" (a rational fit of the ACES RRT + ODT).
  constexpr float a = 2.51f, b = 0.03f, c = 2.43f, d = 0.59f, e = 0.14f;
  return std::clamp(x * (a * x + b) / (x * (c * x + d) + e), 0.0f, 1.0f);
}

float srgb_encode(float linear) {
  // IEC 61966-2-1 (sRGB) transfer function.
  if (linear <= 0.0031308f) return 12.92f * linear;
  return 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

std::uint8_t tone_map_channel(float value, const ToneMapping& tone_mapping) {
  if (std::isnan(value) || value <= 0.0f) return 0;
  if (std::isinf(value)) return 255;
  const float exposed = value * std::exp2(tone_mapping.exposure_stops);
  const float display = tone_mapping.curve == ToneCurve::aces_fitted
                            ? (std::isinf(exposed) ? 1.0f : aces_fitted_tone_curve(exposed))
                            : std::min(exposed, 1.0f);
  const float encoded = std::clamp(srgb_encode(display), 0.0f, 1.0f);
  return static_cast<std::uint8_t>(std::lround(255.0f * encoded));
}

std::vector<std::uint8_t> tone_map_image(const RgbImage& image, const ToneMapping& tone_mapping) {
  std::vector<std::uint8_t> bytes(image.values.size());
  std::transform(image.values.begin(), image.values.end(), bytes.begin(),
                 [&tone_mapping](float value) { return tone_map_channel(value, tone_mapping); });
  return bytes;
}

}  // namespace shclip::host
