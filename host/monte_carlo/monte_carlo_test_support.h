// Fixtures and statistics the Monte Carlo tests share (test-only, header-only): double-precision
// vector helpers, the solid angle of spherical triangles, the exact value of a configuration from
// the `reference` method, and the mean and standard error of a run of the estimator.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "material.h"
#include "monte_carlo_glsl_shim.h"
#include "polygon_light.h"
#include "polygon_light_integral.h"

namespace shclip::host::monte_carlo_testing {

using glm::dvec3;
using monte_carlo_glsl::Float3;

inline Float3 to_float3(const dvec3& v) {
  return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
}
inline dvec3 to_dvec3(const Float3& v) { return dvec3(v[0], v[1], v[2]); }

// Van Oosterom & Strackee (1983), in double, for any lengths; unsigned.
inline double triangle_solid_angle(dvec3 a, dvec3 b, dvec3 c) {
  a = glm::normalize(a);
  b = glm::normalize(b);
  c = glm::normalize(c);
  const double determinant = std::fabs(glm::dot(a, glm::cross(b, c)));
  return 2.0 * std::atan2(determinant, 1.0 + glm::dot(a, b) + glm::dot(b, c) + glm::dot(c, a));
}

// Whether the direction lies in the cone over the triangle, with a relative tolerance.
inline bool direction_in_triangle(const dvec3& a, const dvec3& b, const dvec3& c, const dvec3& l,
                                  double tolerance = 1e-5) {
  const double s = glm::dot(a, glm::cross(b, c)) > 0 ? 1.0 : -1.0;
  return s * glm::dot(l, glm::cross(a, b)) >= -tolerance && s * glm::dot(l, glm::cross(b, c)) >= -tolerance &&
         s * glm::dot(l, glm::cross(c, a)) >= -tolerance;
}

// One configuration of the estimator: a light, a shading point, a material.
struct Configuration {
  std::string name;
  PolygonLight light;
  dvec3 position{0.0};
  dvec3 normal{0.0, 0.0, 1.0};
  dvec3 view{0.0, 0.0, 1.0};
  Material material;
};

// The exact value: the reference method's adaptive quadrature of the true BRDF.
inline dvec3 exact_radiance(const Configuration& c) {
  const ShadingPoint point{c.position, c.normal, c.view, reference_brdf_material(c.material)};
  return integrate_polygon_light(c.light, point).radiance;
}

inline monte_carlo_glsl::Material shim_material(const Material& m) {
  const GgxMaterial<long double> g = reference_brdf_material(m);
  monte_carlo_glsl::Material result;
  result.alpha = static_cast<float>(g.alpha);
  result.f0 = {static_cast<float>(g.f0.x), static_cast<float>(g.f0.y), static_cast<float>(g.f0.z)};
  result.diffuse_albedo = {static_cast<float>(g.diffuse_albedo.x), static_cast<float>(g.diffuse_albedo.y),
                           static_cast<float>(g.diffuse_albedo.z)};
  return result;
}

// shclip_mc_estimate_polygon_light as C++: the default build or a variant (monte_carlo_glsl_shim.h).
using Estimator = Float3 (*)(const Float3&, const Float3&, const Float3&, const monte_carlo_glsl::Material&,
                             const std::vector<Float3>&, const Float3&, bool, const std::array<std::uint32_t, 3>&, int);

// The GLSL estimator with `sample_count` iterations for seed (k, seed_y, seed_z).
inline dvec3 estimate(const Configuration& c, std::uint32_t k, std::uint32_t seed_y, std::uint32_t seed_z,
                      int sample_count, Estimator estimator = &monte_carlo_glsl::estimate_polygon_light) {
  std::vector<Float3> vertices;
  for (const dvec3& v : c.light.vertices) vertices.push_back(to_float3(v));
  const Float3 e = estimator(to_float3(c.position), to_float3(c.normal),
                                                           to_float3(c.view), shim_material(c.material), vertices,
                                                           to_float3(c.light.radiance), c.light.two_sided,
                                                           {k, seed_y, seed_z}, sample_count);
  return to_dvec3(e);
}

struct SampleStatistics {
  dvec3 mean{0.0};
  dvec3 standard_error{0.0};      // of the mean
  dvec3 standard_deviation{0.0};  // of one iteration
};

// `count` one-iteration estimates (seeds (k, 0, seed_z), k = 0..count-1): their mean, standard
// deviation and the standard error of the mean.
inline SampleStatistics one_sample_statistics(const Configuration& c, int count, std::uint32_t seed_z,
                                              Estimator estimator = &monte_carlo_glsl::estimate_polygon_light) {
  dvec3 sum(0.0), sum_of_squares(0.0);
  for (int k = 0; k < count; ++k) {
    const dvec3 e = estimate(c, static_cast<std::uint32_t>(k), 0u, seed_z, 1, estimator);
    sum += e;
    sum_of_squares += e * e;
  }
  SampleStatistics s;
  s.mean = sum / static_cast<double>(count);
  const dvec3 variance = (sum_of_squares / static_cast<double>(count) - s.mean * s.mean) *
                         (static_cast<double>(count) / (count - 1.0));
  for (int i = 0; i < 3; ++i) {
    s.standard_deviation[i] = std::sqrt(std::max(variance[i], 0.0));
    s.standard_error[i] = s.standard_deviation[i] / std::sqrt(static_cast<double>(count));
  }
  return s;
}

const dvec3 kRadiance(10.0, 9.5, 9.0);

// A 1 m x 0.6 m quad in the plane z = height, facing down (counter-clockwise seen from below).
inline PolygonLight ceiling_quad(double height, double x_offset = 0.0, bool two_sided = false) {
  return make_polygon_light("quad",
                            {{x_offset - 0.5, -0.3, height}, {x_offset - 0.5, 0.3, height},
                             {x_offset + 0.5, 0.3, height}, {x_offset + 0.5, -0.3, height}},
                            kRadiance, two_sided);
}

// The same quad facing up (clockwise seen from below: a point under it sees its back).
inline PolygonLight ceiling_quad_facing_up(double height, bool two_sided) {
  return make_polygon_light("quad facing up",
                            {{0.5, -0.3, height}, {0.5, 0.3, height}, {-0.5, 0.3, height}, {-0.5, -0.3, height}},
                            kRadiance, two_sided);
}

// A wall light in the plane x = 1 facing -x, from z = -0.5 to 0.7: cut by the horizon of a point at
// the origin with normal +z.
inline PolygonLight wall_light_across_the_horizon() {
  return make_polygon_light("wall", {{1.0, -0.4, -0.5}, {1.0, -0.4, 0.7}, {1.0, 0.4, 0.7}, {1.0, 0.4, -0.5}},
                            kRadiance, false);
}

// An L-shaped (concave) hexagon in the plane z = height, facing down, starting at a vertex from
// which the fan has a triangle of the opposite winding (triangle 0, outside the L: the notch).
inline PolygonLight concave_ceiling_light(double height) {
  return make_polygon_light("L",
                            {{0.0, 0.5, height}, {0.0, 0.0, height}, {0.5, 0.0, height}, {0.5, -0.5, height},
                             {-0.5, -0.5, height}, {-0.5, 0.5, height}},
                            kRadiance, false);
}

// Rough dielectric (diffuse albedo = base colour), and a metal.
inline Material dielectric(float base_color, float roughness) {
  return make_metallic_roughness_material("dielectric", glm::vec3(base_color, 0.9f * base_color, 0.8f * base_color),
                                          0.0f, roughness, false);
}
inline Material metal(float roughness) {
  return make_metallic_roughness_material("metal", glm::vec3(0.95f, 0.64f, 0.54f), 1.0f, roughness, false);
}

}  // namespace shclip::host::monte_carlo_testing
