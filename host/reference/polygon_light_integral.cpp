#include "polygon_light_integral.h"

#include <array>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "scene_effects.h"
#include "shclip/errors.h"
#include "shclip/horizon_clipping.h"
#include "shclip/spherical_polygon.h"

namespace shclip::host {
namespace {

using LongVector = Vector3<long double>;

LongVector long_vector(const glm::dvec3& v) { return {v.x, v.y, v.z}; }

bool is_finite_nonzero(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && glm::dot(v, v) > 0.0;
}

// The nested squares about the glossy peak (see integrate_polygon_light): half-widths
// kInnermostHalfWidthPerAlpha * alpha * kShellRatio^k, those below kLargestHalfWidth radians.
// GGX's D falls to 1/25 of its peak at a half-vector angle of 2 alpha (l about 4 alpha from the
// mirror direction) and then like angle^-4, so on a piece of the shell between two squares the
// integrand varies on the scale of the piece: its distance from the peak is at least the inner
// half-width and its extent at most about twice the outer one, kShellRatio times more.
constexpr double kInnermostHalfWidthPerAlpha = 4.0;
constexpr double kShellRatio = 4.0;
constexpr double kLargestHalfWidth = 0.5;

// The inward normals of the four great circles bounding the spherical square of the given
// half-width about the unit direction centre: the square is where every dot(normal, u) >= 0.
// The circle at angle half_width from centre towards side d has normal cos(w) d - sin(w) centre
// (it holds centre cos(w) + d sin(w)); the inside, towards centre, is the negative side of it.
std::array<Vector3<double>, 4> square_inward_normals(const Vector3<double>& centre, double half_width) {
  const Vector3<double> helper = std::fabs(centre.x) < 0.9 ? Vector3<double>(1, 0, 0) : Vector3<double>(0, 1, 0);
  const Vector3<double> first = normalize(cross(centre, helper));
  const Vector3<double> second = cross(centre, first);
  const double s = std::sin(half_width), c = std::cos(half_width);
  return {centre * s - first * c, centre * s + first * c, centre * s - second * c, centre * s + second * c};
}

// Integrates the integrand over pieces of the clipped light and sums the results.
class PieceIntegrator {
 public:
  PieceIntegrator(const ground_truth::Integrand& integrand, const ground_truth::QuadratureOptions& options)
      : integrand_(integrand), options_(options) {}

  // One piece: a polygon in the lune where both the light's open hemisphere (the side of the
  // light's plane the point is on) and the surface's closed hemisphere hold.
  void add(const SphericalPolygon<double>& piece) {
    if (piece.empty()) return;
    // The fan apex (ground_truth.h integrates the triangles (apex, v_i, v_(i+1))): the vertices'
    // mean direction. It lies in the lune, which is convex, so every fan triangle stays in the
    // lune, above the horizon where the integrand is smooth, and the fan gives the piece's
    // integral; for a convex piece it lies inside it and the fan is a triangulation without
    // cancellation.
    std::vector<ground_truth::Direction> vertices(static_cast<std::size_t>(piece.size));
    LongVector apex;
    for (int i = 0; i < piece.size; ++i) {
      vertices[static_cast<std::size_t>(i)] = normalize(LongVector(piece[i]));
      apex += vertices[static_cast<std::size_t>(i)];
    }
    if (!(length(apex) > 0)) return;
    const ground_truth::QuadratureResult quadrature =
        ground_truth::integrate_over_polygon(vertices, normalize(apex), 3, integrand_, options_);
    for (int c = 0; c < 3; ++c) sum_.radiance[c] += static_cast<double>(quadrature.values[static_cast<std::size_t>(c)]);
    sum_.error_estimate += static_cast<double>(quadrature.error_estimate);
    sum_.integrand_evaluations += quadrature.integrand_evaluations;
  }

  const LightIntegral& sum() const { return sum_; }
  void reset() { sum_ = {}; }

 private:
  const ground_truth::Integrand& integrand_;
  const ground_truth::QuadratureOptions& options_;
  LightIntegral sum_;
};

// Splits the polygon by the nested squares about `peak` (largest first) and integrates every
// piece: for each square, the parts outside each of its four sides in turn (outside side j and
// inside sides 1..j-1: disjoint, and together the part outside the square), then the part inside
// goes on to the next smaller square; the part inside the smallest is the last piece.
void integrate_in_shells(const SphericalPolygon<double>& polygon, const Vector3<double>& peak,
                         const std::vector<double>& half_widths, PieceIntegrator& pieces) {
  SphericalPolygon<double> inside = polygon;
  for (auto width = half_widths.rbegin(); width != half_widths.rend() && !inside.empty(); ++width) {
    for (const Vector3<double>& normal : square_inward_normals(peak, *width)) {
      pieces.add(clip_polygon_to_hemisphere(inside, -normal));
      inside = clip_polygon_to_hemisphere(inside, normal);
      if (inside.empty()) break;
    }
  }
  pieces.add(inside);
}

// The phong BRDF of polygon_light_integral.h in the shading frame (view and light unit, +z the
// normal): 0 for a light below the horizon, like evaluate_brdf.
LongVector phong_brdf(const GgxMaterial<long double>& material, int exponent, const LongVector& view,
                      const LongVector& light) {
  if (!(light.z > 0) || !(view.z > 0)) return LongVector(0, 0, 0);
  const LongVector mirror(-view.x, -view.y, view.z);
  const long double t = std::min(1.0L, dot(mirror, light));
  const long double lobe =
      t > 0 ? (exponent + 2.0L) / (2.0L * std::numbers::pi_v<long double>) * std::pow(t, static_cast<long double>(exponent))
            : (exponent == 0 ? 1.0L / std::numbers::pi_v<long double> : 0.0L);
  const long double diffuse = 1.0L / std::numbers::pi_v<long double>;
  return LongVector(material.diffuse_albedo.x * diffuse + material.f0.x * lobe,
                    material.diffuse_albedo.y * diffuse + material.f0.y * lobe,
                    material.diffuse_albedo.z * diffuse + material.f0.z * lobe);
}

}  // namespace

const char* reference_brdf_name(ReferenceBrdf brdf) { return brdf == ReferenceBrdf::phong ? "phong" : "ggx"; }

GgxMaterial<long double> reference_brdf_material(const Material& material, ReferenceBrdf brdf) {
  if (brdf == ReferenceBrdf::ggx) return reference_brdf_material(material);
  Material any_roughness = material;
  any_roughness.roughness = 1.0f;  // f0 and the albedo do not depend on it
  return reference_brdf_material(any_roughness);
}

GgxMaterial<long double> reference_brdf_material(const Material& material) {
  try {
    return ggx_material_from_metallic_roughness<long double>(
        {material.base_color.r, material.base_color.g, material.base_color.b}, material.metallic,
        material.roughness);
  } catch (const InvalidInput& error) {
    throw InvalidInput("material '" + material.name + "': " + error.what() +
                       " (the reference integrates the GGX BRDF, which needs roughness > 0)");
  }
}

namespace {

// What arrives along a direction l of the shading frame: the radiance per channel, and a factor
// the caller may apply to cos(theta_l) (a light's emission profile) in place of the radiance, so
// that a light's integrand is computed exactly as it always was.
using IncomingRadiance = std::function<void(const LongVector& direction, std::array<long double, 3>& radiance,
                                            long double& cosine)>;
using IncomingRadianceMaker = std::function<IncomingRadiance(const ShadingFrame<long double>& frame)>;

// The integral of L_in(l) f(v, l) cos(theta_l) over the polygon (world-space vertices,
// counter-clockwise seen from its front; front_normal and plane_point its plane) seen from the
// point and clipped to its hemisphere, by the rules of integrate_polygon_light (sidedness, the
// view below the horizon, the shells about the glossy peak).
LightIntegral integrate_incoming_radiance_over_polygon(const std::vector<glm::dvec3>& polygon_vertices,
                                                       const glm::dvec3& front_normal, const glm::dvec3& plane_point,
                                                       bool two_sided, const ShadingPoint& point,
                                                       const IncomingRadianceMaker& make_incoming,
                                                       const ground_truth::QuadratureOptions& options) {
  if (!is_finite_nonzero(point.normal)) throw InvalidInput("shading point: the normal must be finite and non-zero");
  if (!is_finite_nonzero(point.view_direction))
    throw InvalidInput("shading point: the view direction must be finite and non-zero");
  // The side of the light's plane the point is on: the sign of the polygon's solid angle.
  const double plane_offset = glm::dot(front_normal, point.position - plane_point);
  const bool front_side = plane_offset > 0.0;
  if (plane_offset == 0.0 || (!front_side && !two_sided)) return {};

  // The frame of the point: +z the normal, the view in the xz-plane (right-handed, so a rotation:
  // orientations are kept). Every direction below is in this frame.
  const ShadingFrame<long double> frame =
      make_shading_frame<long double>(long_vector(point.normal), long_vector(point.view_direction));
  if (!(frame.cos_theta_view > 0)) return {};  // the BRDF is 0 for a view below the horizon
  const LongVector view = frame.to_local(normalize(long_vector(point.view_direction)));

  // The light's vertices seen from the point, in the order that faces it (reversed on the back of
  // a two-sided light), then clipped to the horizon z >= 0.
  const std::size_t count = polygon_vertices.size();
  std::vector<Vector3<double>> directions(count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t source = front_side ? i : count - 1 - i;
    directions[i] = Vector3<double>(frame.to_local(long_vector(polygon_vertices[source] - point.position)));
  }
  const SphericalPolygon<double> clipped = clip_polygon_to_hemisphere(
      make_spherical_polygon<double>(std::span<const Vector3<double>>(directions)), Vector3<double>(0, 0, 1));
  if (clipped.empty()) return {};

  const GgxMaterial<long double>& material = point.material;
  const IncomingRadiance incoming = make_incoming(frame);
  const ground_truth::Integrand integrand = [&](const ground_truth::Direction& direction, long double* values) {
    // L_in f(v, l) cos(theta_l), per channel; f is 0 below the horizon (rounding at the clipped
    // edge), where the integrand's limit is 0 too.
    const LongVector brdf = point.brdf == ReferenceBrdf::phong ? phong_brdf(material, point.phong_exponent, view, direction)
                                                               : evaluate_brdf(material, view, direction);
    long double cosine = direction.z > 0 ? direction.z : 0.0L;
    std::array<long double, 3> radiance;
    incoming(direction, radiance, cosine);
    values[0] = radiance[0] * brdf.x * cosine;
    values[1] = radiance[1] * brdf.y * cosine;
    values[2] = radiance[2] * brdf.z * cosine;
  };

  // A glossy lobe is a narrow peak about the mirror direction of the view (where h = n): for a
  // GGX width alpha = 0.01 it is ~0.04 rad wide on a light that may span 0.5 rad. Integrated over
  // the whole polygon, the quadrature can sample too few points on it and still see two levels
  // agree, and its tolerance is relative to max |f| (the peak) times the triangle's solid angle.
  // So for narrow lobes the polygon is cut by nested squares about the mirror direction into
  // shells (see kShellRatio) and each piece is integrated on its own: on every piece the
  // integrand varies on the scale of the piece, the regime the ground truth is built for, and
  // each tolerance is relative to that piece's own max |f|. Pieces that miss the polygon are
  // empty and cost nothing; broad lobes (no square below kLargestHalfWidth) are not cut.
  std::vector<double> half_widths;
  // A Phong lobe max(0, r . l)^n falls to 1/e at sqrt(2 / n) rad: the width of a GGX lobe of
  // alpha = sqrt(2 / (n + 2)) (the mapping n = 2 / alpha^2 - 2 of material.h).
  const double lobe_alpha = point.brdf == ReferenceBrdf::phong ? std::sqrt(2.0 / (point.phong_exponent + 2.0))
                                                               : static_cast<double>(material.alpha);
  for (double width = kInnermostHalfWidthPerAlpha * lobe_alpha; width < kLargestHalfWidth;
       width *= kShellRatio)
    half_widths.push_back(width);
  PieceIntegrator pieces(integrand, options);
  try {
    const Vector3<double> mirror(static_cast<double>(-view.x), static_cast<double>(-view.y), static_cast<double>(view.z));
    integrate_in_shells(clipped, mirror, half_widths, pieces);
  } catch (const std::length_error&) {
    // A concave light cut many times could exceed the clipper's 72 vertices: integrate it whole.
    pieces.reset();
    pieces.add(clipped);
  }
  return pieces.sum();
}

}  // namespace

LightIntegral integrate_polygon_light(const PolygonLight& light, const ShadingPoint& point,
                                      const ground_truth::QuadratureOptions& options) {
  const std::array<long double, 3> radiance = {light.radiance.r, light.radiance.g, light.radiance.b};
  // A band-limited emitter (scene_effects.h; one-sided, so the point is in front): the radiance
  // leaving the light towards the point along -l is scaled by the profile of cos = -l . n.
  const bool has_profile = !light.emission_profile.empty();
  const IncomingRadianceMaker make_incoming = [&](const ShadingFrame<long double>& frame) -> IncomingRadiance {
    const LongVector light_normal = frame.to_local(normalize(long_vector(light.front_normal)));
    return [&radiance, &light, has_profile, light_normal](const LongVector& direction,
                                                          std::array<long double, 3>& incoming, long double& cosine) {
      incoming = radiance;
      if (has_profile)
        cosine *= evaluate_zonal_emission_profile(light.emission_profile, static_cast<double>(-dot(direction, light_normal)));
    };
  };
  return integrate_incoming_radiance_over_polygon(light.vertices, light.front_normal, light.centroid, light.two_sided,
                                                  point, make_incoming, options);
}

LightIntegral integrate_directional_radiance_over_polygon(const std::vector<glm::dvec3>& vertices,
                                                          const glm::dvec3& front_normal, const ShadingPoint& point,
                                                          const DirectionalRadiance& radiance,
                                                          const ground_truth::QuadratureOptions& options) {
  if (vertices.size() < 3) throw InvalidInput("a polygon of " + std::to_string(vertices.size()) + " vertices");
  glm::dvec3 plane_point(0.0);  // any point of the plane: the vertex mean
  for (const glm::dvec3& vertex : vertices) plane_point += vertex / static_cast<double>(vertices.size());
  const IncomingRadianceMaker make_incoming = [&](const ShadingFrame<long double>& frame) -> IncomingRadiance {
    return [&radiance, frame](const LongVector& direction, std::array<long double, 3>& incoming, long double&) {
      const LongVector world = frame.tangent * direction.x + frame.bitangent * direction.y + frame.normal * direction.z;
      const glm::dvec3 value = radiance(glm::dvec3(static_cast<double>(world.x), static_cast<double>(world.y),
                                                   static_cast<double>(world.z)));
      incoming = {value.x, value.y, value.z};
    };
  };
  return integrate_incoming_radiance_over_polygon(vertices, front_normal, plane_point, false, point, make_incoming,
                                                  options);
}

}  // namespace shclip::host
