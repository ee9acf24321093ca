// The BRDF every method of shclip shares: Lambert diffuse plus GGX (Trowbridge-Reitz) specular
// with height-correlated Smith masking-shadowing and Schlick's Fresnel. The SH route, LTC
// (ltc.h), Arvo's Phong baseline and the Monte Carlo references all integrate this function.
//
// Shading frame. Every direction is expressed in the frame of the shading point: the surface
// normal is +z, and for the LTC tables the view direction lies in the xz-plane with x >= 0
// (make_shading_frame builds that frame from world-space vectors). The BRDF itself is isotropic,
// so it only needs the normal at +z. view and light point AWAY from the surface (towards the eye
// and towards the light) and are UNIT vectors; the functions below do not normalise them.
// Everything is 0 when view or light is at or below the horizon (z <= 0).
//
// The formulas (Walter et al. 2007, "Microfacet Models for Refraction through Rough Surfaces";
// Heitz 2014, "Understanding the Masking-Shadowing Function in Microfacet-Based BRDFs"):
//   h = normalize(view + light), cos_o = view.z, cos_i = light.z,
//   D(h)      = alpha^2 / (pi (cos_h^2 (alpha^2 - 1) + 1)^2)              (GGX, Trowbridge-Reitz)
//             = alpha^2 / (pi (h_x^2 + h_y^2 + alpha^2 h_z^2)^2)          (unit h; no 1 - cos^2)
//   Lambda(w) = (sqrt(1 + alpha^2 tan^2 theta_w) - 1) / 2                 (Smith's Lambda for GGX, Heitz 2014)
//   G1(w)     = 1 / (1 + Lambda(w))                                        (Smith masking)
//   G2(o, i)  = 1 / (1 + Lambda(o) + Lambda(i))                            (height-correlated form, Heitz 2014)
//   F         = F0 + (1 - F0) w,   w = (1 - h.view)^5                      (Schlick 1994)
//   f(o, i)   = diffuse_albedo / pi + D G2 F / (4 cos_o cos_i).
// With q(w) = sqrt(w_z^2 + alpha^2 (w_x^2 + w_y^2)) (= w_z sqrt(1 + alpha^2 tan^2), computed
// from the components, so nothing cancels at grazing angles or for tiny alpha):
//   G1(w) = 2 w_z / (w_z + q(w)),   Lambda(w) = (q - w_z) / (2 w_z) = alpha^2 (w_x^2 + w_y^2) / (2 w_z (q + w_z)),
//   G2(o, i) = 2 cos_o cos_i / (q(o) cos_i + q(i) cos_o),
// so the specular term is D F / (2 (q(o) cos_i + q(i) cos_o)): symmetric in (o, i) (reciprocity)
// and free of any division by a vanishing cosine.
//
// The F0 split (what the LTC tables store). F = F0 (1 - w) + w, so the cosine-weighted specular
// lobe is
//   f_spec(o, i) cos_i = D G2 F / (4 cos_o cos_i) * cos_i = D G2 F / (4 cos_o) = F0 A(i) + B(i),
//   A(i) = D G2 (1 - w) / (4 cos_o),   B(i) = D G2 w / (4 cos_o)
// (the cos_i of the measure cancels the cos_i of the microfacet denominator, which leaves the
// 1/cos_o; in the q form, D G2 / (4 cos_o) = D cos_i / (2 (q(o) cos_i + q(i) cos_o))). Integrated
// over the hemisphere, A + B gives the directional albedo with F = 1 (LTC's "magnitude") and B
// alone LTC's "Fresnel" part, so the albedo for any F0 is F0 (magnitude - fresnel) + fresnel.
//
// glTF 2.0 metallic-roughness mapping (ggx_material_from_metallic_roughness):
//   alpha = roughness^2,  F0 = mix(0.04, base_color, metallic),  diffuse albedo = base_color (1 - metallic).
// Unlike glTF's reference BRDF the diffuse term is not weighted by (1 - F): every method in
// shclip integrates exactly the f above, so their comparisons are about integration only.
#pragma once

#include "shclip/vector3.h"

namespace shclip {

// GGX parameters of a glTF metallic-roughness material. Colours are linear RGB in x, y, z.
template <typename Real>
struct GgxMaterial {
  Real alpha = 1;                // the GGX width, roughness^2
  Vector3<Real> f0;              // specular reflectance at normal incidence
  Vector3<Real> diffuse_albedo;  // Lambert albedo
};

// The mapping above. Throws InvalidInput for a non-finite value or one outside [0, 1] (base_color
// components, metallic, roughness) and for roughness 0 (alpha must be > 0: a mirror has no GGX
// lobe).
template <typename Real>
GgxMaterial<Real> ggx_material_from_metallic_roughness(const Vector3<Real>& base_color, Real metallic,
                                                       Real roughness);

// The GGX distribution of normals D(h) for a half vector h of any positive length (the formula
// is written homogeneously: D = alpha^2 |h|^4 / (pi (h_x^2 + h_y^2 + alpha^2 h_z^2)^2)); 0 for
// h_z <= 0. Integrates to 1 against h_z over the hemisphere. Every function taking alpha throws
// InvalidInput unless alpha is finite and > 0.
template <typename Real>
Real ggx_normal_distribution(Real alpha, const Vector3<Real>& half_vector);

// Smith's Lambda(w) for GGX (w_z > 0; any positive length); +infinity for w_z <= 0.
template <typename Real>
Real ggx_smith_lambda(Real alpha, const Vector3<Real>& direction);

// Smith's masking G1(w) = 1 / (1 + Lambda(w)) = 2 w_z / (w_z + q(w)); 0 for w_z <= 0.
template <typename Real>
Real ggx_smith_masking(Real alpha, const Vector3<Real>& direction);

// The height-correlated masking-shadowing G2(o, i) = 1 / (1 + Lambda(o) + Lambda(i)); 0 when
// either direction is at or below the horizon.
template <typename Real>
Real ggx_height_correlated_masking_shadowing(Real alpha, const Vector3<Real>& view, const Vector3<Real>& light);

// Schlick's weight w = (1 - c)^5 for c = cos(angle between h and view), clamped to [0, 1].
template <typename Real>
Real schlick_fresnel_weight(Real cos_angle);

// The two parts of the cosine-weighted specular lobe: f_spec cos_i = F0 * f0_part + constant_part.
template <typename Real>
struct GgxSpecularParts {
  Real f0_part = 0;        // A = D G2 (1 - w) / (4 cos_o)
  Real constant_part = 0;  // B = D G2 w / (4 cos_o)
};
template <typename Real>
GgxSpecularParts<Real> ggx_cosine_weighted_specular_parts(Real alpha, const Vector3<Real>& view,
                                                          const Vector3<Real>& light);

// The specular BRDF D G2 F / (4 cos_o cos_i) for a scalar F0 (not multiplied by cos_i).
template <typename Real>
Real ggx_specular_brdf(Real alpha, Real f0, const Vector3<Real>& view, const Vector3<Real>& light);

// The whole BRDF f(view, light) (diffuse + specular, per RGB channel; not multiplied by cos_i).
template <typename Real>
Vector3<Real> evaluate_brdf(const GgxMaterial<Real>& material, const Vector3<Real>& view,
                            const Vector3<Real>& light);

// The orthonormal shading frame of a surface point: z = normal, x = the view direction's
// projection onto the surface (so the view lies in the xz-plane with x >= 0), y = z cross x
// (right-handed, so polygon orientations are kept). When view is (nearly) parallel to the normal,
// x is the world axis least aligned with the normal, projected onto the surface. view may be at
// or below the horizon (the frame is still defined); cos_theta_view is then <= 0.
template <typename Real>
struct ShadingFrame {
  Vector3<Real> tangent, bitangent, normal;
  Real cos_theta_view = 1;  // normal . view for the unit view direction
  Vector3<Real> to_local(const Vector3<Real>& w) const {
    return {dot(tangent, w), dot(bitangent, w), dot(normal, w)};
  }
};

// Throws InvalidInput for a zero or non-finite normal or view. Neither needs unit length.
template <typename Real>
ShadingFrame<Real> make_shading_frame(const Vector3<Real>& normal, const Vector3<Real>& view);

}  // namespace shclip
