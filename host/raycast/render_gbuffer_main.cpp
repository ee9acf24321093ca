// shclip-render-gbuffer: loads a glTF scene, ray casts its G-buffer on the CPU and writes it as
// images, to look at a scene and time the ray caster.
//
//   shclip-render-gbuffer SCENE.gltf [--width W] [--height H] [--threads N] [--output PREFIX]
//
// Writes PREFIX_normal.png (shading normal, n / 2 + 1/2), PREFIX_albedo.png (each pixel's
// material base colour; misses black) and PREFIX_position.exr (world position); prints the
// scene's counts, its warnings and the ray-casting time.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "gbuffer.h"
#include "gltf_scene_loader.h"
#include "image_files.h"

namespace {

int usage() {
  std::fprintf(stderr, "usage: shclip-render-gbuffer SCENE.gltf [--width W] [--height H] [--threads N] "
                       "[--output PREFIX]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace shclip::host;
  if (argc < 2) return usage();
  const std::string scene_path = argv[1];
  int width = 640, height = 360, threads = 2;
  std::string prefix = "gbuffer";
  for (int i = 2; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) return usage();
    const std::string value = argv[++i];
    if (flag == "--width") width = std::atoi(value.c_str());
    else if (flag == "--height") height = std::atoi(value.c_str());
    else if (flag == "--threads") threads = std::atoi(value.c_str());
    else if (flag == "--output") prefix = value;
    else return usage();
  }
  try {
    const auto load_start = std::chrono::steady_clock::now();
    const LoadedScene loaded = load_gltf_scene(scene_path);
    const auto load_end = std::chrono::steady_clock::now();
    for (const std::string& warning : loaded.warnings) std::fprintf(stderr, "warning: %s\n", warning.c_str());
    const Scene& scene = loaded.scene;
    std::printf("%s: %zu meshes, %zu triangles, %zu materials, %zu lights; loaded in %.1f ms\n", scene_path.c_str(),
                scene.meshes.size(), scene.triangle_count(), scene.materials.size(), scene.lights.size(),
                std::chrono::duration<double, std::milli>(load_end - load_start).count());
    for (const PolygonLight& light : scene.lights) {
      std::printf("  light %-24s %zu vertices, area %.4f m^2, normal (%.3f, %.3f, %.3f)%s\n", light.name.c_str(),
                  light.vertices.size(), light.area, light.front_normal.x, light.front_normal.y, light.front_normal.z,
                  light.two_sided ? ", two-sided" : "");
    }
    const auto bvh_start = std::chrono::steady_clock::now();
    const SceneRayCaster caster(scene);
    const auto cast_start = std::chrono::steady_clock::now();
    GBufferOptions options;
    options.thread_count = threads;
    const GBuffer gbuffer = render_gbuffer(scene, caster, width, height, options);
    const auto cast_end = std::chrono::steady_clock::now();
    std::size_t hits = 0;
    for (const std::uint8_t hit : gbuffer.hit) hits += hit;
    std::printf("BVH: %zu nodes, depth %d, built in %.1f ms; G-buffer %d x %d on %d thread(s): %.1f ms, %.1f%% of "
                "pixels hit\n",
                caster.bvh().node_count(), caster.bvh().depth(),
                std::chrono::duration<double, std::milli>(cast_start - bvh_start).count(), width, height, threads,
                std::chrono::duration<double, std::milli>(cast_end - cast_start).count(),
                100.0 * static_cast<double>(hits) / static_cast<double>(gbuffer.hit.size()));

    RgbImage normals(width, height), albedo(width, height), positions(width, height);
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const std::size_t pixel = gbuffer.pixel_index(x, y);
        if (!gbuffer.hit[pixel]) continue;
        const Material& material = scene.materials[static_cast<std::size_t>(gbuffer.material_index[pixel])];
        for (int c = 0; c < 3; ++c) {
          normals.at(x, y, c) = 0.5f * gbuffer.normal[pixel][c] + 0.5f;
          albedo.at(x, y, c) = material.base_color[c];
          positions.at(x, y, c) = gbuffer.position[pixel][c];
        }
      }
    }
    // The normal map is display-referred already; albedo is linear and only sRGB-encoded.
    write_png_image(prefix + "_normal.png", normals, {0.0f, ToneCurve::clamp});
    write_png_image(prefix + "_albedo.png", albedo, {0.0f, ToneCurve::clamp});
    write_exr_image(prefix + "_position.exr", positions);
    std::printf("wrote %s_normal.png, %s_albedo.png, %s_position.exr\n", prefix.c_str(), prefix.c_str(), prefix.c_str());
  } catch (const std::exception& error) {
    std::fprintf(stderr, "error: %s\n", error.what());
    return 1;
  }
  return 0;
}
