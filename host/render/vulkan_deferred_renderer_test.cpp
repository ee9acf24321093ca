// The Vulkan deferred renderer against the OpenGL one (the same shaders, both in float) and
// against the CPU reference's exact pixels, at 64 x 36 on assets/scenes/room_spheres.gltf and
// polygon_lights.gltf. Without a Vulkan device (or an OpenGL context) every test FAILS with the
// error (CI has lavapipe, Debian mesa-vulkan-drivers, and llvmpipe); nothing is skipped.
//
// Comparison: pixels whose kind (background, surface, emitter) differs between the two G-buffers
// are silhouette pixels (a pixel centre within float rounding of an edge, rasterised by two
// pipelines); they are counted and bounded. On the other pixels the two images are compared: the
// relative RMS difference over the image and the largest per-pixel difference relative to the
// image's RMS value.
#include "vulkan_deferred_renderer.h"

#include <cmath>
#include <cstdio>
#include <future>
#include <map>
#include <memory>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "gbuffer.h"
#include "gl_deferred_renderer.h"
#include "reference_renderer.h"
#include "render_test_support.h"
#include "shclip/errors.h"

namespace shclip::host {
namespace {

constexpr int kWidth = kTestWidth, kHeight = kTestHeight;

struct SharedState {
  Scene scene;
  ReferenceRender reference;
  std::unique_ptr<VulkanDeferredRenderer> vulkan;
  std::unique_ptr<GlDeferredRenderer> gl;
  std::string vulkan_error, gl_error;
  GpuGBuffer vulkan_gbuffer, gl_gbuffer;
};

// One state per scene file, built on first use: the CPU reference and both renderers. Released by
// the environment below before exit: Vulkan objects must not outlive the loader and its layers,
// whose globals static destruction may already have torn down.
std::map<std::string, std::unique_ptr<SharedState>> states;
class ReleaseRenderersAtTearDown : public ::testing::Environment {
 public:
  void TearDown() override { states.clear(); }
};
const ::testing::Environment* const release_renderers =
    ::testing::AddGlobalTestEnvironment(new ReleaseRenderersAtTearDown);

SharedState& shared(const std::string& scene_file) {
  std::unique_ptr<SharedState>& state = states[scene_file];
  if (!state) {
    state = std::make_unique<SharedState>();
    state->scene = load_test_scene(scene_file);
    state->reference = render_reference(state->scene, render_gbuffer(state->scene, kWidth, kHeight));
    state->vulkan = make_test_renderer<VulkanDeferredRenderer>(state->scene, state->vulkan_error, &state->vulkan_gbuffer);
    state->gl = make_test_renderer<GlDeferredRenderer>(state->scene, state->gl_error, &state->gl_gbuffer);
  }
  return *state;
}

// Both renderers of the scene, or a failed test naming the Vulkan or EGL error.
#define SHCLIP_REQUIRE_RENDERERS(scene_file)                                                                   \
  ASSERT_NE(shared(scene_file).vulkan, nullptr) << "no Vulkan deferred renderer: " << shared(scene_file).vulkan_error; \
  ASSERT_NE(shared(scene_file).gl, nullptr) << "no OpenGL deferred renderer: " << shared(scene_file).gl_error;         \
  SharedState& state = shared(scene_file)

TEST(VulkanDeferredRenderer, CreatesAVulkanDevice) {
  ASSERT_NE(shared("room_spheres.gltf").vulkan, nullptr)
      << "no Vulkan deferred renderer: " << shared("room_spheres.gltf").vulkan_error;
  const std::string description = shared("room_spheres.gltf").vulkan->device_description();
  std::printf("device: %s\n", description.c_str());
  EXPECT_EQ(description.rfind("Vulkan 1.", 0), 0u) << description;
  EXPECT_NE(description.find(" on "), std::string::npos) << description;
}

// The pixels whose kind differs between the two G-buffers; on the others, the worst position and
// normal differences (surfaces) and whether the materials agree.
struct GBufferDifference {
  int kind_mismatches = 0, surfaces = 0, emitters = 0;
  double worst_position = 0, worst_normal = 0;
  bool materials_match = true;
};
GBufferDifference compare_gbuffers(const SharedState& state, const std::string& scene_file) {
  GBufferDifference difference;
  const GpuGBuffer& vk = state.vulkan_gbuffer;
  const GpuGBuffer& gl = state.gl_gbuffer;
  for (std::size_t pixel = 0; pixel < vk.kind.size(); ++pixel) {
    if (vk.kind[pixel] != gl.kind[pixel]) {
      ++difference.kind_mismatches;
      continue;
    }
    difference.emitters += vk.kind[pixel] == GpuPixelKind::emitter;
    if (vk.kind[pixel] != GpuPixelKind::surface) continue;
    ++difference.surfaces;
    difference.materials_match = difference.materials_match && vk.material_index[pixel] == gl.material_index[pixel];
    difference.worst_position = std::max(difference.worst_position,
                                         static_cast<double>(glm::length(vk.position[pixel] - gl.position[pixel])));
    difference.worst_normal =
        std::max(difference.worst_normal, static_cast<double>(glm::length(vk.normal[pixel] - gl.normal[pixel])));
  }
  std::printf("%s Vulkan vs OpenGL G-buffer: %d kind mismatches of %zu pixels; %d surface, %d emitter pixels agree; "
              "worst position %.3g m, worst normal %.3g\n",
              scene_file.c_str(), difference.kind_mismatches, vk.kind.size(), difference.surfaces, difference.emitters,
              difference.worst_position, difference.worst_normal);
  return difference;
}

// The same matrices and viewport transform, the same winding and culling rules, the same shaders:
// the two rasterisers (llvmpipe's OpenGL and lavapipe's Vulkan) give the same coverage except for
// pixel centres exactly on an edge, where the two APIs' tie-breaking rules (top-left with y up or
// y down) may differ. Measured at 64 x 36: 0 mismatches of 2304 pixels on both scenes; allowed 1%
// (23). On the agreeing pixels: the same material, positions within 5e-5 m and normals within
// 5e-5 (measured room_spheres 1.0e-5 m and 5.8e-6, polygon_lights 5.1e-6 m and 3.3e-6: float
// interpolation of the same vertices by two pipelines, ~10 ulps at 8 m).
void expect_gbuffers_agree(const std::string& scene_file, bool expect_emitters) {
  SHCLIP_REQUIRE_RENDERERS(scene_file);
  const GBufferDifference difference = compare_gbuffers(state, scene_file);
  EXPECT_LE(difference.kind_mismatches, kWidth * kHeight / 100);
  EXPECT_TRUE(difference.materials_match);
  EXPECT_GT(difference.surfaces, kWidth * kHeight / 4);
  if (expect_emitters) EXPECT_GT(difference.emitters, 0);
  EXPECT_LT(difference.worst_position, 5e-5);
  EXPECT_LT(difference.worst_normal, 5e-5);
}

TEST(VulkanDeferredRenderer, GBufferMatchesOpenGlOnRoomSpheres) { expect_gbuffers_agree("room_spheres.gltf", false); }
TEST(VulkanDeferredRenderer, GBufferMatchesOpenGlOnPolygonLights) { expect_gbuffers_agree("polygon_lights.gltf", true); }

struct ImageDifference {
  double relative_rms = 0, worst_relative = 0;
  int compared = 0, silhouette = 0;
};
// Renders with both; the Vulkan render runs on a second thread so that the two drivers' shader
// compilers (each single-threaded, seconds to tens of seconds on lavapipe and llvmpipe) overlap.
// The OpenGL context stays on this thread; the Vulkan renderer is used by one thread at a time.
ImageDifference compare_with_opengl(SharedState& state, ShadingMethod method, int order, const std::string& scene_file,
                                    int frames = 1) {
  std::future<GlRenderResult> vulkan_render = std::async(
      std::launch::async, [&state, method, order, frames] { return state.vulkan->render(method, order, frames); });
  const GlRenderResult gl = state.gl->render(method, order, frames);
  const GlRenderResult vk = vulkan_render.get();
  ImageDifference difference;
  double squared = 0, norm = 0, worst = 0;
  for (std::size_t pixel = 0; pixel < state.vulkan_gbuffer.kind.size(); ++pixel) {
    if (state.vulkan_gbuffer.kind[pixel] != state.gl_gbuffer.kind[pixel]) {
      ++difference.silhouette;
      continue;
    }
    ++difference.compared;
    for (std::size_t c = 0; c < 3; ++c) {
      const double a = vk.radiance.values[pixel * 3 + c], b = gl.radiance.values[pixel * 3 + c];
      squared += (a - b) * (a - b);
      norm += b * b;
      worst = std::max(worst, std::abs(a - b));
    }
  }
  difference.relative_rms = std::sqrt(squared / norm);
  difference.worst_relative = worst / std::sqrt(norm / (3.0 * difference.compared));
  std::printf("%s %s%s: Vulkan vs OpenGL relative RMS difference %.3g, worst pixel %.3g of the RMS value, over %d "
              "pixels (%d silhouette pixels left out); Vulkan compile %.2f s, OpenGL %.2f s\n",
              scene_file.c_str(), shading_method_name(method),
              shading_method_uses_order(method) ? (" order " + std::to_string(order)).c_str() : "",
              difference.relative_rms, difference.worst_relative, difference.compared, difference.silhouette,
              vk.compile_seconds, gl.compile_seconds);
  return difference;
}

// The same SPIR-V-equivalent shader programs on the same G-buffer values: differences come from
// the two compilers' float code (fused multiply-adds, the order of operations) only. Measured
// relative RMS difference (worst pixel / image RMS) on room_spheres: sh order 1 4.2e-7 (7.8e-6),
// order 2 4.6e-7 (8.0e-6; order 4, not run: 1.6e-6), ltc 1.3e-6 (7.8e-5), arvo 3.7e-6
// (2.1e-4); polygon_lights: ltc 1.2e-7 (4.2e-6), sh order 2 1.1e-7 (4.6e-6). Allowed: relative
// RMS 1e-4 and a worst pixel within 1e-2 of the image's RMS value. The sh orders tested are 1 and 2: lavapipe compiles the lighting
// shader slowly (order 4: ~30 s, arvo ~50 s on a loaded 2-core machine), and the test should stay
// near 90 s.
void expect_images_agree(const std::string& scene_file, ShadingMethod method, int order) {
  SHCLIP_REQUIRE_RENDERERS(scene_file);
  const ImageDifference difference = compare_with_opengl(state, method, order, scene_file);
  EXPECT_LE(difference.silhouette, kWidth * kHeight / 100);
  EXPECT_LT(difference.relative_rms, 1e-4) << shading_method_name(method) << " " << order;
  EXPECT_LT(difference.worst_relative, 1e-2) << shading_method_name(method) << " " << order;
}

TEST(VulkanDeferredRenderer, ShOrder1MatchesOpenGl) { expect_images_agree("room_spheres.gltf", ShadingMethod::sh, 1); }
TEST(VulkanDeferredRenderer, ShOrder2MatchesOpenGl) { expect_images_agree("room_spheres.gltf", ShadingMethod::sh, 2); }
TEST(VulkanDeferredRenderer, LtcMatchesOpenGl) { expect_images_agree("room_spheres.gltf", ShadingMethod::ltc, 1); }
TEST(VulkanDeferredRenderer, ArvoMatchesOpenGl) { expect_images_agree("room_spheres.gltf", ShadingMethod::arvo, 1); }
TEST(VulkanDeferredRenderer, PolygonLightsMatchOpenGl) {
  expect_images_agree("polygon_lights.gltf", ShadingMethod::ltc, 1);
  expect_images_agree("polygon_lights.gltf", ShadingMethod::sh, 2);
}

// mc: the same random numbers (seeded by pixel, frame and light) through the same estimator, 4
// progressive frames of 2 samples, so the two means agree to float rounding except where rounding
// moves a sample across a decision (a light or BRDF sample's branch). Measured relative RMS
// difference 9.3e-6, worst pixel 2.8e-4 of the image's RMS value (both APIs see OpenGL's
// gl_FragCoord, the seed); allowed 1e-3 and 0.1, room for a flipped decision on another driver.
TEST(VulkanDeferredRenderer, MonteCarloMatchesOpenGl) {
  SHCLIP_REQUIRE_RENDERERS("room_spheres.gltf");
  state.vulkan->set_monte_carlo_samples_per_frame(2);
  state.gl->set_monte_carlo_samples_per_frame(2);
  EXPECT_EQ(state.vulkan->monte_carlo_samples_per_frame(), 2);
  EXPECT_THROW(state.vulkan->set_monte_carlo_samples_per_frame(0), InvalidInput);
  EXPECT_THROW(state.vulkan->set_monte_carlo_first_frame(-1), InvalidInput);
  const ImageDifference difference = compare_with_opengl(state, ShadingMethod::mc, 1, "room_spheres.gltf", 4);
  EXPECT_LT(difference.relative_rms, 1e-3);
  EXPECT_LT(difference.worst_relative, 0.1);
  // Other random numbers give another image (the seed's frame offset reaches the shader).
  state.vulkan->set_monte_carlo_first_frame(4);
  const RgbImage other = state.vulkan->render(ShadingMethod::mc, 1, 4).radiance;
  state.vulkan->set_monte_carlo_first_frame(0);
  const RgbImage same = state.vulkan->render(ShadingMethod::mc, 1, 4).radiance;
  const RgbImage again = state.vulkan->render(ShadingMethod::mc, 1, 4).radiance;
  EXPECT_EQ(same.values, again.values);  // reproducible
  EXPECT_NE(same.values, other.values);
  state.vulkan->set_monte_carlo_samples_per_frame(1);
  state.gl->set_monte_carlo_samples_per_frame(1);
}

// An emitter pixel carries the light's float radiance unchanged; background pixels are exactly 0
// (polygon_lights: seven lights, concave ones, a two-sided one seen edge-on).
TEST(VulkanDeferredRenderer, EmitterAndBackgroundPixelsEqualTheReferenceExactly) {
  SHCLIP_REQUIRE_RENDERERS("polygon_lights.gltf");
  for (ShadingMethod method : {ShadingMethod::ltc, ShadingMethod::sh, ShadingMethod::mc}) {
    const RgbImage image = state.vulkan->render(method, 2, method == ShadingMethod::mc ? 3 : 1).radiance;
    int emitters = 0, backgrounds = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const std::size_t pixel = static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x);
        const PixelKind expected = state.reference.pixel_kind[pixel];
        const GpuPixelKind got = state.vulkan_gbuffer.kind[pixel];
        const bool emitter = expected == PixelKind::emitter && got == GpuPixelKind::emitter;
        const bool background = expected == PixelKind::background && got == GpuPixelKind::background;
        if (!emitter && !background) continue;
        emitters += emitter;
        backgrounds += background;
        for (int c = 0; c < 3; ++c)
          ASSERT_EQ(image.at(x, y, c), state.reference.radiance.at(x, y, c))
              << shading_method_name(method) << " pixel (" << x << ", " << y << ") channel " << c;
      }
    EXPECT_GT(emitters, 10);
    EXPECT_GT(backgrounds, 10);
  }
}

TEST(VulkanDeferredRenderer, TimesEveryFrameAndRejectsBadArguments) {
  SHCLIP_REQUIRE_RENDERERS("room_spheres.gltf");
  const GlRenderResult result = state.vulkan->render(ShadingMethod::ltc, 1, 3);
  ASSERT_EQ(result.frames.size(), 3u);
  for (const GlFrameTimes& frame : result.frames) {
    EXPECT_GT(frame.wall_milliseconds, 0.0);
    EXPECT_GT(frame.frame_milliseconds, 0.0);
    EXPECT_GT(frame.lighting_milliseconds, 0.0);
    EXPECT_LE(frame.lighting_milliseconds, frame.frame_milliseconds);
    EXPECT_LE(frame.frame_milliseconds, frame.wall_milliseconds * 1.01);
  }
  EXPECT_THROW(state.vulkan->render(ShadingMethod::sh, 0, 1), InvalidInput);
  EXPECT_THROW(state.vulkan->render(ShadingMethod::sh, 17, 1), InvalidInput);
  EXPECT_THROW(state.vulkan->render(ShadingMethod::ltc, 1, 0), InvalidInput);
  EXPECT_THROW(new VulkanDeferredRenderer(state.scene, 0, 10), InvalidInput);
}

}  // namespace
}  // namespace shclip::host
