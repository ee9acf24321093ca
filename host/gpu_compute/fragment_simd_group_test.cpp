// Regression test: a sliver beside ordinary polygons in one SIMD group of fragments.
//
// llvmpipe shades fragments in SIMD groups; the GL fragment backend puts query i at pixel
// (i % 64, i / 64), so queries 0..3 share a group. Query 0 is the sliver a pixel at the top of
// room_spheres' back wall sees of the ceiling light (320x180, pixel (150, 2), light 0 in the
// shading frame): at order 8 it takes the thin-polygon rule (small-polygon level 2), hundreds of
// pieces of 36 nodes each. Mesa's CPU drivers end every loop of a shader invocation once all its
// loops together have run 65535 iterations (gallivm's LP_MAX_TGSI_LOOP_ITERATIONS, one counter
// per SIMD group), so the sliver used up the group's iterations and every later loop of the group
// ran once: queries 0..3 came out wrong (their solid angles too), queries 4..7, the same polygons
// in the next group without a sliver, right. The backends now give CPU drivers a loop budget
// (gpu::driver_defines, SHCLIP_SMALL_POLYGON_LOOP_BUDGET): there the sliver takes the boundary
// formulas, with their float error, and its group-mates are exact again.
// Error of a query as in the parity test: max |basis - reference| / |solid angle|, reference in
// double on the float-rounded vertices.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "gpu_compute.h"
#include "shclip/horizon_clipping.h"
#include "shclip/polygon_integrator.h"
#include "shclip/small_polygon_cubature.h"
#include "shclip/solid_angle.h"
#include "shclip/spherical_polygon.h"

namespace {

using shclip::Vector3;
using Polygon = std::vector<std::array<double, 3>>;

constexpr int kOrder = 8;

std::vector<Polygon> queries() {
  const Polygon sliver = {{-0.734471321, -1.05877399, 2.4000001},
                          {0.0058465004, 1.84844637, 2.4000001},
                          {0.0058465004, 1.84844637, 3.4000001},
                          {-0.734471321, -1.05877399, 3.4000001}};
  const Polygon wall_quad = {{0.706593573, 1.82173407, 2.4000001},
                             {3.66701794, 1.33605206, 2.4000001},
                             {3.66701794, 1.33605206, 3.4000001},
                             {0.706593573, 1.82173407, 3.4000001}};
  const Polygon small_quad = {{0.3, 0.2, 1.0}, {0.5, 0.2, 1.0}, {0.5, 0.4, 1.0}, {0.3, 0.4, 1.0}};
  const Polygon small_triangle = {{-0.3, 0.2, 1.0}, {-0.1, 0.2, 1.0}, {-0.2, 0.45, 1.0}};
  const Polygon large_quad = {{-1, -1, 0.5}, {1, -1, 0.5}, {1, 1, 0.5}, {-1, 1, 0.5}};
  const Polygon other_quad = {{0.2, -0.5, 1.0}, {0.6, -0.5, 1.0}, {0.6, -0.1, 1.0}, {0.2, -0.1, 1.0}};
  std::vector<Polygon> all = {sliver, wall_quad, small_quad, small_triangle,
                              large_quad, other_quad, sliver, small_quad};
  for (Polygon& polygon : all)
    for (auto& vertex : polygon)
      for (double& coordinate : vertex) coordinate = static_cast<float>(coordinate);
  return all;
}

shclip::SphericalPolygon<double> clipped(const Polygon& polygon) {
  std::vector<Vector3<double>> vertices;
  for (const auto& v : polygon) vertices.emplace_back(v[0], v[1], v[2]);
  return shclip::clip_polygon_to_hemisphere(shclip::make_spherical_polygon<double>(vertices), Vector3<double>(0, 0, 1));
}

TEST(FragmentSimdGroup, ASliverLeavesTheOtherFragmentsOfItsGroupExact) {
  const std::vector<Polygon> polygons = queries();
  // The premise: the sliver takes the thin-polygon rule in float, the others do not.
  std::vector<Vector3<float>> sliver_vertices;
  for (const auto& v : polygons[0]) sliver_vertices.emplace_back(float(v[0]), float(v[1]), float(v[2]));
  const auto sliver = shclip::clip_polygon_to_hemisphere(shclip::make_spherical_polygon<float>(sliver_vertices),
                                                         Vector3<float>(0, 0, 1));
  ASSERT_EQ(shclip::small_polygon_subdivision_level(sliver, kOrder), shclip::kThinPolygonLevel);

  std::string start_error;
  auto backend = shclip::gpu::make_gl_fragment_backend(shclip::IntegrationMethod::legendre, start_error);
  if (!backend) {
    if (std::getenv("SHCLIP_REQUIRE_GPU_BACKENDS")) FAIL() << "gl fragment backend cannot start: " << start_error;
    GTEST_SKIP() << "gl fragment backend cannot start: " << start_error;
  }
  shclip::gpu::QueryBatch batch("gl");
  const std::array<double, 3> normal{0, 0, 1};
  for (const Polygon& polygon : polygons) {
    shclip::gpu::QueryInput query;
    query.polygon = polygon;
    query.order = kOrder;
    query.normal = normal;
    std::string error;
    ASSERT_GE(batch.add(query, error), 0) << error;
  }
  backend->run(batch);
  // The sliver's error by the C++ float boundary formulas (no small-polygon rule): what a CPU
  // driver's budget falls back to.
  double float_boundary_error = 0;
  {
    const shclip::SphericalPolygon<double> region = clipped(polygons[0]);
    std::vector<double> reference(kOrder * kOrder);
    shclip::project_polygon_onto_spherical_harmonics<double>(region, kOrder, reference.data());
    std::vector<float> boundary(kOrder * kOrder);
    shclip::project_polygon_by_boundary_formulas<float>(sliver, kOrder, boundary.data(),
                                                        shclip::IntegrationMethod::legendre);
    for (int k = 0; k < kOrder * kOrder; ++k)
      float_boundary_error = std::max(float_boundary_error, std::fabs(boundary[k] - reference[k]));
    float_boundary_error /= std::fabs(shclip::polygon_solid_angle(region));
  }
  std::printf("%s; the sliver's C++ float boundary-formula error %.2e\n", backend->device_description().c_str(),
              float_boundary_error);
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    const shclip::SphericalPolygon<double> region = clipped(polygons[i]);
    std::vector<double> reference(kOrder * kOrder);
    shclip::project_polygon_onto_spherical_harmonics<double>(region, kOrder, reference.data());
    const double solid_angle = region.empty() ? 0.0 : shclip::polygon_solid_angle(region);
    const std::span<const float> basis = batch.basis(i);
    double worst = 0;
    for (int k = 0; k < kOrder * kOrder; ++k) worst = std::max(worst, std::fabs(basis[k] - reference[k]));
    // Every query within the thin-polygon rule's 1e-5, the slivers (queries 0 and 6) included: on a
    // CPU driver they take the boundary formulas, whose float error on this sliver (printed above)
    // is below it.
    EXPECT_LE(worst / std::fabs(solid_angle), 1e-5) << "query " << i;
    EXPECT_NEAR(batch.solid_angle(i), solid_angle, 1e-6 * std::fabs(solid_angle)) << "query " << i;
  }
}

}  // namespace
