// Golden images (label render): every asset scene rendered offscreen by the OpenGL deferred
// renderer with every GPU method that draws it at 160 x 90 (golden_cases), compared with the
// committed EXR in tests/golden/images/SCENE_METHOD[ORDER][_shadowed].exr. A missing golden FAILS (with the command that makes it).
//
// Regenerate, after a deliberate change of what a method computes:
//     cmake --build build --target shclip-regenerate-goldens
// (runs this binary with SHCLIP_REGENERATE_GOLDENS=1: it writes the goldens instead of comparing).
//
// Tolerances. The goldens come from this renderer on Mesa's llvmpipe; on the same driver a render
// was bit-identical when they were made (RMSE 0; since a restructuring of the shader's loops the
// sh images differ by float rounding, relative RMSE <= 4.9e-7: tests/golden/README.md), so a
// difference above rounding there is a change of behaviour. Another
// driver runs the same float shaders with other rounding (fused multiply-adds, its own sqrt/exp),
// and rasterises silhouette pixels by its own rules. Hence, per image:
//   - relative RMSE (over all pixels and channels, against the golden's RMS) <= 1e-3: a change of
//     what a method computes moves it far more (measured: sh at order 5 against these order-4
//     goldens, 0.019 on polygon_lights to 0.24 on room_spheres), float rounding far less (the ZHF
//     and Legendre integrators, equal but for rounding, differ by 1.6e-6: gl_deferred_renderer_test);
//   - at most 1% of pixels off by more than 1e-2 relative (to max(the pixel's value, 1e-2 of the
//     image's RMS)): room for silhouette pixels that another rasteriser assigns differently.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "gl_deferred_renderer.h"
#include "gltf_scene_loader.h"
#include "image_comparison.h"
#include "image_files.h"
#include "shading_method.h"

namespace shclip::host {
namespace {

constexpr int kWidth = 160, kHeight = 90;
constexpr int kShOrder = 4;
constexpr int kMonteCarloFrames = 16;
constexpr double kMaximumRelativeRmse = 1e-3;
constexpr double kPixelTolerance = 1e-2;
constexpr double kMaximumFractionOfPixelsOff = 0.01;

struct GoldenCase {
  std::string scene;  // assets/scenes/NAME.gltf
  ShadingMethod method;
  int order = kShOrder;  // the sh methods'
  bool shadows = false;  // GlDeferredRendererOptions::shadows (the sh methods by control variates, mc)
  int environment_order = kDefaultEnvironmentOrder;  // GlDeferredRendererOptions::environment_order
  int frames = kMonteCarloFrames;  // of a progressive render (mc, or shadows)
};

// Every asset scene with every method that draws it. The scenes of issue 7's effects (a medium,
// portals, band-limited emitters: the sh methods only) with sh-legendre at the order their own
// tests use (gl_deferred_renderer_{medium,portal,emitter}_test), so that a run of the whole suite
// compiles those variants once (Mesa's shader cache); shadow_board also shadowed, by control
// variates (sh, the order of gl_deferred_renderer_shadow_test) and by mc; portal_window by mc too
// (its samples carry the projected environment); portal_fog_room (the effects combined) as
// gl_deferred_renderer_portal_fog_test draws it (order 4, environment order 3), unshadowed and
// shadowed (surfaces and fog; 2 frames, as its shadowed march costs ~10 s a frame on llvmpipe).
std::vector<GoldenCase> golden_cases() {
  std::vector<GoldenCase> cases;
  for (const char* scene : {"room_spheres", "polygon_lights", "glossy_plane", "diffuse_quad", "shadow_board"})
    for (ShadingMethod method : {ShadingMethod::sh, ShadingMethod::sh_legendre, ShadingMethod::ltc, ShadingMethod::arvo,
                                 ShadingMethod::mc})
      cases.push_back({scene, method});
  cases.push_back({"shadow_board", ShadingMethod::sh, kShOrder, true});
  cases.push_back({"shadow_board", ShadingMethod::mc, kShOrder, true});
  cases.push_back({"fog_quad", ShadingMethod::sh_legendre, 8});
  cases.push_back({"portal_window", ShadingMethod::sh_legendre, 6});
  cases.push_back({"emitter_panel", ShadingMethod::sh_legendre, 6});
  cases.push_back({"portal_window", ShadingMethod::mc});
  cases.push_back({"portal_fog_room", ShadingMethod::sh_legendre, kShOrder, false, 3});
  cases.push_back({"portal_fog_room", ShadingMethod::sh_legendre, kShOrder, true, 3, 2});
  return cases;
}

std::string case_label(const GoldenCase& c) {
  return c.scene + "_" + shading_method_name(c.method) + (c.order != kShOrder ? std::to_string(c.order) : "") +
         (c.shadows ? "_shadowed" : "");
}

std::string golden_path(const GoldenCase& c) { return std::string(SHCLIP_GOLDEN_DIRECTORY) + "/" + case_label(c) + ".exr"; }

bool regenerating() {
  const char* value = std::getenv("SHCLIP_REGENERATE_GOLDENS");
  return value && std::string(value) == "1";
}

// One scene and renderer per scene file, shadow setting and environment order, made on first use.
struct SceneRenderer {
  Scene scene;
  std::unique_ptr<GlDeferredRenderer> renderer;
};
SceneRenderer& scene_renderer(const std::string& name, bool shadows, int environment_order) {
  static std::map<std::tuple<std::string, bool, int>, std::unique_ptr<SceneRenderer>> renderers;
  std::unique_ptr<SceneRenderer>& entry = renderers[{name, shadows, environment_order}];
  if (!entry) {
    entry = std::make_unique<SceneRenderer>();
    entry->scene = load_gltf_scene(std::string(SHCLIP_SCENES_DIRECTORY) + "/" + name + ".gltf").scene;
    GlDeferredRendererOptions options;
    options.shadows = shadows;
    options.environment_order = environment_order;
    entry->renderer = std::make_unique<GlDeferredRenderer>(entry->scene, kWidth, kHeight, options);
  }
  return *entry;
}

RgbImage render(const GoldenCase& c) {
  GlDeferredRenderer& renderer = *scene_renderer(c.scene, c.shadows, c.environment_order).renderer;
  const int frames = renderer.draws_shadows(c.method) || c.method == ShadingMethod::mc ? c.frames : 1;
  return renderer.render(c.method, c.order, frames).radiance;
}

class GoldenImage : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(GoldenImage, MatchesTheCommittedGolden) {
  const GoldenCase& c = GetParam();
  const std::string path = golden_path(c);
  const RgbImage image = render(c);
  if (regenerating()) {
    write_exr_image(path, image);
    std::printf("wrote %s\n", path.c_str());
    return;
  }
  ASSERT_TRUE(std::filesystem::exists(path))
      << "missing golden " << path << ": make it with `cmake --build build --target shclip-regenerate-goldens`";
  const RgbImage golden = read_exr_image(path);
  ASSERT_EQ(golden.width, kWidth);
  ASSERT_EQ(golden.height, kHeight);
  const ImageDifference difference = compare_images(image, golden);
  double squared = 0;
  for (float v : golden.values) squared += static_cast<double>(v) * v;
  const double rms = std::sqrt(squared / static_cast<double>(golden.values.size()));
  int pixels_off = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      bool off = false;
      for (int channel = 0; channel < 3; ++channel) {
        const double expected = golden.at(x, y, channel);
        const double scale = std::max(std::abs(expected), 1e-2 * rms);
        off = off || std::abs(image.at(x, y, channel) - expected) > kPixelTolerance * scale;
      }
      pixels_off += off ? 1 : 0;
    }
  std::printf("%s: relative RMSE %.3g, max error %.3g, %d pixel(s) off by more than %.0e relative\n",
              case_label(c).c_str(), difference.relative_rmse, difference.max_abs_error,
              pixels_off, kPixelTolerance);
  EXPECT_LE(difference.relative_rmse, kMaximumRelativeRmse);
  EXPECT_LE(pixels_off, static_cast<int>(kMaximumFractionOfPixelsOff * kWidth * kHeight));
}

std::string case_name(const ::testing::TestParamInfo<GoldenCase>& info) {
  std::string name = case_label(info.param);
  for (char& character : name)
    if (character == '-') character = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(EveryAssetSceneAndMethod, GoldenImage, ::testing::ValuesIn(golden_cases()), case_name);

// Every golden on disk belongs to a case (a renamed scene or method leaves none behind).
TEST(GoldenImages, EveryCommittedGoldenHasACase) {
  if (regenerating()) GTEST_SKIP() << "regenerating";
  std::vector<std::string> expected;
  for (const GoldenCase& c : golden_cases()) expected.push_back(golden_path(c));
  for (const auto& entry : std::filesystem::directory_iterator(SHCLIP_GOLDEN_DIRECTORY)) {
    if (entry.path().extension() != ".exr") continue;
    EXPECT_NE(std::find(expected.begin(), expected.end(), entry.path().string()), expected.end())
        << entry.path() << " is not made by any case";
  }
}

}  // namespace
}  // namespace shclip::host
