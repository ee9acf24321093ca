// The estimator of shaders/monte_carlo_lighting.glsl compiled as C++ with other compile-time
// settings, for the variance comparison of monte_carlo_convergence_test: this file is built once
// per variant (host/monte_carlo/CMakeLists.txt) with SHCLIP_MC_STRATEGY / SHCLIP_MC_MIS_HEURISTIC
// and SHCLIP_MC_VARIANT_NAMESPACE defined, -fsingle-precision-constant -ffp-contract=off.
#include <algorithm>
#include <cmath>

#include "glsl_cpp_shim.h"
#include "monte_carlo_glsl_shim.h"

#ifndef SHCLIP_MC_VARIANT_NAMESPACE
#error "define SHCLIP_MC_VARIANT_NAMESPACE"
#endif

namespace monte_carlo_glsl::SHCLIP_MC_VARIANT_NAMESPACE {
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
}  // namespace glsl

Float3 estimate_polygon_light(const Float3& position, const Float3& normal, const Float3& view,
                              const Material& material, const std::vector<Float3>& light_vertices,
                              const Float3& radiance, bool two_sided, const std::array<std::uint32_t, 3>& seed,
                              int sample_count) {
  glsl::vec3 vertices[SHCLIP_MC_MAX_LIGHT_VERTICES];
  const int count = static_cast<int>(std::min<std::size_t>(light_vertices.size(), SHCLIP_MC_MAX_LIGHT_VERTICES));
  for (int i = 0; i < count; ++i) vertices[i] = glsl::vector(light_vertices[i]);
  glsl::ShclipGgxMaterial m;
  m.alpha = material.alpha;
  m.f0 = glsl::vector(material.f0);
  m.diffuse_albedo = glsl::vector(material.diffuse_albedo);
  const glsl::vec3 e = glsl::shclip_mc_estimate_polygon_light(
      glsl::vector(position), glsl::vector(normal), glsl::vector(view), m, vertices, count, glsl::vector(radiance),
      two_sided, glsl::uvec3(seed[0], seed[1], seed[2]), sample_count);
  return {e.x, e.y, e.z};
}

}  // namespace monte_carlo_glsl::SHCLIP_MC_VARIANT_NAMESPACE
