#include "shclip/spherical_harmonics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "shclip/errors.h"
#include "testing/random_polygons.h"

namespace shclip {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(SphericalHarmonics, FirstBandsMatchTheClosedFormsWithCondonShortleyPhase) {
  const Vector3<double> u = normalize(Vector3<double>(0.3, -0.5, 0.8));
  std::vector<double> y(9);
  evaluate_spherical_harmonics(3, u, y.data());
  const double c1 = std::sqrt(3 / (4 * kPi));
  EXPECT_NEAR(y[0], 1 / std::sqrt(4 * kPi), 1e-15);
  EXPECT_NEAR(y[1], -c1 * u.y, 1e-15);  // y(1,-1)
  EXPECT_NEAR(y[2], c1 * u.z, 1e-15);   // y(1,0)
  EXPECT_NEAR(y[3], -c1 * u.x, 1e-15);  // y(1,1)
  const double c2 = std::sqrt(15 / (4 * kPi));
  EXPECT_NEAR(y[4], c2 * u.x * u.y, 1e-15);                                        // y(2,-2)
  EXPECT_NEAR(y[5], -c2 * u.y * u.z, 1e-15);                                       // y(2,-1)
  EXPECT_NEAR(y[6], std::sqrt(5 / (16 * kPi)) * (3 * u.z * u.z - 1), 1e-15);        // y(2,0)
  EXPECT_NEAR(y[7], -c2 * u.x * u.z, 1e-15);                                       // y(2,1)
  EXPECT_NEAR(y[8], std::sqrt(15 / (16 * kPi)) * (u.x * u.x - u.y * u.y), 1e-15);   // y(2,2)
}

TEST(SphericalHarmonics, DirectionLengthDoesNotMatter) {
  std::vector<double> a(1600), b(1600);
  evaluate_spherical_harmonics(40, Vector3<double>(0.2, 0.3, -0.9), a.data());
  evaluate_spherical_harmonics(40, Vector3<double>(2e5, 3e5, -9e5), b.data());
  for (int i = 0; i < 1600; ++i) EXPECT_NEAR(a[i], b[i], 1e-13) << i;
}

// Gauss-Legendre in z times a uniform rule in phi integrates band-limited products exactly.
TEST(SphericalHarmonics, OrthonormalToOrder40) {
  // Exact for the products checked: degree <= 78 in z needs 40 Gauss points, |m1 +- m2| <= 78 in phi
  // needs more than 78 uniform points. All pairs among the functions of a few low, middle and top bands.
  const int order = 40, count = order * order, z_points = 41, phi_points = 82;
  std::vector<int> checked;
  for (int band : {0, 1, 2, 19, 20, 38, 39})
    for (int m = -band; m <= band; ++m) checked.push_back(spherical_harmonic_index(band, m));
  const int checked_count = static_cast<int>(checked.size());
  // Gauss-Legendre nodes by Newton on P_n.
  std::vector<double> nodes(z_points), weights(z_points);
  for (int i = 0; i < z_points; ++i) {
    double x = std::cos(kPi * (i + 0.75) / (z_points + 0.5)), derivative = 1;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1, p1 = x;
      for (int k = 2; k <= z_points; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      derivative = z_points * (x * p1 - p0) / (x * x - 1);
      x -= p1 / derivative;
    }
    nodes[i] = x;
    weights[i] = 2 / ((1 - x * x) * derivative * derivative);
  }
  std::vector<double> gram(size_t(checked_count) * checked_count, 0.0), y(count);
  for (int i = 0; i < z_points; ++i)
    for (int j = 0; j < phi_points; ++j) {
      const double phi = 2 * kPi * j / phi_points, s = std::sqrt(1 - nodes[i] * nodes[i]);
      evaluate_spherical_harmonics(order, Vector3<double>(s * std::cos(phi), s * std::sin(phi), nodes[i]),
                                   y.data());
      const double w = weights[i] * 2 * kPi / phi_points;
      for (int a = 0; a < checked_count; ++a)
        for (int b = a; b < checked_count; ++b) gram[size_t(a) * checked_count + b] += w * y[checked[a]] * y[checked[b]];
    }
  double worst = 0;
  for (int a = 0; a < checked_count; ++a)
    for (int b = a; b < checked_count; ++b)
      worst = std::fmax(worst, std::fabs(gram[size_t(a) * checked_count + b] - (a == b ? 1.0 : 0.0)));
  EXPECT_LT(worst, 1e-12);
}

TEST(SphericalHarmonics, AdditionTheorem) {
  const Vector3<double> w = normalize(Vector3<double>(1, 2, 3)), u = normalize(Vector3<double>(-2, 0.5, 1));
  std::vector<double> yw(1600), yu(1600);
  evaluate_spherical_harmonics(40, w, yw.data());
  evaluate_spherical_harmonics(40, u, yu.data());
  for (int l = 0; l < 40; ++l) {
    double sum = 0;
    for (int m = -l; m <= l; ++m) sum += yw[spherical_harmonic_index(l, m)] * yu[spherical_harmonic_index(l, m)];
    EXPECT_NEAR(4 * kPi / (2 * l + 1) * sum, legendre_polynomial(l, dot(w, u)), 1e-13) << l;
  }
}

TEST(SphericalHarmonics, FloatAgreesWithDoubleAndStaysFiniteAtOrder40) {
  std::vector<float> f(1600);
  std::vector<double> d(1600);
  for (const Vector3<double> u : {Vector3<double>(0, 0, 1), Vector3<double>(1, 0, 0), Vector3<double>(0.3, 0.4, -0.2)}) {
    evaluate_spherical_harmonics(40, Vector3<float>(u), f.data());
    evaluate_spherical_harmonics(40, u, d.data());
    for (int i = 0; i < 1600; ++i) {
      ASSERT_TRUE(std::isfinite(f[i]));
      EXPECT_NEAR(f[i], d[i], 2e-5) << i;
    }
  }
}

// The float evaluation runs the recurrence about the nearer pole (spherical_harmonics.cpp): near
// z = +-1 the recurrence in z loses ~l^2 eps, and z itself is known only to ~eps. Measured over
// 100,000 random float directions against double on the same directions, by |z|: the float error
// near the poles stays within that elsewhere (the recurrence in z gave 2.05e-5 where |z| > 0.9 at
// order 20, 3.0e-6 elsewhere). Double keeps the recurrence in z; its loss near the poles, printed
// here against long double, stays far below double's targets (1e-10).
struct PoleStudy {
  double float_near_poles = 0, float_elsewhere = 0, double_near_poles = 0, double_elsewhere = 0;
};
PoleStudy measure_near_the_poles(int order) {
  constexpr int kDirections = 100000;
  testing::SplitMix64 random(20);
  PoleStudy study;
  const int count = order * order;
  std::vector<float> value_float(count);
  std::vector<double> value_double(count);
  std::vector<long double> value_long_double(count);
  for (int i = 0; i < kDirections; ++i) {
    const Vector3<float> direction(testing::random_unit_vector(random));
    evaluate_spherical_harmonics(order, direction, value_float.data());
    evaluate_spherical_harmonics(order, Vector3<double>(direction), value_double.data());
    evaluate_spherical_harmonics(order, Vector3<long double>(direction), value_long_double.data());
    double float_error = 0, double_error = 0;
    for (int k = 0; k < count; ++k) {
      float_error = std::max(float_error, std::fabs(double(value_float[k]) - value_double[k]));
      double_error = std::max(double_error, double(std::fabs(value_double[k] - value_long_double[k])));
    }
    const bool near_poles = std::fabs(direction.z) > 0.9f;
    double& worst_float = near_poles ? study.float_near_poles : study.float_elsewhere;
    double& worst_double = near_poles ? study.double_near_poles : study.double_elsewhere;
    worst_float = std::max(worst_float, float_error);
    worst_double = std::max(worst_double, double_error);
  }
  std::printf("order %d, max |y - y_reference| over %d directions, where |z| > 0.9 / elsewhere: float %.3g / %.3g, "
              "double %.3g / %.3g\n", order, kDirections, study.float_near_poles, study.float_elsewhere,
              study.double_near_poles, study.double_elsewhere);
  return study;
}

TEST(SphericalHarmonics, FloatKeepsItsAccuracyNearThePoles) {
  for (const int order : {20, 40}) {
    const PoleStudy study = measure_near_the_poles(order);
    // ~l eps with a constant of a few (values ~sqrt((2l+1)/4pi)): 2.3e-6 at order 20, 4.6e-6 at 40.
    EXPECT_LE(study.float_near_poles, study.float_elsewhere) << "order " << order;
    EXPECT_LE(study.float_elsewhere, order * 2e-7) << "order " << order;
    EXPECT_LE(study.double_near_poles, 1e-12) << "order " << order;
  }
}

TEST(SphericalHarmonics, OrderValidation) {
  EXPECT_THROW(validate_order(0), InvalidInput);
  EXPECT_THROW(validate_order(41), InvalidInput);
  EXPECT_NO_THROW(validate_order(1));
  EXPECT_NO_THROW(validate_order(40));
  try {
    validate_order(41);
  } catch (const InvalidInput& error) {
    EXPECT_NE(std::string(error.what()).find("1..40"), std::string::npos);
  }
}

}  // namespace
}  // namespace shclip
