#include "material.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "shclip/errors.h"

namespace shclip::host {
namespace {

void require_unit_interval(float value, const char* what) {
  if (!std::isfinite(value) || value < 0.0f || value > 1.0f) {
    throw InvalidInput(std::string(what) + " is " + std::to_string(value) + " (must be in [0, 1])");
  }
}

}  // namespace

int phong_integer_exponent(const Material& material) {
  const float n = std::min(material.phong_exponent, static_cast<float>(kMaxRenderedPhongExponent));
  return static_cast<int>(std::lround(std::max(n, 0.0f)));
}

float default_phong_exponent(float ggx_alpha) {
  const float alpha = std::max(ggx_alpha, kMinimumAlphaForPhong);
  return 2.0f / (alpha * alpha) - 2.0f;
}

Material make_metallic_roughness_material(std::string name, glm::vec3 base_color, float metallic,
                                          float roughness, bool double_sided,
                                          std::optional<float> phong_exponent) {
  for (int channel = 0; channel < 3; ++channel) {
    require_unit_interval(base_color[channel], "baseColorFactor");
  }
  require_unit_interval(metallic, "metallicFactor");
  require_unit_interval(roughness, "roughnessFactor");
  if (phong_exponent && (!std::isfinite(*phong_exponent) || *phong_exponent < 0.0f)) {
    throw InvalidInput("shclipPhongExponent is " + std::to_string(*phong_exponent) +
                       " (must be a finite number >= 0)");
  }
  Material material;
  material.name = std::move(name);
  material.base_color = base_color;
  material.metallic = metallic;
  material.roughness = roughness;
  material.double_sided = double_sided;
  material.diffuse_color = base_color * (1.0f - metallic);
  material.specular_f0 =
      glm::vec3(kDielectricSpecularReflectance) * (1.0f - metallic) + base_color * metallic;
  material.ggx_alpha = roughness * roughness;
  material.phong_exponent_from_file = phong_exponent.has_value();
  material.phong_exponent = phong_exponent ? *phong_exponent : default_phong_exponent(material.ggx_alpha);
  return material;
}

}  // namespace shclip::host
