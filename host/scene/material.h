// A surface material: the glTF metallic-roughness parameters and the BRDF parameters every
// renderer of the host shares (Lambert diffuse + GGX specular, and a Phong exponent for the Arvo
// comparison).
//
// Mapping (glTF 2.0 specification, Appendix B "BRDF Implementation"):
//   diffuse_color = base_color (1 - metallic)        the Lambert albedo (BRDF = diffuse_color / pi)
//   specular_f0   = mix(0.04, base_color, metallic)  Schlick's reflectance at normal incidence
//   ggx_alpha     = roughness^2                       the GGX (Trowbridge-Reitz) width
// Phong exponent n (Arvo 1995 cosine-power lobes): the file's extras.shclipPhongExponent when
// present, otherwise n = 2 / alpha^2 - 2 (Walter et al. 2007, "Microfacet Models for Refraction
// through Rough Surfaces", Sec. 5.2: the Blinn-Phong exponent matching a Beckmann width alpha;
// used here with the GGX alpha) with alpha clamped to >= kMinimumAlphaForPhong, so a perfect
// mirror (roughness 0) gets a large finite exponent (2e6) instead of infinity, and roughness 1
// gets n = 0.
#pragma once

#include <optional>
#include <string>

#include <glm/vec3.hpp>

namespace shclip::host {

inline constexpr float kDielectricSpecularReflectance = 0.04f;
inline constexpr float kMinimumAlphaForPhong = 1e-3f;

struct Material {
  std::string name;
  // glTF pbrMetallicRoughness factors (linear RGB; defaults are glTF's).
  glm::vec3 base_color{1.0f};
  float metallic = 1.0f;
  float roughness = 1.0f;
  bool double_sided = false;  // glTF doubleSided: no back-face culling, back faces lit with -normal
  // Derived BRDF parameters (see the mapping above).
  glm::vec3 diffuse_color{0.0f};
  glm::vec3 specular_f0{1.0f};
  float ggx_alpha = 1.0f;
  float phong_exponent = 0.0f;
  bool phong_exponent_from_file = false;  // true when extras.shclipPhongExponent gave it
};

// The Phong exponent of the default mapping for a GGX width alpha: 2 / alpha^2 - 2.
float default_phong_exponent(float ggx_alpha);

// The largest Phong exponent the renderers use (Arvo's moments are accurate to it: arvo_phong.h).
inline constexpr int kMaxRenderedPhongExponent = 10000;
// The integer exponent the `arvo` method and the Phong reference use for a material (Arvo's
// moments need an integer n): phong_exponent rounded to the nearest integer, at most
// kMaxRenderedPhongExponent.
int phong_integer_exponent(const Material& material);

// A material from glTF metallic-roughness factors; throws shclip::InvalidInput naming the bad
// value if a factor is outside [0, 1] or non-finite, or the Phong exponent is negative or non-finite.
Material make_metallic_roughness_material(std::string name, glm::vec3 base_color, float metallic,
                                          float roughness, bool double_sided,
                                          std::optional<float> phong_exponent = std::nullopt);

}  // namespace shclip::host
