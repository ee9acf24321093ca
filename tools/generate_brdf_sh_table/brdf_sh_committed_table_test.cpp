// The committed table (assets/brdf_sh/ggx_sh_table.bin) is what shclip-generate-brdf-sh-table
// writes now: its header has the generator's grid and order, its diffuse coefficients are the
// analytic ones rounded to float, and cells regenerated with the generator's code (generate_cell)
// agree with the committed values bit for bit or, where the double sums round the other way, to
// 1 ulp. The full generation takes minutes; a few cells, corners and interior, take seconds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <bit>
#include <cstdint>
#include <cstdlib>

#include "brdf_sh_projection.h"
#include "brdf_sh_table.h"

namespace shclip::brdf_sh {
namespace {

// The distance in units in the last place between two finite floats of the same sign, or a large
// number when the signs differ (both zero counts as equal).
long ulp_distance(float a, float b) {
  if (a == b) return 0;
  if ((a < 0) != (b < 0)) return 1L << 40;
  return std::labs(static_cast<long>(std::bit_cast<std::int32_t>(std::fabs(a))) -
                   static_cast<long>(std::bit_cast<std::int32_t>(std::fabs(b))));
}

TEST(BrdfShCommittedTable, HeaderIsTheGeneratorsGridAndOrder) {
  const host::BrdfShTable table = host::BrdfShTable::load(SHCLIP_BRDF_SH_TABLE_PATH);
  const host::BrdfShGrid generator_grid;  // what generate_brdf_sh_table.cpp uses
  EXPECT_EQ(table.order(), host::kBrdfShTableOrder);
  EXPECT_EQ(table.grid().roughness_count, generator_grid.roughness_count);
  EXPECT_EQ(table.grid().view_count, generator_grid.view_count);
  EXPECT_EQ(table.grid().minimum_roughness, generator_grid.minimum_roughness);
  EXPECT_EQ(table.grid().minimum_cos_theta_view, generator_grid.minimum_cos_theta_view);
  const std::vector<double> diffuse = diffuse_zonal_coefficients(table.order());
  for (int band = 0; band < table.order(); ++band)
    EXPECT_EQ(table.diffuse_zonal()[band], static_cast<float>(diffuse[band])) << band;
}

TEST(BrdfShCommittedTable, RegeneratedCellsMatchTheCommittedValues) {
  const host::BrdfShTable table = host::BrdfShTable::load(SHCLIP_BRDF_SH_TABLE_PATH);
  const int last_roughness = table.grid().roughness_count - 1, last_view = table.grid().view_count - 1;
  const int cells[][2] = {{0, 0}, {0, last_view}, {last_roughness, 0}, {last_roughness, last_view}, {13, 7}, {5, 24}};
  int exact = 0, one_ulp = 0;
  for (const auto& [j, i] : cells) {
    const GeneratedCell regenerated = generate_cell(table.grid(), j, i, table.order());
    const auto committed_f0 = table.cell(j, i, host::BrdfShPart::f0_part);
    const auto committed_constant = table.cell(j, i, host::BrdfShPart::constant_part);
    ASSERT_EQ(regenerated.f0_part.size(), committed_f0.size());
    for (std::size_t p = 0; p < committed_f0.size(); ++p) {
      for (const auto& [mine, theirs] : {std::pair{regenerated.f0_part[p], committed_f0[p]},
                                         std::pair{regenerated.constant_part[p], committed_constant[p]}}) {
        const long distance = ulp_distance(mine, theirs);
        EXPECT_LE(distance, 1) << "cell (" << j << ", " << i << ") packed " << p << ": regenerated " << mine
                               << ", committed " << theirs;
        (distance == 0 ? exact : one_ulp) += distance <= 1;
      }
    }
  }
  std::printf("%d values bit for bit, %d within 1 ulp\n", exact, one_ulp);
}

}  // namespace
}  // namespace shclip::brdf_sh
