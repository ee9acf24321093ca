// The SH order per material from an error budget (material_order.h) on the committed table.
#include "material_order.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "shclip/errors.h"

namespace shclip::host {
namespace {

using Rgb = std::array<double, 3>;
const Rgb kDielectricF0 = {0.04, 0.04, 0.04};
const Rgb kMatteAlbedo = {0.7, 0.7, 0.7};
const Rgb kNoAlbedo = {0, 0, 0};
const Rgb kGoldF0 = {1.0, 0.78, 0.34};

const MaterialOrderTable& table() {
  static const MaterialOrderTable loaded = MaterialOrderTable::load_default();
  return loaded;
}

TEST(MaterialOrderTable, TheCommittedTableCoversTheBrdfTablesNodesAndOrders) {
  EXPECT_EQ(table().maximum_order(), 16);
  ASSERT_EQ(table().roughness_nodes().size(), 32u);
  EXPECT_DOUBLE_EQ(table().roughness_nodes().front(), 0.05);
  EXPECT_DOUBLE_EQ(table().roughness_nodes().back(), 1.0);
}

// The bound of the header comment, by hand from the committed row (roughness 1, order 7):
// rms_error_f0_part ... rms_diffuse_part.
TEST(MaterialOrderTable, TheEstimateIsTheHeadersBoundOnTheRow) {
  std::ifstream file(std::string(SHCLIP_ASSETS_DIRECTORY) + "/brdf_sh/material_order_errors.csv");
  std::string line, found;
  while (std::getline(file, line))
    if (line.rfind("31,1,7,", 0) == 0) found = line;
  ASSERT_FALSE(found.empty());
  double v[9];
  ASSERT_EQ(std::sscanf(found.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5],
                        &v[6], &v[7], &v[8]),
            9);
  const double f = 0.04, d = 0.7;
  const double expected = (f * v[3] + v[5] + d * v[7]) / std::sqrt(f * f * v[4] * v[4] + v[6] * v[6] + d * d * v[8] * v[8]);
  EXPECT_NEAR(table().estimated_error(kDielectricF0, kMatteAlbedo, 1.0, 7), expected, 1e-15);
  // The worst channel: gold's red F0 (1.0) against its blue (0.34).
  EXPECT_GE(table().estimated_error(kGoldF0, kNoAlbedo, 1.0, 7), table().estimated_error({0.34, 0.34, 0.34}, kNoAlbedo, 1.0, 7));
}

// Between two nodes the estimate is the larger of theirs.
TEST(MaterialOrderTable, BetweenNodesTheLargerOfTheTwoNodesErrors) {
  const double lower = table().roughness_nodes()[20], upper = table().roughness_nodes()[21];
  for (int order : {2, 5, 9}) {
    const double a = table().estimated_error(kGoldF0, kMatteAlbedo, lower, order);
    const double b = table().estimated_error(kGoldF0, kMatteAlbedo, upper, order);
    EXPECT_EQ(table().estimated_error(kGoldF0, kMatteAlbedo, 0.5 * (lower + upper), order), std::max(a, b));
  }
  // Below the first node: the first node's (the BRDF table clamps there too).
  EXPECT_EQ(table().estimated_error(kGoldF0, kNoAlbedo, 0.0, 4), table().estimated_error(kGoldF0, kNoAlbedo, 0.05, 4));
}

// The lowest order meeting the budget: it meets it and every lower order does not.
TEST(MaterialOrderTable, ChoosesTheLowestOrderThatMeetsTheBudget) {
  struct Case {
    Rgb f0, albedo;
    double roughness;
  };
  for (const Case& c : {Case{kDielectricF0, kMatteAlbedo, 1.0}, Case{kGoldF0, kNoAlbedo, 0.6},
                        Case{kDielectricF0, kMatteAlbedo, 0.4}, Case{kGoldF0, kNoAlbedo, 0.1}})
    for (double budget : {0.2, 0.1, 0.05, 0.02, 0.01}) {
      const MaterialOrderChoice choice = table().choose(c.f0, c.albedo, c.roughness, budget, 16);
      std::printf("F0 %.2f albedo %.1f roughness %.2f budget %.2f: order %d (estimated error %.3g%s)\n", c.f0[0],
                  c.albedo[0], c.roughness, budget, choice.order, choice.estimated_error,
                  choice.meets_budget ? "" : ", over the budget");
      EXPECT_EQ(choice.estimated_error, table().estimated_error(c.f0, c.albedo, c.roughness, choice.order));
      if (choice.meets_budget) {
        EXPECT_LE(choice.estimated_error, budget);
        for (int lower = 1; lower < choice.order; ++lower)
          EXPECT_GT(table().estimated_error(c.f0, c.albedo, c.roughness, lower), budget);
      } else {
        for (int order = 1; order <= 16; ++order)
          EXPECT_GE(table().estimated_error(c.f0, c.albedo, c.roughness, order), choice.estimated_error);
      }
      // A looser budget never asks for a higher order.
      if (choice.meets_budget)
        EXPECT_LE(table().choose(c.f0, c.albedo, c.roughness, 2 * budget, 16).order, choice.order);
    }
}

// What the default budget gives (5%): the matte floor of the asset scenes needs far fewer bands
// than a rough metal, and a narrow glossy lobe meets no order up to 16 (docs/brdf-sh-table.md).
TEST(MaterialOrderTable, TheDefaultBudgetSeparatesMatteFromGlossy) {
  const MaterialOrderChoice matte = table().choose(kDielectricF0, kMatteAlbedo, 1.0, kDefaultMaterialErrorBudget, 16);
  const MaterialOrderChoice metal = table().choose(kGoldF0, kNoAlbedo, 0.5, kDefaultMaterialErrorBudget, 16);
  const MaterialOrderChoice mirror = table().choose(kGoldF0, kNoAlbedo, 0.1, kDefaultMaterialErrorBudget, 16);
  std::printf("default budget %.2f: matte order %d (%.3g), rough metal order %d (%.3g), glossy metal order %d (%.3g)\n",
              kDefaultMaterialErrorBudget, matte.order, matte.estimated_error, metal.order, metal.estimated_error,
              mirror.order, mirror.estimated_error);
  EXPECT_TRUE(matte.meets_budget);
  EXPECT_TRUE(metal.meets_budget);
  EXPECT_LT(matte.order, metal.order);
  EXPECT_FALSE(mirror.meets_budget);
  // The cap: with at most order 2 the matte floor does not meet 5%.
  EXPECT_FALSE(table().choose(kDielectricF0, kMatteAlbedo, 1.0, kDefaultMaterialErrorBudget, 2).meets_budget);
}

TEST(MaterialOrderTable, RejectsBadArguments) {
  EXPECT_THROW(table().estimated_error(kGoldF0, kNoAlbedo, 0.5, 0), InvalidInput);
  EXPECT_THROW(table().estimated_error(kGoldF0, kNoAlbedo, 0.5, 17), InvalidInput);
  EXPECT_THROW(table().estimated_error(kGoldF0, kNoAlbedo, 1.5, 4), InvalidInput);
  EXPECT_THROW(table().estimated_error(kGoldF0, kNoAlbedo, std::nan(""), 4), InvalidInput);
  EXPECT_THROW(table().estimated_error({-1, 0, 0}, kNoAlbedo, 0.5, 4), InvalidInput);
  EXPECT_THROW(table().choose(kGoldF0, kNoAlbedo, 0.5, 0.0, 16), InvalidInput);
  EXPECT_THROW(table().choose(kGoldF0, kNoAlbedo, 0.5, 0.05, 0), InvalidInput);
  EXPECT_THROW(table().choose(kGoldF0, kNoAlbedo, 0.5, 0.05, 17), InvalidInput);
}

std::string load_error(const std::string& text) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "shclip_material_order_test.csv";
  std::ofstream(path) << text;
  try {
    MaterialOrderTable::load(path.string());
  } catch (const InvalidInput& error) {
    return error.what();
  }
  return "";
}

TEST(MaterialOrderTable, MalformedFilesAreRejectedWithTheLine) {
  const std::string header =
      "roughness_index,roughness,order,rms_error_f0_part,rms_f0_part,rms_error_constant_part,rms_constant_part,"
      "rms_error_diffuse_part,rms_diffuse_part\n";
  const std::string node0 = "0,0.5,1,1,1,1,1,1,1\n0,0.5,2,1,1,1,1,1,1\n";
  EXPECT_EQ(load_error(header + node0 + "1,1,1,1,1,1,1,1,1\n1,1,2,1,1,1,1,1,1\n"), "");
  EXPECT_NE(MaterialOrderTable::load(std::filesystem::temp_directory_path() / "shclip_material_order_test.csv")
                .maximum_order(),
            0);
  EXPECT_NE(load_error("wrong header\n").find("line 1: expected the header"), std::string::npos);
  EXPECT_NE(load_error(header + "0,0.5,1,1,1,1,1,1\n").find("line 2: expected 9 fields"), std::string::npos);
  EXPECT_NE(load_error(header + "0,0.5,1,1,nan,1,1,1,1\n").find("not a finite number"), std::string::npos);
  EXPECT_NE(load_error(header + "0,0.5,1,1,-1,1,1,1,1\n").find("not a finite number"), std::string::npos);
  EXPECT_NE(load_error(header + node0 + "1,1,1,1,1,1,1,1,1\n").find("stops at order 1"), std::string::npos);
  EXPECT_NE(load_error(header + node0 + "1,0.4,1,1,1,1,1,1,1\n1,0.4,2,1,1,1,1,1,1\n").find("must increase"),
            std::string::npos);
  EXPECT_NE(load_error(header + "0,0.5,1,1,1,1,1,1,1\n0,0.5,3,1,1,1,1,1,1\n").find("line 3: expected roughness node 0, order 2"),
            std::string::npos);
  EXPECT_NE(load_error(header + node0).find("at least two roughness nodes"), std::string::npos);
  EXPECT_NE(load_error(header + node0 + "2,1,1,1,1,1,1,1,1\n").find("expected roughness node 1"), std::string::npos);
  try {
    MaterialOrderTable::load("/nonexistent/material_order_errors.csv");
    ADD_FAILURE() << "a missing file loaded";
  } catch (const InvalidInput& error) {
    EXPECT_NE(std::string(error.what()).find("cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace shclip::host
