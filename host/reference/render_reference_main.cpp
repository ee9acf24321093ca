// shclip-render-reference: the `reference` image of a glTF scene (render_reference), as EXR, with
// its per-pixel error estimates beside it and optionally a tone-mapped PNG. The rendering is in
// the library (reference_renderer.h); this file only parses the command line and writes files.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "gltf_scene_loader.h"
#include "image_files.h"
#include "reference_renderer.h"
#include "render_progress.h"
#include "render_size.h"
#include "shclip/errors.h"

namespace {

constexpr const char* kUsage =
    "usage: shclip-render-reference SCENE.gltf --size WxH --out FILE.exr [--png FILE.png]\n"
    "                               [--error-out FILE.exr] [--threads N] [--tolerance T] [--check N]\n"
    "                               [--brdf ggx|phong] [--quiet]\n";

constexpr const char* kHelp =
    "\n"
    "Renders the exact image of an unshadowed scene on the CPU: per pixel, each polygon light clipped\n"
    "to the surface's hemisphere and radiance * BRDF * cos integrated over it by adaptive quadrature\n"
    "(long double). Pixels that see a light get its radiance; pixels that see nothing are black.\n"
    "\n"
    "  SCENE.gltf        a glTF 2.0 scene with SHCLIP_polygon_light lights (assets/scenes/*.gltf)\n"
    "  --size WxH        image size in pixels, e.g. 320x180 (required)\n"
    "  --out FILE.exr    linear RGB radiance, 32-bit float OpenEXR (required)\n"
    "  --png FILE.png    also a tone-mapped sRGB PNG (ACES filmic, exposure 0)\n"
    "  --error-out FILE  the per-pixel error estimates as EXR: R absolute, G relative to the pixel's\n"
    "                    largest channel, B integrand evaluations (default: FILE_error.exr beside --out)\n"
    "  --threads N       worker threads (default 2); the image does not depend on N\n"
    "  --tolerance T     the quadrature's relative tolerance (default %.0Le)\n"
    "  --check N         afterwards recompute N surface pixels (evenly spaced, and the one with the\n"
    "                    largest relative error estimate) with a finer quadrature (tolerance %.0Le,\n"
    "                    depth %d) and print the largest differences\n"
    "  --brdf ggx|phong  the BRDF integrated: ggx, the shared Lambert + GGX BRDF (default), or phong,\n"
    "                    Lambert + f0 times the normalized Phong lobe of the material's integer exponent\n"
    "                    (the `arvo` method's BRDF)\n"
    "  --quiet           no progress line on stderr\n"
    "\n"
    "Prints the scene, the time and the largest error estimate. Exit code 0 on success, 1 when the\n"
    "scene cannot be loaded or rendered or a file cannot be written, 2 for bad usage.\n";

int usage_error(const std::string& message) {
  std::fprintf(stderr, "shclip-render-reference: %s\n%s", message.c_str(), kUsage);
  return 2;
}

// FILE.exr -> FILE_error.exr (any other name gets _error.exr appended).
std::string default_error_path(const std::string& out) {
  const std::string suffix = ".exr";
  const bool has_suffix = out.size() > suffix.size() && out.compare(out.size() - suffix.size(), suffix.size(), suffix) == 0;
  return (has_suffix ? out.substr(0, out.size() - suffix.size()) : out) + "_error.exr";
}

struct Arguments {
  std::string scene, out, png, error_out, size;
  int threads = 2;
  int check_pixels = 0;
  long double tolerance = shclip::host::kReferenceRelativeTolerance;
  bool quiet = false;
  shclip::host::ReferenceBrdf brdf = shclip::host::ReferenceBrdf::ggx;
};

// Parses argv into arguments; returns an error message, or "" on success.
std::string parse_arguments(int argc, char** argv, Arguments& arguments) {
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--quiet") {
      arguments.quiet = true;
      continue;
    }
    if (flag.rfind("--", 0) != 0) {
      if (!arguments.scene.empty()) return "more than one scene given ('" + arguments.scene + "', '" + flag + "')";
      arguments.scene = flag;
      continue;
    }
    if (flag != "--size" && flag != "--out" && flag != "--png" && flag != "--error-out" && flag != "--threads" &&
        flag != "--tolerance" && flag != "--check" && flag != "--brdf")
      return "unknown option '" + flag + "'";
    if (i + 1 >= argc) return flag + " needs a value";
    const std::string value = argv[++i];
    if (flag == "--size") arguments.size = value;
    else if (flag == "--out") arguments.out = value;
    else if (flag == "--png") arguments.png = value;
    else if (flag == "--error-out") arguments.error_out = value;
    else if (flag == "--brdf") {
      if (value != "ggx" && value != "phong") return "bad --brdf '" + value + "' (ggx or phong)";
      arguments.brdf = value == "phong" ? shclip::host::ReferenceBrdf::phong : shclip::host::ReferenceBrdf::ggx;
    }
    else if (flag == "--threads" || flag == "--check") {
      char* end = nullptr;
      const long number = std::strtol(value.c_str(), &end, 10);
      const long smallest = flag == "--threads" ? 1 : 0, largest = flag == "--threads" ? 256 : 1000000;
      if (value.empty() || *end != '\0' || number < smallest || number > largest)
        return "bad " + flag + " '" + value + "' (an integer " + std::to_string(smallest) + " to " +
               std::to_string(largest) + ")";
      (flag == "--threads" ? arguments.threads : arguments.check_pixels) = static_cast<int>(number);
    } else {
      char* end = nullptr;
      const long double tolerance = std::strtold(value.c_str(), &end);
      if (value.empty() || *end != '\0' || !(tolerance > 0 && tolerance < 1))
        return "bad --tolerance '" + value + "' (a number in (0, 1))";
      arguments.tolerance = tolerance;
    }
  }
  if (arguments.scene.empty()) return "no scene given";
  if (arguments.size.empty()) return "--size is required";
  if (arguments.out.empty()) return "--out is required";
  if (arguments.error_out.empty()) arguments.error_out = default_error_path(arguments.out);
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace shclip::host;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
      std::printf("%s", kUsage);
      const shclip::ground_truth::QuadratureOptions finer = finer_quadrature_options();
      std::printf(kHelp, kReferenceRelativeTolerance, finer.relative_tolerance, finer.max_depth);
      return 0;
    }
  }
  Arguments arguments;
  if (const std::string problem = parse_arguments(argc, argv, arguments); !problem.empty()) return usage_error(problem);
  RenderSize size;
  try {
    size = parse_render_size(arguments.size);
  } catch (const shclip::InvalidInput& error) {
    return usage_error(error.what());
  }

  try {
    const LoadedScene loaded = load_gltf_scene(arguments.scene);
    for (const std::string& warning : loaded.warnings) std::fprintf(stderr, "warning: %s\n", warning.c_str());
    const Scene& scene = loaded.scene;
    std::printf("%s: %zu triangles, %zu materials, %zu lights; %d x %d, %d thread(s), tolerance %.3Lg, BRDF %s\n",
                arguments.scene.c_str(), scene.triangle_count(), scene.materials.size(), scene.lights.size(), size.width,
                size.height, arguments.threads, arguments.tolerance, reference_brdf_name(arguments.brdf));
    std::fflush(stdout);

    ReferenceRenderOptions options;
    options.thread_count = arguments.threads;
    options.brdf = arguments.brdf;
    options.quadrature.relative_tolerance = arguments.tolerance;
    if (!arguments.quiet) options.progress = RenderProgressPrinter(stderr, "reference");
    const auto start = std::chrono::steady_clock::now();
    GBufferOptions gbuffer_options;
    gbuffer_options.thread_count = arguments.threads;
    const GBuffer gbuffer = render_gbuffer(scene, size.width, size.height, gbuffer_options);
    const auto gbuffer_end = std::chrono::steady_clock::now();
    const ReferenceRender render = render_reference(scene, gbuffer, options);
    const auto end = std::chrono::steady_clock::now();

    std::printf("rendered in %.2f s (G-buffer %.2f s, shading %.2f s): %d surface pixels, %d emitter pixels, "
                "%lld integrand evaluations\n",
                std::chrono::duration<double>(end - start).count(),
                std::chrono::duration<double>(gbuffer_end - start).count(),
                std::chrono::duration<double>(end - gbuffer_end).count(), render.surface_pixels, render.emitter_pixels,
                render.total_integrand_evaluations);
    std::printf("max error estimate: %.3g W/(m^2 sr) absolute, %.3g relative to the pixel's largest channel\n",
                render.max_error_estimate, render.max_relative_error_estimate);
    if (arguments.check_pixels > 0) {
      const auto check_start = std::chrono::steady_clock::now();
      const FinerQuadratureCheck check = check_against_finer_quadrature(
          scene, gbuffer, render, arguments.check_pixels, finer_quadrature_options(), arguments.threads, arguments.brdf);
      std::printf("finer quadrature on %d pixels (%.2f s): max difference %.3g absolute, %.3g relative, %.3g of the "
                  "error estimates; %d pixel(s) outside their estimates\n",
                  check.pixels_checked,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - check_start).count(),
                  check.max_difference, check.max_relative_difference, check.max_difference_over_estimates,
                  check.pixels_outside_estimates);
    }
    write_exr_image(arguments.out, render.radiance);
    write_exr_image(arguments.error_out, error_estimate_image(render));
    std::printf("wrote %s, %s", arguments.out.c_str(), arguments.error_out.c_str());
    if (!arguments.png.empty()) {
      write_png_image(arguments.png, render.radiance);
      std::printf(", %s", arguments.png.c_str());
    }
    std::printf("\n");
  } catch (const std::exception& error) {
    std::fprintf(stderr, "shclip-render-reference: error: %s\n", error.what());
    return 1;
  }
  return 0;
}
