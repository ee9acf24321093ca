#include "roughness_range.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "shclip/errors.h"

namespace shclip::host {
namespace {

TEST(RoughnessRange, ParsesClosedAndOpenRanges) {
  const RoughnessRange low = parse_roughness_range("0:0.5");
  EXPECT_FLOAT_EQ(low.low, 0.0f);
  EXPECT_FLOAT_EQ(low.high, 0.5f);
  EXPECT_TRUE(low.bounded);
  EXPECT_TRUE(low.contains(0.0f));
  EXPECT_TRUE(low.contains(0.49f));
  EXPECT_FALSE(low.contains(0.5f));  // half-open: [0, 0.5)
  const RoughnessRange high = parse_roughness_range("0.5:");
  EXPECT_FALSE(high.bounded);
  EXPECT_TRUE(high.contains(0.5f));
  EXPECT_TRUE(high.contains(1.0f));
  EXPECT_FALSE(high.contains(0.49f));
  EXPECT_EQ(high.text, "0.5:");
}

TEST(RoughnessRange, RejectsMalformedRangesWithTheReason) {
  const struct {
    const char* text;
    const char* message;
  } cases[] = {
      {"0.5", "is not LO:HI"},      {"0:1:2", "is not LO:HI"},       {":0.5", "lower bound '' is not a number"},
      {"a:1", "lower bound 'a'"},   {"0:b", "upper bound 'b'"},      {"-0.1:1", "negative"},
      {"0.5:0.5", "is empty"},      {"0.7:0.2", "is empty"},         {"nan:1", "is not a number"},
  };
  for (const auto& c : cases) {
    try {
      parse_roughness_range(c.text);
      FAIL() << c.text << " was accepted";
    } catch (const InvalidInput& error) {
      EXPECT_NE(std::string(error.what()).find(c.message), std::string::npos) << c.text << ": " << error.what();
    }
  }
}

// A synthetic 3 x 2 G-buffer: background, an emitter and four surface pixels of three materials.
TEST(RoughnessRange, MaskSelectsTheSurfacePixelsOfTheRange) {
  std::vector<Material> materials(3);
  materials[0].roughness = 0.1f;
  materials[1].roughness = 0.5f;
  materials[2].roughness = 0.9f;
  GpuGBuffer gbuffer;
  gbuffer.width = 3;
  gbuffer.height = 2;
  gbuffer.kind = {GpuPixelKind::background, GpuPixelKind::surface, GpuPixelKind::surface,
                  GpuPixelKind::emitter,    GpuPixelKind::surface, GpuPixelKind::surface};
  gbuffer.material_index = {-1, 0, 1, -1, 2, 1};
  EXPECT_EQ(roughness_range_mask(gbuffer, materials, parse_roughness_range("0.5:")),
            (std::vector<bool>{false, false, true, false, true, true}));
  EXPECT_EQ(roughness_range_mask(gbuffer, materials, parse_roughness_range("0:0.5")),
            (std::vector<bool>{false, true, false, false, false, false}));
  EXPECT_EQ(roughness_range_mask(gbuffer, materials, parse_roughness_range("0.95:")), std::vector<bool>(6, false));
  EXPECT_EQ(material_roughness_list(materials), "0.1, 0.5, 0.9");
  gbuffer.material_index[4] = 7;
  EXPECT_THROW(roughness_range_mask(gbuffer, materials, parse_roughness_range("0:")), InvalidInput);
}

}  // namespace
}  // namespace shclip::host
