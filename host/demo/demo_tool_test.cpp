// shclip-demo as a program: the help and the error paths (no display needed), and under xvfb-run
// (a virtual X server; GLFW gets an OpenGL 4.5 context on llvmpipe) its non-interactive mode:
// the screenshot of the window is the renderer's image exactly (compared with shclip-render's PNG),
// the panel is drawn over it, the method and the orbit change it, and the RMSE it shows against
// its background reference equals shclip-render's against the same reference. The tests that need
// xvfb-run skip, saying so, only when it was not found at configure time (CI installs it).
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "image_files.h"
#include "rgb_image.h"

namespace shclip::host {
namespace {

const std::string kDemo = SHCLIP_DEMO_PATH;
const std::string kRender = SHCLIP_RENDER_PATH;
const std::string kXvfbRun = SHCLIP_XVFB_RUN;
const std::string kScene = std::string(SHCLIP_SCENES_DIRECTORY) + "/room_spheres.gltf";

struct ProgramRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

class DemoTool : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("shclip_demo_tool_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }
  std::string path(const std::string& name) const { return (folder_ / name).string(); }

  ProgramRun run(const std::string& command) const {
    const std::string log = path("output.txt");
    const int status = std::system((command + " > '" + log + "' 2>&1").c_str());
    ProgramRun result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream file(log);
    std::stringstream text;
    text << file.rdbuf();
    result.output = text.str();
    return result;
  }
  // The demo without a display (DISPLAY and WAYLAND_DISPLAY removed).
  ProgramRun run_demo_without_display(const std::string& arguments) const {
    return run("env -u DISPLAY -u WAYLAND_DISPLAY '" + kDemo + "' " + arguments);
  }
  // The demo under its own virtual X server.
  ProgramRun run_demo_on_xvfb(const std::string& arguments) const {
    return run("'" + kXvfbRun + "' -a -s '-screen 0 640x480x24' '" + kDemo + "' " + arguments);
  }

  // 320x180 ltc with and without the panel (the demo's `options`): the panel (250 pixels wide at
  // the top left) changes its area and leaves the right edge alone.
  void expect_panel_drawn_over_the_image(const std::string& options) const {
    const std::string common = "'" + kScene + "' --size 320x180 --method ltc --frames 2 " + options + " --screenshot ";
    ASSERT_EQ(run_demo_on_xvfb(common + "'" + path("panel.png") + "'").exit_code, 0);
    ASSERT_EQ(run_demo_on_xvfb(common + "'" + path("plain.png") + "' --no-panel").exit_code, 0);
    const RgbImage panel = read_exr_image(path("panel.png")), plain = read_exr_image(path("plain.png"));
    ASSERT_EQ(panel.width, 320);
    int changed_inside = 0, changed_outside = 0;
    for (int y = 0; y < panel.height; ++y)
      for (int x = 0; x < panel.width; ++x)
        for (int c = 0; c < 3; ++c)
          if (panel.at(x, y, c) != plain.at(x, y, c)) ++(x < 256 ? changed_inside : changed_outside);
    EXPECT_GT(changed_inside, 256 * 180 / 2);
    EXPECT_EQ(changed_outside, 0);
  }

  std::filesystem::path folder_;
};

#define SHCLIP_REQUIRE_XVFB_RUN()                                                                       \
  if (kXvfbRun.empty())                                                                                 \
  GTEST_SKIP() << "xvfb-run was not found at configure time (install the xvfb and xauth packages): "   \
                  "the demo needs an X display"

// The value of `key=` in the demo's or shclip-render's machine-readable line (the key at the start
// of a line or after a space, so "rmse" does not match "relative_rmse"); "" when absent.
std::string value_of(const std::string& output, const std::string& key) {
  for (std::size_t at = output.find(key + "="); at != std::string::npos; at = output.find(key + "=", at + 1)) {
    if (at != 0 && output[at - 1] != ' ' && output[at - 1] != '\n') continue;
    const std::size_t value = at + key.size() + 1;
    return output.substr(value, output.find_first_of(" \n", value) - value);
  }
  return "";
}

// Mean over the values of |first - second| (8-bit images read as [0, 1]).
double mean_absolute_difference(const RgbImage& first, const RgbImage& second) {
  double sum = 0;
  for (std::size_t i = 0; i < first.values.size(); ++i) sum += std::abs(first.values[i] - second.values[i]);
  return sum / static_cast<double>(first.values.size());
}

// The share of pixels that are not black.
double lit_fraction(const RgbImage& image) {
  int lit = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.at(x, y, 0) + image.at(x, y, 1) + image.at(x, y, 2) > 0) ++lit;
  return static_cast<double>(lit) / (image.width * image.height);
}

TEST_F(DemoTool, HelpNeedsNoDisplay) {
  const ProgramRun help = run_demo_without_display("--help");
  EXPECT_EQ(help.exit_code, 0) << help.output;
  EXPECT_NE(help.output.find("usage: shclip-demo SCENE.gltf"), std::string::npos) << help.output;
  EXPECT_NE(help.output.find("Mouse: left drag orbits"), std::string::npos) << help.output;
}

TEST_F(DemoTool, BadUsageExitsWithTwoAndTheUsage) {
  const ProgramRun no_scene = run_demo_without_display("");
  EXPECT_EQ(no_scene.exit_code, 2);
  EXPECT_NE(no_scene.output.find("shclip-demo: no scene given"), std::string::npos) << no_scene.output;
  EXPECT_NE(no_scene.output.find("usage:"), std::string::npos);
  const ProgramRun bad_order = run_demo_without_display("'" + kScene + "' --order 99");
  EXPECT_EQ(bad_order.exit_code, 2);
  EXPECT_NE(bad_order.output.find("bad --order '99'"), std::string::npos) << bad_order.output;
  const ProgramRun bad_method = run_demo_without_display("'" + kScene + "' --method fast");
  EXPECT_EQ(bad_method.exit_code, 2);
  EXPECT_NE(bad_method.output.find("bad --method 'fast'"), std::string::npos) << bad_method.output;
  const ProgramRun bad_option = run_demo_without_display("'" + kScene + "' --fullscreen");
  EXPECT_EQ(bad_option.exit_code, 2);
  EXPECT_NE(bad_option.output.find("unknown option '--fullscreen'"), std::string::npos) << bad_option.output;
  const ProgramRun bad_backend = run_demo_without_display("'" + kScene + "' --backend metal");
  EXPECT_EQ(bad_backend.exit_code, 2);
  EXPECT_NE(bad_backend.output.find("bad --backend 'metal' (gl or vulkan)"), std::string::npos) << bad_backend.output;
  EXPECT_NE(bad_backend.output.find("usage:"), std::string::npos);
}

TEST_F(DemoTool, MissingOrMalformedSceneExitsWithOne) {
  const ProgramRun missing = run_demo_without_display("'" + path("missing.gltf") + "'");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("shclip-demo: error:"), std::string::npos) << missing.output;
  EXPECT_NE(missing.output.find("missing.gltf"), std::string::npos) << missing.output;
  std::ofstream(path("broken.gltf")) << "{ this is not JSON";
  const ProgramRun broken = run_demo_without_display("'" + path("broken.gltf") + "'");
  EXPECT_EQ(broken.exit_code, 1);
  EXPECT_NE(broken.output.find("broken.gltf"), std::string::npos) << broken.output;
}

TEST_F(DemoTool, NoDisplayExitsWithOneNamingIt) {
  const ProgramRun headless = run_demo_without_display("'" + kScene + "' --frames 1");
  EXPECT_EQ(headless.exit_code, 1);
  EXPECT_NE(headless.output.find("DISPLAY"), std::string::npos) << headless.output;
  EXPECT_NE(headless.output.find("xvfb-run"), std::string::npos) << headless.output;
}

TEST_F(DemoTool, ScreenshotWithoutThePanelIsTheRenderersImage) {
  SHCLIP_REQUIRE_XVFB_RUN();
  const ProgramRun demo = run_demo_on_xvfb("'" + kScene + "' --size 160x90 --method ltc --frames 2 --no-panel --screenshot '" +
                                    path("demo.png") + "'");
  ASSERT_EQ(demo.exit_code, 0) << demo.output;
  EXPECT_NE(demo.output.find("method ltc, 2 frame(s): GPU frame"), std::string::npos) << demo.output;
  EXPECT_GT(std::stod(value_of(demo.output, "frame_ms")), 0.0) << demo.output;
  const ProgramRun render = run("'" + kRender + "' '" + kScene + "' --method ltc --size 160x90 --frames 1 --out '" +
                         path("render.png") + "'");
  ASSERT_EQ(render.exit_code, 0) << render.output;
  const RgbImage shown = read_exr_image(path("demo.png")), rendered = read_exr_image(path("render.png"));
  ASSERT_EQ(shown.width, 160);
  ASSERT_EQ(shown.height, 90);
  EXPECT_GT(lit_fraction(shown), 0.5);  // not blank: the room fills the view
  EXPECT_EQ(shown.values, rendered.values);  // the same tone-mapped bytes, pixel for pixel
}

TEST_F(DemoTool, PanelIsDrawnOverTheImage) {
  SHCLIP_REQUIRE_XVFB_RUN();
  expect_panel_drawn_over_the_image("");
}

TEST_F(DemoTool, MethodAndOrbitChangeTheImage) {
  SHCLIP_REQUIRE_XVFB_RUN();
  const std::string common = "'" + kScene + "' --size 160x90 --frames 1 --no-panel --screenshot ";
  const ProgramRun ltc = run_demo_on_xvfb(common + "'" + path("ltc.png") + "' --method ltc");
  ASSERT_EQ(ltc.exit_code, 0) << ltc.output;
  const ProgramRun arvo = run_demo_on_xvfb(common + "'" + path("arvo.png") + "' --method arvo");
  ASSERT_EQ(arvo.exit_code, 0) << arvo.output;
  const ProgramRun orbit = run_demo_on_xvfb(common + "'" + path("orbit.png") + "' --method ltc --orbit 40,15 --zoom 0.8");
  ASSERT_EQ(orbit.exit_code, 0) << orbit.output;
  const RgbImage ltc_image = read_exr_image(path("ltc.png"));
  // Different BRDFs (GGX by LTC, Phong by Arvo): a visible difference, over 1/255 on average.
  EXPECT_GT(mean_absolute_difference(ltc_image, read_exr_image(path("arvo.png"))), 1.0 / 255);
  // Another viewpoint: larger still; the camera moved (the summary's camera position).
  EXPECT_GT(mean_absolute_difference(ltc_image, read_exr_image(path("orbit.png"))), 4.0 / 255);
  EXPECT_NE(value_of(ltc.output, "camera"), value_of(orbit.output, "camera")) << ltc.output << orbit.output;
  EXPECT_EQ(value_of(ltc.output, "camera"), value_of(arvo.output, "camera"));
}

TEST_F(DemoTool, ScriptedMouseDragOrbitsAndTheWheelZooms) {
  SHCLIP_REQUIRE_XVFB_RUN();
  // 320x180: the panel covers x < 254; the image to its right takes the mouse. A 50-pixel drag
  // to the right and 20 down (pressed at frame 2, moved over frames 3 to 5): 0.4 degrees per
  // pixel, yaw -20, pitch +8.
  const std::string common = "'" + kScene + "' --size 320x180 --method ltc --frames 6 ";
  const ProgramRun drag = run_demo_on_xvfb(common + "--drag 260,80,310,100");
  ASSERT_EQ(drag.exit_code, 0) << drag.output;
  EXPECT_EQ(value_of(drag.output, "yaw"), "-20.0000") << drag.output;
  EXPECT_EQ(value_of(drag.output, "pitch"), "8.0000") << drag.output;
  // The same drag over the panel moves the panel's widgets, not the camera.
  const ProgramRun over_panel = run_demo_on_xvfb(common + "--drag 60,150,110,170");
  ASSERT_EQ(over_panel.exit_code, 0) << over_panel.output;
  EXPECT_EQ(value_of(over_panel.output, "yaw"), "0.0000") << over_panel.output;
  EXPECT_EQ(value_of(over_panel.output, "pitch"), "0.0000") << over_panel.output;
  // Two wheel steps (the mouse outside the panel): the distance times 0.9^2.
  const ProgramRun wheel = run_demo_on_xvfb(common + "--drag 300,170,300,170 --wheel 2");
  ASSERT_EQ(wheel.exit_code, 0) << wheel.output;
  EXPECT_EQ(value_of(wheel.output, "zoom"), "0.8100") << wheel.output;
}

TEST_F(DemoTool, RmseAgainstTheBackgroundReferenceEqualsShclipRenders) {
  SHCLIP_REQUIRE_XVFB_RUN();
  const ProgramRun demo =
      run_demo_on_xvfb("'" + kScene + "' --size 64x36 --method ltc --frames 1 --wait-for-reference --reference-threads 2");
  ASSERT_EQ(demo.exit_code, 0) << demo.output;
  EXPECT_NE(demo.output.find("reference: Reference current (GGX"), std::string::npos) << demo.output;
  const ProgramRun reference = run("'" + kRender + "' '" + kScene + "' --method reference --size 64x36 --quiet --out '" +
                            path("reference.exr") + "'");
  ASSERT_EQ(reference.exit_code, 0) << reference.output;
  const ProgramRun render = run("'" + kRender + "' '" + kScene + "' --method ltc --size 64x36 --frames 1 --reference '" +
                         path("reference.exr") + "' --out '" + path("ltc.exr") + "'");
  ASSERT_EQ(render.exit_code, 0) << render.output;
  ASSERT_NE(value_of(render.output, "rmse"), "");
  EXPECT_EQ(value_of(demo.output, "rmse"), value_of(render.output, "rmse")) << demo.output << render.output;
  EXPECT_EQ(value_of(demo.output, "max_error"), value_of(render.output, "max_error"));
}

TEST_F(DemoTool, ReferenceIsStaleAfterTheCameraMoved) {
  SHCLIP_REQUIRE_XVFB_RUN();
  const ProgramRun demo = run_demo_on_xvfb("'" + kScene + "' --size 64x36 --method ltc --frames 1 --wait-for-reference " +
                                           "--reference-threads 2 --orbit-after-reference 10,0 --screenshot '" +
                                           path("stale.png") + "'");
  ASSERT_EQ(demo.exit_code, 0) << demo.output;
  EXPECT_NE(demo.output.find("reference: Reference stale: the camera"), std::string::npos) << demo.output;
  EXPECT_EQ(value_of(demo.output, "rmse"), "") << demo.output;  // no RMSE against a stale reference
}

TEST_F(DemoTool, MonteCarloMeanConvergesTowardsTheReference) {
  SHCLIP_REQUIRE_XVFB_RUN();
  const std::string common = "'" + kScene + "' --size 64x36 --method mc --wait-for-reference --reference-threads 2 ";
  const ProgramRun one = run_demo_on_xvfb(common + "--frames 1");
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const ProgramRun many = run_demo_on_xvfb(common + "--frames 16");
  ASSERT_EQ(many.exit_code, 0) << many.output;
  const double rmse_one = std::stod(value_of(one.output, "rmse")), rmse_many = std::stod(value_of(many.output, "rmse"));
  // An unbiased mean of 16 independent frames: RMSE about 1/4 of one frame's; at most half.
  EXPECT_LT(rmse_many, 0.5 * rmse_one) << one.output << many.output;
}

// --backend vulkan: the Vulkan renderer's frame copied into a swapchain image of a Vulkan surface
// (vulkan_demo_window.h); the screenshot is that image read back after ImGui's pass, before
// present.

// Max over the values of |first - second| in 8-bit levels.
int max_level_difference(const RgbImage& first, const RgbImage& second) {
  double largest = 0;
  for (std::size_t i = 0; i < first.values.size(); ++i)
    largest = std::max(largest, static_cast<double>(std::abs(first.values[i] - second.values[i])));
  return static_cast<int>(std::lround(largest * 255.0));
}

TEST_F(DemoTool, VulkanScreenshotIsTheVulkanRenderersImageAndMatchesTheGlWindow) {
  SHCLIP_REQUIRE_XVFB_RUN();
  const std::string common = "'" + kScene + "' --size 160x90 --method ltc --frames 2 --no-panel --screenshot ";
  const ProgramRun vulkan = run_demo_on_xvfb(common + "'" + path("vulkan.png") + "' --backend vulkan");
  ASSERT_EQ(vulkan.exit_code, 0) << vulkan.output;
  EXPECT_NE(vulkan.output.find("method ltc, 2 frame(s): GPU frame"), std::string::npos) << vulkan.output;
  EXPECT_NE(vulkan.output.find("Vulkan timestamp queries"), std::string::npos) << vulkan.output;
  EXPECT_GT(std::stod(value_of(vulkan.output, "frame_ms")), 0.0) << vulkan.output;
  const ProgramRun gl = run_demo_on_xvfb(common + "'" + path("gl.png") + "'");
  ASSERT_EQ(gl.exit_code, 0) << gl.output;
  const ProgramRun render = run("'" + kRender + "' '" + kScene + "' --method ltc --size 160x90 --frames 1 --backend vulkan " +
                                "--out '" + path("render.png") + "'");
  ASSERT_EQ(render.exit_code, 0) << render.output;
  const RgbImage shown = read_exr_image(path("vulkan.png"));
  ASSERT_EQ(shown.width, 160);
  ASSERT_EQ(shown.height, 90);
  EXPECT_GT(lit_fraction(shown), 0.5);
  // The swapchain holds the bytes of the CPU tone map, copied raw (a UNORM surface format).
  EXPECT_EQ(shown.values, read_exr_image(path("render.png")).values);
  // The two renderers agree to ~1e-6 in linear values: after the 8-bit tone map at most one level
  // apart (measured: 0 levels, the images were identical, on lavapipe and llvmpipe).
  EXPECT_LE(max_level_difference(shown, read_exr_image(path("gl.png"))), 1);
  EXPECT_EQ(value_of(vulkan.output, "camera"), value_of(gl.output, "camera"));
}

TEST_F(DemoTool, VulkanPanelIsDrawnOverTheImage) {
  SHCLIP_REQUIRE_XVFB_RUN();
  expect_panel_drawn_over_the_image("--backend vulkan");  // ImGui's Vulkan backend over the copied image
}

TEST_F(DemoTool, VulkanScriptedMouseDragOrbitsAndMethodChangesTheImage) {
  SHCLIP_REQUIRE_XVFB_RUN();
  // As ScriptedMouseDragOrbitsAndTheWheelZooms: ImGui's GLFW backend initialised for Vulkan feeds
  // the same input handling.
  const ProgramRun drag =
      run_demo_on_xvfb("'" + kScene + "' --size 320x180 --method ltc --frames 6 --backend vulkan --drag 260,80,310,100");
  ASSERT_EQ(drag.exit_code, 0) << drag.output;
  EXPECT_EQ(value_of(drag.output, "yaw"), "-20.0000") << drag.output;
  EXPECT_EQ(value_of(drag.output, "pitch"), "8.0000") << drag.output;
  const std::string common = "'" + kScene + "' --size 160x90 --frames 1 --no-panel --backend vulkan --screenshot ";
  ASSERT_EQ(run_demo_on_xvfb(common + "'" + path("ltc.png") + "' --method ltc").exit_code, 0);
  ASSERT_EQ(run_demo_on_xvfb(common + "'" + path("arvo.png") + "' --method arvo").exit_code, 0);
  EXPECT_GT(mean_absolute_difference(read_exr_image(path("ltc.png")), read_exr_image(path("arvo.png"))), 1.0 / 255);
}

TEST_F(DemoTool, VulkanWithoutADriverExitsWithOneNamingTheCall) {
  SHCLIP_REQUIRE_XVFB_RUN();
  // No Vulkan driver (the loader finds no ICD): no surface extensions to create an instance with.
  // The demo's own exit code is printed inside xvfb-run: when the program exits at once, xvfb-run
  // sometimes fails to clean up its temporary directory and exits with 5 instead.
  const ProgramRun demo = run("VK_ICD_FILENAMES=/nonexistent/icd.json '" + kXvfbRun + "' -a -s '-screen 0 640x480x24' " +
                              "sh -c \"'" + kDemo + "' '" + kScene +
                              "' --size 160x90 --frames 1 --backend vulkan; echo demo_exit_code=\\$?\"");
  EXPECT_EQ(value_of(demo.output, "demo_exit_code"), "1") << demo.output;
  EXPECT_NE(demo.output.find("shclip-demo: error:"), std::string::npos) << demo.output;
  EXPECT_NE(demo.output.find("glfwGetRequiredInstanceExtensions"), std::string::npos) << demo.output;
}

}  // namespace
}  // namespace shclip::host
