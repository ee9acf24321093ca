// compensated_arithmetic.h and the float ZHF route's compensated moments
// (compensated_cosine_power_integrals, zonal_integrals.h).
#include "compensated_arithmetic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "shclip/spherical_polygon.h"
#include "shclip/zonal_integrals.h"

namespace shclip {
namespace {

TEST(CompensatedArithmetic, TwoSumAndTwoProductAreExact) {
  std::mt19937 random(7);
  std::uniform_real_distribution<float> mantissa(-1, 1);
  std::uniform_int_distribution<int> exponent(-20, 20);
  for (int i = 0; i < 10000; ++i) {
    const float a = std::ldexp(mantissa(random), exponent(random)), b = std::ldexp(mantissa(random), exponent(random));
    const auto sum = compensated::two_sum(a, b);
    const auto product = compensated::two_product(a, b);
    // Float sums of these magnitudes and all float products are exact in double.
    EXPECT_EQ(double(sum.high) + double(sum.low), double(a) + double(b));
    EXPECT_EQ(double(product.high) + double(product.low), double(a) * double(b));
    EXPECT_EQ(sum.high, a + b);
  }
}

TEST(CompensatedArithmetic, PairOperationsCarryAboutTwiceTheDigits) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> value(-2, 2);
  const auto pair = [](double x) {
    const float high = float(x);
    return compensated::Pair<float>{high, float(x - high)};
  };
  const auto as_double = [](compensated::Pair<float> p) { return double(p.high) + double(p.low); };
  double worst = 0;
  for (int i = 0; i < 10000; ++i) {
    const double x = value(random), y = value(random);
    const double px = as_double(pair(x)), py = as_double(pair(y));  // the pairs' exact values
    const int divisor = 1 + i % 40;
    worst = std::fmax(worst, std::fabs(as_double(compensated::add(pair(x), pair(y))) - (px + py)) / (std::fabs(px) + std::fabs(py)));
    worst = std::fmax(worst, std::fabs(as_double(compensated::multiply(pair(x), pair(y))) - px * py) / std::fabs(px * py));
    worst = std::fmax(worst, std::fabs(as_double(compensated::divide(pair(x), divisor)) - px / divisor) / std::fabs(px / divisor));
  }
  // eps^2 = 1.4e-14 for float: a few units of it.
  EXPECT_LE(worst, 1e-13);
}

// The compensated kernel computes the same recurrence as the double kernel on the same (float)
// edge data, to ~eps_float^2 of the terms instead of ~eps_float.
TEST(CompensatedArithmetic, CosinePowerMomentsMatchTheDoubleRecurrenceOnTheSameEdges) {
  const std::vector<Vector3<float>> triangle = {{0.6f, 0.1f, 0.79f}, {0.1f, 0.7f, 0.7f}, {-0.2f, 0.2f, 0.95f}};
  const PolygonEdges<float> edges = prepare_polygon_edges(make_spherical_polygon<float>(triangle));
  PolygonEdges<double> wide;
  wide.count = edges.count;
  for (int e = 0; e < edges.count; ++e) {
    const auto& f = edges.edges[e];
    wide.edges[e] = {Vector3<double>(f.start), Vector3<double>(f.normal), Vector3<double>(f.tangent), f.arc,
                     f.sin_arc, f.cos_arc, f.one_minus_cos_arc};
  }
  const float solid_angle = 0.1f;  // any value: the same one goes to both kernels
  // Lobes toward the triangle, sideways and away from it (where even powers cancel).
  const std::vector<Vector3<float>> lobes = {{0.2f, 0.3f, 0.93f}, {1, 0, 0}, {-0.3f, -0.3f, -0.9f}, {0, -1, 0.1f}};
  const int lobe_count = int(lobes.size()), powers = 40, stride = lobe_count;
  std::vector<Vector3<double>> wide_lobes(lobes.begin(), lobes.end());
  std::vector<float> plain(powers * stride), high(powers * stride), low(powers * stride);
  std::vector<double> reference(powers * stride);
  cosine_power_integrals(edges, solid_angle, lobes.data(), lobe_count, powers, plain.data(), stride);
  compensated_cosine_power_integrals(edges, solid_angle, lobes.data(), lobe_count, powers, high.data(), low.data(),
                                     stride);
  cosine_power_integrals(wide, double(solid_angle), wide_lobes.data(), lobe_count, powers, reference.data(), stride);
  double worst_compensated = 0, worst_plain = 0;
  for (int i = 0; i < powers * stride; ++i) {
    // Relative to the terms' scale: the solid angle and the arc lengths are O(0.1..1).
    worst_compensated = std::fmax(worst_compensated, std::fabs(double(high[i]) + double(low[i]) - reference[i]));
    worst_plain = std::fmax(worst_plain, std::fabs(double(plain[i]) - reference[i]));
  }
  std::printf("worst difference from the double recurrence: plain float %.2g, compensated %.2g\n", worst_plain,
              worst_compensated);
  EXPECT_LE(worst_compensated, 1e-12);
  EXPECT_GE(worst_plain, 1e-9);  // the plain float kernel is ~eps away (why the float route needs this)
}

}  // namespace
}  // namespace shclip
