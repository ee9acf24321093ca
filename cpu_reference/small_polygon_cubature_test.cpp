// The switch between the boundary formulas and the small- and thin-polygon rules, in float: the
// route it picks must leave the GPU drivers room for their own rounding. (The rules' accuracy on
// hard cases is tests/stability's; the accuracy study checks the targets on its own set.)
#include "shclip/small_polygon_cubature.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "shclip/horizon_clipping.h"
#include "shclip/polygon_integrator.h"
#include "shclip/solid_angle.h"
#include "shclip/spherical_harmonics.h"
#include "testing/random_polygons.h"

namespace shclip {
namespace {

TEST(SmallPolygonCubature, ThinPolygonErrorFactorGrowsWithTheOrderInFloatOnly) {
  for (int order = 1; order <= 40; ++order) {
    EXPECT_EQ(thin_polygon_error_factor<double>(order), 8.0) << order;
    EXPECT_EQ(thin_polygon_error_factor<float>(order), std::max(10.0f, 1.5f * order)) << order;
  }
}

// The width the thin-polygon rule predicts the boundary formulas' error from: 4 |Omega| / perimeter.
double polygon_width(const SphericalPolygon<double>& polygon) {
  double perimeter = 0;
  for (int i = 0; i < polygon.size; ++i) perimeter += length(normalize(polygon.next(i)) - normalize(polygon[i]));
  return 4 * std::fabs(polygon_solid_angle(polygon)) / perimeter;
}

// Random float-exact polygons as the GPU parity set draws them (3 to 8 vertices, ~1e-6 sr to above
// 2 pi, a third clipped by a plane near their centre), orders 1..24 in turn. Per order: the worst
// error of the route the switch picks (max |basis - reference| / |Omega|, reference in double); the
// worst error * w / eps of the boundary formulas alone over the polygons the thin-polygon rule's
// switch decides on (those the small-polygon rule's levels 0 and 1 do not take), the quantity
// thin_polygon_error_factor predicts; and the same over the polygons the switch leaves to them.
struct FloatRouteStudy {
  static constexpr int kPolygons = 24000, kMaxOrder = 24;
  std::vector<double> worst = std::vector<double>(kMaxOrder + 1, 0.0);
  std::vector<double> worst_boundary_ratio = std::vector<double>(kMaxOrder + 1, 0.0);
  std::vector<double> worst_boundary_formulas_ratio = std::vector<double>(kMaxOrder + 1, 0.0);  // levels -1 and 2
  std::vector<int> worst_level = std::vector<int>(kMaxOrder + 1, 0);
  std::vector<double> worst_centre_z = std::vector<double>(kMaxOrder + 1, 0.0);  // its vertex mean's z
  std::vector<double> worst_solid_angle = std::vector<double>(kMaxOrder + 1, 0.0);  // its |Omega|
  std::vector<int> thin_rule = std::vector<int>(kMaxOrder + 1, 0), boundary = std::vector<int>(kMaxOrder + 1, 0);
};

FloatRouteStudy run_float_route_study() {
  FloatRouteStudy study;
  testing::SplitMix64 random(20261222);
  for (int i = 0; i < FloatRouteStudy::kPolygons; ++i) {
    const testing::TestPolygon test_polygon = testing::random_test_polygon(random, true);
    const int order = 1 + i % FloatRouteStudy::kMaxOrder;
    std::vector<Vector3<double>> vertices_double;
    std::vector<Vector3<float>> vertices_float;
    for (const Vector3<double>& v : test_polygon.vertices) {
      vertices_double.push_back(v);
      vertices_float.emplace_back(float(v.x), float(v.y), float(v.z));
    }
    SphericalPolygon<double> polygon_double = make_spherical_polygon<double>(vertices_double);
    SphericalPolygon<float> polygon_float = make_spherical_polygon<float>(vertices_float);
    if (i % 3 == 1 && test_polygon.kind != "crown") {
      const Vector3<float> normal(normalize(test_polygon.fan_apex + 0.8 * testing::random_unit_vector(random)));
      polygon_double = clip_polygon_to_hemisphere(polygon_double, Vector3<double>(normal));
      polygon_float = clip_polygon_to_hemisphere(polygon_float, normal);
    }
    if (polygon_double.empty() || polygon_float.empty()) continue;
    const int count = order * order;
    std::vector<double> reference(count);
    std::vector<float> value(count);
    project_polygon_onto_spherical_harmonics<double>(polygon_double, order, reference.data());
    project_polygon_onto_spherical_harmonics<float>(polygon_float, order, value.data());
    double error = 0;
    for (int k = 0; k < count; ++k) error = std::max(error, std::fabs(value[k] - reference[k]));
    const double solid_angle = std::fabs(polygon_solid_angle(polygon_double));
    error /= solid_angle;
    const double width = polygon_width(polygon_double);
    const int level = small_polygon_subdivision_level(polygon_float, order);
    if (level < 0 || level == kThinPolygonLevel) {
      std::vector<float> boundary_formulas(count);
      project_polygon_by_boundary_formulas<float>(polygon_float, order, boundary_formulas.data(), IntegrationMethod::legendre);
      double boundary_formulas_error = 0;
      for (int k = 0; k < count; ++k)
        boundary_formulas_error = std::max(boundary_formulas_error, std::fabs(boundary_formulas[k] - reference[k]));
      study.worst_boundary_formulas_ratio[order] =
          std::max(study.worst_boundary_formulas_ratio[order],
                   boundary_formulas_error / solid_angle * width / std::numeric_limits<float>::epsilon());
    }
    if (error > study.worst[order]) {
      study.worst[order] = error;
      study.worst_level[order] = level;
      study.worst_solid_angle[order] = solid_angle;
      Vector3<double> centre(0, 0, 0);
      for (const Vector3<double>& v : test_polygon.vertices) centre = centre + v;
      study.worst_centre_z[order] = normalize(centre).z;
    }
    study.thin_rule[order] += level == kThinPolygonLevel;
    if (level < 0) {
      ++study.boundary[order];
      study.worst_boundary_ratio[order] =
          std::max(study.worst_boundary_ratio[order], error * width / std::numeric_limits<float>::epsilon());
    }
  }
  std::printf("order  worst error  (its route, centre z, sr)  boundary formulas, levels -1 and 2: worst error * w / eps  factor  "
              "boundary polygons  their worst error * w / eps  thin-rule polygons\n");
  for (int order = 1; order <= FloatRouteStudy::kMaxOrder; ++order)
    std::printf("%5d  %11.3g  %11d %9.4f %9.2e  %56.2f  %6.1f  %17d  %27.2f  %18d\n", order, study.worst[order],
                study.worst_level[order], study.worst_centre_z[order], study.worst_solid_angle[order],
                study.worst_boundary_formulas_ratio[order],
                thin_polygon_error_factor<float>(order), study.boundary[order], study.worst_boundary_ratio[order],
                study.thin_rule[order]);
  std::printf("(route: small_polygon_subdivision_level, -1 the boundary formulas)\n");
  return study;
}

const FloatRouteStudy& float_route_study() {
  static const FloatRouteStudy study = run_float_route_study();
  return study;
}

// The GPU drivers round the same expressions their own way, up to 1.5x the C++ float error (GPU
// parity query 7246, before the factor grew with the order: 7.4e-6 in C++, 1.13e-5 on llvmpipe and
// lavapipe), so up to order 16 (the GPU parity set's orders, target 1e-5) the C++ float error must
// stay below 1e-5 / 1.5.
// The prediction itself: at every order the factor is at least the measured worst error * w / eps
// of the boundary formulas on the polygons the switch decides on. The figure depends on whether
// the kernels fuse multiply-adds, so both test trees check it: the Release tree (GCC, the
// x86-64-v3 clone with FMA on this VM) and the sanitizer tree (Clang, no FMA). A fixed 8 fails at
// orders 11, 14 and 16 to 23 with FMA; max(8, 1.5 N) failed at order 4 without FMA (8.04).
TEST(SmallPolygonCubature, FloatRouteLeavesRoomForTheDriversRounding) {
  constexpr int kParityMaxOrder = 16;
  constexpr double kParityTarget = 1e-5, kDriverRounding = 1.5;
  const FloatRouteStudy& study = float_route_study();
  for (int order = 1; order <= kParityMaxOrder; ++order)
    EXPECT_LE(study.worst[order], kParityTarget / kDriverRounding) << "order " << order;
  for (int order = 1; order <= FloatRouteStudy::kMaxOrder; ++order)
    EXPECT_LE(study.worst_boundary_formulas_ratio[order], thin_polygon_error_factor<float>(order)) << "order " << order;
}

// The core's float target, 1e-5 up to order 20 (README, "Accuracy"), on this larger set. Until the
// float SH evaluation ran its recurrence about the nearer pole (spherical_harmonics.cpp) it was a
// known gap: 1.14e-5 at order 20, on a 5e-5 sr polygon near the pole that the small-polygon rule
// integrates (the rule's error there was the float SH evaluation's). Above order 20 float has no
// target.
TEST(SmallPolygonCubature, FloatRouteMeetsTheFloatTargetUpToOrder20) {
  constexpr int kFloatTargetMaxOrder = 20;
  constexpr double kTarget = 1e-5;
  const FloatRouteStudy& study = float_route_study();
  for (int order = 1; order <= kFloatTargetMaxOrder; ++order) EXPECT_LE(study.worst[order], kTarget) << "order " << order;
}

}  // namespace
}  // namespace shclip
