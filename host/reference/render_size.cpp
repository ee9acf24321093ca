#include "render_size.h"

#include <cctype>

#include "shclip/errors.h"

namespace shclip::host {
namespace {

// The dimension text[begin, end) when it is all digits and in range, else -1.
int parse_dimension(const std::string& text, std::size_t begin, std::size_t end) {
  if (begin >= end || end - begin > 9) return -1;
  int value = 0;
  for (std::size_t i = begin; i < end; ++i) {
    if (!std::isdigit(static_cast<unsigned char>(text[i]))) return -1;
    value = value * 10 + (text[i] - '0');
  }
  return value >= 1 && value <= kMaximumRenderDimension ? value : -1;
}

}  // namespace

RenderSize parse_render_size(const std::string& text) {
  const std::size_t separator = text.find_first_of("xX");
  const RenderSize size = separator == std::string::npos
                              ? RenderSize{-1, -1}
                              : RenderSize{parse_dimension(text, 0, separator),
                                           parse_dimension(text, separator + 1, text.size())};
  if (size.width < 0 || size.height < 0) {
    throw InvalidInput("bad size '" + text + "': expected WIDTHxHEIGHT, each 1 to " +
                       std::to_string(kMaximumRenderDimension) + " (e.g. 320x180)");
  }
  return size;
}

}  // namespace shclip::host
