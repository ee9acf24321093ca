// A range of material roughness (the glTF roughnessFactor, 0 to 1) and the mask of the G-buffer
// pixels whose material lies in it: shclip-render --error-roughness-range restricts its RMSE and
// max error to those pixels, so that a method's error can be given per roughness range.
#pragma once

#include <string>
#include <vector>

#include "gl_deferred_renderer.h"  // GpuGBuffer
#include "material.h"

namespace shclip::host {

// [low, high): low <= roughness < high; `bounded` false means no upper end (roughness >= low).
struct RoughnessRange {
  float low = 0.0f;
  float high = 0.0f;
  bool bounded = true;
  std::string text;  // as given, e.g. "0:0.5" or "0.5:"
  bool contains(float roughness) const { return roughness >= low && (!bounded || roughness < high); }
};

// Parses "LO:HI" ([LO, HI)) or "LO:" ([LO, infinity)): finite numbers, LO >= 0, HI > LO. Throws
// shclip::InvalidInput naming the text and the problem otherwise.
RoughnessRange parse_roughness_range(const std::string& text);

// Per pixel (y * width + x): true for surface pixels whose material's roughness is in the range
// (background and emitter pixels are never selected). Throws InvalidInput when a pixel's material
// index is not one of `materials`.
std::vector<bool> roughness_range_mask(const GpuGBuffer& gbuffer, const std::vector<Material>& materials,
                                       const RoughnessRange& range);

// The distinct roughness values of the materials, sorted, as text ("0.1, 0.3, 0.5"), for messages.
std::string material_roughness_list(const std::vector<Material>& materials);

}  // namespace shclip::host
