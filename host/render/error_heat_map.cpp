#include "error_heat_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>

#include <glm/common.hpp>

#include "shclip/errors.h"

namespace shclip::host {
namespace {

// A 3 x 5 pixel font for the scale labels: rows top to bottom, bit 2 = left column.
struct Glyph {
  char character;
  std::uint8_t rows[5];
};
constexpr Glyph kGlyphs[] = {
    {'0', {7, 5, 5, 5, 7}}, {'1', {2, 6, 2, 2, 7}}, {'2', {7, 1, 7, 4, 7}}, {'3', {7, 1, 7, 1, 7}},
    {'4', {5, 5, 7, 1, 1}}, {'5', {7, 4, 7, 1, 7}}, {'6', {7, 4, 7, 5, 7}}, {'7', {7, 1, 1, 1, 1}},
    {'8', {7, 5, 7, 5, 7}}, {'9', {7, 5, 7, 1, 7}}, {'.', {0, 0, 0, 0, 2}}, {'-', {0, 0, 7, 0, 0}},
    {'+', {0, 2, 7, 2, 0}}, {'e', {0, 7, 7, 4, 7}}, {'n', {0, 6, 5, 5, 5}}, {'a', {0, 7, 1, 7, 7}},
    {'i', {2, 0, 2, 2, 2}}, {'f', {3, 4, 6, 4, 4}},
};

const Glyph* find_glyph(char character) {
  for (const Glyph& glyph : kGlyphs)
    if (glyph.character == character) return &glyph;
  return nullptr;
}

// Draws text with its top-left corner at (x, y), each font pixel a size x size block, clipped to
// the image.
void draw_text(RgbImage& image, const std::string& text, int x, int y, int size, glm::vec3 colour) {
  for (char character : text) {
    if (const Glyph* glyph = find_glyph(character)) {
      for (int row = 0; row < 5; ++row)
        for (int column = 0; column < 3; ++column) {
          if (!(glyph->rows[row] & (4 >> column))) continue;
          for (int dy = 0; dy < size; ++dy)
            for (int dx = 0; dx < size; ++dx) {
              const int px = x + column * size + dx, py = y + row * size + dy;
              if (px < 0 || py < 0 || px >= image.width || py >= image.height) continue;
              for (int c = 0; c < 3; ++c) image.at(px, py, c) = colour[c];
            }
        }
    }
    x += 4 * size;
  }
}

}  // namespace

glm::vec3 heat_map_colour(double t) {
  // Piecewise-linear through five stops (a perceptually rising "heat" ramp, chosen here).
  constexpr glm::vec3 kStops[] = {{0.0f, 0.0f, 0.0f},
                                  {0.1f, 0.15f, 0.75f},
                                  {0.75f, 0.15f, 0.6f},
                                  {1.0f, 0.55f, 0.1f},
                                  {1.0f, 1.0f, 0.75f}};
  const double clamped = std::isnan(t) ? 0.0 : std::clamp(t, 0.0, 1.0);
  const double position = clamped * 4.0;
  const int segment = std::min(3, static_cast<int>(position));
  const float fraction = static_cast<float>(position - segment);
  return glm::mix(kStops[segment], kStops[segment + 1], fraction);
}

std::string heat_map_scale_label(double scale) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", scale);
  return buffer;
}

ErrorHeatMap make_error_heat_map(const RgbImage& image, const RgbImage& reference, double scale) {
  if (image.width != reference.width || image.height != reference.height)
    throw InvalidInput("heat map of a " + std::to_string(image.width) + " x " + std::to_string(image.height) +
                       " image against a " + std::to_string(reference.width) + " x " +
                       std::to_string(reference.height) + " reference (the sizes must match)");
  if (!(scale >= 0) || !std::isfinite(scale)) throw InvalidInput("heat map scale " + std::to_string(scale) + " (>= 0)");
  const int width = image.width, height = image.height;
  std::vector<double> error(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0.0);
  ErrorHeatMap map;
  double sum = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      double largest = 0;
      for (int c = 0; c < 3; ++c) {
        const float a = image.at(x, y, c), b = reference.at(x, y, c);
        if (!std::isfinite(a) || !std::isfinite(b))
          throw InvalidInput("heat map: pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") is not finite");
        largest = std::max(largest, std::abs(static_cast<double>(a) - static_cast<double>(b)));
      }
      error[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] = largest;
      map.max_error = std::max(map.max_error, largest);
      sum += largest;
    }
  map.mean_error = sum / static_cast<double>(error.size());
  map.scale = scale > 0 ? scale : map.max_error;

  // Layout below the map: gap, bar, gap, labels (font pixel size grows with the width).
  const int font_size = std::max(1, width / 160);
  const int gap = std::max(1, height / 60);
  const int bar_height = std::max(3, height / 16);
  const int label_height = 5 * font_size;
  const int total_height = height + gap + bar_height + gap + label_height + gap;
  map.image = RgbImage(width, total_height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double e = error[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
      const glm::vec3 colour = heat_map_colour(map.scale > 0 ? e / map.scale : 0.0);
      for (int c = 0; c < 3; ++c) map.image.at(x, y, c) = colour[c];
    }
  for (int y = height + gap; y < height + gap + bar_height; ++y)
    for (int x = 0; x < width; ++x) {
      const glm::vec3 colour = heat_map_colour(width > 1 ? static_cast<double>(x) / (width - 1) : 1.0);
      for (int c = 0; c < 3; ++c) map.image.at(x, y, c) = colour[c];
    }
  const int label_y = height + gap + bar_height + gap;
  const glm::vec3 white(1.0f);
  draw_text(map.image, "0", 0, label_y, font_size, white);
  const std::string label = heat_map_scale_label(map.scale);
  const int label_width = static_cast<int>(label.size()) * 4 * font_size - font_size;
  draw_text(map.image, label, std::max(0, width - label_width), label_y, font_size, white);
  return map;
}

}  // namespace shclip::host
