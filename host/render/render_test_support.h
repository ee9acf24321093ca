// What the deferred renderers' tests (gl_deferred_renderer_test.cpp, gl_deferred_renderer_mc_test.cpp,
// vulkan_deferred_renderer_test.cpp) share: the scenes of assets/scenes at 64 x 36, and renderers
// that keep the reason they could not be made, so that a test FAILS naming it (nothing is
// skipped). Needs SHCLIP_SCENES_DIRECTORY (CMakeLists.txt).
#pragma once

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <string>

#include "gl_deferred_renderer.h"
#include "gltf_scene_loader.h"

#ifndef SHCLIP_SCENES_DIRECTORY
#error "SHCLIP_SCENES_DIRECTORY must name the repository's assets/scenes folder"
#endif

namespace shclip::host {

inline constexpr int kTestWidth = 64, kTestHeight = 36;

// The largest |second - 2 first| / max(|2 first|, 1e-3) over the values (the light-edit tests:
// doubling every radiance doubles every pixel).
inline double largest_deviation_from_double(const RgbImage& first, const RgbImage& second) {
  double largest = 0;
  for (std::size_t i = 0; i < first.values.size(); ++i) {
    const double doubled = 2.0 * first.values[i];
    largest = std::max(largest, std::abs(second.values[i] - doubled) / std::max(std::abs(doubled), 1e-3));
  }
  return largest;
}

// assets/scenes/<scene_file>.
inline Scene load_test_scene(const std::string& scene_file) {
  return load_gltf_scene(std::string(SHCLIP_SCENES_DIRECTORY) + "/" + scene_file).scene;
}

// A Renderer (GlDeferredRenderer or VulkanDeferredRenderer) of the scene at the test size, with its
// G-buffer in *gbuffer when given; null, with the exception's text in `error`, when either throws.
template <typename Renderer>
std::unique_ptr<Renderer> make_test_renderer(const Scene& scene, std::string& error, GpuGBuffer* gbuffer = nullptr) {
  try {
    auto renderer = std::make_unique<Renderer>(scene, kTestWidth, kTestHeight);
    if (gbuffer) *gbuffer = renderer->render_gbuffer();
    return renderer;
  } catch (const std::exception& exception) {
    error = exception.what();
    return nullptr;
  }
}

}  // namespace shclip::host
