// The shared Lambert + GGX BRDF (ggx_brdf.h has the formulas and their sources).
#include "shclip/ggx_brdf.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <cstdio>
#include <string>

#include "shclip/errors.h"

namespace shclip {

namespace {

// Throws InvalidInput("<message>, got <value>") with the value in full precision.
template <typename Real>
[[noreturn]] void throw_invalid_value(const std::string& message, Real value) {
  char digits[64];
  std::snprintf(digits, sizeof digits, "%.21Lg", static_cast<long double>(value));
  throw InvalidInput(message + ", got " + digits);
}

template <typename Real>
void check_alpha(Real alpha) {
  if (!(alpha > 0) || !std::isfinite(alpha)) throw_invalid_value("the GGX width alpha must be finite and > 0", alpha);
}

template <typename Real>
void check_unit_interval(Real value, const char* name) {
  if (!(value >= 0 && value <= 1)) throw_invalid_value(std::string(name) + " must lie in [0, 1]", value);
}

// q(w) = sqrt(w_z^2 + alpha^2 (w_x^2 + w_y^2)) = w_z sqrt(1 + alpha^2 tan^2 theta_w): the only
// place tan theta appears, written from the components so that neither 1 - cos^2 nor a division
// by w_z is ever formed.
template <typename Real>
Real projected_roughness_length(Real alpha, const Vector3<Real>& w) {
  return std::sqrt(w.z * w.z + alpha * alpha * (w.x * w.x + w.y * w.y));
}

// The specular BRDF with F = 1, D G2 / (4 cos_o cos_i) = D / (2 (q(o) cos_i + q(i) cos_o)), and
// the Schlick weight w of the pair, for view and light strictly above the horizon.
template <typename Real>
struct SpecularTerms {
  Real brdf_with_unit_fresnel;
  Real fresnel_weight;
};

template <typename Real>
SpecularTerms<Real> specular_terms(Real alpha, const Vector3<Real>& view, const Vector3<Real>& light) {
  const Vector3<Real> half_vector = normalize(view + light);
  const Real q_view = projected_roughness_length(alpha, view);
  const Real q_light = projected_roughness_length(alpha, light);
  return {ggx_normal_distribution(alpha, half_vector) / (2 * (q_view * light.z + q_light * view.z)),
          schlick_fresnel_weight(dot(half_vector, view))};
}

}  // namespace

template <typename Real>
GgxMaterial<Real> ggx_material_from_metallic_roughness(const Vector3<Real>& base_color, Real metallic,
                                                       Real roughness) {
  check_unit_interval(base_color.x, "base_color.r");
  check_unit_interval(base_color.y, "base_color.g");
  check_unit_interval(base_color.z, "base_color.b");
  check_unit_interval(metallic, "metallic");
  check_unit_interval(roughness, "roughness");
  if (roughness == 0) throw InvalidInput("roughness must be > 0 (alpha = roughness^2 = 0 is a mirror)");
  GgxMaterial<Real> material;
  material.alpha = roughness * roughness;
  const Real dielectric_f0 = Real(0.04);
  // mix(a, b, t) = a + (b - a) t, per channel.
  material.f0 = {dielectric_f0 + (base_color.x - dielectric_f0) * metallic,
                 dielectric_f0 + (base_color.y - dielectric_f0) * metallic,
                 dielectric_f0 + (base_color.z - dielectric_f0) * metallic};
  material.diffuse_albedo = base_color * (1 - metallic);
  return material;
}

template <typename Real>
Real ggx_normal_distribution(Real alpha, const Vector3<Real>& half_vector) {
  check_alpha(alpha);
  const Vector3<Real>& h = half_vector;
  if (!(h.z > 0)) return 0;
  const Real sin_squared = h.x * h.x + h.y * h.y;  // |h|^2 sin^2 theta_h, without 1 - cos^2
  const Real length_squared = sin_squared + h.z * h.z;
  const Real alpha_squared = alpha * alpha;
  const Real denominator = sin_squared + alpha_squared * h.z * h.z;
  return alpha_squared * length_squared * length_squared /
         (std::numbers::pi_v<Real> * denominator * denominator);
}

template <typename Real>
Real ggx_smith_lambda(Real alpha, const Vector3<Real>& direction) {
  check_alpha(alpha);
  const Vector3<Real>& w = direction;
  if (!(w.z > 0)) return std::numeric_limits<Real>::infinity();
  const Real q = projected_roughness_length(alpha, w);
  return alpha * alpha * (w.x * w.x + w.y * w.y) / (2 * w.z * (q + w.z));
}

template <typename Real>
Real ggx_smith_masking(Real alpha, const Vector3<Real>& direction) {
  check_alpha(alpha);
  const Vector3<Real>& w = direction;
  if (!(w.z > 0)) return 0;
  return 2 * w.z / (w.z + projected_roughness_length(alpha, w));
}

template <typename Real>
Real ggx_height_correlated_masking_shadowing(Real alpha, const Vector3<Real>& view, const Vector3<Real>& light) {
  check_alpha(alpha);
  if (!(view.z > 0) || !(light.z > 0)) return 0;
  const Real q_view = projected_roughness_length(alpha, view);
  const Real q_light = projected_roughness_length(alpha, light);
  return 2 * view.z * light.z / (q_view * light.z + q_light * view.z);
}

template <typename Real>
Real schlick_fresnel_weight(Real cos_angle) {
  const Real c = std::fmin(std::fmax(cos_angle, Real(0)), Real(1));
  const Real m = 1 - c, m2 = m * m;
  return m2 * m2 * m;
}

template <typename Real>
GgxSpecularParts<Real> ggx_cosine_weighted_specular_parts(Real alpha, const Vector3<Real>& view,
                                                          const Vector3<Real>& light) {
  check_alpha(alpha);
  if (!(view.z > 0) || !(light.z > 0)) return {};
  const SpecularTerms<Real> terms = specular_terms(alpha, view, light);
  const Real lobe = terms.brdf_with_unit_fresnel * light.z;  // D G2 / (4 cos_o)
  return {lobe * (1 - terms.fresnel_weight), lobe * terms.fresnel_weight};
}

template <typename Real>
Real ggx_specular_brdf(Real alpha, Real f0, const Vector3<Real>& view, const Vector3<Real>& light) {
  check_alpha(alpha);
  if (!(view.z > 0) || !(light.z > 0)) return 0;
  const SpecularTerms<Real> terms = specular_terms(alpha, view, light);
  return terms.brdf_with_unit_fresnel * (f0 * (1 - terms.fresnel_weight) + terms.fresnel_weight);
}

template <typename Real>
Vector3<Real> evaluate_brdf(const GgxMaterial<Real>& material, const Vector3<Real>& view,
                            const Vector3<Real>& light) {
  check_alpha(material.alpha);
  if (!(view.z > 0) || !(light.z > 0)) return {};
  const SpecularTerms<Real> terms = specular_terms(material.alpha, view, light);
  // f_spec = F0 a + b per channel, with a = (1 - w) D G2 / (4 cos_o cos_i), b = w D G2 / (4 cos_o cos_i).
  const Real a = terms.brdf_with_unit_fresnel * (1 - terms.fresnel_weight);
  const Real b = terms.brdf_with_unit_fresnel * terms.fresnel_weight;
  const Real inverse_pi = std::numbers::inv_pi_v<Real>;
  return {material.diffuse_albedo.x * inverse_pi + material.f0.x * a + b,
          material.diffuse_albedo.y * inverse_pi + material.f0.y * a + b,
          material.diffuse_albedo.z * inverse_pi + material.f0.z * a + b};
}

template <typename Real>
ShadingFrame<Real> make_shading_frame(const Vector3<Real>& normal, const Vector3<Real>& view) {
  if (!is_finite(normal) || length(normal) == 0)
    throw InvalidInput("the shading normal must be finite and non-zero");
  if (!is_finite(view) || length(view) == 0)
    throw InvalidInput("the view direction must be finite and non-zero");
  ShadingFrame<Real> frame;
  frame.normal = normalize(normal);
  const Vector3<Real> unit_view = normalize(view);
  frame.cos_theta_view = dot(frame.normal, unit_view);
  Vector3<Real> tangent = unit_view - frame.normal * frame.cos_theta_view;
  // Below this the projection is rounding noise: fall back to a fixed world axis.
  const Real parallel_threshold = 64 * std::numeric_limits<Real>::epsilon();
  if (!(length(tangent) > parallel_threshold)) {
    const Real ax = std::fabs(frame.normal.x), ay = std::fabs(frame.normal.y), az = std::fabs(frame.normal.z);
    const Vector3<Real> axis = (ax <= ay && ax <= az) ? Vector3<Real>(1, 0, 0)
                               : (ay <= az)           ? Vector3<Real>(0, 1, 0)
                                                      : Vector3<Real>(0, 0, 1);
    tangent = axis - frame.normal * dot(frame.normal, axis);
  }
  frame.tangent = normalize(tangent);
  frame.bitangent = cross(frame.normal, frame.tangent);
  return frame;
}

#define SHCLIP_INSTANTIATE(Real)                                                                          \
  template GgxMaterial<Real> ggx_material_from_metallic_roughness<Real>(const Vector3<Real>&, Real, Real); \
  template Real ggx_normal_distribution<Real>(Real, const Vector3<Real>&);                                \
  template Real ggx_smith_lambda<Real>(Real, const Vector3<Real>&);                                       \
  template Real ggx_smith_masking<Real>(Real, const Vector3<Real>&);                                      \
  template Real ggx_height_correlated_masking_shadowing<Real>(Real, const Vector3<Real>&,                 \
                                                              const Vector3<Real>&);                      \
  template Real schlick_fresnel_weight<Real>(Real);                                                       \
  template GgxSpecularParts<Real> ggx_cosine_weighted_specular_parts<Real>(Real, const Vector3<Real>&,    \
                                                                           const Vector3<Real>&);         \
  template Real ggx_specular_brdf<Real>(Real, Real, const Vector3<Real>&, const Vector3<Real>&);          \
  template Vector3<Real> evaluate_brdf<Real>(const GgxMaterial<Real>&, const Vector3<Real>&,              \
                                             const Vector3<Real>&);                                       \
  template ShadingFrame<Real> make_shading_frame<Real>(const Vector3<Real>&, const Vector3<Real>&);
SHCLIP_INSTANTIATE(float)
SHCLIP_INSTANTIATE(double)
SHCLIP_INSTANTIATE(long double)
#undef SHCLIP_INSTANTIATE

}  // namespace shclip
