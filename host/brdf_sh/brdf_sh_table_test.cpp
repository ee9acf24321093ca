// Tests of the BRDF SH table's grid, file format, loader and bilinear lookup (brdf_sh_table.h), on
// small synthetic tables and on the committed one.
#include "brdf_sh_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "shclip/errors.h"
#include "shclip/spherical_harmonics.h"

namespace shclip::host {
namespace {

// A 3 x 4 grid of order 3 whose stored values are a known affine function of the node indices
// (so bilinear interpolation reproduces it exactly at any fractional position).
BrdfShGrid small_grid() {
  BrdfShGrid grid;
  grid.roughness_count = 3;
  grid.view_count = 4;
  grid.minimum_roughness = 0.125f;
  grid.minimum_cos_theta_view = 0.0625f;
  return grid;
}
constexpr int kSmallOrder = 3;

double affine_value(double j, double i, int packed, int part) { return 1 + 0.5 * j - 0.25 * i + packed + 10 * part; }

BrdfShTable small_table() {
  const BrdfShGrid grid = small_grid();
  std::vector<float> diffuse = {0.5f, 0.25f, 0.125f};
  std::vector<float> cells;
  for (int j = 0; j < grid.roughness_count; ++j)
    for (int i = 0; i < grid.view_count; ++i)
      for (int part = 0; part < 2; ++part)
        for (int p = 0; p < brdf_sh_packed_count(kSmallOrder); ++p)
          cells.push_back(static_cast<float>(affine_value(j, i, p, part)));
  return BrdfShTable(grid, kSmallOrder, diffuse, cells);
}

std::string temporary_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("shclip_brdf_sh_table_test_" + name)).string();
}

void write_bytes(const std::string& path, const std::vector<std::byte>& bytes) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

void set_word(std::vector<std::byte>& bytes, std::size_t offset, std::uint32_t word) {
  for (int k = 0; k < 4; ++k) bytes[offset + k] = static_cast<std::byte>((word >> (8 * k)) & 0xffu);
}

// Expects parse to throw InvalidInput whose message contains `fragment`.
void expect_parse_error(const std::vector<std::byte>& bytes, const std::string& fragment) {
  try {
    BrdfShTable::parse(bytes, "table.bin");
    FAIL() << "no error, expected one mentioning: " << fragment;
  } catch (const InvalidInput& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("table.bin: "), std::string::npos) << message;
    EXPECT_NE(message.find(fragment), std::string::npos) << message;
  }
}

TEST(BrdfShGrid, NodesFollowTheDocumentedFormulas) {
  const BrdfShGrid grid;  // the committed table's grid
  const double r_min = static_cast<double>(0.05f);
  EXPECT_EQ(grid.roughness_count, 32);
  EXPECT_EQ(grid.view_count, 64);
  EXPECT_EQ(grid.roughness(0), r_min);
  EXPECT_EQ(grid.roughness(31), 1.0);
  const double s_min = std::sqrt(r_min);
  EXPECT_NEAR(grid.roughness(10), std::pow(s_min + (1 - s_min) * 10 / 31, 2), 1e-15);
  EXPECT_NEAR(grid.roughness_at(10.5), std::pow(s_min + (1 - s_min) * 10.5 / 31, 2), 1e-15);
  EXPECT_EQ(grid.cos_theta_view(0), 1.0);
  EXPECT_EQ(grid.cos_theta_view(63), 1.0 / 256);
  EXPECT_NEAR(grid.cos_theta_view(16), std::cos(std::acos(1.0 / 256) * 16 / 63), 1e-15);
  EXPECT_NEAR(grid.cos_theta_view_at(16.25), std::cos(std::acos(1.0 / 256) * 16.25 / 63), 1e-15);
  for (int k = 0; k < 32; ++k) EXPECT_NEAR(grid.roughness_coordinate(grid.roughness(k)), k, 1e-12);
  for (int k = 0; k < 64; ++k) EXPECT_NEAR(grid.view_coordinate(grid.cos_theta_view(k)), k, 1e-12);
  // Clamping.
  EXPECT_EQ(grid.roughness_coordinate(0.01), 0.0);
  EXPECT_EQ(grid.roughness_coordinate(2.0), 31.0);
  EXPECT_EQ(grid.view_coordinate(1e-6), 63.0);
  EXPECT_EQ(grid.view_coordinate(1.5), 0.0);
  EXPECT_THROW(grid.roughness(32), InvalidInput);
  EXPECT_THROW(grid.cos_theta_view(-1), InvalidInput);
  EXPECT_THROW(grid.roughness_at(31.5), InvalidInput);
  EXPECT_THROW(grid.cos_theta_view_at(-0.5), InvalidInput);
  EXPECT_THROW(grid.roughness_coordinate(std::nan("")), InvalidInput);
  EXPECT_THROW(grid.view_coordinate(INFINITY), InvalidInput);
  BrdfShGrid bad = grid;
  bad.view_count = 1;
  EXPECT_THROW(bad.validate(), InvalidInput);
  bad = grid;
  bad.minimum_roughness = 0;
  EXPECT_THROW(bad.validate(), InvalidInput);
}

TEST(BrdfShTable, LookupAtNodesReturnsTheStoredValues) {
  const BrdfShTable table = small_table();
  const BrdfShGrid& grid = table.grid();
  for (int j = 0; j < grid.roughness_count; ++j)
    for (int i = 0; i < grid.view_count; ++i) {
      const BrdfShCoefficients c = table.lookup(grid.roughness(j), grid.cos_theta_view(i), kSmallOrder);
      for (int band = 0; band < kSmallOrder; ++band)
        for (int m = -band; m <= band; ++m) {
          const int index = spherical_harmonic_index(band, m);
          const int packed = brdf_sh_packed_index(band, m < 0 ? -m : m);
          const double a = m < 0 ? 0 : table.cell(j, i, BrdfShPart::f0_part)[packed];
          const double b = m < 0 ? 0 : table.cell(j, i, BrdfShPart::constant_part)[packed];
          EXPECT_NEAR(c.f0_part[index], a, 1e-12 * std::fabs(a)) << j << " " << i << " " << index;
          EXPECT_NEAR(c.constant_part[index], b, 1e-12 * std::fabs(b));
          EXPECT_EQ(c.diffuse_part[index], m == 0 ? table.diffuse_zonal()[band] : 0.0f);
        }
    }
}

TEST(BrdfShTable, LookupIsBilinearInTheGridCoordinates) {
  const BrdfShTable table = small_table();
  const double r_min = 0.125, cos_min = 0.0625;
  for (double roughness : {0.13, 0.2, 0.35, 0.5, 0.77, 0.99})
    for (double cos_view : {0.07, 0.2, 0.5, 0.8, 0.999}) {
      // The coordinates from the documented formulas, computed here independently.
      const double x = 2 * (std::sqrt(roughness) - std::sqrt(r_min)) / (1 - std::sqrt(r_min));
      const double y = 3 * std::acos(cos_view) / std::acos(cos_min);
      const BrdfShCoefficients c = table.lookup(roughness, cos_view, 2);
      ASSERT_EQ(c.f0_part.size(), 4u);
      for (int band = 0; band < 2; ++band)
        for (int m = 0; m <= band; ++m) {
          const int index = spherical_harmonic_index(band, m), packed = brdf_sh_packed_index(band, m);
          EXPECT_NEAR(c.f0_part[index], affine_value(x, y, packed, 0), 1e-12);
          EXPECT_NEAR(c.constant_part[index], affine_value(x, y, packed, 1), 1e-12);
        }
    }
}

TEST(BrdfShTable, LookupClampsAndZeroesBelowTheHorizon) {
  const BrdfShTable table = small_table();
  const auto at = [&](double r, double c) { return table.lookup(r, c, kSmallOrder).f0_part; };
  EXPECT_EQ(at(0.01, 0.5), at(0.125, 0.5));
  EXPECT_EQ(at(3.0, 0.5), at(1.0, 0.5));
  EXPECT_EQ(at(0.5, 0.01), at(0.5, 0.0625));
  EXPECT_EQ(at(0.5, 1.5), at(0.5, 1.0));
  for (double cos_view : {0.0, -0.5}) {
    const BrdfShCoefficients c = table.lookup(0.5, cos_view, kSmallOrder);
    for (std::size_t k = 0; k < c.f0_part.size(); ++k) {
      EXPECT_EQ(c.f0_part[k], 0.0);
      EXPECT_EQ(c.constant_part[k], 0.0);
      EXPECT_EQ(c.diffuse_part[k], 0.0);
    }
  }
  EXPECT_THROW(table.lookup(0.5, 0.5, 0), InvalidInput);
  EXPECT_THROW(table.lookup(0.5, 0.5, kSmallOrder + 1), InvalidInput);
  EXPECT_THROW(table.lookup(std::nan(""), 0.5, 1), InvalidInput);
  EXPECT_THROW(table.lookup(0.5, -INFINITY, 1), InvalidInput);
  EXPECT_THROW(table.cell(3, 0, BrdfShPart::f0_part), InvalidInput);
}

TEST(BrdfShTable, ConstructorRejectsWrongSizesAndNonFiniteValues) {
  const BrdfShGrid grid = small_grid();
  const std::size_t cells = 3 * 4 * 2 * brdf_sh_packed_count(kSmallOrder);
  EXPECT_NO_THROW(BrdfShTable(grid, kSmallOrder, std::vector<float>(3), std::vector<float>(cells)));
  EXPECT_THROW(BrdfShTable(grid, kSmallOrder, std::vector<float>(2), std::vector<float>(cells)), InvalidInput);
  EXPECT_THROW(BrdfShTable(grid, kSmallOrder, std::vector<float>(3), std::vector<float>(cells - 1)), InvalidInput);
  EXPECT_THROW(BrdfShTable(grid, 0, std::vector<float>(0), std::vector<float>(0)), InvalidInput);
  std::vector<float> bad(cells);
  bad[17] = NAN;
  EXPECT_THROW(BrdfShTable(grid, kSmallOrder, std::vector<float>(3), bad), InvalidInput);
}

TEST(BrdfShTable, FileRoundTripIsExact) {
  const BrdfShTable table = small_table();
  const std::vector<std::byte> bytes = table.serialize();
  ASSERT_EQ(bytes.size(), 64 + 4 * table.gpu_buffer_values().size());
  // The header, byte by byte (little-endian).
  EXPECT_EQ(std::memcmp(bytes.data(), "SHCLIPSH", 8), 0);
  EXPECT_EQ(std::to_integer<int>(bytes[8]), 1);
  EXPECT_EQ(std::to_integer<int>(bytes[12]), 64);
  EXPECT_EQ(std::to_integer<int>(bytes[16]), 3);
  EXPECT_EQ(std::to_integer<int>(bytes[20]), 4);
  EXPECT_EQ(std::to_integer<int>(bytes[24]), 3);
  EXPECT_EQ(std::to_integer<int>(bytes[28]), 2);
  const std::string path = temporary_path("round_trip.bin");
  table.write(path);
  const BrdfShTable loaded = BrdfShTable::load(path);
  std::filesystem::remove(path);
  EXPECT_EQ(loaded.order(), kSmallOrder);
  EXPECT_EQ(loaded.grid().roughness_count, 3);
  EXPECT_EQ(loaded.grid().view_count, 4);
  EXPECT_EQ(loaded.grid().minimum_roughness, 0.125f);
  EXPECT_EQ(loaded.grid().minimum_cos_theta_view, 0.0625f);
  EXPECT_EQ(loaded.gpu_buffer_values(), table.gpu_buffer_values());
  EXPECT_EQ(loaded.serialize(), bytes);
}

TEST(BrdfShTable, MalformedFilesGiveClearErrors) {
  const std::vector<std::byte> good = small_table().serialize();
  EXPECT_NO_THROW(BrdfShTable::parse(good, "table.bin"));
  expect_parse_error(std::vector<std::byte>(good.begin(), good.begin() + 40), "shorter than the 64-byte header");
  std::vector<std::byte> bytes = good;
  bytes[0] = std::byte{'X'};
  expect_parse_error(bytes, "does not start with \"SHCLIPSH\"");
  expect_parse_error(std::vector<std::byte>(good.begin(), good.end() - 4), "bytes, the header describes");
  bytes = good;
  bytes.push_back(std::byte{0});
  expect_parse_error(bytes, "bytes, the header describes");
  // One header or value word replaced.
  struct Corruption {
    std::size_t offset;
    std::uint32_t word;
    const char* message;
  };
  const Corruption corruptions[] = {
      {8, 2, "format version 2"},           {12, 60, "header size 60"},
      {28, 3, "3 parts per cell"},          {48, 1, "reserved bytes"},
      {24, 0, "order 0 is outside"},        {16, 1, "at least 2 x 2 nodes"},
      {16, 100000, "too large"},            {40, 7, "header says 7 values"},
      {64 + 4 * 20, 0x7fc00000u, "is not finite"},  // a NaN value
      {32, 0, "minimum roughness"},         // r_min = 0
  };
  for (const Corruption& corruption : corruptions) {
    bytes = good;
    set_word(bytes, corruption.offset, corruption.word);
    expect_parse_error(bytes, corruption.message);
  }
}

TEST(BrdfShTable, MissingFileNamesThePath) {
  const std::string path = temporary_path("does_not_exist.bin");
  try {
    BrdfShTable::load(path);
    FAIL() << "no error for a missing file";
  } catch (const InvalidInput& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("cannot open"), std::string::npos) << message;
  }
}

TEST(BrdfShTable, CommittedTableHasTheDocumentedGridAndDiffuseCoefficients) {
  const BrdfShTable table = BrdfShTable::load(SHCLIP_BRDF_SH_TABLE_PATH);
  const BrdfShGrid defaults;
  EXPECT_EQ(table.order(), kBrdfShTableOrder);
  EXPECT_EQ(table.grid().roughness_count, defaults.roughness_count);
  EXPECT_EQ(table.grid().view_count, defaults.view_count);
  EXPECT_EQ(table.grid().minimum_roughness, defaults.minimum_roughness);
  EXPECT_EQ(table.grid().minimum_cos_theta_view, defaults.minimum_cos_theta_view);
  // C = max(0, z) / pi: c_0 = sqrt(pi)/2, c_1 = sqrt(pi/3), c_2 = sqrt(5 pi)/8, c_3 = 0,
  // c_4 = -sqrt(pi)/16, all over pi (../shared/math-notes.md, "Zonal coefficients of common lobes").
  const double pi = std::numbers::pi;
  const double expected[5] = {std::sqrt(pi) / 2 / pi, std::sqrt(pi / 3) / pi, std::sqrt(5 * pi) / 8 / pi, 0,
                              -std::sqrt(pi) / 16 / pi};
  for (int band = 0; band < 5; ++band) EXPECT_NEAR(table.diffuse_zonal()[band], expected[band], 3e-8);
  // The lobes of a physically based BRDF: the hemisphere integral sqrt(4 pi) c_00 of A + B (the
  // directional albedo with F = 1) lies in (0, 1].
  for (int j = 0; j < table.grid().roughness_count; ++j)
    for (int i = 0; i < table.grid().view_count; ++i) {
      const double albedo = std::sqrt(4 * pi) * (static_cast<double>(table.cell(j, i, BrdfShPart::f0_part)[0]) +
                                                 table.cell(j, i, BrdfShPart::constant_part)[0]);
      EXPECT_GT(albedo, 0.0) << j << " " << i;
      EXPECT_LE(albedo, 1.0) << j << " " << i;
    }
}

}  // namespace
}  // namespace shclip::host
