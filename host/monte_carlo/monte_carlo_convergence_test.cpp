// Convergence of the `mc` method's estimator (label accuracy): for each configuration, the RMSE
// against the exact `reference` value over 256 seeds falls like 1 / sqrt(samples) (16 vs 1024
// iterations per estimate: the ratio of the RMSEs within [5, 11] of the ideal 8; a bias would
// flatten the 1024-iteration RMSE and pull the ratio down), and the mean of all 256 x 1024
// iterations is within 4 standard errors of the exact value. A second test compares the standard
// deviation of one iteration of MIS (power and balance heuristics) with light sampling alone and
// BRDF sampling alone (each unbiased too) and prints the figures that README.md quotes.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "monte_carlo_test_support.h"

namespace shclip::host {
namespace {

using glm::dvec3;
using namespace monte_carlo_testing;

constexpr int kSeeds = 256;
constexpr int kFewSamples = 16;
constexpr int kManySamples = 1024;

std::vector<Configuration> configurations() {
  const dvec3 up(0, 0, 1);
  return {
      {"diffuse (roughness 1)", ceiling_quad(1.0, 0.4), dvec3(0.0), up, glm::normalize(dvec3(0.3, 0.1, 1.0)),
       dielectric(0.8f, 1.0f)},
      {"rough GGX alpha 0.5", ceiling_quad(1.0, 0.4), dvec3(0.0), up, glm::normalize(dvec3(0.3, 0.1, 1.0)),
       dielectric(0.5f, std::sqrt(0.5f))},
      {"glossy metal alpha 0.1", ceiling_quad(1.0, 0.4), dvec3(0.0), up, glm::normalize(dvec3(-0.5, 0.1, 1.0)),
       metal(std::sqrt(0.1f))},
      {"very glossy metal alpha 0.01", ceiling_quad(1.0, 0.4), dvec3(0.0), up, glm::normalize(dvec3(-0.5, 0.1, 1.0)),
       metal(0.1f)},
      {"light across the horizon", wall_light_across_the_horizon(), dvec3(0.0), up,
       glm::normalize(dvec3(-0.5, 0.1, 0.8)), dielectric(0.8f, 0.9f)},
      {"two-sided light from behind", ceiling_quad_facing_up(1.0, true), dvec3(0.2, 0.1, 0.0), up,
       glm::normalize(dvec3(0.3, 0.1, 1.0)), dielectric(0.5f, 0.5f)},
      {"concave light", concave_ceiling_light(0.6), dvec3(0.1, -0.05, 0.0), up, glm::normalize(dvec3(0.2, 0.4, 1.0)),
       dielectric(0.7f, 0.7f)},
  };
}

TEST(MonteCarloConvergence, ErrorFallsLikeOneOverSquareRootOfSamples) {
  std::printf("%-30s %12s %10s %12s %12s %7s %8s\n", "configuration", "exact (R)", "sigma/L", "RMSE16/L",
              "RMSE1024/L", "ratio", "z(mean)");
  std::uint32_t configuration_index = 100;
  for (const Configuration& c : configurations()) {
    const dvec3 exact = exact_radiance(c);
    ASSERT_GT(exact.r, 0.0) << c.name;
    // One-iteration statistics (the per-sample standard deviation of the estimator).
    const SampleStatistics one = one_sample_statistics(c, 100000, configuration_index);
    double few_squared = 0, many_squared = 0;
    dvec3 sum_of_many(0.0), sum_of_squares_of_many(0.0);
    for (int k = 0; k < kSeeds; ++k) {
      const dvec3 few = estimate(c, static_cast<std::uint32_t>(k), 1u, configuration_index, kFewSamples);
      const dvec3 many = estimate(c, static_cast<std::uint32_t>(k), 2u, configuration_index, kManySamples);
      few_squared += (few.r - exact.r) * (few.r - exact.r);
      many_squared += (many.r - exact.r) * (many.r - exact.r);
      sum_of_many += many;
      sum_of_squares_of_many += many * many;
    }
    const double rmse_few = std::sqrt(few_squared / kSeeds), rmse_many = std::sqrt(many_squared / kSeeds);
    const double ratio = rmse_few / rmse_many;
    // The grand mean of the 1024-iteration estimates, its standard error from their spread.
    const dvec3 mean = sum_of_many / static_cast<double>(kSeeds);
    std::string channels_ok;
    double worst_z = 0;
    for (int ch = 0; ch < 3; ++ch) {
      const double variance = (sum_of_squares_of_many[ch] / kSeeds - mean[ch] * mean[ch]) * kSeeds / (kSeeds - 1.0);
      const double standard_error = std::sqrt(std::max(variance, 0.0) / kSeeds);
      const double z = (mean[ch] - exact[ch]) / standard_error;
      if (std::fabs(z) > std::fabs(worst_z)) worst_z = z;
      EXPECT_LE(std::fabs(z), 4.0) << c.name << " channel " << ch;
    }
    std::printf("%-30s %12.6g %10.4f %12.5f %12.6f %7.2f %8.2f\n", c.name.c_str(), exact.r,
                one.standard_deviation.r / exact.r, rmse_few / exact.r, rmse_many / exact.r, ratio, worst_z);
    EXPECT_GE(ratio, 5.0) << c.name;
    EXPECT_LE(ratio, 11.0) << c.name;
    // The one-iteration mean agrees too (a second, independent set of samples).
    for (int ch = 0; ch < 3; ++ch)
      EXPECT_LE(std::fabs(one.mean[ch] - exact[ch]), 4.0 * one.standard_error[ch]) << c.name << " channel " << ch;
    ++configuration_index;
  }
}

TEST(MonteCarloConvergence, LongRunsShowNoBiasAboveTheirNoise) {
  // 4096 estimates of 1024 iterations (4 million iterations) per configuration: the mean within
  // 4 standard errors of the exact value, the standard error below 3e-4 of it (so a bias of 1.2e-3
  // would be seen). Prints the relative bias measured.
  std::printf("%-30s %14s %14s %8s\n", "configuration", "bias / L", "std. err. / L", "z");
  std::uint32_t configuration_index = 300;
  const std::vector<Configuration> all = configurations();
  for (std::size_t i : {std::size_t(0), std::size_t(1), std::size_t(2), std::size_t(5)}) {
    const Configuration& c = all[i];
    const dvec3 exact = exact_radiance(c);
    constexpr int kEstimates = 4096;
    double sum = 0, sum_of_squares = 0;
    for (int k = 0; k < kEstimates; ++k) {
      const double e = estimate(c, static_cast<std::uint32_t>(k), 3u, configuration_index, kManySamples).r;
      sum += e;
      sum_of_squares += e * e;
    }
    const double mean = sum / kEstimates;
    const double standard_error =
        std::sqrt(std::max(sum_of_squares / kEstimates - mean * mean, 0.0) / (kEstimates - 1.0));
    std::printf("%-30s %14.2e %14.2e %8.2f\n", c.name.c_str(), (mean - exact.r) / exact.r, standard_error / exact.r,
                (mean - exact.r) / standard_error);
    EXPECT_LE(std::fabs(mean - exact.r), 4.0 * standard_error) << c.name;
    EXPECT_LT(standard_error, 3e-4 * exact.r) << c.name;
    ++configuration_index;
  }
}

TEST(MonteCarloConvergence, EachStrategyAndHeuristicIsUnbiased) {
  // sigma / L of one iteration; an MIS iteration takes two samples (one per strategy), so its
  // variance per sample is 2 sigma^2: the column "MIS x sqrt 2" is comparable with the others.
  struct Variant {
    const char* name;
    Estimator estimator;
  };
  const Variant variants[] = {
      {"MIS power", &monte_carlo_glsl::estimate_polygon_light},
      {"MIS balance", &monte_carlo_glsl::balance_heuristic::estimate_polygon_light},
      {"light only", &monte_carlo_glsl::light_sampling_only::estimate_polygon_light},
      {"BRDF only", &monte_carlo_glsl::brdf_sampling_only::estimate_polygon_light},
  };
  constexpr int kIterations = 200000;
  std::printf("sigma / L of one iteration (%d iterations each)\n%-30s", kIterations, "configuration");
  for (const Variant& v : variants) std::printf(" %12s", v.name);
  std::printf(" %14s\n", "MIS x sqrt 2");
  std::uint32_t configuration_index = 200;
  for (const Configuration& c : configurations()) {
    const dvec3 exact = exact_radiance(c);
    std::printf("%-30s", c.name.c_str());
    double power_sigma = 0;
    for (const Variant& v : variants) {
      const SampleStatistics s = one_sample_statistics(c, kIterations, configuration_index, v.estimator);
      for (int ch = 0; ch < 3; ++ch)
        EXPECT_LE(std::fabs(s.mean[ch] - exact[ch]), 4.0 * s.standard_error[ch])
            << c.name << " " << v.name << " channel " << ch;
      std::printf(" %12.4f", s.standard_deviation.r / exact.r);
      if (v.estimator == variants[0].estimator) power_sigma = s.standard_deviation.r / exact.r;
    }
    std::printf(" %14.4f\n", power_sigma * std::sqrt(2.0));
    ++configuration_index;
  }
}

}  // namespace
}  // namespace shclip::host
