// End-to-end tests of shclip-render-reference (SHCLIP_RENDER_REFERENCE_PATH): --help, the errors
// and their exit codes, and a small render whose files are read back.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "image_files.h"

#ifndef SHCLIP_RENDER_REFERENCE_PATH
#error "SHCLIP_RENDER_REFERENCE_PATH must name the shclip-render-reference binary"
#endif

namespace shclip::host {
namespace {

namespace fs = std::filesystem;

const std::string kScenes = SHCLIP_SCENES_DIRECTORY;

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

class RenderReferenceTool : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "shclip_render_reference_XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    directory_ = pattern;
  }
  void TearDown() override { fs::remove_all(directory_); }

  // Runs the tool with the arguments (a shell word list) and captures its output.
  ToolRun run(const std::string& arguments) const {
    const fs::path out = directory_ / "stdout.txt", err = directory_ / "stderr.txt";
    const std::string command = std::string("'") + SHCLIP_RENDER_REFERENCE_PATH + "' " + arguments + " >'" +
                                out.string() + "' 2>'" + err.string() + "'";
    const int status = std::system(command.c_str());
    ToolRun result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = file_text(out);
    result.err = file_text(err);
    return result;
  }

  fs::path directory_;
};

TEST_F(RenderReferenceTool, HelpDescribesEveryOptionAndSucceeds) {
  const ToolRun result = run("--help");
  EXPECT_EQ(result.exit_code, 0);
  for (const char* option : {"--size", "--out", "--png", "--error-out", "--threads", "--tolerance", "--quiet"})
    EXPECT_NE(result.out.find(option), std::string::npos) << option;
}

TEST_F(RenderReferenceTool, AMissingSceneIsAnErrorNamingTheFile) {
  const ToolRun result = run("'" + (directory_ / "no_such_scene.gltf").string() + "' --size 8x6 --out '" +
                             (directory_ / "x.exr").string() + "'");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("no_such_scene.gltf"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(directory_ / "x.exr"));
}

TEST_F(RenderReferenceTool, AnUnwritableOutputIsAnErrorNamingTheFile) {
  const std::string out = (directory_ / "no_such_directory" / "x.exr").string();
  const ToolRun result = run("'" + kScenes + "/glossy_plane.gltf' --size 4x3 --quiet --out '" + out + "'");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find(out), std::string::npos) << result.err;
}

TEST_F(RenderReferenceTool, BadUsageExitsWithCodeTwoAndSaysWhy) {
  const std::string scene = "'" + kScenes + "/glossy_plane.gltf'";
  const std::string out = " --out '" + (directory_ / "x.exr").string() + "'";
  struct Case {
    std::string arguments, message;
  };
  for (const Case& bad : {Case{scene + " --size 32by18" + out, "bad size '32by18'"},
                          Case{scene + " --size 0x18" + out, "bad size '0x18'"},
                          Case{scene + out, "--size is required"},
                          Case{scene + " --size 8x6", "--out is required"},
                          Case{"--size 8x6" + out, "no scene given"},
                          Case{scene + " --size 8x6 --bogus 1" + out, "unknown option '--bogus'"},
                          Case{scene + " --size 8x6 --threads 0" + out, "bad --threads '0'"},
                          Case{scene + " --size 8x6 --tolerance -1" + out, "bad --tolerance '-1'"},
                          Case{scene + " --size 8x6 --check -1" + out, "bad --check '-1'"},
                          Case{scene + out + " --size", "--size needs a value"}}) {
    const ToolRun result = run(bad.arguments);
    EXPECT_EQ(result.exit_code, 2) << bad.arguments;
    EXPECT_NE(result.err.find(bad.message), std::string::npos) << bad.arguments << "\n" << result.err;
    EXPECT_NE(result.err.find("usage:"), std::string::npos);
  }
}

TEST_F(RenderReferenceTool, RendersTheImageItsErrorEstimatesAndAPng) {
  const fs::path exr = directory_ / "glossy.exr", png = directory_ / "glossy.png";
  const ToolRun result = run("'" + kScenes + "/glossy_plane.gltf' --size 16x9 --check 4 --out '" + exr.string() +
                             "' --png '" + png.string() + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("rendered in"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("max error estimate:"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("finer quadrature on 4 pixels"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("; 0 pixel(s) outside their estimates"), std::string::npos) << result.out;
  EXPECT_NE(result.err.find("100.0% (9/9 rows)"), std::string::npos) << result.err;
  const RgbImage image = read_exr_image(exr.string());
  EXPECT_EQ(image.width, 16);
  EXPECT_EQ(image.height, 9);
  double largest = 0;
  for (const float value : image.values) largest = std::max(largest, static_cast<double>(value));
  EXPECT_GT(largest, 0.0);
  const RgbImage errors = read_exr_image((directory_ / "glossy_error.exr").string());
  EXPECT_EQ(errors.width, 16);
  EXPECT_TRUE(fs::exists(png));
}

}  // namespace
}  // namespace shclip::host
