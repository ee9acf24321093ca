// Tests of the progress line (percent and ETA) and of the render-size parser of the tools.
#include "render_progress.h"

#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "render_size.h"
#include "shclip/errors.h"

namespace shclip::host {
namespace {

TEST(RenderProgress, ShowsPercentRowsElapsedTimeAndTheEstimateLeft) {
  // 45 of 180 rows in 10 s: 135 rows left at the same pace take 30 s.
  EXPECT_EQ(format_render_progress("reference", 45, 180, 10.0),
            "reference: 25.0% (45/180 rows), 10.0 s elapsed, ETA 30.0 s");
  EXPECT_EQ(format_render_progress("reference", 180, 180, 12.34),
            "reference: 100.0% (180/180 rows), 12.3 s elapsed, ETA 0.0 s");
  EXPECT_EQ(format_render_progress("r", 0, 10, 0.5), "r: 0.0% (0/10 rows), 0.5 s elapsed, ETA ?");
}

TEST(RenderProgress, PrinterRewritesOneLineAndEndsItAtTheLastRow) {
  std::FILE* stream = std::tmpfile();
  ASSERT_NE(stream, nullptr);
  RenderProgressPrinter printer(stream, "test", 0.0);
  for (int done = 1; done <= 3; ++done) printer(done, 3);
  std::rewind(stream);
  std::string text;
  for (int c = std::fgetc(stream); c != EOF; c = std::fgetc(stream)) text.push_back(static_cast<char>(c));
  std::fclose(stream);
  EXPECT_EQ(text.find("\rtest: 33.3% (1/3 rows)"), 0u) << text;
  EXPECT_NE(text.find("\rtest: 100.0% (3/3 rows)"), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(text.find('\n'), text.size() - 1);  // one line, rewritten in place
}

TEST(RenderSize, ParsesWidthByHeight) {
  const RenderSize size = parse_render_size("320x180");
  EXPECT_EQ(size.width, 320);
  EXPECT_EQ(size.height, 180);
  EXPECT_EQ(parse_render_size("1X1").height, 1);
}

TEST(RenderSize, RejectsMalformedAndOutOfRangeSizes) {
  for (const char* text : {"", "320", "x180", "320x", "0x180", "320x0", "-3x4", "3x-4", "32 x 18", "32x18x2",
                           "1e3x10", "20000x10", "320x180 "}) {
    try {
      parse_render_size(text);
      ADD_FAILURE() << "accepted '" << text << "'";
    } catch (const InvalidInput& error) {
      EXPECT_NE(std::string(error.what()).find("bad size '" + std::string(text) + "'"), std::string::npos) << error.what();
    }
  }
}

}  // namespace
}  // namespace shclip::host
