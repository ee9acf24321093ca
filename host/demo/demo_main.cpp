// shclip-demo: the interactive viewer (demo_app.h). This file parses the command line, loads the
// scene and reports errors.
#include <cstdio>
#include <exception>
#include <string>

#include "demo_app.h"
#include "demo_options.h"
#include "gltf_scene_loader.h"

int main(int argc, char** argv) {
  using namespace shclip::host;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
      std::printf("%s%s", kDemoUsage, kDemoHelp);
      return 0;
    }
  }
  std::string problem;
  const std::optional<DemoOptions> options = parse_demo_options(argc, argv, problem);
  if (!options) {
    std::fprintf(stderr, "shclip-demo: %s\n%s", problem.c_str(), kDemoUsage);
    return 2;
  }
  try {
    LoadedScene loaded = load_gltf_scene(options->scene);
    for (const std::string& warning : loaded.warnings) std::fprintf(stderr, "warning: %s\n", warning.c_str());
    DemoApp app(*options, std::move(loaded.scene));
    return app.run();
  } catch (const std::exception& error) {
    std::fprintf(stderr, "shclip-demo: error: %s\n", error.what());
    return 1;
  }
}
