#include "material.h"

#include <gtest/gtest.h>

#include "shclip/errors.h"

namespace shclip::host {
namespace {

TEST(Material, DielectricKeepsItsBaseColourAsDiffuseAndReflectsFourPercent) {
  const Material material = make_metallic_roughness_material("d", {0.2f, 0.4f, 0.6f}, 0.0f, 0.5f, false);
  for (int c = 0; c < 3; ++c) {
    EXPECT_FLOAT_EQ(material.diffuse_color[c], material.base_color[c]);
    EXPECT_FLOAT_EQ(material.specular_f0[c], kDielectricSpecularReflectance);
  }
  EXPECT_FLOAT_EQ(material.ggx_alpha, 0.25f);
}

TEST(Material, MetalHasNoDiffuseAndReflectsItsBaseColour) {
  const Material material = make_metallic_roughness_material("m", {0.9f, 0.7f, 0.3f}, 1.0f, 0.3f, false);
  for (int c = 0; c < 3; ++c) {
    EXPECT_FLOAT_EQ(material.diffuse_color[c], 0.0f);
    EXPECT_FLOAT_EQ(material.specular_f0[c], material.base_color[c]);
  }
}

TEST(Material, PartlyMetallicMixesLinearly) {
  const glm::vec3 base(0.8f, 0.5f, 0.1f);
  const float metallic = 0.25f;
  const Material material = make_metallic_roughness_material("p", base, metallic, 0.6f, true);
  for (int c = 0; c < 3; ++c) {
    EXPECT_FLOAT_EQ(material.diffuse_color[c], base[c] * (1.0f - metallic));
    EXPECT_FLOAT_EQ(material.specular_f0[c], 0.04f + (base[c] - 0.04f) * metallic);
  }
  EXPECT_TRUE(material.double_sided);
}

TEST(Material, PhongExponentDefaultsToTheWalterMappingAndTheFileOverridesIt) {
  const Material mapped = make_metallic_roughness_material("a", glm::vec3(0.5f), 0.0f, 0.5f, false);
  const float alpha = 0.25f;
  EXPECT_FLOAT_EQ(mapped.phong_exponent, 2.0f / (alpha * alpha) - 2.0f);
  EXPECT_FALSE(mapped.phong_exponent_from_file);
  const Material given = make_metallic_roughness_material("b", glm::vec3(0.5f), 0.0f, 0.5f, false, 17.0f);
  EXPECT_FLOAT_EQ(given.phong_exponent, 17.0f);
  EXPECT_TRUE(given.phong_exponent_from_file);
  // Roughness 1 is a uniform (n = 0) lobe; roughness 0 gets the clamped, finite exponent.
  EXPECT_FLOAT_EQ(make_metallic_roughness_material("c", glm::vec3(0.5f), 0.0f, 1.0f, false).phong_exponent, 0.0f);
  const float mirror = make_metallic_roughness_material("e", glm::vec3(0.5f), 0.0f, 0.0f, false).phong_exponent;
  EXPECT_FLOAT_EQ(mirror, 2.0f / (kMinimumAlphaForPhong * kMinimumAlphaForPhong) - 2.0f);
}

TEST(Material, RejectsFactorsOutsideTheUnitInterval) {
  EXPECT_THROW(make_metallic_roughness_material("x", {1.5f, 0.0f, 0.0f}, 0.0f, 0.5f, false), InvalidInput);
  EXPECT_THROW(make_metallic_roughness_material("x", glm::vec3(0.5f), -0.1f, 0.5f, false), InvalidInput);
  EXPECT_THROW(make_metallic_roughness_material("x", glm::vec3(0.5f), 0.0f, 1.1f, false), InvalidInput);
  EXPECT_THROW(make_metallic_roughness_material("x", glm::vec3(0.5f), 0.0f, 0.5f, false, -1.0f), InvalidInput);
}

}  // namespace
}  // namespace shclip::host
