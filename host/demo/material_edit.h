// A material edited in the demo's panel: new glTF factors with the derived BRDF parameters
// (diffuse colour, F0, GGX alpha, Phong exponent) recomputed as the glTF loader computes them
// (make_metallic_roughness_material, host/scene/material.h), so every renderer and the reference
// see a consistent material.
#pragma once

#include <glm/vec3.hpp>

#include "material.h"

namespace shclip::host {

// The material with the new factors; its name and double-sidedness are kept, and a Phong
// exponent that came from the file (extras.shclipPhongExponent) stays, otherwise it follows the
// new roughness. Throws InvalidInput (as make_metallic_roughness_material) for a factor outside
// [0, 1] or non-finite.
Material with_metallic_roughness(const Material& material, glm::vec3 base_color, float metallic, float roughness);

}  // namespace shclip::host
