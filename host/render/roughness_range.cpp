#include "roughness_range.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "shclip/errors.h"

namespace shclip::host {
namespace {

// A finite number filling the whole text, or throws.
float parse_bound(const std::string& text, const std::string& whole, const char* which) {
  char* end = nullptr;
  const float value = std::strtof(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value))
    throw InvalidInput("roughness range '" + whole + "': the " + which + " bound '" + text + "' is not a number");
  return value;
}

}  // namespace

RoughnessRange parse_roughness_range(const std::string& text) {
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos || text.find(':', colon + 1) != std::string::npos)
    throw InvalidInput("roughness range '" + text + "' is not LO:HI or LO: (e.g. 0:0.5 or 0.5:)");
  RoughnessRange range;
  range.text = text;
  range.low = parse_bound(text.substr(0, colon), text, "lower");
  if (range.low < 0.0f) throw InvalidInput("roughness range '" + text + "': the lower bound is negative");
  const std::string high = text.substr(colon + 1);
  range.bounded = !high.empty();
  if (range.bounded) {
    range.high = parse_bound(high, text, "upper");
    if (!(range.high > range.low))
      throw InvalidInput("roughness range '" + text + "' is empty (the upper bound must exceed the lower)");
  }
  return range;
}

std::vector<bool> roughness_range_mask(const GpuGBuffer& gbuffer, const std::vector<Material>& materials,
                                       const RoughnessRange& range) {
  std::vector<bool> selected(gbuffer.kind.size(), false);
  for (std::size_t p = 0; p < gbuffer.kind.size(); ++p) {
    if (gbuffer.kind[p] != GpuPixelKind::surface) continue;
    const int index = gbuffer.material_index[p];
    if (index < 0 || static_cast<std::size_t>(index) >= materials.size())
      throw InvalidInput("G-buffer pixel " + std::to_string(p) + " has material index " + std::to_string(index) +
                         " of " + std::to_string(materials.size()) + " materials");
    selected[p] = range.contains(materials[static_cast<std::size_t>(index)].roughness);
  }
  return selected;
}

std::string material_roughness_list(const std::vector<Material>& materials) {
  std::vector<float> values;
  for (const Material& material : materials) values.push_back(material.roughness);
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  std::ostringstream text;
  for (std::size_t i = 0; i < values.size(); ++i) text << (i ? ", " : "") << values[i];
  return text.str();
}

}  // namespace shclip::host
