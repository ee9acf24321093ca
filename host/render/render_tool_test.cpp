// End-to-end tests of shclip-render (SHCLIP_RENDER_PATH): --help, the usage errors and their exit
// codes, and small renders whose files are read back (on the OpenGL context: they fail, never
// skip, without one); and of shclip-render-polygon-lights (SHCLIP_RENDER_POLYGON_LIGHTS_PATH), the
// same tool built without the scene effects.
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "image_files.h"

#ifndef SHCLIP_RENDER_PATH
#error "SHCLIP_RENDER_PATH must name the shclip-render binary"
#endif
#ifndef SHCLIP_RENDER_POLYGON_LIGHTS_PATH
#error "SHCLIP_RENDER_POLYGON_LIGHTS_PATH must name the shclip-render-polygon-lights binary"
#endif

namespace shclip::host {
namespace {

namespace fs = std::filesystem;

const std::string kScene = std::string(SHCLIP_SCENES_DIRECTORY) + "/room_spheres.gltf";

struct ToolRun {
  int exit_code = -1;
  std::string out, err;
};

std::string file_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class RenderTool : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "shclip_render_tool_XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    directory_ = pattern;
  }
  void TearDown() override { fs::remove_all(directory_); }

  // Runs the tool (shclip-render unless another binary is given) with the arguments (a shell word
  // list) and captures its output.
  ToolRun run(const std::string& arguments, const std::string& binary = SHCLIP_RENDER_PATH) const {
    const fs::path out = directory_ / "stdout.txt", err = directory_ / "stderr.txt";
    const std::string command = "'" + binary + "' " + arguments + " >'" + out.string() +
                                "' 2>'" + err.string() + "'";
    const int status = std::system(command.c_str());
    ToolRun result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = file_text(out);
    result.err = file_text(err);
    return result;
  }
  std::string path(const std::string& name) const { return (directory_ / name).string(); }

  fs::path directory_;
};

TEST_F(RenderTool, HelpDescribesEveryMethodAndOption) {
  const ToolRun run_result = run("--help");
  EXPECT_EQ(run_result.exit_code, 0);
  for (const char* word : {"usage:", "sh-legendre", "ltc", "arvo", "reference", "diff", "--order", "--size",
                           "--backend", "--frames", "--reference", "--diff-of", "Phong", "mc", "--samples", "MIS",
                           "--error-roughness-range", "error_roughness_range=", "--order auto", "--error-budget"})
    EXPECT_NE(run_result.out.find(word), std::string::npos) << word;
}

TEST_F(RenderTool, MissingSceneFileFailsWithItsName) {
  const ToolRun run_result = run("'" + path("no_such_scene.gltf") + "' --out '" + path("x.png") + "'");
  EXPECT_EQ(run_result.exit_code, 1);
  EXPECT_NE(run_result.err.find("no_such_scene.gltf"), std::string::npos) << run_result.err;
  EXPECT_FALSE(fs::exists(path("x.png")));
}

TEST_F(RenderTool, UsageErrorsExitWithTwoAndSayWhy) {
  const std::string base = "'" + kScene + "' --out '" + path("x.png") + "' ";
  const struct {
    std::string arguments, message;
  } cases[] = {
      {"--method phong", "unknown method 'phong'"},
      {"--backend metal", "unknown backend 'metal'"},
      {"--order 0", "bad --order '0'"},
      {"--order 17", "bad --order '17'"},
      {"--frames x", "bad --frames 'x'"},
      {"--samples 0", "bad --samples '0'"},
      {"--size 10", "10"},
      {"--method diff", "needs --reference"},
      {"--diff-of reference", "unknown --diff-of method"},
      {"--colour red", "unknown option '--colour'"},
      {"--error-roughness-range 0.5", "bad --error-roughness-range: roughness range '0.5' is not LO:HI"},
      {"--error-roughness-range 0.7:0.2", "is empty"},
      {"--error-roughness-range 0:0.5", "--error-roughness-range needs --reference"},
  };
  for (const auto& c : cases) {
    const ToolRun run_result = run(base + c.arguments);
    EXPECT_EQ(run_result.exit_code, 2) << c.arguments;
    EXPECT_NE(run_result.err.find(c.message), std::string::npos) << c.arguments << ": " << run_result.err;
  }
  const ToolRun no_out = run("'" + kScene + "'");
  EXPECT_EQ(no_out.exit_code, 2);
  EXPECT_NE(no_out.err.find("--out is required"), std::string::npos);
  const ToolRun bad_extension = run("'" + kScene + "' --out '" + path("x.jpg") + "'");
  EXPECT_EQ(bad_extension.exit_code, 2);
}

// A tiny reference, an LTC render compared with it (RMSE printed), and the diff heat map.
TEST_F(RenderTool, RendersComparesAndWritesAHeatMap) {
  const std::string scene = "'" + kScene + "' --size 16x9 ";
  const ToolRun reference = run(scene + "--method reference --quiet --out '" + path("reference.exr") + "'");
  ASSERT_EQ(reference.exit_code, 0) << reference.err;
  const ToolRun ltc = run(scene + "--method ltc --frames 2 --out '" + path("ltc.exr") + "' --reference '" +
                          path("reference.exr") + "'");
  ASSERT_EQ(ltc.exit_code, 0) << ltc.err;
  EXPECT_NE(ltc.out.find("device: OpenGL"), std::string::npos) << ltc.out;
  EXPECT_NE(ltc.out.find("ms per frame"), std::string::npos) << ltc.out;
  EXPECT_NE(ltc.out.find("RMSE"), std::string::npos) << ltc.out;
  const RgbImage image = read_exr_image(path("ltc.exr"));
  EXPECT_EQ(image.width, 16);
  EXPECT_EQ(image.height, 9);

  const ToolRun diff = run(scene + "--method diff --diff-of ltc --frames 1 --out '" + path("diff.png") +
                           "' --reference '" + path("reference.exr") + "'");
  ASSERT_EQ(diff.exit_code, 0) << diff.err;
  EXPECT_NE(diff.out.find("colour bar 0"), std::string::npos) << diff.out;
  EXPECT_TRUE(fs::exists(path("diff.png")));

  const ToolRun wrong_size = run("'" + kScene + "' --size 8x8 --method ltc --out '" + path("x.png") +
                                 "' --reference '" + path("reference.exr") + "'");
  EXPECT_EQ(wrong_size.exit_code, 1);
  EXPECT_NE(wrong_size.err.find("16 x 9"), std::string::npos) << wrong_size.err;
}

// The figures of one --error-roughness-range line: pixels, rmse.
struct RangeFigures {
  long long pixels = -1;
  double rmse = -1;
};
RangeFigures range_figures(const std::string& out, const std::string& range) {
  RangeFigures figures;
  const std::string key = "error_roughness_range=" + range + " ";
  const std::size_t at = out.find(key);
  if (at == std::string::npos) return figures;
  std::sscanf(out.c_str() + at + key.size(), "pixels=%lld rmse=%lf", &figures.pixels, &figures.rmse);
  return figures;
}

// --error-roughness-range on room_spheres (roughness 0.1 to 0.9): two ranges that split the
// surface pixels add up to the whole range "0:" (pixel counts, and the squared errors weighted by
// them); a range with no material in it is an error. (That background and emitter pixels are never
// selected is roughness_range_test's.)
TEST_F(RenderTool, ErrorPerRoughnessRangeSplitsTheSurfacePixels) {
  const std::string scene = "'" + kScene + "' --size 32x18 ";
  const ToolRun reference = run(scene + "--method reference --quiet --out '" + path("reference.exr") + "'");
  ASSERT_EQ(reference.exit_code, 0) << reference.err;
  const std::string ltc = scene + "--method ltc --frames 1 --out '" + path("ltc.exr") + "' --reference '" +
                          path("reference.exr") + "' ";
  const ToolRun ranges = run(ltc + "--error-roughness-range 0:0.5 --error-roughness-range 0.5: "
                                   "--error-roughness-range 0:");
  ASSERT_EQ(ranges.exit_code, 0) << ranges.err;
  const RangeFigures low = range_figures(ranges.out, "0:0.5"), high = range_figures(ranges.out, "0.5:"),
                     all = range_figures(ranges.out, "0:");
  ASSERT_GT(low.pixels, 0) << ranges.out;
  ASSERT_GT(high.pixels, 0) << ranges.out;
  EXPECT_LE(all.pixels, 32 * 18);
  EXPECT_EQ(low.pixels + high.pixels, all.pixels);
  EXPECT_GT(all.rmse, 0.0);
  const double weighted = (static_cast<double>(low.pixels) * low.rmse * low.rmse +
                           static_cast<double>(high.pixels) * high.rmse * high.rmse) /
                          static_cast<double>(all.pixels);
  EXPECT_NEAR(std::sqrt(weighted), all.rmse, 1e-4 * all.rmse) << ranges.out;

  const ToolRun none = run(ltc + "--error-roughness-range 0.95:");
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.err.find("--error-roughness-range 0.95: selects no surface pixel"), std::string::npos) << none.err;
  EXPECT_NE(none.err.find("0.1, 0.3, 0.5, 0.7, 0.9"), std::string::npos) << none.err;
  const ToolRun on_reference = run(scene + "--method reference --out '" + path("x.exr") + "' --reference '" +
                                   path("reference.exr") + "' --error-roughness-range 0:");
  EXPECT_EQ(on_reference.exit_code, 2);
  EXPECT_NE(on_reference.err.find("needs a GPU method"), std::string::npos) << on_reference.err;
}

// mc: progressive frames with --samples, compared with a reference, and as the diff's method.
TEST_F(RenderTool, RendersMonteCarloAndItsDiff) {
  const std::string scene = "'" + kScene + "' --size 16x9 ";
  const ToolRun reference = run(scene + "--method reference --quiet --out '" + path("reference.exr") + "'");
  ASSERT_EQ(reference.exit_code, 0) << reference.err;
  const ToolRun mc = run(scene + "--method mc --frames 4 --samples 2 --out '" + path("mc.exr") + "' --reference '" +
                         path("reference.exr") + "'");
  ASSERT_EQ(mc.exit_code, 0) << mc.err;
  EXPECT_NE(mc.out.find("method mc, 2 sample(s) per pixel per light per frame"), std::string::npos) << mc.out;
  EXPECT_NE(mc.out.find("4 frame(s)"), std::string::npos) << mc.out;
  EXPECT_NE(mc.out.find("RMSE"), std::string::npos) << mc.out;
  EXPECT_EQ(read_exr_image(path("mc.exr")).width, 16);
  const ToolRun diff = run(scene + "--method diff --diff-of mc --frames 2 --out '" + path("diff.png") +
                           "' --reference '" + path("reference.exr") + "'");
  ASSERT_EQ(diff.exit_code, 0) << diff.err;
  EXPECT_NE(diff.out.find("|mc - reference|"), std::string::npos) << diff.out;
  EXPECT_TRUE(fs::exists(path("diff.png")));
  // Without --frames, mc renders 64 frames.
  const ToolRun defaults = run(scene + "--method mc --out '" + path("mc64.exr") + "'");
  ASSERT_EQ(defaults.exit_code, 0) << defaults.err;
  EXPECT_NE(defaults.out.find("64 frame(s)"), std::string::npos) << defaults.out;
}

// --backend vulkan: the same tool on VulkanDeferredRenderer (lavapipe on CI; it FAILS, with the
// Vulkan error on stderr, where no device can be created).
TEST_F(RenderTool, VulkanBackendRendersAnExr) {
  const ToolRun ltc = run("'" + kScene + "' --size 16x9 --backend vulkan --method ltc --frames 2 --out '" +
                          path("ltc.exr") + "'");
  ASSERT_EQ(ltc.exit_code, 0) << ltc.err;
  EXPECT_NE(ltc.out.find("device: Vulkan 1."), std::string::npos) << ltc.out;
  EXPECT_NE(ltc.out.find("Vulkan timestamps"), std::string::npos) << ltc.out;
  EXPECT_NE(ltc.out.find("frame_ms_median="), std::string::npos) << ltc.out;
  const RgbImage image = read_exr_image(path("ltc.exr"));
  EXPECT_EQ(image.width, 16);
  EXPECT_EQ(image.height, 9);
}

// --features SCENE: the scene's features, one per line, nothing else on stdout.
TEST_F(RenderTool, FeaturesPrintsTheScenesFeaturesOnePerLine) {
  const std::string scenes = SHCLIP_SCENES_DIRECTORY;
  const ToolRun diffuse = run("--features '" + scenes + "/diffuse_quad.gltf'");
  EXPECT_EQ(diffuse.exit_code, 0) << diffuse.err;
  EXPECT_EQ(diffuse.out, "polygon-lights\ndiffuse\n");
  EXPECT_EQ(diffuse.err, "");
  const ToolRun room = run("--features '" + kScene + "'");
  EXPECT_EQ(room.exit_code, 0) << room.err;
  EXPECT_EQ(room.out, "polygon-lights\nshadows\ndiffuse\nglossy\n");
  const ToolRun help = run("--help");
  EXPECT_NE(help.out.find("--features SCENE"), std::string::npos);
}

TEST_F(RenderTool, FeaturesUsageAndSceneErrors) {
  const ToolRun missing = run("--features '" + path("no_such_scene.gltf") + "'");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("no_such_scene.gltf: no such file"), std::string::npos) << missing.err;
  EXPECT_EQ(missing.out, "");
  for (const std::string arguments : {std::string("--features"), "--features '" + kScene + "' --size 4x4",
                                      "'" + kScene + "' --features"}) {
    const ToolRun bad = run(arguments);
    EXPECT_EQ(bad.exit_code, 2) << arguments;
    EXPECT_NE(bad.err.find("--features"), std::string::npos) << arguments << ": " << bad.err;
  }
}

// A scene that marks an effect a method cannot draw yet (a light with an emission profile: drawn by
// sh, sh-legendre, mc and the reference, not by ltc, arvo or the Vulkan backend) is rejected with
// "not implemented yet", never rendered without the effect. A shadowing scene is rendered
// unshadowed with a warning saying so.
TEST_F(RenderTool, EffectsNotImplementedYetAreRejectedAndShadowsWarned) {
  std::string text = file_text(std::string(SHCLIP_SCENES_DIRECTORY) + "/diffuse_quad.gltf");
  const std::string radiance = "\"radiance\": [";
  ASSERT_NE(text.find(radiance), std::string::npos);
  text.replace(text.find(radiance), radiance.size(), "\"emission\": {\"zonal\": [1.0, 0.5]}, " + radiance);
  std::ofstream(path("emitter.gltf")) << text;
  const ToolRun features = run("--features '" + path("emitter.gltf") + "'");
  EXPECT_EQ(features.out, "emitters\ndiffuse\n") << features.err;
  for (const char* method : {"ltc", "arvo"}) {
    const ToolRun rejected =
        run("'" + path("emitter.gltf") + "' --size 8x4 --quiet --method " + method + " --out '" + path("x.exr") + "'");
    EXPECT_EQ(rejected.exit_code, 1) << method;
    EXPECT_NE(rejected.err.find("the scene calls for emitters: not implemented yet"), std::string::npos)
        << method << ": " << rejected.err;
    EXPECT_FALSE(fs::exists(path("x.exr")));
  }
  // The sh methods, mc and the reference draw band-limited emitters.
  for (const char* method : {"sh-legendre", "mc", "reference"}) {
    const ToolRun drawn = run("'" + path("emitter.gltf") + "' --size 8x4 --quiet --order 2 --frames 1 --method " +
                              method + " --out '" + path("emitter.exr") + "'");
    EXPECT_EQ(drawn.exit_code, 0) << method << ": " << drawn.err;
  }
  const ToolRun vulkan =
      run("'" + path("emitter.gltf") + "' --size 8x4 --backend vulkan --method ltc --out '" + path("x.exr") + "'");
  EXPECT_EQ(vulkan.exit_code, 1);
  EXPECT_NE(vulkan.err.find("not implemented yet in the Vulkan deferred renderer"), std::string::npos) << vulkan.err;

  const ToolRun shadowed = run("'" + kScene + "' --size 8x4 --method ltc --frames 1 --out '" + path("room.exr") + "'");
  EXPECT_EQ(shadowed.exit_code, 0) << shadowed.err;
  EXPECT_NE(shadowed.err.find("draws the scene unshadowed"), std::string::npos) << shadowed.err;
}

// The portal scene (issue 7: the sky through a skylight): its features; the reference, sh and mc
// draw it; ltc, arvo and the Vulkan backend reject it (the GL renderer's error against the
// reference is gl_deferred_renderer_portal_test's, mc's gl_deferred_renderer_portal_shadow_test's).
TEST_F(RenderTool, RendersThePortalSceneWithTheReferenceAndSh) {
  const std::string window = std::string(SHCLIP_SCENES_DIRECTORY) + "/portal_window.gltf";
  const ToolRun features = run("--features '" + window + "'");
  EXPECT_EQ(features.out, "portals\ndiffuse\n") << features.err;
  for (const char* method : {"reference", "sh", "mc"}) {
    const ToolRun drawn = run("'" + window + "' --size 16x9 --quiet --order 3 --frames 1 --method " + method +
                              " --out '" + path("window.exr") + "'");
    EXPECT_EQ(drawn.exit_code, 0) << method << ": " << drawn.err;
    EXPECT_TRUE(fs::exists(path("window.exr"))) << method;
    fs::remove(path("window.exr"));
  }
  for (const char* method : {"ltc", "arvo"}) {
    const ToolRun rejected =
        run("'" + window + "' --size 8x4 --quiet --method " + method + " --out '" + path("x.exr") + "'");
    EXPECT_EQ(rejected.exit_code, 1) << method;
    EXPECT_NE(rejected.err.find("the scene calls for portals: not implemented yet"), std::string::npos)
        << method << ": " << rejected.err;
    EXPECT_FALSE(fs::exists(path("x.exr")));
  }
  const ToolRun vulkan = run("'" + window + "' --size 8x4 --backend vulkan --method sh --out '" + path("x.exr") + "'");
  EXPECT_EQ(vulkan.exit_code, 1);
  EXPECT_NE(vulkan.err.find("portals: not implemented yet in the Vulkan deferred renderer"), std::string::npos)
      << vulkan.err;
}

// Shadows (on by default): room_spheres (a shadowing scene) is drawn shadowed by sh and mc (and
// sh-legendre: the same code path, GlDeferredRenderer::draws_shadows in
// gl_deferred_renderer_shadow_test; left out here for its compile time) with no "unshadowed"
// warning, and says so; ltc, --shadows off and the Vulkan backend keep the warning; a bad
// --shadows value is a usage error.
TEST_F(RenderTool, ShadowedMethodsPrintNoUnshadowedWarning) {
  const std::string scene = "'" + kScene + "' --size 8x4 --quiet --order 2 --frames 2 ";
  for (const char* method : {"sh", "mc"}) {
    const ToolRun drawn = run(scene + "--method " + method + " --out '" + path("shadowed.exr") + "'");
    EXPECT_EQ(drawn.exit_code, 0) << method << ": " << drawn.err;
    EXPECT_EQ(drawn.err.find("unshadowed"), std::string::npos) << method << ": " << drawn.err;
    EXPECT_NE(drawn.out.find("shadows: drawn"), std::string::npos) << method << ": " << drawn.out;
  }
  for (const std::string arguments : {std::string("--method ltc"), std::string("--method mc --shadows off"),
                                      std::string("--method ltc --backend vulkan")}) {
    const ToolRun unshadowed = run(scene + arguments + " --out '" + path("unshadowed.exr") + "'");
    EXPECT_EQ(unshadowed.exit_code, 0) << arguments << ": " << unshadowed.err;
    EXPECT_NE(unshadowed.err.find("draws the scene unshadowed"), std::string::npos) << arguments << ": " << unshadowed.err;
    EXPECT_EQ(unshadowed.out.find("shadows: drawn"), std::string::npos) << arguments << ": " << unshadowed.out;
  }
  const ToolRun bad = run(scene + "--method sh --shadows maybe --out '" + path("x.exr") + "'");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("bad --shadows 'maybe' (on or off)"), std::string::npos) << bad.err;
}

// The fog scene (a medium, issue 7 step C): its features, an sh-legendre render and the reference
// from the command line, close to each other (the GL renderer's error against the reference is
// gl_deferred_renderer_medium_test's, mc's too); ltc, arvo and the Vulkan backend reject it.
TEST_F(RenderTool, RendersTheFogScene) {
  const std::string fog = std::string(SHCLIP_SCENES_DIRECTORY) + "/fog_quad.gltf";
  const ToolRun features = run("--features '" + fog + "'");
  EXPECT_EQ(features.out, "polygon-lights\nmedium\ndiffuse\n") << features.err;
  const ToolRun gl = run("'" + fog + "' --size 32x18 --quiet --order 8 --frames 1 --method sh-legendre --out '" +
                         path("fog.exr") + "'");
  ASSERT_EQ(gl.exit_code, 0) << gl.err;
  const ToolRun reference = run("'" + fog + "' --size 32x18 --quiet --method reference --out '" + path("fog_reference.exr") + "'");
  ASSERT_EQ(reference.exit_code, 0) << reference.err;
  const RgbImage image = read_exr_image(path("fog.exr")), exact = read_exr_image(path("fog_reference.exr"));
  ASSERT_EQ(image.values.size(), exact.values.size());
  double squared = 0, exact_squared = 0;
  int lit_background = 0;
  for (std::size_t i = 0; i < image.values.size(); ++i) {
    squared += (image.values[i] - exact.values[i]) * (image.values[i] - exact.values[i]);
    exact_squared += exact.values[i] * exact.values[i];
  }
  for (int x = 0; x < 32; ++x) lit_background += image.at(x, 0, 0) > 0.0f;  // the top row sees only fog
  EXPECT_LT(std::sqrt(squared / exact_squared), 0.02);
  EXPECT_EQ(lit_background, 32);
  for (const char* method : {"ltc", "arvo"}) {
    const ToolRun rejected = run("'" + fog + "' --size 8x4 --quiet --method " + method + " --out '" + path("x.exr") + "'");
    EXPECT_EQ(rejected.exit_code, 1) << method;
    EXPECT_NE(rejected.err.find("the scene calls for medium: not implemented yet"), std::string::npos)
        << method << ": " << rejected.err;
  }
  const ToolRun vulkan = run("'" + fog + "' --size 8x4 --backend vulkan --method ltc --out '" + path("x.exr") + "'");
  EXPECT_EQ(vulkan.exit_code, 1);
  EXPECT_NE(vulkan.err.find("medium: not implemented yet in the Vulkan deferred renderer"), std::string::npos) << vulkan.err;
  EXPECT_FALSE(fs::exists(path("x.exr")));
}

// --order auto: the per-material orders from the error budget, printed, and the shader compiled at
// the largest (diffuse_quad and emitter_panel: one matte material, order 3 at the default 5%); the
// usage errors.
TEST_F(RenderTool, OrderAutoPicksAnOrderPerMaterialFromTheErrorBudget) {
  const std::string quad = std::string(SHCLIP_SCENES_DIRECTORY) + "/diffuse_quad.gltf";
  const ToolRun automatic =
      run("'" + quad + "' --method sh-legendre --order auto --size 16x9 --frames 1 --out '" + path("auto.exr") + "'");
  ASSERT_EQ(automatic.exit_code, 0) << automatic.err;
  EXPECT_NE(automatic.out.find("per-material SH orders for an error budget of 0.05"), std::string::npos)
      << automatic.out;
  EXPECT_NE(automatic.out.find("material 'matte': roughness 1, order 3, estimated error"), std::string::npos)
      << automatic.out;
  EXPECT_NE(automatic.out.find("method sh-legendre, order 3:"), std::string::npos) << automatic.out;
  const ToolRun loose = run("'" + quad + "' --method sh-legendre --order auto --error-budget 0.3 --size 16x9 --frames 1 --out '" +
                            path("loose.exr") + "'");
  ASSERT_EQ(loose.exit_code, 0) << loose.err;
  EXPECT_NE(loose.out.find("for an error budget of 0.3"), std::string::npos) << loose.out;
  EXPECT_EQ(loose.out.find("order 3, estimated error"), std::string::npos) << loose.out;  // fewer bands
  // With an effect: the emitter's product is formed at each material's order (emitter_panel).
  const std::string panel = std::string(SHCLIP_SCENES_DIRECTORY) + "/emitter_panel.gltf";
  const ToolRun emitters =
      run("'" + panel + "' --method sh-legendre --order auto --size 16x9 --frames 1 --out '" + path("panel.exr") + "'");
  ASSERT_EQ(emitters.exit_code, 0) << emitters.err;
  EXPECT_NE(emitters.out.find("material 'matte': roughness 1, order 3, estimated error"), std::string::npos)
      << emitters.out;
  EXPECT_TRUE(fs::exists(path("panel.exr")));
  // The usage errors (exit 2) and the backend that does not draw per-material orders (exit 1).
  for (const char* arguments : {" --error-budget 0.1", " --order auto --error-budget 0", " --order auto --error-budget x",
                                " --order automatic"}) {
    const ToolRun bad = run("'" + quad + "' --out '" + path("bad.exr") + "'" + arguments);
    EXPECT_EQ(bad.exit_code, 2) << arguments << ": " << bad.err;
  }
  const ToolRun vulkan =
      run("'" + quad + "' --backend vulkan --order auto --size 16x9 --frames 1 --out '" + path("vk.exr") + "'");
  EXPECT_EQ(vulkan.exit_code, 1);
  EXPECT_NE(vulkan.err.find("per-material SH orders (--order auto): not implemented yet"), std::string::npos)
      << vulkan.err;
}

// The combined scene (issue 7: a portal window, fog and an occluder, with a quad light): its
// features; with shadows on (the default) sh-legendre and mc draw it shadowed (no unshadowed
// warning); ltc, arvo and the Vulkan backend reject it (the shadowed images' checks are
// gl_deferred_renderer_portal_shadow_test's).
TEST_F(RenderTool, DrawsTheCombinedSceneWithShadowsAndRejectsItElsewhere) {
  const std::string room = std::string(SHCLIP_SCENES_DIRECTORY) + "/portal_fog_room.gltf";
  const ToolRun features = run("--features '" + room + "'");
  EXPECT_EQ(features.out, "polygon-lights\nportals\nmedium\nshadows\ndiffuse\nglossy\n") << features.err;
  const ToolRun drawn = run("'" + room + "' --size 8x4 --order 2 --frames 2 --method sh-legendre --out '" +
                            path("room.exr") + "'");
  EXPECT_EQ(drawn.exit_code, 0) << drawn.err;
  EXPECT_TRUE(fs::exists(path("room.exr")));
  EXPECT_EQ(drawn.err.find("unshadowed"), std::string::npos) << drawn.err;
  EXPECT_NE(drawn.out.find("medium: the fog is sampled too (one shadow ray"), std::string::npos) << drawn.out;
  const ToolRun mc = run("'" + room + "' --size 8x4 --frames 2 --method mc --out '" + path("room_mc.exr") + "'");
  EXPECT_EQ(mc.exit_code, 0) << mc.err;
  EXPECT_TRUE(fs::exists(path("room_mc.exr")));
  EXPECT_EQ(mc.err.find("unshadowed"), std::string::npos) << mc.err;
  EXPECT_NE(mc.out.find("medium: the fog is sampled too (one direction sample"), std::string::npos) << mc.out;
  for (const char* method : {"ltc", "arvo"}) {
    const ToolRun rejected =
        run("'" + room + "' --size 8x4 --quiet --method " + method + " --out '" + path("x.exr") + "'");
    EXPECT_EQ(rejected.exit_code, 1) << method;
    EXPECT_NE(rejected.err.find("not implemented yet"), std::string::npos) << method << ": " << rejected.err;
  }
  const ToolRun vulkan = run("'" + room + "' --size 8x4 --backend vulkan --method sh --out '" + path("x.exr") + "'");
  EXPECT_EQ(vulkan.exit_code, 1);
  EXPECT_NE(vulkan.err.find("not implemented yet in the Vulkan deferred renderer"), std::string::npos) << vulkan.err;
  EXPECT_FALSE(fs::exists(path("x.exr")));
}

}  // namespace
}  // namespace shclip::host

namespace shclip::host {
namespace {

// The build without the scene effects (SHCLIP_RENDER_EFFECTS=0; the benchmark times the
// effect-free scene through both builds): the same image of that scene, bit for bit, for a
// method with an order and for the progressive mc; a scene that calls for an effect is an error
// that says why; a shadowing scene is drawn unshadowed, with shclip-render's warning.
TEST_F(RenderTool, ThePolygonLightsBuildDrawsEffectFreeScenesAsTheFullBuildAndRejectsEffects) {
  const std::string quad = "'" + std::string(SHCLIP_SCENES_DIRECTORY) + "/diffuse_quad.gltf' --size 32x18 --quiet ";
  for (const char* method : {"sh-legendre --order 3", "mc --frames 2"}) {
    const ToolRun full = run(quad + "--method " + method + " --out '" + path("full.exr") + "'");
    ASSERT_EQ(full.exit_code, 0) << method << ": " << full.err;
    const ToolRun lean =
        run(quad + "--method " + method + " --out '" + path("lean.exr") + "'", SHCLIP_RENDER_POLYGON_LIGHTS_PATH);
    ASSERT_EQ(lean.exit_code, 0) << method << ": " << lean.err;
    const RgbImage a = read_exr_image(path("full.exr")), b = read_exr_image(path("lean.exr"));
    ASSERT_EQ(a.values.size(), b.values.size());
    EXPECT_TRUE(a.values == b.values) << method << ": the two builds' images differ";
  }
  const ToolRun fog = run("'" + std::string(SHCLIP_SCENES_DIRECTORY) + "/fog_quad.gltf' --size 8x4 --quiet " +
                              "--method sh-legendre --order 2 --out '" + path("fog.exr") + "'",
                          SHCLIP_RENDER_POLYGON_LIGHTS_PATH);
  EXPECT_EQ(fog.exit_code, 1);
  EXPECT_NE(fog.err.find("the scene calls for medium: not implemented yet in the OpenGL deferred renderer built "
                         "without the scene effects (SHCLIP_RENDER_EFFECTS=0)"),
            std::string::npos)
      << fog.err;
  EXPECT_FALSE(fs::exists(path("fog.exr")));
  const ToolRun board = run("'" + std::string(SHCLIP_SCENES_DIRECTORY) + "/shadow_board.gltf' --size 8x4 " +
                                "--method sh-legendre --order 2 --out '" + path("board.exr") + "'",
                            SHCLIP_RENDER_POLYGON_LIGHTS_PATH);
  EXPECT_EQ(board.exit_code, 0) << board.err;
  EXPECT_NE(board.err.find("draws the scene unshadowed"), std::string::npos) << board.err;
}

}  // namespace
}  // namespace shclip::host
