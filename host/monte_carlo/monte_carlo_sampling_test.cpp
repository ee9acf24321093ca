// Tests of the `mc` method's samplers and densities (shaders/monte_carlo_lighting.glsl compiled as
// C++): the counter-based random numbers; uniform solid-angle sampling of spherical triangles
// (samples inside, histogram over sub-triangles = their solid angles); the polygon light sampler
// (inside the clipped light, its weights integrate the solid angle and Lambert's projected solid
// angle, concave lights included); the BRDF mixture density (integrates to 1 over the sphere, and
// the sampler's histogram matches it). Each histogram check is also shown to reject a sampler that
// is slightly wrong, so that the checks can fail.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "monte_carlo_test_support.h"
#include "reference_test_support.h"

namespace shclip::host {
namespace {

using glm::dvec3;
using monte_carlo_glsl::Float3;
using namespace monte_carlo_testing;

constexpr double kPi = std::numbers::pi;

// Pearson's chi-square over bins with expected counts (bins with expected < 5 merged into one).
double chi_square(const std::vector<double>& observed, const std::vector<double>& expected, int* degrees_of_freedom) {
  double statistic = 0, small_observed = 0, small_expected = 0;
  int bins = 0;
  for (std::size_t i = 0; i < observed.size(); ++i) {
    if (expected[i] < 5) {
      small_observed += observed[i];
      small_expected += expected[i];
      continue;
    }
    statistic += (observed[i] - expected[i]) * (observed[i] - expected[i]) / expected[i];
    ++bins;
  }
  if (small_expected > 0) {
    statistic += (small_observed - small_expected) * (small_observed - small_expected) / std::max(small_expected, 1.0);
    ++bins;
  }
  *degrees_of_freedom = bins - 1;
  return statistic;
}

// The chi-square statistic is within 5 standard deviations of its mean (k + 5 sqrt(2k)).
bool chi_square_is_consistent(double statistic, int degrees_of_freedom) {
  return statistic < degrees_of_freedom + 5.0 * std::sqrt(2.0 * degrees_of_freedom);
}

TEST(MonteCarloRandomNumbers, AreInTheUnitIntervalUniformAndReproducible) {
  const int count = 200000;
  std::vector<double> histogram(64, 0.0);
  double sum = 0;
  for (int k = 0; k < count; ++k) {
    const std::array<std::uint32_t, 3> seed{static_cast<std::uint32_t>(k % 640),
                                            static_cast<std::uint32_t>(k / 640), 7u};
    const float u = monte_carlo_glsl::random_number(seed, k % 3, k % 5);
    ASSERT_GE(u, 0.0f);
    ASSERT_LT(u, 1.0f);
    sum += u;
    histogram[static_cast<int>(u * 64)] += 1;
  }
  EXPECT_NEAR(sum / count, 0.5, 5.0 * std::sqrt(1.0 / 12.0 / count));
  int dof = 0;
  const double statistic = chi_square(histogram, std::vector<double>(64, count / 64.0), &dof);
  EXPECT_TRUE(chi_square_is_consistent(statistic, dof)) << statistic;
  EXPECT_EQ(monte_carlo_glsl::random_number({3u, 4u, 5u}, 6, 2), monte_carlo_glsl::random_number({3u, 4u, 5u}, 6, 2));
}

TEST(MonteCarloRandomNumbers, DifferForEveryPixelFrameSampleAndDimension) {
  // Neighbouring counters give different numbers (no collisions among 4096 of them), and the
  // numbers of adjacent dimensions and adjacent pixels are uncorrelated.
  std::set<float> seen;
  for (std::uint32_t x = 0; x < 4; ++x)
    for (std::uint32_t y = 0; y < 4; ++y)
      for (std::uint32_t frame = 0; frame < 4; ++frame)
        for (int sample = 0; sample < 8; ++sample)
          for (int dimension = 0; dimension < 8; ++dimension)
            seen.insert(monte_carlo_glsl::random_number({x, y, frame}, sample, dimension));
  EXPECT_GE(seen.size(), 4090u);  // 24-bit numbers: a handful of coincidences is expected at most
  const int count = 100000;
  double dimension_product = 0, pixel_product = 0;
  for (int k = 0; k < count; ++k) {
    const std::uint32_t x = static_cast<std::uint32_t>(k % 1000), y = static_cast<std::uint32_t>(k / 1000);
    const double a = monte_carlo_glsl::random_number({x, y, 0u}, 0, 0) - 0.5;
    const double b = monte_carlo_glsl::random_number({x, y, 0u}, 0, 1) - 0.5;
    const double c = monte_carlo_glsl::random_number({x + 1, y, 0u}, 0, 0) - 0.5;
    dimension_product += a * b;
    pixel_product += a * c;
  }
  // Correlation coefficient = 12 E[ab]; its standard deviation is 1 / sqrt(count).
  EXPECT_LT(std::fabs(12.0 * dimension_product / count), 5.0 / std::sqrt(count));
  EXPECT_LT(std::fabs(12.0 * pixel_product / count), 5.0 / std::sqrt(count));
}

TEST(MonteCarloSphericalTriangle, SolidAngleMatchesClosedForms) {
  // The octant: pi / 2.
  EXPECT_NEAR(monte_carlo_glsl::spherical_triangle_solid_angle({1, 0, 0}, {0, 1, 0}, {0, 0, 1}), kPi / 2, 1e-6);
  EXPECT_NEAR(monte_carlo_glsl::spherical_triangle_solid_angle({1, 0, 0}, {0, 0, 1}, {0, 1, 0}), kPi / 2, 1e-6);
  // A tiny triangle at distance 1: its area (relative precision, no cancellation).
  const double h = 1e-3;
  const dvec3 a(0, 0, 1), b(h, 0, 1), c(0, h, 1);
  const float tiny = monte_carlo_glsl::spherical_triangle_solid_angle(
      to_float3(glm::normalize(a)), to_float3(glm::normalize(b)), to_float3(glm::normalize(c)));
  EXPECT_NEAR(tiny / triangle_solid_angle(a, b, c), 1.0, 1e-5);
  // A triangle larger than pi (around the pole, vertices just above the equator).
  const dvec3 p = glm::normalize(dvec3(1, 0, 0.1)), q = glm::normalize(dvec3(-0.5, 0.866, 0.1)),
              r = glm::normalize(dvec3(-0.5, -0.866, 0.1));
  EXPECT_NEAR(monte_carlo_glsl::spherical_triangle_solid_angle(to_float3(p), to_float3(q), to_float3(r)),
              triangle_solid_angle(p, q, r), 1e-5);
  EXPECT_GT(triangle_solid_angle(p, q, r), kPi);
}

// The triangle split recursively at its (normalised) edge midpoints: 4^levels sub-triangles that
// tile it exactly (great-circle arcs between the midpoints).
void subdivide(const dvec3& a, const dvec3& b, const dvec3& c, int levels, std::vector<std::array<dvec3, 3>>* out) {
  if (levels == 0) {
    out->push_back({a, b, c});
    return;
  }
  const dvec3 ab = glm::normalize(a + b), bc = glm::normalize(b + c), ca = glm::normalize(c + a);
  subdivide(a, ab, ca, levels - 1, out);
  subdivide(ab, b, bc, levels - 1, out);
  subdivide(ca, bc, c, levels - 1, out);
  subdivide(ab, bc, ca, levels - 1, out);
}

// Samples the triangle with (u1, warp(u2)) and returns the chi-square consistency of the histogram
// over 64 sub-triangles against their solid angles; every sample must lie in the triangle.
template <class Warp>
bool triangle_histogram_is_uniform(const dvec3& a_in, const dvec3& b_in, const dvec3& c_in, Warp warp) {
  const dvec3 a = glm::normalize(a_in), b = glm::normalize(b_in), c = glm::normalize(c_in);
  std::vector<std::array<dvec3, 3>> cells;
  subdivide(a, b, c, 3, &cells);
  const double total = triangle_solid_angle(a, b, c);
  const float solid_angle = monte_carlo_glsl::spherical_triangle_solid_angle(to_float3(a), to_float3(b), to_float3(c));
  EXPECT_NEAR(solid_angle / total, 1.0, 1e-5);
  const int count = 200000;
  std::vector<double> observed(cells.size(), 0.0), expected(cells.size(), 0.0);
  for (std::size_t i = 0; i < cells.size(); ++i)
    expected[i] = count * triangle_solid_angle(cells[i][0], cells[i][1], cells[i][2]) / total;
  std::mt19937 generator(12345);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  int outside = 0;
  for (int k = 0; k < count; ++k) {
    const float u1 = uniform(generator), u2 = uniform(generator);
    const dvec3 l = to_dvec3(monte_carlo_glsl::sample_spherical_triangle(to_float3(a), to_float3(b), to_float3(c),
                                                                          solid_angle, u1, warp(u2)));
    if (!(std::fabs(glm::length(l) - 1.0) < 1e-5) || !direction_in_triangle(a, b, c, l)) {
      ++outside;
      continue;
    }
    // The sub-triangle (with a tolerance; on a shared edge the first one found takes it).
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (direction_in_triangle(cells[i][0], cells[i][1], cells[i][2], l, 1e-7)) {
        observed[i] += 1;
        break;
      }
    }
  }
  EXPECT_EQ(outside, 0);
  int dof = 0;
  const double statistic = chi_square(observed, expected, &dof);
  return chi_square_is_consistent(statistic, dof);
}

TEST(MonteCarloSphericalTriangle, SamplesLieInTheTriangleUniformlyInSolidAngle) {
  const auto identity = [](float u) { return u; };
  // The octant, both orientations; a small far triangle; a thin one; one larger than pi.
  EXPECT_TRUE(triangle_histogram_is_uniform({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, identity));
  EXPECT_TRUE(triangle_histogram_is_uniform({1, 0, 0}, {0, 0, 1}, {0, 1, 0}, identity));
  EXPECT_TRUE(triangle_histogram_is_uniform({0.1, 0.0, 2.0}, {0.3, 0.05, 2.0}, {0.15, 0.2, 2.0}, identity));
  EXPECT_TRUE(triangle_histogram_is_uniform({-1.0, -0.02, 0.3}, {1.0, 0.0, 0.3}, {0.2, 0.05, 1.0}, identity));
  EXPECT_TRUE(triangle_histogram_is_uniform({1, 0, 0.1}, {-0.5, 0.866, 0.1}, {-0.5, -0.866, 0.1}, identity));
}

TEST(MonteCarloSphericalTriangle, HistogramCheckRejectsASlightlyNonUniformSampler) {
  // u2 -> u2^1.1 moves samples by a few percent towards vertex b: the check must see it.
  EXPECT_FALSE(triangle_histogram_is_uniform({1, 0, 0}, {0, 1, 0}, {0, 0, 1},
                                             [](float u) { return std::pow(u, 1.1f); }));
}

// The light sampler's weight s_t Omega_total per sample, averaged: estimates of the light's solid
// angle (h = 1) and of Lambert's projected solid angle (h = cos), against closed forms.
struct LightSamplerMoments {
  double solid_angle = 0, solid_angle_error = 0, projected = 0, projected_error = 0;
  int invalid = 0, outside = 0;
};
LightSamplerMoments light_sampler_moments(const std::vector<dvec3>& local_vertices, bool two_sided, int count) {
  std::vector<Float3> vertices;
  for (const dvec3& v : local_vertices) vertices.push_back(to_float3(v));
  std::vector<dvec3> visible = testing::clip_planar_polygon(local_vertices, dvec3(0.0), dvec3(0, 0, 1));
  for (dvec3& v : visible) v = glm::normalize(v);
  std::mt19937 generator(777);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  double s1 = 0, s1_squared = 0, s2 = 0, s2_squared = 0;
  LightSamplerMoments m;
  for (int k = 0; k < count; ++k) {
    const float u0 = uniform(generator), u1 = uniform(generator), u2 = uniform(generator);
    const monte_carlo_glsl::LightSample s = monte_carlo_glsl::sample_light(vertices, two_sided, u0, u1, u2);
    if (!s.valid) {
      ++m.invalid;
      continue;
    }
    // Independently of the GLSL's fan: the direction is above the horizon and in one of the fan
    // triangles of the light clipped in its plane (double, with a tolerance).
    const dvec3 l = to_dvec3(s.direction);
    bool in_fan = false;
    for (std::size_t t = 1; t + 1 < visible.size(); ++t)
      in_fan = in_fan || direction_in_triangle(visible[0], visible[t], visible[t + 1], l, 1e-6);
    if (l.z < -1e-6 || !in_fan) ++m.outside;
    const double w = s.winding_sign * s.total_solid_angle;
    s1 += w;
    s1_squared += w * w;
    s2 += w * l.z;
    s2_squared += w * l.z * w * l.z;
  }
  const double n = count;
  m.solid_angle = s1 / n;
  m.solid_angle_error = std::sqrt(std::max(s1_squared / n - m.solid_angle * m.solid_angle, 0.0) / n);
  m.projected = s2 / n;
  m.projected_error = std::sqrt(std::max(s2_squared / n - m.projected * m.projected, 0.0) / n);
  return m;
}

// The solid angle of a planar polygon seen from the origin (signed fan of exact triangles; any
// winding gives the absolute value).
double polygon_solid_angle(const std::vector<dvec3>& polygon) {
  // The side of the plane (Newell), and each fan triangle signed by its winding relative to it.
  double side = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i)
    side += glm::dot(glm::cross(polygon[i], polygon[(i + 1) % polygon.size()]), polygon[0]);
  double sum = 0;
  for (std::size_t t = 1; t + 1 < polygon.size(); ++t) {
    const double det = glm::dot(polygon[0], glm::cross(polygon[t], polygon[t + 1]));
    sum += (det * side > 0 ? 1.0 : -1.0) * triangle_solid_angle(polygon[0], polygon[t], polygon[t + 1]);
  }
  return sum;
}

void expect_light_sampler_integrates(const std::vector<dvec3>& local_vertices, bool two_sided) {
  const std::vector<dvec3> visible = testing::clip_planar_polygon(local_vertices, dvec3(0.0), dvec3(0, 0, 1));
  const double solid_angle = polygon_solid_angle(visible);
  // Lambert's formula wants the vertices counter-clockwise seen from the point.
  double projected = testing::projected_solid_angle(visible, dvec3(0.0), dvec3(0, 0, 1));
  projected = std::fabs(projected);
  const LightSamplerMoments m = light_sampler_moments(local_vertices, two_sided, 200000);
  EXPECT_EQ(m.invalid, 0);
  EXPECT_EQ(m.outside, 0);
  EXPECT_NEAR(m.solid_angle, solid_angle, 4.0 * m.solid_angle_error + 1e-5 * solid_angle);
  EXPECT_NEAR(m.projected, projected, 4.0 * m.projected_error + 1e-5 * projected);
}

// The light's vertices relative to a shading point at the origin with normal +z (the shading
// frame is the world frame there).
std::vector<dvec3> relative_vertices(const PolygonLight& light) { return light.vertices; }

TEST(MonteCarloLightSampler, ConvexLightIsSampledUniformlyInSolidAngle) {
  // The ceiling quad (two fan triangles): every sample has weight Omega_total (c(l) = 1, s = +1),
  // so the solid angle comes out exactly; the cosine moment is Lambert's formula.
  const std::vector<dvec3> quad = relative_vertices(ceiling_quad(0.8, 0.3));
  const LightSamplerMoments m = light_sampler_moments(quad, false, 1000);
  EXPECT_NEAR(m.solid_angle, polygon_solid_angle(quad), 1e-5);
  EXPECT_LT(m.solid_angle_error, 1e-6);
  expect_light_sampler_integrates(quad, false);
}

TEST(MonteCarloLightSampler, LightAcrossTheHorizonIsClippedToIt) {
  expect_light_sampler_integrates(relative_vertices(wall_light_across_the_horizon()), false);
}

TEST(MonteCarloLightSampler, ConcaveLightWithSignedFanTriangles) {
  const std::vector<dvec3> l_shape = relative_vertices(concave_ceiling_light(0.6));
  // The fixture's fan really has a triangle of the opposite winding.
  const double det0 = glm::dot(l_shape[0], glm::cross(l_shape[1], l_shape[2]));
  const double det1 = glm::dot(l_shape[0], glm::cross(l_shape[2], l_shape[3]));
  ASSERT_LT(det0 * det1, 0.0);
  expect_light_sampler_integrates(l_shape, false);
}

TEST(MonteCarloLightSampler, SidednessOfOneAndTwoSidedLights) {
  // Seen from behind: a one-sided light has nothing to sample; a two-sided one is sampled as its
  // front.
  const std::vector<dvec3> back = relative_vertices(ceiling_quad_facing_up(0.8, false));
  const monte_carlo_glsl::LightSample one_sided =
      monte_carlo_glsl::sample_light({to_float3(back[0]), to_float3(back[1]), to_float3(back[2]), to_float3(back[3])},
                                     false, 0.5f, 0.5f, 0.5f);
  EXPECT_FALSE(one_sided.valid);
  EXPECT_EQ(one_sided.total_solid_angle, 0.0f);
  expect_light_sampler_integrates(back, true);
  // A light entirely below the horizon, and a point in the light's plane.
  const monte_carlo_glsl::LightSample below =
      monte_carlo_glsl::sample_light({{-1, 0, -0.5f}, {1, 0, -0.5f}, {0, 1, -0.5f}}, true, 0.5f, 0.5f, 0.5f);
  EXPECT_FALSE(below.valid);
  const monte_carlo_glsl::LightSample in_plane =
      monte_carlo_glsl::sample_light({{1, -1, 0}, {1, 1, 0}, {2, 0, 0}}, true, 0.5f, 0.5f, 0.5f);
  EXPECT_FALSE(in_plane.valid);
}

TEST(MonteCarloLightSampler, RayPolygonTestAgreesWithARayPlaneIntersection) {
  // Directions on a grid over the upper hemisphere: hit by the GLSL's coverage test iff the ray
  // meets the light's plane inside the (convex or concave) polygon, tested in double in the plane.
  for (const PolygonLight& light : {ceiling_quad(0.8, 0.3), concave_ceiling_light(0.6)}) {
    std::vector<Float3> vertices;
    for (const dvec3& v : light.vertices) vertices.push_back(to_float3(v));
    int disagreements = 0, hits = 0;
    for (int i = 0; i < 200; ++i) {
      for (int j = 0; j < 200; ++j) {
        const dvec3 l = glm::normalize(dvec3(-1.5 + 3.0 * (i + 0.5) / 200, -1.5 + 3.0 * (j + 0.5) / 200, 1.0));
        const double t = light.vertices[0].z / l.z;
        const dvec3 p = l * t;
        // Crossing-number point-in-polygon test in the plane z = height.
        bool inside = false;
        const std::size_t n = light.vertices.size();
        for (std::size_t k = 0; k < n; ++k) {
          const dvec3& a = light.vertices[k];
          const dvec3& b = light.vertices[(k + 1) % n];
          if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) inside = !inside;
        }
        const monte_carlo_glsl::LightCoverage c = monte_carlo_glsl::light_coverage(vertices, false, to_float3(l));
        const bool hit = c.signed_coverage > 0.5f;
        hits += hit;
        if (hit != inside) ++disagreements;
        if (hit) EXPECT_EQ(c.signed_coverage, 1.0f);
        else EXPECT_EQ(c.signed_coverage, 0.0f);
      }
    }
    EXPECT_GT(hits, 1000);
    EXPECT_EQ(disagreements, 0) << light.name;
  }
}

// The integral over the sphere of the BRDF mixture density, by the midpoint rule in (z, phi)
// (d omega = dz dphi), refined near the specular peak by many cells.
double integrate_brdf_pdf_over_sphere(const monte_carlo_glsl::Material& material, const dvec3& view,
                                      float specular_probability, int cells) {
  double sum = 0;
  const Float3 v = to_float3(view);
  for (int i = 0; i < cells; ++i) {
    const double z = -1.0 + 2.0 * (i + 0.5) / cells;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    for (int j = 0; j < cells; ++j) {
      const double phi = 2.0 * kPi * (j + 0.5) / cells;
      const Float3 l = to_float3(dvec3(r * std::cos(phi), r * std::sin(phi), z));
      sum += monte_carlo_glsl::brdf_pdf(material, v, l, specular_probability);
    }
  }
  return sum * (2.0 / cells) * (2.0 * kPi / cells);
}

monte_carlo_glsl::Material test_material(float alpha, float f0, float diffuse) {
  monte_carlo_glsl::Material m;
  m.alpha = alpha;
  m.f0 = {f0, f0, f0};
  m.diffuse_albedo = {diffuse, 0.9f * diffuse, 0.8f * diffuse};
  return m;
}

TEST(MonteCarloBrdfSampling, MixtureDensityIntegratesToOne) {
  for (const float alpha : {1.0f, 0.5f, 0.2f}) {
    for (const double cos_view : {1.0, 0.6, 0.15}) {
      const dvec3 view(std::sqrt(1.0 - cos_view * cos_view), 0.0, cos_view);
      const monte_carlo_glsl::Material m = test_material(alpha, 0.04f, 0.5f);
      for (const float p : {0.0f, 0.3f, 1.0f}) {
        EXPECT_NEAR(integrate_brdf_pdf_over_sphere(m, view, p, 1600), 1.0, 2e-3)
            << "alpha " << alpha << " cos_view " << cos_view << " p_spec " << p;
      }
    }
  }
}

TEST(MonteCarloBrdfSampling, SpecularLobeProbabilityFollowsTheAlbedos) {
  EXPECT_EQ(monte_carlo_glsl::specular_lobe_probability(test_material(0.5f, 0.04f, 0.0f), {0, 0, 1}), 1.0f);
  EXPECT_EQ(monte_carlo_glsl::specular_lobe_probability(test_material(0.0f, 0.04f, 0.5f), {0, 0, 1}), 0.0f);
  // Normal incidence: F = F0 = 0.04 against the diffuse mean 0.45.
  EXPECT_NEAR(monte_carlo_glsl::specular_lobe_probability(test_material(0.5f, 0.04f, 0.5f), {0, 0, 1}),
              0.04 / (0.04 + 0.45), 1e-6);
  EXPECT_EQ(monte_carlo_glsl::specular_lobe_probability(test_material(0.5f, 0.0f, 0.0f), {0, 0, 1}), 0.5f);
}

// The sampler's histogram over 24 x 24 (z, phi) cells of the sphere against the cells'
// probabilities from its density (midpoint rule on 24 x 24 sub-cells per cell). `scale` multiplies
// the density, to show that the check rejects a density off by a few percent.
bool brdf_histogram_matches_pdf(const monte_carlo_glsl::Material& material, const dvec3& view, double scale) {
  const float p = monte_carlo_glsl::specular_lobe_probability(material, to_float3(view));
  const int cells = 24, sub = 24, count = 400000;
  std::vector<double> observed(cells * cells, 0.0), expected(cells * cells, 0.0);
  const Float3 v = to_float3(view);
  for (int i = 0; i < cells * sub; ++i) {
    const double z = -1.0 + 2.0 * (i + 0.5) / (cells * sub);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    for (int j = 0; j < cells * sub; ++j) {
      const double phi = 2.0 * kPi * (j + 0.5) / (cells * sub);
      const Float3 l = to_float3(dvec3(r * std::cos(phi), r * std::sin(phi), z));
      const double cell_solid_angle = (2.0 / (cells * sub)) * (2.0 * kPi / (cells * sub));
      const double density = monte_carlo_glsl::brdf_pdf(material, v, l, p);
      expected[(i / sub) * cells + j / sub] += scale * count * density * cell_solid_angle;
    }
  }
  std::mt19937 generator(4242);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  for (int k = 0; k < count; ++k) {
    const float u0 = uniform(generator), u1 = uniform(generator), u2 = uniform(generator);
    const dvec3 l = glm::normalize(to_dvec3(monte_carlo_glsl::sample_brdf(material, v, p, u0, u1, u2)));
    const int i = std::clamp(static_cast<int>((l.z + 1.0) / 2.0 * cells), 0, cells - 1);
    double phi = std::atan2(l.y, l.x);
    if (phi < 0) phi += 2.0 * kPi;
    const int j = std::clamp(static_cast<int>(phi / (2.0 * kPi) * cells), 0, cells - 1);
    observed[i * cells + j] += 1;
  }
  int dof = 0;
  const double statistic = chi_square(observed, expected, &dof);
  return chi_square_is_consistent(statistic, dof);
}

TEST(MonteCarloBrdfSampling, SampledDirectionsFollowTheMixtureDensity) {
  EXPECT_TRUE(brdf_histogram_matches_pdf(test_material(1.0f, 0.04f, 0.8f), dvec3(0.0, 0.0, 1.0), 1.0));
  EXPECT_TRUE(brdf_histogram_matches_pdf(test_material(0.5f, 0.9f, 0.1f), glm::normalize(dvec3(0.6, 0.0, 0.8)), 1.0));
  EXPECT_TRUE(brdf_histogram_matches_pdf(test_material(0.3f, 0.5f, 0.0f), glm::normalize(dvec3(0.9, 0.0, 0.3)), 1.0));
  EXPECT_TRUE(brdf_histogram_matches_pdf(test_material(0.5f, 0.04f, 0.5f), glm::normalize(dvec3(0.2, 0.3, 0.9)), 1.0));
}

TEST(MonteCarloBrdfSampling, HistogramCheckRejectsADensityOffByThreePercent) {
  EXPECT_FALSE(brdf_histogram_matches_pdf(test_material(0.5f, 0.9f, 0.1f), glm::normalize(dvec3(0.6, 0.0, 0.8)), 1.03));
}

}  // namespace
}  // namespace shclip::host
