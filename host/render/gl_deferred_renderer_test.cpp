// The OpenGL deferred renderer against the CPU: its G-buffer against host/raycast's, and every
// method's image against the exact `reference` (host/reference) on assets/scenes/room_spheres.gltf
// at 64 x 36. Without an OpenGL context every test FAILS with the EGL error (CI has llvmpipe).
//
// Errors are measured on the pixels that both renderers call surfaces (silhouette pixels where
// rasteriser and ray caster disagree are counted by the G-buffer test, not averaged into the
// methods' errors), per channel, relative to the reference's RMS value there.
#include "gl_deferred_renderer.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "gbuffer.h"
#include "reference_renderer.h"
#include "render_test_support.h"
#include "shclip/errors.h"

namespace shclip::host {
namespace {

constexpr int kWidth = kTestWidth, kHeight = kTestHeight;

struct SharedState {
  Scene scene;
  GBuffer cpu_gbuffer;
  ReferenceRender reference;
  ReferenceRender phong_reference;  // the Phong BRDF (the arvo method's), made on first use
  std::unique_ptr<GlDeferredRenderer> renderer;
  std::string renderer_error;
};

// One state per scene file, built on first use: the CPU G-buffer, the reference and a renderer.
SharedState& shared(const std::string& scene_file = "room_spheres.gltf") {
  static std::map<std::string, std::unique_ptr<SharedState>> states;
  std::unique_ptr<SharedState>& state = states[scene_file];
  if (!state) {
    state = std::make_unique<SharedState>();
    state->scene = load_test_scene(scene_file);
    state->cpu_gbuffer = render_gbuffer(state->scene, kWidth, kHeight);
    state->reference = render_reference(state->scene, state->cpu_gbuffer);
    state->renderer = make_test_renderer<GlDeferredRenderer>(state->scene, state->renderer_error);
  }
  return *state;
}

// The renderer of the scene, or a failed test naming the EGL/GL error.
#define SHCLIP_REQUIRE_RENDERER(scene_file)                                                       \
  ASSERT_NE(shared(scene_file).renderer, nullptr) << "no OpenGL deferred renderer: " << shared(scene_file).renderer_error; \
  GlDeferredRenderer& renderer = *shared(scene_file).renderer

struct SurfaceError {
  double rmse = 0, relative_rmse = 0, max_error = 0;
  int pixels = 0;
};

// Over the pixels that are surfaces in both the GPU G-buffer and the reference, of materials
// with at least minimum_roughness (0: all).
SurfaceError surface_error(const RgbImage& image, const GpuGBuffer& gpu, float minimum_roughness = 0,
                           const std::string& scene_file = "room_spheres.gltf", bool phong_reference = false) {
  const ReferenceRender& reference = phong_reference ? shared(scene_file).phong_reference : shared(scene_file).reference;
  const Scene& scene = shared(scene_file).scene;
  SurfaceError error;
  double squared = 0, reference_squared = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const std::size_t pixel = static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x);
      if (reference.pixel_kind[pixel] != PixelKind::surface || gpu.kind[pixel] != GpuPixelKind::surface) continue;
      const int material = shared(scene_file).cpu_gbuffer.material_index[pixel];
      if (scene.materials[static_cast<std::size_t>(material)].roughness < minimum_roughness) continue;
      ++error.pixels;
      for (int c = 0; c < 3; ++c) {
        const double difference = image.at(x, y, c) - reference.radiance.at(x, y, c);
        squared += difference * difference;
        reference_squared += reference.radiance.at(x, y, c) * reference.radiance.at(x, y, c);
        error.max_error = std::max(error.max_error, std::abs(difference));
      }
    }
  error.rmse = std::sqrt(squared / (3.0 * error.pixels));
  error.relative_rmse = std::sqrt(squared / reference_squared);
  return error;
}

// The error of a method over all surface pixels, and over the rough materials (roughness >= 0.5:
// floor, wall and the red, green and blue spheres; the gold (0.3) and silver (0.1) spheres'
// highlights are what low SH orders cannot resolve).
struct MethodError {
  SurfaceError all, rough;
};
MethodError method_error(ShadingMethod method, int order) {
  GlDeferredRenderer& renderer = *shared().renderer;
  const GlRenderResult result = renderer.render(method, order, 1);
  const GpuGBuffer gbuffer = renderer.render_gbuffer();
  const MethodError error{surface_error(result.radiance, gbuffer), surface_error(result.radiance, gbuffer, 0.5f)};
  std::printf("%s order %d: relative RMSE %.5f, RMSE %.5g, max error %.5g over %d surface pixels; rough materials: "
              "relative RMSE %.5f, max error %.5g over %d pixels (compile %.1f s)\n",
              shading_method_name(method), order, error.all.relative_rmse, error.all.rmse, error.all.max_error,
              error.all.pixels, error.rough.relative_rmse, error.rough.max_error, error.rough.pixels,
              result.compile_seconds);
  return error;
}

TEST(GlDeferredRenderer, CreatesAnOpenGlContext) {
  SHCLIP_REQUIRE_RENDERER("room_spheres.gltf");
  EXPECT_NE(renderer.device_description().find("OpenGL"), std::string::npos);
}

// GPU pixel kinds against the reference's (background, surface, emitter) and, on agreeing surface
// pixels, material, position and normal against the CPU G-buffer.
struct GBufferAgreement {
  int kind_mismatches = 0, surfaces = 0, emitters = 0;
  double worst_position = 0, worst_normal = 0;
  bool materials_match = true;
};
GBufferAgreement compare_gbuffers(const std::string& scene_file) {
  SharedState& state = shared(scene_file);
  const GpuGBuffer gpu = state.renderer->render_gbuffer();
  const GBuffer& cpu = state.cpu_gbuffer;
  GBufferAgreement agreement;
  for (std::size_t pixel = 0; pixel < gpu.kind.size(); ++pixel) {
    const PixelKind expected = state.reference.pixel_kind[pixel];
    const GpuPixelKind got = gpu.kind[pixel];
    const bool same = static_cast<int>(expected) == static_cast<int>(got);
    agreement.kind_mismatches += !same;
    agreement.emitters += same && got == GpuPixelKind::emitter;
    if (!same || got != GpuPixelKind::surface) continue;
    ++agreement.surfaces;
    agreement.materials_match = agreement.materials_match && gpu.material_index[pixel] == cpu.material_index[pixel];
    agreement.worst_position =
        std::max(agreement.worst_position, static_cast<double>(glm::length(gpu.position[pixel] - cpu.position[pixel])));
    agreement.worst_normal =
        std::max(agreement.worst_normal, static_cast<double>(glm::length(gpu.normal[pixel] - cpu.normal[pixel])));
  }
  std::printf("%s G-buffer: %d kind mismatches of %zu pixels; %d surface, %d emitter pixels agree; worst position "
              "%.3g m, worst normal %.3g\n",
              scene_file.c_str(), agreement.kind_mismatches, gpu.kind.size(), agreement.surfaces, agreement.emitters,
              agreement.worst_position, agreement.worst_normal);
  return agreement;
}

// static_cast<int> above relies on the two enums numbering the kinds alike.
static_assert(static_cast<int>(PixelKind::background) == static_cast<int>(GpuPixelKind::background) &&
              static_cast<int>(PixelKind::surface) == static_cast<int>(GpuPixelKind::surface) &&
              static_cast<int>(PixelKind::emitter) == static_cast<int>(GpuPixelKind::emitter));

// Both sample the exact pixel centres with the same matrices, so a pixel's kind differs only where
// its centre lies within float rounding of an edge (the GPU rasterises in float, the ray caster
// intersects in double). Measured at 64 x 36: room_spheres 0 of 2304 pixels,
// polygon_lights 1 (on an edge of one of its 7 lights). Allowed: 1%
// (23 pixels). On agreeing surface pixels: the same material, positions within 1e-3 m (measured
// 1.7e-4 m: float interpolation against double intersection, scenes ~12 m across) and normals
// within 1e-3 (measured 3.7e-4).
void expect_gbuffer_agreement(const std::string& scene_file, bool expect_emitters) {
  const GBufferAgreement agreement = compare_gbuffers(scene_file);
  EXPECT_LE(agreement.kind_mismatches, kWidth * kHeight / 100);
  EXPECT_TRUE(agreement.materials_match);
  EXPECT_GT(agreement.surfaces, kWidth * kHeight / 4);
  if (expect_emitters) EXPECT_GT(agreement.emitters, 0);
  EXPECT_LT(agreement.worst_position, 1e-3);
  EXPECT_LT(agreement.worst_normal, 1e-3);
}

TEST(GlDeferredRenderer, GBufferMatchesTheCpuRayCasterOnRoomSpheres) {
  SHCLIP_REQUIRE_RENDERER("room_spheres.gltf");
  expect_gbuffer_agreement("room_spheres.gltf", false);  // its light is above the camera's view
}

TEST(GlDeferredRenderer, GBufferMatchesTheCpuRayCasterOnPolygonLights) {
  SHCLIP_REQUIRE_RENDERER("polygon_lights.gltf");
  expect_gbuffer_agreement("polygon_lights.gltf", true);
}

// An emitter pixel carries the light's float radiance unchanged in every method (polygon_lights:
// seven lights, concave, one two-sided seen edge-on); background pixels are exactly 0.
TEST(GlDeferredRenderer, EmitterAndBackgroundPixelsEqualTheReferenceExactly) {
  SHCLIP_REQUIRE_RENDERER("polygon_lights.gltf");
  const GpuGBuffer gpu = renderer.render_gbuffer();
  const ReferenceRender& reference = shared("polygon_lights.gltf").reference;
  for (ShadingMethod method : {ShadingMethod::ltc, ShadingMethod::sh}) {
    const RgbImage image = renderer.render(method, 2, 1).radiance;
    int emitters = 0, backgrounds = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const std::size_t pixel = static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x);
        const bool emitter = reference.pixel_kind[pixel] == PixelKind::emitter && gpu.kind[pixel] == GpuPixelKind::emitter;
        const bool background =
            reference.pixel_kind[pixel] == PixelKind::background && gpu.kind[pixel] == GpuPixelKind::background;
        if (!emitter && !background) continue;
        emitters += emitter;
        backgrounds += background;
        for (int c = 0; c < 3; ++c)
          ASSERT_EQ(image.at(x, y, c), reference.radiance.at(x, y, c))
              << shading_method_name(method) << " pixel (" << x << ", " << y << ") channel " << c;
      }
    EXPECT_GT(emitters, 10);
    EXPECT_GT(backgrounds, 10);
  }
}

// The SH methods converge to the reference as the order rises: the BRDF's SH expansion is
// truncated at order N, so the error falls with N. Measured relative RMSE (ZHF integrator) over
// all surface pixels: order 2 0.771, order 4 0.619, order 8 0.361 (the gold and silver spheres'
// highlights dominate); over the rough materials: order 2 0.191, order 4
// 0.0306, order 8 0.0080 (allowed at order 8: 0.45 and 0.02).
TEST(GlDeferredRenderer, ShErrorFallsAsTheOrderRises) {
  SHCLIP_REQUIRE_RENDERER("room_spheres.gltf");
  const MethodError order2 = method_error(ShadingMethod::sh, 2);
  const MethodError order4 = method_error(ShadingMethod::sh, 4);
  const MethodError order8 = method_error(ShadingMethod::sh, 8);
  EXPECT_LT(order4.all.rmse, order2.all.rmse);
  EXPECT_LT(order8.all.rmse, order4.all.rmse);
  EXPECT_LT(order8.all.rmse, 0.6 * order2.all.rmse);
  EXPECT_LT(order8.rough.rmse, order2.rough.rmse);
  EXPECT_LT(order8.all.relative_rmse, 0.45);    // measured 0.361
  EXPECT_LT(order8.rough.relative_rmse, 0.02);  // measured 0.0080
}

// Both integrators compute the same SH projection of the same polygon, so at one order their
// images agree far more closely than either agrees with the reference (measured relative RMS
// difference 1.6e-6 at order 6; allowed 1e-4).
TEST(GlDeferredRenderer, LegendreIntegratorAgreesWithZonalHarmonicFactorization) {
  SHCLIP_REQUIRE_RENDERER("room_spheres.gltf");
  const RgbImage zhf = renderer.render(ShadingMethod::sh, 6, 1).radiance;
  const RgbImage legendre = renderer.render(ShadingMethod::sh_legendre, 6, 1).radiance;
  double squared = 0, norm = 0;
  for (std::size_t i = 0; i < zhf.values.size(); ++i) {
    squared += (zhf.values[i] - legendre.values[i]) * (zhf.values[i] - legendre.values[i]);
    norm += zhf.values[i] * zhf.values[i];
  }
  std::printf("sh vs sh-legendre at order 6: relative RMS difference %.3g\n", std::sqrt(squared / norm));
  EXPECT_LT(std::sqrt(squared / norm), 1e-4);
}

// LTC: the fitted table's approximation of the GGX lobe, good for every roughness (measured
// relative RMSE 0.0135 over all surface pixels, 0.0228 over the rough ones; allowed 3.5%).
TEST(GlDeferredRenderer, LtcIsCloseToTheReference) {
  SHCLIP_REQUIRE_RENDERER("room_spheres.gltf");
  const MethodError error = method_error(ShadingMethod::ltc, 1);
  EXPECT_LT(error.all.relative_rmse, 0.035);
  EXPECT_LT(error.rough.relative_rmse, 0.035);
}

// Arvo shades a different BRDF than the others (Lambert + f0 times a normalised Phong lobe of the
// material's integer exponent, no Fresnel or masking), so it is checked against the exact image of
// that BRDF (ReferenceBrdf::phong): the closed form in float against adaptive quadrature in long
// double. Measured relative RMSE 1.9e-6 over all surface pixels, max error 3.3e-5 W/(m^2 sr)
// (float rounding; exponents up to the cap 1e4, on the silver sphere). Allowed: 1e-4.
// (Against the GGX reference it only resembles it: 0.436 relative RMSE, the metals' highlights.)
TEST(GlDeferredRenderer, ArvoMatchesTheExactPhongReference) {
  SHCLIP_REQUIRE_RENDERER("room_spheres.gltf");
  SharedState& state = shared();
  ReferenceRenderOptions options;
  options.brdf = ReferenceBrdf::phong;
  state.phong_reference = render_reference(state.scene, state.cpu_gbuffer, options);
  const GlRenderResult result = renderer.render(ShadingMethod::arvo, 1, 1);
  const SurfaceError error = surface_error(result.radiance, renderer.render_gbuffer(), 0, "room_spheres.gltf", true);
  std::printf("arvo vs the Phong reference: relative RMSE %.3g, max error %.3g over %d pixels\n", error.relative_rmse,
              error.max_error, error.pixels);
  EXPECT_LT(error.relative_rmse, 1e-4);
}

// polygon_lights: seven lights, two of them concave, one reaching below the floor (clipped by the
// horizon), one two-sided seen edge-on, over a rough floor and sphere. Measured relative RMSE over
// the surface pixels at 64 x 36: ltc 0.101, sh order 8 0.147 (allowed 0.15 and 0.22). The error
// sits on the floor (roughness 0.35) seen at grazing angles next to the low lights (the L and the
// quad cut by the floor plane), where the GGX lobe is sharpest: at 160 x 90 sh's whole-image
// relative RMSE falls from 6.4% (order 4) to 3.2% (8) and 2.0% (12), so it is truncation.
TEST(GlDeferredRenderer, PolygonLightsSceneIsCloseToTheReference) {
  SHCLIP_REQUIRE_RENDERER("polygon_lights.gltf");
  const GpuGBuffer gbuffer = renderer.render_gbuffer();
  const struct {
    ShadingMethod method;
    int order;
    double allowed;
  } cases[] = {{ShadingMethod::ltc, 1, 0.15}, {ShadingMethod::sh, 8, 0.22}};
  for (const auto& [method, order, allowed] : cases) {
    const SurfaceError error =
        surface_error(renderer.render(method, order, 1).radiance, gbuffer, 0.0f, "polygon_lights.gltf");
    std::printf("polygon_lights %s order %d: relative RMSE %.5f, max error %.5g over %d surface pixels\n",
                shading_method_name(method), order, error.relative_rmse, error.max_error, error.pixels);
    EXPECT_LT(error.relative_rmse, allowed) << shading_method_name(method);
  }
}

TEST(GlDeferredRenderer, TimesEveryFrameAndRejectsBadArguments) {
  SHCLIP_REQUIRE_RENDERER("room_spheres.gltf");
  const GlRenderResult result = renderer.render(ShadingMethod::ltc, 1, 3);
  ASSERT_EQ(result.frames.size(), 3u);
  for (const GlFrameTimes& frame : result.frames) {
    EXPECT_GT(frame.wall_milliseconds, 0.0);
    EXPECT_GT(frame.frame_milliseconds, 0.0);
    EXPECT_GT(frame.lighting_milliseconds, 0.0);
    EXPECT_LE(frame.lighting_milliseconds, frame.frame_milliseconds * 1.01);
  }
  EXPECT_GT(result.median_wall_milliseconds(), 0.0);
  EXPECT_THROW(renderer.render(ShadingMethod::sh, 0, 1), InvalidInput);
  EXPECT_THROW(renderer.render(ShadingMethod::sh, 17, 1), InvalidInput);
  EXPECT_THROW(renderer.render(ShadingMethod::ltc, 1, 0), InvalidInput);
}

}  // namespace
}  // namespace shclip::host
