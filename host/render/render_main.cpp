// shclip-render: renders a glTF scene with polygon lights by one method (the OpenGL deferred
// renderer's sh, sh-legendre, ltc, arvo, mc, or the CPU reference), compares it with a reference
// image, or writes an error heat map. The rendering is in the library (gl_deferred_renderer.h,
// host/reference); this file parses the command line, prints the figures and writes files.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "error_heat_map.h"
#include "gl_deferred_renderer.h"
#include "gltf_scene_loader.h"
#include "image_comparison.h"
#include "image_files.h"
#include "reference_renderer.h"
#include "render_plan.h"
#include "render_progress.h"
#include "render_size.h"
#include "roughness_range.h"
#include "shading_method.h"
#include "shclip/errors.h"
#include "scene_material_orders.h"
#include "vulkan_deferred_renderer.h"

namespace {

constexpr const char* kUsage =
    "usage: shclip-render SCENE.gltf --out FILE.exr|FILE.png [--method sh|sh-legendre|ltc|arvo|mc|reference|diff]\n"
    "                     [--order N|auto] [--error-budget E] [--size WxH] [--backend gl|vulkan] [--frames K] [--samples S] [--reference FILE.exr]\n"
    "                     [--diff-of METHOD] [--error-roughness-range LO:HI ...] [--shadows on|off] [--threads N]\n"
    "                     [--quiet]\n"
    "       shclip-render --features SCENE.gltf\n";

constexpr const char* kHelp =
    "\n"
    "Renders a glTF scene lit by polygon lights (assets/scenes/*.gltf) with a deferred renderer: a\n"
    "G-buffer pass rasterises the meshes and the emitters, a lighting pass integrates every light over\n"
    "each pixel's hemisphere (shadowed only where --shadows says so).\n"
    "\n"
    "  --method M        sh (default): the light projected onto SH by zonal harmonic factorisation\n"
    "                    (Belcour et al. 2018) times the GGX BRDF's SH table; sh-legendre: the same\n"
    "                    with the Legendre-recurrence integrator; ltc: linearly transformed cosines\n"
    "                    (Heitz et al. 2016, the project's fitted table); arvo: Lambert + a normalised\n"
    "                    Phong lobe in closed form (Arvo 1995; NOTE a Phong BRDF, not the GGX of the\n"
    "                    others and of the reference); mc: progressive Monte Carlo, light and GGX\n"
    "                    BRDF sampling combined with MIS, the mean of --frames frames (converges to\n"
    "                    the reference); reference: the exact CPU image (adaptive\n"
    "                    quadrature, progress on stderr); diff: a heat map of |METHOD - reference|\n"
    "                    (see --diff-of; needs --reference)\n"
    "  --order N         SH order, 1 to 16 (default 8; orders above 8 compile slowly on llvmpipe);\n"
    "                    accepted and ignored by ltc, arvo, mc and reference\n"
    "  --order auto      sh, sh-legendre (OpenGL, polygon lights): an order per material, the lowest\n"
    "                    whose estimated error meets --error-budget (host/brdf_sh/material_order.h:\n"
    "                    the table assets/brdf_sh/material_order_errors.csv of the bench tool), up to\n"
    "                    16; one line per material on stdout; the shader is compiled at the largest\n"
    "  --error-budget E  with --order auto: the relative error budget per material (default 0.05)\n"
    "  --size WxH        image size (default 320x180)\n"
    "  --backend B       gl (default: OpenGL 4.5 through headless EGL) or vulkan (Vulkan 1.1, offscreen,\n"
    "                    any device: lavapipe without a GPU; the same shaders as SPIR-V)\n"
    "  --out FILE        .exr: linear RGB radiance (float); .png: ACES-tone-mapped sRGB (for diff:\n"
    "                    the heat map, display-referred)\n"
    "  --frames K        frames to render and time (default 5; mc and shadowed sh: 64, the image is\n"
    "                    the mean of the K progressive frames); the median time is printed\n"
    "  --samples S       mc: estimator iterations (one light + one BRDF sample each) per pixel, per\n"
    "                    light, per frame (default 1); also sh and sh-legendre with shadows\n"
    "  --shadows on|off  on (default): a scene whose occluders can shadow a lit receiver is drawn with\n"
    "                    shadows by mc (shadowed samples) and by sh and sh-legendre (control\n"
    "                    variates: the SH integral plus a Monte Carlo estimate of the occluded part,\n"
    "                    progressive like mc: the mean of --frames frames, default 64), OpenGL only;\n"
    "                    ltc, arvo, reference and Vulkan draw it unshadowed (with a warning); off:\n"
    "                    every method unshadowed\n"
    "  --reference FILE  a reference EXR of the same size (e.g. from --method reference): prints\n"
    "                    RMSE, relative RMSE and the max error over pixels and channels\n"
    "  --diff-of METHOD  the method the diff renders (default sh)\n"
    "  --error-roughness-range LO:HI\n"
    "                    with --reference and a GPU method: also the error over the surface pixels\n"
    "                    whose material roughness (glTF roughnessFactor) r has LO <= r < HI ('LO:'\n"
    "                    for r >= LO), from the G-buffer's material index; one line per range,\n"
    "                    error_roughness_range=LO:HI pixels=P rmse=... max_error=... relative_rmse=...;\n"
    "                    may be repeated; a range that selects no pixel is an error (exit code 1)\n"
    "  --threads N       CPU threads of the reference method (default 2)\n"
    "  --quiet           no progress line for the reference\n"
    "\n"
    "The diff heat map shows per pixel the largest channel of |METHOD - reference| (linear), from\n"
    "black (0) to pale yellow (the scale: the image's largest error), with a colour bar and its scale\n"
    "drawn below the map; the scale is printed too.\n"
    "\n"
    "--features SCENE prints the effects the scene calls for, one per line, from this list in this\n"
    "order (host/features/README.md): polygon-lights, emitters, portals, medium, shadows, diffuse,\n"
    "glossy; nothing for an absent one.\n"
    "\n"
    "Prints the device, the time per frame (median over --frames: CPU clock with glFinish, and the GL\n"
    "timer queries of the frame and of the lighting pass). Exit code 0 on success, 1 when the scene\n"
    "cannot be loaded or rendered or a file cannot be read or written, 2 for bad usage (including an\n"
    "unsupported backend).\n";

int usage_error(const std::string& message) {
  std::fprintf(stderr, "shclip-render: %s\n%s", message.c_str(), kUsage);
  return 2;
}

// shclip-render --features SCENE: the scene's feature set, one name per line.
int print_scene_features(int argc, char** argv) {
  if (argc != 3) return usage_error("--features takes exactly one scene and no other option");
  try {
    const shclip::host::LoadedScene loaded = shclip::host::load_gltf_scene(argv[2]);
    for (const std::string& warning : loaded.warnings) std::fprintf(stderr, "warning: %s\n", warning.c_str());
    std::printf("%s", shclip::host::scene_feature_lines(shclip::host::derive_scene_features(loaded.scene)).c_str());
  } catch (const std::exception& error) {
    std::fprintf(stderr, "shclip-render: error: %s\n", error.what());
    return 1;
  }
  return 0;
}

struct Arguments {
  std::string scene, out, reference, method = "sh", diff_of = "sh", backend = "gl", size = "320x180";
  int order = 8, frames = 0, samples = 1, threads = 2;  // frames 0: the method's default (5; mc 64)
  bool order_auto = false;  // --order auto: per-material orders from error_budget
  double error_budget = shclip::host::kDefaultMaterialErrorBudget;
  bool error_budget_given = false;
  bool quiet = false;
  bool shadows = true;
  std::vector<shclip::host::RoughnessRange> error_roughness_ranges;
};

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Parses argv; returns an error message, or "" on success.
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
    if (flag != "--method" && flag != "--order" && flag != "--size" && flag != "--backend" && flag != "--out" &&
        flag != "--reference" && flag != "--frames" && flag != "--samples" && flag != "--diff-of" &&
        flag != "--threads" && flag != "--error-roughness-range" && flag != "--shadows" && flag != "--error-budget")
      return "unknown option '" + flag + "'";
    if (i + 1 >= argc) return flag + " needs a value";
    const std::string value = argv[++i];
    if (flag == "--method") arguments.method = value;
    else if (flag == "--size") arguments.size = value;
    else if (flag == "--backend") arguments.backend = value;
    else if (flag == "--out") arguments.out = value;
    else if (flag == "--reference") arguments.reference = value;
    else if (flag == "--diff-of") arguments.diff_of = value;
    else if (flag == "--order" && value == "auto") arguments.order_auto = true;
    else if (flag == "--error-budget") {
      char* end = nullptr;
      arguments.error_budget = std::strtod(value.c_str(), &end);
      if (value.empty() || *end != '\0' || !(arguments.error_budget > 0) || arguments.error_budget > 10)
        return "bad --error-budget '" + value + "' (a number > 0 and <= 10: a relative error, 0.05 for 5%)";
      arguments.error_budget_given = true;
    }
    else if (flag == "--shadows") {
      if (value != "on" && value != "off") return "bad --shadows '" + value + "' (on or off)";
      arguments.shadows = value == "on";
    }
    else if (flag == "--error-roughness-range") {
      try {
        arguments.error_roughness_ranges.push_back(shclip::host::parse_roughness_range(value));
      } catch (const shclip::InvalidInput& error) {
        return "bad --error-roughness-range: " + std::string(error.what());
      }
    } else {
      char* end = nullptr;
      const long number = std::strtol(value.c_str(), &end, 10);
      const long smallest = 1;
      const long largest = flag == "--order"     ? shclip::host::kMaximumShOrder
                           : flag == "--frames"  ? 100000
                           : flag == "--samples" ? 4096
                                                 : 256;
      if (value.empty() || *end != '\0' || number < smallest || number > largest)
        return "bad " + flag + " '" + value + "' (an integer " + std::to_string(smallest) + " to " +
               std::to_string(largest) + (flag == "--order" ? ", or auto" : "") + ")";
      (flag == "--order"     ? arguments.order
       : flag == "--frames"  ? arguments.frames
       : flag == "--samples" ? arguments.samples
                             : arguments.threads) = static_cast<int>(number);
    }
  }
  if (arguments.error_budget_given && !arguments.order_auto) return "--error-budget needs --order auto";
  if (arguments.scene.empty()) return "no scene given";
  if (arguments.out.empty()) return "--out is required";
  if (!ends_with(arguments.out, ".exr") && !ends_with(arguments.out, ".png"))
    return "--out '" + arguments.out + "' must end in .exr or .png";
  const bool known = arguments.method == "reference" || arguments.method == "diff" ||
                     shclip::host::parse_shading_method(arguments.method).has_value();
  if (!known) return "unknown method '" + arguments.method + "' (sh, sh-legendre, ltc, arvo, mc, reference, diff)";
  if (!shclip::host::parse_shading_method(arguments.diff_of))
    return "unknown --diff-of method '" + arguments.diff_of + "' (sh, sh-legendre, ltc, arvo, mc)";
  // frames 0 (not given) is resolved with the scene (main): 64 for mc and shadowed sh, else 5.
  if (arguments.method == "diff" && arguments.reference.empty()) return "--method diff needs --reference FILE.exr";
  if (!arguments.error_roughness_ranges.empty() && arguments.reference.empty())
    return "--error-roughness-range needs --reference FILE.exr";
  if (!arguments.error_roughness_ranges.empty() && arguments.method == "reference")
    return "--error-roughness-range needs a GPU method (the G-buffer's material index), not reference";
  if (arguments.backend != "gl" && arguments.backend != "vulkan")
    return "unknown backend '" + arguments.backend + "' (gl, vulkan)";
  return "";
}

// The figures of a deferred render (OpenGL or Vulkan: the same lines), after the device line:
// the method's times, then one machine-readable line (tools/bench, tools/compare_methods): the GPU
// timer's frame time, median / min / max over the frames, the compile time and the device.
// cpu_wait names how the CPU clock waited for the GPU, gpu_timer where the GPU times come from.
void print_render_figures(const shclip::host::GlRenderResult& result, shclip::host::ShadingMethod method, int order,
                          int frames, int samples, const std::string& device, const char* cpu_wait,
                          const char* gpu_timer) {
  using namespace shclip::host;
  const std::string order_text =
      shading_method_uses_order(method) ? ", order " + std::to_string(order)
      : method == ShadingMethod::mc
          ? ", " + std::to_string(samples) + " sample(s) per pixel per light per frame, the image the mean of the frames (" +
                std::to_string(samples * frames) + " per pixel per light)"
          : std::string();
  std::printf("method %s%s: shader compile %.2f s; %d frame(s): median %.2f ms per frame (CPU clock, %s); "
              "%s: frame %.2f ms, lighting pass %.2f ms\n",
              shading_method_name(method), order_text.c_str(), result.compile_seconds, frames,
              result.median_wall_milliseconds(), cpu_wait, gpu_timer, result.median_frame_milliseconds(),
              result.median_lighting_milliseconds());
  double fastest = result.frames.front().frame_milliseconds, slowest = fastest;
  for (const GlFrameTimes& frame : result.frames) {
    fastest = std::min(fastest, frame.frame_milliseconds);
    slowest = std::max(slowest, frame.frame_milliseconds);
  }
  std::printf("frame_ms_median=%.4f frame_ms_min=%.4f frame_ms_max=%.4f compile_s=%.3f device=%s\n",
              result.median_frame_milliseconds(), fastest, slowest, result.compile_seconds, device.c_str());
}

void write_image(const std::string& path, const shclip::host::RgbImage& image, bool display_referred) {
  using namespace shclip::host;
  if (ends_with(path, ".exr")) {
    write_exr_image(path, image);
  } else {
    ToneMapping tone_mapping;
    if (display_referred) tone_mapping.curve = ToneCurve::clamp;
    write_png_image(path, image, tone_mapping);
  }
}

void print_comparison(const shclip::host::RgbImage& image, const shclip::host::RgbImage& reference,
                      const std::string& reference_path) {
  const shclip::host::ImageDifference difference = shclip::host::compare_images(image, reference);
  std::printf("against %s: RMSE %.6g (relative %.4g%%), max error %.6g at pixel (%d, %d) channel %d\n",
              reference_path.c_str(), difference.rmse, 100.0 * difference.relative_rmse, difference.max_abs_error,
              difference.max_error_x, difference.max_error_y, difference.max_error_channel);
  std::printf("rmse=%.6g max_error=%.6g relative_rmse=%.6g\n", difference.rmse, difference.max_abs_error,
              difference.relative_rmse);
}

// The error over the surface pixels of each roughness range (the G-buffer of the render); a range
// that selects no pixel throws InvalidInput naming it and the scene's roughness values.
void print_roughness_range_comparisons(const shclip::host::RgbImage& image, const shclip::host::RgbImage& reference,
                                       const shclip::host::GpuGBuffer& gbuffer, const shclip::host::Scene& scene,
                                       const std::vector<shclip::host::RoughnessRange>& ranges) {
  using namespace shclip::host;
  for (const RoughnessRange& range : ranges) {
    const std::vector<bool> selected = roughness_range_mask(gbuffer, scene.materials, range);
    if (std::find(selected.begin(), selected.end(), true) == selected.end())
      throw shclip::InvalidInput("--error-roughness-range " + range.text +
                                 " selects no surface pixel (the scene's material roughness values: " +
                                 material_roughness_list(scene.materials) + ")");
    const ImageDifference difference = compare_images(image, reference, selected);
    std::printf("error_roughness_range=%s pixels=%lld rmse=%.6g max_error=%.6g relative_rmse=%.6g\n",
                range.text.c_str(), difference.pixel_count, difference.rmse, difference.max_abs_error,
                difference.relative_rmse);
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace shclip::host;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
      std::printf("%s%s", kUsage, kHelp);
      return 0;
    }
  }
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--features") return i == 1 ? print_scene_features(argc, argv)
                                                            : usage_error("--features must come first");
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
    const std::string rendered = arguments.method == "diff" ? arguments.diff_of : arguments.method;
    const std::optional<ShadingMethod> rendered_method = parse_shading_method(rendered);
    // Shadows: drawn by OpenGL's mc, sh and sh-legendre (GlDeferredRenderer::draws_shadows), in the
    // build with the scene effects.
    const bool scene_has_shadows = derive_scene_features(scene).has(SceneFeature::shadows);
    const bool shadowed = scene_has_shadows && arguments.shadows && arguments.backend == "gl" &&
                          GlDeferredRenderer::built_with_effects() && rendered_method &&
                          (*rendered_method == ShadingMethod::mc || *rendered_method == ShadingMethod::sh ||
                           *rendered_method == ShadingMethod::sh_legendre);
    if (scene_has_shadows && !shadowed)
      std::fprintf(stderr, "warning: %s: an occluder can shadow a lit receiver; this renderer draws the scene "
                           "unshadowed (host/features/render_plan.h)\n", arguments.scene.c_str());
    if (arguments.frames == 0) arguments.frames = rendered == "mc" || shadowed ? 64 : 5;
    std::printf("%s: %zu triangles, %zu materials, %zu lights; %d x %d\n", arguments.scene.c_str(),
                scene.triangle_count(), scene.materials.size(), scene.lights.size(), size.width, size.height);
    std::optional<RgbImage> reference;
    if (!arguments.reference.empty()) {
      reference = read_exr_image(arguments.reference);
      if (reference->width != size.width || reference->height != size.height)
        throw shclip::InvalidInput("reference " + arguments.reference + " is " + std::to_string(reference->width) +
                                   " x " + std::to_string(reference->height) + ", the render " +
                                   std::to_string(size.width) + " x " + std::to_string(size.height));
    }
    std::fflush(stdout);

    RgbImage image;
    GpuGBuffer gbuffer;  // read back only for --error-roughness-range
    if (arguments.method == "reference") {
      std::printf("device: CPU, %d thread(s) (the exact reference: adaptive quadrature in long double)\n",
                  arguments.threads);
      std::fflush(stdout);
      ReferenceRenderOptions options;
      options.thread_count = arguments.threads;
      if (!arguments.quiet) options.progress = RenderProgressPrinter(stderr, "reference");
      const auto start = std::chrono::steady_clock::now();
      ReferenceRender render = render_reference(scene, size.width, size.height, options);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::printf("method reference: %.1f ms per frame (one frame; G-buffer ray casting included), max error "
                  "estimate %.3g\n",
                  1e3 * seconds, render.max_error_estimate);
      image = std::move(render.radiance);
    } else {
      const ShadingMethod method =
          *parse_shading_method(arguments.method == "diff" ? arguments.diff_of : arguments.method);
      const auto render = [&](auto& renderer, const char* cpu_wait, const char* gpu_timer) {
        std::printf("device: %s\n", renderer.device_description().c_str());
        std::fflush(stdout);
        if (method == ShadingMethod::mc || shadowed) renderer.set_monte_carlo_samples_per_frame(arguments.samples);
        const GlRenderResult result = renderer.render(method, arguments.order, arguments.frames);
        print_render_figures(result, method, arguments.order, arguments.frames, arguments.samples,
                             renderer.device_description(), cpu_wait, gpu_timer);
        if (shadowed)
          std::printf("shadows: drawn (%s), %d sample(s) per pixel per light per frame, the image the mean of the "
                      "%d frames\n",
                      method == ShadingMethod::mc ? "shadowed samples" : "control variates: SH integral + occluded residual",
                      arguments.samples, arguments.frames);
        if ((shadowed || method == ShadingMethod::mc) && scene.medium)
          std::printf("medium: the fog is sampled too (%s per march step and source per frame), so it converges "
                      "over the %d frames like the surfaces\n",
                      method == ShadingMethod::mc ? "one direction sample" : "one shadow ray",
                      arguments.frames);
        if (!arguments.error_roughness_ranges.empty()) gbuffer = renderer.render_gbuffer();
        return result.radiance;
      };
      std::vector<int> material_orders;
      if (arguments.order_auto && shading_method_uses_order(method)) {
        if (arguments.backend == "vulkan")
          throw NotImplementedYet("per-material SH orders (--order auto): not implemented yet in the Vulkan deferred "
                                  "renderer (give --order N)");
        const SceneMaterialOrders chosen = choose_scene_material_orders(
            scene, MaterialOrderTable::load_default(), arguments.error_budget, kMaximumShOrder);
        std::printf("per-material SH orders for an error budget of %g (host/brdf_sh/material_order.h), the shader at "
                    "order %d:\n%s",
                    arguments.error_budget, chosen.maximum_order, describe_scene_material_orders(scene, chosen).c_str());
        material_orders = chosen.orders;
        arguments.order = chosen.maximum_order;
      }
      if (arguments.backend == "vulkan") {
        VulkanDeferredRenderer renderer(scene, size.width, size.height);
        image = render(renderer, "fence", "Vulkan timestamps");
      } else {
        GlDeferredRendererOptions options;
        options.shadows = arguments.shadows;
        options.material_orders = material_orders;
        GlDeferredRenderer renderer(scene, size.width, size.height, options);
        image = render(renderer, "glFinish", "GL timer queries");
      }
    }

    if (reference) print_comparison(image, *reference, arguments.reference);
    if (reference && !arguments.error_roughness_ranges.empty())
      print_roughness_range_comparisons(image, *reference, gbuffer, scene, arguments.error_roughness_ranges);
    if (arguments.method == "diff") {
      const ErrorHeatMap map = make_error_heat_map(image, *reference);
      std::printf("heat map of max-channel |%s - reference|: colour bar 0 (black, left) to %s W/(m^2 sr) (pale "
                  "yellow, right); mean error %.4g\n",
                  arguments.diff_of.c_str(), heat_map_scale_label(map.scale).c_str(), map.mean_error);
      write_image(arguments.out, map.image, true);
    } else {
      write_image(arguments.out, image, false);
    }
    std::printf("wrote %s\n", arguments.out.c_str());
  } catch (const std::exception& error) {
    std::fprintf(stderr, "shclip-render: error: %s\n", error.what());
    return 1;
  }
  return 0;
}
