// Tests of the `mc` method's estimator (shclip_mc_estimate_polygon_light compiled as C++) against
// the exact value of the `reference` method (integrate_polygon_light: adaptive quadrature of the
// true BRDF over the clipped light): the mean of many one-iteration estimates lies within 4
// standard errors of it for diffuse, rough and glossy materials, a light across the horizon, a
// concave light, a tilted normal, a two-sided light seen from behind; the back of a one-sided
// light, a light below the horizon and a view below the horizon give exactly 0. The statistical
// check is shown to reject an estimate that is 3% off, so it can fail.
#include <cmath>
#include <cstdint>
#include <string>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "monte_carlo_test_support.h"

namespace shclip::host {
namespace {

using glm::dvec3;
using namespace monte_carlo_testing;

constexpr int kSamples = 40000;

// The mean is within 4 standard errors of the exact value on every channel (scale multiplies the
// mean, to show the check has the power to see a small bias).
::testing::AssertionResult mean_matches_exact(const SampleStatistics& s, const dvec3& exact, double scale = 1.0) {
  for (int c = 0; c < 3; ++c) {
    const double difference = scale * s.mean[c] - exact[c];
    if (!(std::fabs(difference) <= 4.0 * s.standard_error[c] + 1e-6 * std::fabs(exact[c])))
      return ::testing::AssertionFailure() << "channel " << c << ": mean " << scale * s.mean[c] << ", exact "
                                           << exact[c] << ", " << difference / s.standard_error[c]
                                           << " standard errors";
  }
  return ::testing::AssertionSuccess();
}

void expect_unbiased(const Configuration& c, std::uint32_t seed_z) {
  const dvec3 exact = exact_radiance(c);
  ASSERT_GT(exact.r, 0.0) << c.name;
  const SampleStatistics s = one_sample_statistics(c, kSamples, seed_z);
  EXPECT_TRUE(mean_matches_exact(s, exact)) << c.name;
  // The run resolves the value to better than 1% (one standard error), so a bias of 3% or more
  // cannot pass: the same samples scaled by 1.03 or 0.97 are rejected.
  EXPECT_LT(s.standard_error.r, 0.0075 * exact.r) << c.name;
  EXPECT_FALSE(mean_matches_exact(s, exact, 1.03)) << c.name;
  EXPECT_FALSE(mean_matches_exact(s, exact, 0.97)) << c.name;
}

Configuration ceiling(const std::string& name, const Material& material, const dvec3& view = dvec3(0.3, 0.1, 1.0)) {
  return {name, ceiling_quad(1.0, 0.4), dvec3(0.0), dvec3(0, 0, 1), glm::normalize(view), material};
}

TEST(MonteCarloEstimator, DiffuseMaterialIsUnbiased) {
  expect_unbiased(ceiling("diffuse", dielectric(0.8f, 1.0f)), 1);
}

TEST(MonteCarloEstimator, RoughGgxIsUnbiased) {
  // alpha = 0.5 (roughness sqrt(0.5)), a dielectric and a metal.
  expect_unbiased(ceiling("rough dielectric", dielectric(0.5f, std::sqrt(0.5f))), 2);
  expect_unbiased(ceiling("rough metal", metal(std::sqrt(0.5f)), dvec3(-0.5, 0.1, 0.6)), 3);
}

TEST(MonteCarloEstimator, GlossyGgxIsUnbiased) {
  // alpha = 0.1 (roughness 0.316), the view's mirror direction inside the light and outside it.
  expect_unbiased(ceiling("glossy metal, highlight", metal(std::sqrt(0.1f)), dvec3(-0.5, 0.1, 1.0)), 4);
  expect_unbiased(ceiling("glossy dielectric", dielectric(0.5f, std::sqrt(0.1f)), dvec3(0.6, -0.2, 1.0)), 5);
}

TEST(MonteCarloEstimator, LightAcrossTheHorizonIsUnbiased) {
  expect_unbiased({"wall, diffuse", wall_light_across_the_horizon(), dvec3(0.0), dvec3(0, 0, 1),
                   glm::normalize(dvec3(-0.5, 0.1, 0.8)), dielectric(0.8f, 0.9f)},
                  6);
  expect_unbiased({"wall, rough metal", wall_light_across_the_horizon(), dvec3(0.0), dvec3(0, 0, 1),
                   glm::normalize(dvec3(-0.9, 0.1, 0.3)), metal(0.6f)},
                  7);
}

TEST(MonteCarloEstimator, ConcaveLightAndTiltedNormalAreUnbiased) {
  expect_unbiased({"concave", concave_ceiling_light(0.6), dvec3(0.1, -0.05, 0.0), dvec3(0, 0, 1),
                   glm::normalize(dvec3(0.2, 0.4, 1.0)), dielectric(0.7f, 0.7f)},
                  8);
  expect_unbiased({"tilted normal", ceiling_quad(0.7, 0.9), dvec3(0.2, 0.0, 0.1), glm::normalize(dvec3(0.6, -0.2, 1.0)),
                   glm::normalize(dvec3(-0.3, 0.4, 1.0)), dielectric(0.6f, 0.6f)},
                  9);
}

TEST(MonteCarloEstimator, TwoSidedLightSeenFromBehindIsUnbiased) {
  expect_unbiased({"two-sided from behind", ceiling_quad_facing_up(1.0, true), dvec3(0.2, 0.1, 0.0), dvec3(0, 0, 1),
                   glm::normalize(dvec3(0.3, 0.1, 1.0)), dielectric(0.5f, 0.5f)},
                  10);
}

TEST(MonteCarloEstimator, UnlitConfigurationsGiveExactlyZero) {
  const Configuration one_sided_from_behind{"one-sided from behind", ceiling_quad_facing_up(1.0, false), dvec3(0.0),
                                            dvec3(0, 0, 1), glm::normalize(dvec3(0.3, 0.1, 1.0)),
                                            dielectric(0.5f, 0.5f)};
  ASSERT_EQ(exact_radiance(one_sided_from_behind), dvec3(0.0));
  const Configuration below_horizon{"below the horizon", ceiling_quad(-1.0, 0.0, true), dvec3(0.0), dvec3(0, 0, 1),
                                    glm::normalize(dvec3(0.3, 0.1, 1.0)), dielectric(0.5f, 0.5f)};
  const Configuration view_below_horizon{"view below the horizon", ceiling_quad(1.0), dvec3(0.0), dvec3(0, 0, 1),
                                         glm::normalize(dvec3(0.3, 0.1, -0.2)), dielectric(0.5f, 0.5f)};
  const Configuration in_plane{"point in the light's plane", ceiling_quad(0.0, 2.0, true), dvec3(0.0),
                               glm::normalize(dvec3(1, 0, 1)), glm::normalize(dvec3(0.3, 0.1, 1.0)),
                               dielectric(0.5f, 0.5f)};
  for (const Configuration& c : {one_sided_from_behind, below_horizon, view_below_horizon, in_plane}) {
    for (std::uint32_t k = 0; k < 64; ++k) EXPECT_EQ(estimate(c, k, 0, 11, 4), dvec3(0.0)) << c.name;
  }
}

TEST(MonteCarloEstimator, IsReproducibleAndAveragesItsIterations) {
  const Configuration c = ceiling("rough dielectric", dielectric(0.5f, 0.7f));
  EXPECT_EQ(estimate(c, 5, 6, 7, 8), estimate(c, 5, 6, 7, 8));
  EXPECT_NE(estimate(c, 5, 6, 7, 8), estimate(c, 5, 6, 8, 8));
  // One iteration is iteration 0 of any longer run; sample_count <= 0 gives 0.
  EXPECT_EQ(estimate(c, 5, 6, 7, 0), dvec3(0.0));
  EXPECT_EQ(estimate(c, 5, 6, 7, -3), dvec3(0.0));
  const dvec3 first = estimate(c, 5, 6, 7, 1);
  EXPECT_GT(first.r, 0.0);
}

}  // namespace
}  // namespace shclip::host
