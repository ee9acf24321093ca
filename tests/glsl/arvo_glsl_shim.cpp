// Compiles glsl/shclip/arvo_phong.glsl as C++ (glsl_cpp_shim.h) inside namespace glsl_arvo::glsl
// and exposes the plain wrappers of arvo_glsl_shim.h. Built with -fsingle-precision-constant and
// -ffp-contract=off (GLSL literals are float; no fused operations, like the C++ reference).
#include "arvo_glsl_shim.h"

#include "glsl_cpp_shim.h"

namespace glsl_arvo {
namespace glsl {
using namespace shclip_glsl_shim;
#define in
#define out
#define inout
#include "shclip/arvo_phong.glsl"
#undef in
#undef out
#undef inout

ShclipPolygon make(const float* xyz, int count) {
  vec3 vertices[SHCLIP_MAX_POLYGON_VERTICES];
  for (int i = 0; i < count && i < SHCLIP_MAX_POLYGON_VERTICES; ++i)
    vertices[i] = vec3(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  return shclip_make_polygon(vertices, count);
}
vec3 direction(const float v[3]) { return vec3(v[0], v[1], v[2]); }
}  // namespace glsl

ClampedAxialMoments clamped_axial_moments(const float* xyz, int count, const float axis[3], int exponent,
                                          const float second_axis[3], int method) {
  const glsl::ShclipClampedAxialMoments m = glsl::shclip_clamped_axial_moments(
      glsl::make(xyz, count), glsl::direction(axis), exponent, glsl::direction(second_axis), method);
  return {m.cosine_power, m.cosine_power_times_cosine, m.method_used, m.cancellation};
}

PhongPolygonLightIntegrals integrate_phong_over_polygon_light(const float* xyz, int count, const float normal[3],
                                                              const float reflected_direction[3], int exponent,
                                                              bool two_sided, int method) {
  const glsl::ShclipPhongPolygonLightIntegrals p = glsl::shclip_integrate_phong_over_polygon_light(
      glsl::make(xyz, count), glsl::direction(normal), glsl::direction(reflected_direction), exponent, two_sided,
      method);
  return {p.brdf_times_cosine, p.cosine_power, p.method_used};
}

float normalized_phong_brdf(int exponent, float cos_angle_to_reflected_direction) {
  return glsl::shclip_normalized_phong_brdf(exponent, cos_angle_to_reflected_direction);
}

}  // namespace glsl_arvo
