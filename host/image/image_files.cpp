#include "image_files.h"

#include <cstdint>
#include <vector>

#include <OpenImageIO/imageio.h>

namespace shclip::host {
namespace {

void require_image(const std::string& path, const RgbImage& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.values.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3) {
    throw ImageError(path, "cannot write an image of " + std::to_string(image.width) + " x " +
                               std::to_string(image.height) + " pixels holding " +
                               std::to_string(image.values.size()) + " values");
  }
}

// Writes width x height x 3 interleaved values of `type`, with optional spec attributes.
void write_rgb_file(const std::string& path, int width, int height, OIIO::TypeDesc type, const void* pixels,
                    const char* compression) {
  auto output = OIIO::ImageOutput::create(path);
  if (!output) throw ImageError(path, "cannot write this file type: " + OIIO::geterror());
  OIIO::ImageSpec spec(width, height, 3, type);
  if (compression) spec.attribute("compression", compression);
  if (!output->open(path, spec)) throw ImageError(path, "cannot open for writing: " + output->geterror());
  if (!output->write_image(type, pixels)) throw ImageError(path, "write failed: " + output->geterror());
  if (!output->close()) throw ImageError(path, "write failed: " + output->geterror());
}

}  // namespace

void write_exr_image(const std::string& path, const RgbImage& image) {
  require_image(path, image);
  write_rgb_file(path, image.width, image.height, OIIO::TypeDesc::FLOAT, image.values.data(), "zip");
}

void write_png_image(const std::string& path, const RgbImage& image, const ToneMapping& tone_mapping) {
  require_image(path, image);
  const std::vector<std::uint8_t> bytes = tone_map_image(image, tone_mapping);
  write_rgb_file(path, image.width, image.height, OIIO::TypeDesc::UINT8, bytes.data(), nullptr);
}

void write_rgb8_png_image(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb) {
  if (width <= 0 || height <= 0 || rgb.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3)
    throw ImageError(path, "cannot write an image of " + std::to_string(width) + " x " + std::to_string(height) +
                               " pixels holding " + std::to_string(rgb.size()) + " bytes");
  write_rgb_file(path, width, height, OIIO::TypeDesc::UINT8, rgb.data(), nullptr);
}

RgbImage read_exr_image(const std::string& path) {
  auto input = OIIO::ImageInput::open(path);
  if (!input) throw ImageError(path, "cannot open: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = input->spec();
  if (spec.nchannels < 3) {
    throw ImageError(path, std::to_string(spec.nchannels) + " channel(s) (expected at least R, G, B)");
  }
  if (spec.depth != 1 || spec.width <= 0 || spec.height <= 0) throw ImageError(path, "not a 2D image");
  RgbImage image(spec.width, spec.height);
  if (!input->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, image.values.data())) {
    throw ImageError(path, "read failed: " + input->geterror());
  }
  input->close();
  return image;
}

}  // namespace shclip::host
