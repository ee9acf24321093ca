// Plain C++ entry points into host/monte_carlo/shaders/monte_carlo_lighting.glsl compiled as C++
// (monte_carlo_glsl_shim.cpp, with tests/glsl/glsl_cpp_shim.h), for the tests: the estimator of
// the `mc` method and the samplers and densities it is made of. Vectors are x, y, z floats.
// "Local" directions are in the shading frame (normal +z), as the GLSL's helpers take them.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace monte_carlo_glsl {

using Float3 = std::array<float, 3>;

// ShclipGgxMaterial.
struct Material {
  float alpha = 1.0f;
  Float3 f0{0.04f, 0.04f, 0.04f};
  Float3 diffuse_albedo{0.0f, 0.0f, 0.0f};
};

// shclip_mc_estimate_polygon_light (world space; at most 8 vertices).
Float3 estimate_polygon_light(const Float3& position, const Float3& normal, const Float3& view,
                              const Material& material, const std::vector<Float3>& light_vertices,
                              const Float3& radiance, bool two_sided, const std::array<std::uint32_t, 3>& seed,
                              int sample_count);

// shclip_mc_random(shclip_mc_random_base(seed), sample_index, dimension).
float random_number(const std::array<std::uint32_t, 3>& seed, int sample_index, int dimension);

// Spherical triangles (unit vertices).
float spherical_triangle_solid_angle(const Float3& a, const Float3& b, const Float3& c);
Float3 sample_spherical_triangle(const Float3& a, const Float3& b, const Float3& c, float solid_angle, float u1,
                                 float u2);

// The light sampler over a polygon given relative to the point in the shading frame (prepared:
// clipped to z >= 0, sidedness applied).
struct LightSample {
  bool valid = false;          // false: no triangle (the light contributes nothing) or a bad sample
  Float3 direction{};
  float winding_sign = 0.0f;   // s_t of the fan triangle it came from
  float coverage_count = 0.0f; // c(l): fan triangles containing it
  float total_solid_angle = 0.0f;
};
LightSample sample_light(const std::vector<Float3>& local_vertices, bool two_sided, float u0, float u1, float u2);
// {signed coverage (1 inside the polygon, 0 outside), count c(l)} of a direction, and the total
// solid angle of the prepared light (0 when it contributes nothing).
struct LightCoverage {
  float signed_coverage = 0.0f, count = 0.0f, total_solid_angle = 0.0f;
};
LightCoverage light_coverage(const std::vector<Float3>& local_vertices, bool two_sided, const Float3& direction);

// BRDF sampling in the shading frame (view unit, view.z > 0).
float specular_lobe_probability(const Material& material, const Float3& local_view);
Float3 sample_brdf(const Material& material, const Float3& local_view, float specular_probability, float u_lobe,
                   float u1, float u2);
float brdf_pdf(const Material& material, const Float3& local_view, const Float3& local_light,
               float specular_probability);

// The estimator compiled with other settings (monte_carlo_glsl_variant_shim.cpp), same arguments:
// SHCLIP_MC_STRATEGY 1 (light sampling only), 2 (BRDF sampling only), and MIS with the balance
// heuristic (SHCLIP_MC_MIS_HEURISTIC 1) instead of the default power heuristic.
#define SHCLIP_MC_DECLARE_VARIANT(name)                                                                           \
  namespace name {                                                                                               \
  Float3 estimate_polygon_light(const Float3& position, const Float3& normal, const Float3& view,               \
                                const Material& material, const std::vector<Float3>& light_vertices,            \
                                const Float3& radiance, bool two_sided, const std::array<std::uint32_t, 3>& seed, \
                                int sample_count);                                                               \
  }
SHCLIP_MC_DECLARE_VARIANT(light_sampling_only)
SHCLIP_MC_DECLARE_VARIANT(brdf_sampling_only)
SHCLIP_MC_DECLARE_VARIANT(balance_heuristic)
#undef SHCLIP_MC_DECLARE_VARIANT

}  // namespace monte_carlo_glsl
