// The exact (reference) radiance that one polygon light sends off one surface point towards the
// viewer, without shadows:
//
//   L_out = integral over the light's solid angle, above the horizon, of
//           L_light * E(-l . n_light) * f(v, l) * cos(theta_l) dl
//
// with E the light's band-limited emission profile (host/scene/scene_effects.h; E = 1 for a
// uniform light),
// with f the shared BRDF (shclip/ggx_brdf.h: Lambert + GGX, height-correlated Smith, Schlick) of
// the point's material. The light's vertices minus the shading point form a spherical polygon
// (vertices counter-clockwise seen from the point = the light's front faces it = positive, the
// library's convention), which is clipped to the hemisphere of the normal
// (clip_polygon_to_hemisphere) and integrated over its REGION by the ground truth's adaptive
// quadrature in long double (shclip/ground_truth.h). The integrand is smooth on the clipped
// region (it is continuous and vanishes at the horizon, where clipping cuts it off). For narrow
// GGX lobes the region is first cut into shells about the mirror direction of the view, each
// integrated on its own (polygon_light_integral.cpp, README.md), so that the quadrature resolves
// the peak and its error estimate means something.
//
// Sidedness (the semantics of apply_light_sidedness / shclip_apply_light_sidedness): a point on
// the front side of the light's plane sees the polygon counter-clockwise (positive); on the back
// side a one-sided light gives exactly 0 (no quadrature is run) and a two-sided light gives the
// integral over the polygon with its vertex order reversed (the orientation facing the point).
// The side is read from the plane, dot(front_normal, point - centroid), which for a planar
// polygon has the sign of its solid angle; a point in the plane gives 0 (zero solid angle).
// A view direction at or below the horizon of the normal (possible with interpolated normals)
// gives 0, as the shared BRDF is 0 there.
#pragma once

#include <functional>
#include <vector>

#include <glm/vec3.hpp>

#include "material.h"
#include "polygon_light.h"
#include "shclip/ggx_brdf.h"
#include "shclip/ground_truth.h"

namespace shclip::host {

// The quadrature settings of the `reference` renderer (README.md gives the accuracy they reach):
// a relative tolerance of 1e-8 of (max |integrand| x solid angle) per subdivision triangle, and
// the ground truth's default depth limit. Checked on every surface pixel of the three asset scenes
// at 160 x 90 against a finer quadrature, tolerance 1e-7 left errors of up to 1.8e-6 of a
// pixel's value and 1e-8 up to 7.7e-7, for 4 to 17% more integrand evaluations.
inline constexpr long double kReferenceRelativeTolerance = 1e-8L;
inline constexpr int kReferenceMaximumDepth = 12;
inline ground_truth::QuadratureOptions reference_quadrature_options() {
  return {kReferenceRelativeTolerance, kReferenceMaximumDepth};
}

// The BRDF the reference integrates:
//   ggx    the shared BRDF above (every method but `arvo` is compared with it);
//   phong  the `arvo` method's BRDF: Lambert plus a normalized Phong lobe about the mirror
//          direction r of the view, f = diffuse_albedo / pi + f0 (n + 2) / (2 pi) max(0, r . l)^n
//          (arvo_phong.h), n = phong_integer_exponent of the material; alpha is not used.
enum class ReferenceBrdf { ggx, phong };
const char* reference_brdf_name(ReferenceBrdf brdf);

// A surface point as the G-buffer describes it. Directions need not be unit length.
struct ShadingPoint {
  glm::dvec3 position{0.0};
  glm::dvec3 normal{0.0, 0.0, 1.0};
  glm::dvec3 view_direction{0.0, 0.0, 1.0};  // from the point towards the viewer
  GgxMaterial<long double> material;         // f0 and diffuse_albedo; alpha for ggx
  ReferenceBrdf brdf = ReferenceBrdf::ggx;
  int phong_exponent = 0;  // phong: n, 0..kMaxRenderedPhongExponent
};

struct LightIntegral {
  glm::dvec3 radiance{0.0};     // outgoing radiance, W / (m^2 sr), per linear RGB channel
  double error_estimate = 0.0;  // the quadrature's estimate of |error|, largest over the channels
  long long integrand_evaluations = 0;
};

// The shared BRDF's parameters of a host material (ggx_material_from_metallic_roughness, in long
// double, from the glTF factors). Throws InvalidInput naming the material for roughness 0 (a
// mirror has no GGX lobe, so it has no reference) or factors outside [0, 1].
GgxMaterial<long double> reference_brdf_material(const Material& material);
// The same for `brdf`: for phong, roughness 0 is allowed (alpha is left 1, unused).
GgxMaterial<long double> reference_brdf_material(const Material& material, ReferenceBrdf brdf);

// L_out of the point under the light (see above). Throws InvalidInput for a zero or non-finite
// normal or view direction.
LightIntegral integrate_polygon_light(const PolygonLight& light, const ShadingPoint& point,
                                      const ground_truth::QuadratureOptions& options = reference_quadrature_options());

// The radiance arriving from far away along a world direction w (unit, from the point outwards),
// per linear RGB channel: an environment map seen through a portal (portal_integral.h).
using DirectionalRadiance = std::function<glm::dvec3(const glm::dvec3& world_direction)>;
// The same integral with L_light E(-l . n_light) replaced by radiance(l), over a one-sided polygon
// (world-space vertices, counter-clockwise seen from its front, 3 or more; front_normal its unit
// normal towards the front): 0 for a point behind or in its plane. Throws InvalidInput as above
// and for fewer than 3 vertices.
LightIntegral integrate_directional_radiance_over_polygon(
    const std::vector<glm::dvec3>& vertices, const glm::dvec3& front_normal, const ShadingPoint& point,
    const DirectionalRadiance& radiance, const ground_truth::QuadratureOptions& options = reference_quadrature_options());

}  // namespace shclip::host
