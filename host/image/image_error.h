// The exception the image files throw when a file cannot be written or read: the message names
// the file and the reason (OpenImageIO's own message where it gives one).
#pragma once

#include <stdexcept>
#include <string>

namespace shclip::host {

class ImageError : public std::runtime_error {
 public:
  ImageError(const std::string& file, const std::string& problem) : std::runtime_error(file + ": " + problem) {}
};

}  // namespace shclip::host
