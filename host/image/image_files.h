// Image files through OpenImageIO: linear RGB float images as OpenEXR (32-bit float channels
// R, G, B, ZIP compression: lossless, a write and read back gives the same floats) and as
// tone-mapped 8-bit sRGB PNG (tone_mapping.h). Failures throw ImageError naming the file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "image_error.h"
#include "rgb_image.h"
#include "tone_mapping.h"

namespace shclip::host {

void write_exr_image(const std::string& path, const RgbImage& image);
void write_png_image(const std::string& path, const RgbImage& image, const ToneMapping& tone_mapping = {});
// Display-referred 8-bit RGB as PNG, written as given (no tone mapping): width x height pixels,
// interleaved, row 0 at the top (e.g. a window's framebuffer). Throws ImageError when `rgb` does
// not hold width x height x 3 bytes or the file cannot be written.
void write_rgb8_png_image(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb);

// Reads the first three channels of any image OpenImageIO opens (EXR above all) as linear float
// (8-bit files are NOT linearised: their values are scaled to [0, 1] as stored). Throws
// ImageError for a missing or unreadable file or one with fewer than 3 channels.
RgbImage read_exr_image(const std::string& path);

}  // namespace shclip::host
