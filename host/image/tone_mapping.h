// The tone mapping of the PNG files: linear RGB radiance to 8-bit sRGB, per channel.
//
//   1. exposure:  x = value * 2^exposure_stops
//   2. curve:     ACES filmic curve as fitted by Narkowicz 2015 ("ACES Filmic Tone Mapping Curve"):
//                 f(x) = x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14), clamped to [0, 1]
//                 (f(0) = 0, f'(0) ~ 0.21, f(1) ~ 0.80, f(x) -> 1.03 as x -> infinity, hence the clamp).
//                 ToneCurve::clamp skips the curve and only clamps x to [0, 1] (for images that
//                 are already display-referred, e.g. normals or albedo visualisations).
//   3. encoding:  the sRGB transfer function (IEC 61966-2-1): 12.92 v for v <= 0.0031308,
//                 1.055 v^(1/2.4) - 0.055 above;
//   4. quantise:  round(255 v).
// Negative values and NaN give 0; +infinity gives 255.
#pragma once

#include <cstdint>
#include <vector>

#include "rgb_image.h"

namespace shclip::host {

enum class ToneCurve { aces_fitted, clamp };

struct ToneMapping {
  float exposure_stops = 0.0f;
  ToneCurve curve = ToneCurve::aces_fitted;
};

float aces_fitted_tone_curve(float x);    // step 2 (input >= 0)
float srgb_encode(float linear);           // step 3, for linear in [0, 1]
std::uint8_t tone_map_channel(float value, const ToneMapping& tone_mapping);  // steps 1-4

// The whole image, interleaved RGB bytes in the image's row order.
std::vector<std::uint8_t> tone_map_image(const RgbImage& image, const ToneMapping& tone_mapping);

}  // namespace shclip::host
