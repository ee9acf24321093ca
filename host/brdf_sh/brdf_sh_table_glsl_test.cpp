// glsl/shclip/brdf_sh_table.glsl compiled as C++ (brdf_sh_table_glsl_shim.cpp) against the C++
// loader's lookup (brdf_sh_table.h), on the committed table.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "brdf_sh_table.h"
#include "brdf_sh_table_glsl_shim.h"
#include "shclip/spherical_harmonics.h"

namespace shclip::host {
namespace {

class BrdfShTableGlsl : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    table_ = new BrdfShTable(BrdfShTable::load(SHCLIP_BRDF_SH_TABLE_PATH));
    glsl_brdf_sh::set_table(table_->gpu_buffer_values().data());
  }
  static void TearDownTestSuite() {
    delete table_;
    table_ = nullptr;
  }
  static BrdfShTable* table_;
};
BrdfShTable* BrdfShTableGlsl::table_ = nullptr;

constexpr float kSentinel = -12345.0f;

struct GlslCoefficients {
  std::vector<float> f0_part, constant_part, diffuse_part;
};
GlslCoefficients glsl_lookup(float roughness, float cos_view, int order) {
  const int count = glsl_brdf_sh::max_order() * glsl_brdf_sh::max_order();
  GlslCoefficients c{std::vector<float>(count, kSentinel), std::vector<float>(count, kSentinel),
                     std::vector<float>(count, kSentinel)};
  glsl_brdf_sh::coefficients(roughness, cos_view, order, c.f0_part.data(), c.constant_part.data(),
                             c.diffuse_part.data());
  return c;
}

double largest_magnitude(const std::vector<double>& values) {
  double largest = 0;
  for (double v : values) largest = std::max(largest, std::fabs(v));
  return largest;
}

TEST_F(BrdfShTableGlsl, BufferLengthMatchesTheCommittedTable) {
  EXPECT_EQ(static_cast<std::size_t>(glsl_brdf_sh::value_count()), table_->gpu_buffer_values().size());
  EXPECT_EQ(glsl_brdf_sh::max_order(), table_->order());
}

TEST_F(BrdfShTableGlsl, CoefficientsMatchTheCppLookup) {
  std::mt19937 generator(20261214);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<std::pair<float, float>> points = {{0.05f, 1.0f},  {1.0f, 1.0f / 256}, {0.3f, 0.7f},
                                                 {0.02f, 0.5f}, {0.5f, 1e-3f},      {0.07f, 0.999f}};
  for (int k = 0; k < 40; ++k) points.push_back({0.03f + unit(generator), 0.001f + unit(generator)});
  double worst = 0;
  for (const auto& [roughness, cos_view] : points)
    for (int order : {1, 2, 5, 8, 16}) {
      const BrdfShCoefficients expected = table_->lookup(roughness, cos_view, order);
      const GlslCoefficients actual = glsl_lookup(roughness, cos_view, order);
      const double scale = std::max(largest_magnitude(expected.f0_part), largest_magnitude(expected.constant_part));
      for (int index = 0; index < glsl_brdf_sh::max_order() * glsl_brdf_sh::max_order(); ++index) {
        if (index >= order * order) {
          EXPECT_EQ(actual.f0_part[index], kSentinel) << "wrote beyond order^2";
          EXPECT_EQ(actual.diffuse_part[index], kSentinel);
          continue;
        }
        const double error = std::max(std::fabs(actual.f0_part[index] - expected.f0_part[index]),
                                      std::fabs(actual.constant_part[index] - expected.constant_part[index]));
        worst = std::max(worst, error / scale);
        EXPECT_LE(error, 2e-6 * scale) << roughness << " " << cos_view << " order " << order << " index " << index;
        EXPECT_NEAR(actual.diffuse_part[index], expected.diffuse_part[index], 1e-7);
      }
    }
  std::printf("largest |GLSL - C++| / largest coefficient: %.2e\n", worst);
}

TEST_F(BrdfShTableGlsl, InvalidInputGivesZerosAndBadOrdersWriteNothing) {
  for (const auto& [roughness, cos_view] :
       std::vector<std::pair<float, float>>{{NAN, 0.5f}, {0.5f, NAN}, {INFINITY, 0.5f}, {0.5f, 0.0f}, {0.5f, -0.3f}}) {
    const GlslCoefficients c = glsl_lookup(roughness, cos_view, 4);
    for (int index = 0; index < 16; ++index) {
      EXPECT_EQ(c.f0_part[index], 0.0f);
      EXPECT_EQ(c.constant_part[index], 0.0f);
      EXPECT_EQ(c.diffuse_part[index], 0.0f);
    }
    float basis[256], result[3];
    for (float& b : basis) b = 1.0f;
    glsl_brdf_sh::integrate_parts(basis, roughness, cos_view, 4, result);
    EXPECT_EQ(result[0], 0.0f);
    EXPECT_EQ(result[1], 0.0f);
    EXPECT_EQ(result[2], 0.0f);
  }
  for (int order : {0, -1, 17}) {
    const GlslCoefficients c = glsl_lookup(0.5f, 0.5f, order);
    for (float value : c.f0_part) EXPECT_EQ(value, kSentinel);
  }
}

TEST_F(BrdfShTableGlsl, IntegratePartsIsTheDotProductWithTheBasisIntegrals) {
  std::mt19937 generator(7);
  std::uniform_real_distribution<float> symmetric(-1.0f, 1.0f);
  std::vector<float> basis(256);
  for (float& b : basis) b = symmetric(generator);
  for (const auto& [roughness, cos_view] : std::vector<std::pair<float, float>>{{0.1f, 0.9f}, {0.6f, 0.2f}})
    for (int order : {1, 3, 8, 16}) {
      const BrdfShCoefficients c = table_->lookup(roughness, cos_view, order);
      double expected[3] = {0, 0, 0}, magnitude[3] = {0, 0, 0};
      for (int index = 0; index < order * order; ++index) {
        expected[0] += c.f0_part[index] * basis[index];
        expected[1] += c.constant_part[index] * basis[index];
        expected[2] += c.diffuse_part[index] * basis[index];
        magnitude[0] += std::fabs(c.f0_part[index] * basis[index]);
        magnitude[1] += std::fabs(c.constant_part[index] * basis[index]);
        magnitude[2] += std::fabs(c.diffuse_part[index] * basis[index]);
      }
      float result[3];
      glsl_brdf_sh::integrate_parts(basis.data(), roughness, cos_view, order, result);
      for (int part = 0; part < 3; ++part)
        EXPECT_NEAR(result[part], expected[part], 2e-6 * magnitude[part] + 1e-30)
            << roughness << " " << cos_view << " order " << order << " part " << part;
    }
}

}  // namespace
}  // namespace shclip::host
