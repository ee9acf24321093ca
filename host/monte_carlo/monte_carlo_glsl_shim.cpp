// Compiles host/monte_carlo/shaders/monte_carlo_lighting.glsl as C++ (tests/glsl/glsl_cpp_shim.h)
// inside namespace monte_carlo_glsl::glsl and exposes the wrappers of monte_carlo_glsl_shim.h.
// Built with -fsingle-precision-constant and -ffp-contract=off (GLSL literals are float; no fused
// operations), like the shim instances of tests/glsl. The shared shim lacks uvec3, sin, cos and
// an int clamp, which this shader needs; they are added here, in this file's namespace only.
#include "monte_carlo_glsl_shim.h"

#include <algorithm>
#include <cmath>

#include "glsl_cpp_shim.h"

namespace monte_carlo_glsl {
namespace glsl {
using namespace shclip_glsl_shim;

struct uvec3 {
  uint x = 0, y = 0, z = 0;
  uvec3() = default;
  uvec3(uint x_, uint y_, uint z_) : x(x_), y(y_), z(z_) {}
};
inline float sin(float x) { return std::sin(x); }
inline float cos(float x) { return std::cos(x); }
inline int clamp(int x, int lo, int hi) { return std::min(std::max(x, lo), hi); }
using shclip_glsl_shim::clamp;

#define in
#define out
#define inout
#include "shaders/monte_carlo_lighting.glsl"
#undef in
#undef out
#undef inout

vec3 vector(const Float3& v) { return vec3(v[0], v[1], v[2]); }
Float3 array(const vec3& v) { return {v.x, v.y, v.z}; }
ShclipGgxMaterial material(const Material& m) {
  ShclipGgxMaterial result;
  result.alpha = m.alpha;
  result.f0 = vector(m.f0);
  result.diffuse_albedo = vector(m.diffuse_albedo);
  return result;
}
ShclipMcPreparedLight prepare(const std::vector<Float3>& vertices, bool two_sided) {
  vec3 local[SHCLIP_MC_MAX_LIGHT_VERTICES];
  const int count = static_cast<int>(std::min<std::size_t>(vertices.size(), SHCLIP_MC_MAX_LIGHT_VERTICES));
  for (int i = 0; i < count; ++i) local[i] = vector(vertices[i]);
  return shclip_mc_prepare_light(local, count, two_sided);
}
}  // namespace glsl

Float3 estimate_polygon_light(const Float3& position, const Float3& normal, const Float3& view,
                              const Material& material, const std::vector<Float3>& light_vertices,
                              const Float3& radiance, bool two_sided, const std::array<std::uint32_t, 3>& seed,
                              int sample_count) {
  glsl::vec3 vertices[SHCLIP_MC_MAX_LIGHT_VERTICES];
  const int count = static_cast<int>(std::min<std::size_t>(light_vertices.size(), SHCLIP_MC_MAX_LIGHT_VERTICES));
  for (int i = 0; i < count; ++i) vertices[i] = glsl::vector(light_vertices[i]);
  return glsl::array(glsl::shclip_mc_estimate_polygon_light(
      glsl::vector(position), glsl::vector(normal), glsl::vector(view), glsl::material(material), vertices, count,
      glsl::vector(radiance), two_sided, glsl::uvec3(seed[0], seed[1], seed[2]), sample_count));
}

float random_number(const std::array<std::uint32_t, 3>& seed, int sample_index, int dimension) {
  return glsl::shclip_mc_random(glsl::shclip_mc_random_base(glsl::uvec3(seed[0], seed[1], seed[2])), sample_index,
                                dimension);
}

float spherical_triangle_solid_angle(const Float3& a, const Float3& b, const Float3& c) {
  return glsl::shclip_mc_spherical_triangle_solid_angle(glsl::vector(a), glsl::vector(b), glsl::vector(c));
}

Float3 sample_spherical_triangle(const Float3& a, const Float3& b, const Float3& c, float solid_angle, float u1,
                                 float u2) {
  return glsl::array(glsl::shclip_mc_sample_spherical_triangle(glsl::vector(a), glsl::vector(b), glsl::vector(c),
                                                               solid_angle, u1, u2));
}

LightSample sample_light(const std::vector<Float3>& local_vertices, bool two_sided, float u0, float u1, float u2) {
  const glsl::ShclipMcPreparedLight light = glsl::prepare(local_vertices, two_sided);
  LightSample result;
  result.total_solid_angle = light.triangle_count > 0 ? light.total_solid_angle : 0.0f;
  if (light.triangle_count == 0) return result;
  const glsl::ShclipMcLightSample sample = glsl::shclip_mc_sample_light(light, u0, u1, u2);
  if (sample.triangle < 0) return result;
  result.valid = true;
  result.direction = glsl::array(sample.direction);
  result.winding_sign = sample.winding_sign;
  result.coverage_count = glsl::shclip_mc_light_coverage(light, sample.direction, sample.triangle).y;
  return result;
}

LightCoverage light_coverage(const std::vector<Float3>& local_vertices, bool two_sided, const Float3& direction) {
  const glsl::ShclipMcPreparedLight light = glsl::prepare(local_vertices, two_sided);
  const glsl::vec2 coverage = glsl::shclip_mc_light_coverage(light, glsl::vector(direction), -1);
  return {coverage.x, coverage.y, light.triangle_count > 0 ? light.total_solid_angle : 0.0f};
}

float specular_lobe_probability(const Material& material, const Float3& local_view) {
  return glsl::shclip_mc_specular_lobe_probability(glsl::material(material), glsl::vector(local_view));
}

Float3 sample_brdf(const Material& material, const Float3& local_view, float specular_probability, float u_lobe,
                   float u1, float u2) {
  return glsl::array(glsl::shclip_mc_sample_brdf(glsl::material(material), glsl::vector(local_view),
                                                 specular_probability, u_lobe, u1, u2));
}

float brdf_pdf(const Material& material, const Float3& local_view, const Float3& local_light,
               float specular_probability) {
  return glsl::shclip_mc_brdf_pdf(glsl::material(material), glsl::vector(local_view), glsl::vector(local_light),
                                  specular_probability);
}

}  // namespace monte_carlo_glsl
