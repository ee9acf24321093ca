// shclip-make-environments --output-dir DIR: writes DIR/sky.exr, the project's test environment
// (host/environment/sky_environment.h: a sky gradient with a soft sun, 128 x 64, lat-long, float).
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "image_files.h"
#include "sky_environment.h"

int main(int argc, char** argv) {
  if (argc != 3 || std::string(argv[1]) != "--output-dir") {
    std::fprintf(stderr, "usage: shclip-make-environments --output-dir DIR\n");
    return 2;
  }
  try {
    std::filesystem::create_directories(argv[2]);
    const std::string path = (std::filesystem::path(argv[2]) / "sky.exr").string();
    shclip::host::write_exr_image(path, shclip::host::make_sky_environment_image());
    std::printf("wrote %s (%d x %d)\n", path.c_str(), shclip::host::kSkyEnvironmentWidth,
                shclip::host::kSkyEnvironmentHeight);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "shclip-make-environments: %s\n", error.what());
    return 1;
  }
  return 0;
}
