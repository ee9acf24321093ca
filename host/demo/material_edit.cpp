#include "material_edit.h"

#include <optional>

namespace shclip::host {

Material with_metallic_roughness(const Material& material, glm::vec3 base_color, float metallic, float roughness) {
  return make_metallic_roughness_material(
      material.name, base_color, metallic, roughness, material.double_sided,
      material.phong_exponent_from_file ? std::optional<float>(material.phong_exponent) : std::nullopt);
}

}  // namespace shclip::host
