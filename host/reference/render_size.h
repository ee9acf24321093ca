// The render size of the command-line tools: "WIDTHxHEIGHT", e.g. "320x180".
#pragma once

#include <string>

namespace shclip::host {

inline constexpr int kMaximumRenderDimension = 16384;

struct RenderSize {
  int width = 0;
  int height = 0;
};

// Parses "WxH" (decimal digits, a lower-case or upper-case x, decimal digits; nothing else).
// Throws InvalidInput naming the text for anything else, or a dimension outside
// 1..kMaximumRenderDimension.
RenderSize parse_render_size(const std::string& text);

}  // namespace shclip::host
