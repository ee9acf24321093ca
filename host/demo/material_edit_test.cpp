#include "material_edit.h"

#include <cmath>

#include <gtest/gtest.h>

#include "shclip/errors.h"

namespace shclip::host {
namespace {

TEST(MaterialEdit, RecomputesTheDerivedParametersAndKeepsTheRest) {
  const Material original = make_metallic_roughness_material("paint", glm::vec3(0.8f, 0.2f, 0.1f), 0.0f, 0.9f, true);
  const Material edited = with_metallic_roughness(original, glm::vec3(0.5f, 0.6f, 0.7f), 0.25f, 0.3f);
  const Material fresh = make_metallic_roughness_material("paint", glm::vec3(0.5f, 0.6f, 0.7f), 0.25f, 0.3f, true);
  EXPECT_EQ(edited.name, "paint");
  EXPECT_TRUE(edited.double_sided);
  EXPECT_EQ(edited.diffuse_color, fresh.diffuse_color);
  EXPECT_EQ(edited.specular_f0, fresh.specular_f0);
  EXPECT_EQ(edited.ggx_alpha, fresh.ggx_alpha);
  EXPECT_FLOAT_EQ(edited.ggx_alpha, 0.09f);  // roughness^2
  EXPECT_EQ(edited.phong_exponent, fresh.phong_exponent);
  EXPECT_NE(edited.phong_exponent, original.phong_exponent);  // follows the roughness
  EXPECT_FALSE(edited.phong_exponent_from_file);
}

TEST(MaterialEdit, KeepsAPhongExponentFromTheFile) {
  const Material original = make_metallic_roughness_material("phong", glm::vec3(0.5f), 1.0f, 0.5f, false, 42.0f);
  ASSERT_TRUE(original.phong_exponent_from_file);
  const Material edited = with_metallic_roughness(original, glm::vec3(0.5f), 1.0f, 0.2f);
  EXPECT_EQ(edited.phong_exponent, 42.0f);
  EXPECT_TRUE(edited.phong_exponent_from_file);
}

TEST(MaterialEdit, RejectsFactorsOutsideTheUnitInterval) {
  const Material original = make_metallic_roughness_material("m", glm::vec3(0.5f), 0.0f, 0.5f, false);
  EXPECT_THROW(with_metallic_roughness(original, glm::vec3(0.5f), 1.5f, 0.5f), InvalidInput);
  EXPECT_THROW(with_metallic_roughness(original, glm::vec3(0.5f), 0.0f, NAN), InvalidInput);
}

}  // namespace
}  // namespace shclip::host
