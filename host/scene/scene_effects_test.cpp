#include "scene_effects.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "shclip/errors.h"

namespace shclip::host {
namespace {

// The message of the InvalidInput the call throws ("" and a failure when it does not throw).
template <typename Call>
std::string rejection(Call call) {
  try {
    call();
  } catch (const InvalidInput& error) {
    return error.what();
  }
  ADD_FAILURE() << "accepted";
  return "";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(ZonalEmissionProfile, EvaluatesLegendreSeriesAgainstClosedForms) {
  for (double x : {-1.0, -0.3, 0.0, 0.25, 0.7, 1.0}) {
    const double p2 = 0.5 * (3 * x * x - 1), p3 = 0.5 * (5 * x * x * x - 3 * x);
    const double p4 = (35 * std::pow(x, 4) - 30 * x * x + 3) / 8;
    EXPECT_NEAR(evaluate_zonal_emission_profile({2.0, -1.0, 0.5, 0.25, -0.125}, x),
                2.0 - x + 0.5 * p2 + 0.25 * p3 - 0.125 * p4, 1e-15)
        << x;
  }
  EXPECT_DOUBLE_EQ(evaluate_zonal_emission_profile({3.0}, 0.2), 3.0);
}

TEST(ZonalEmissionProfile, AcceptsForwardPeakedProfiles) {
  check_zonal_emission_profile({1.0});
  check_zonal_emission_profile({1.0, 1.0});             // 1 + cos theta
  check_zonal_emission_profile({0.5, 1.0, 0.5});        // >= 0 on [0, 1]
  check_zonal_emission_profile(std::vector<double>(kMaximumEmissionProfileOrder, 1.0 / 16));
}

TEST(ZonalEmissionProfile, RejectsBadCoefficientCountsNonFiniteValuesAndNegativeEmission) {
  EXPECT_TRUE(contains(rejection([] { check_zonal_emission_profile({}); }), "0 coefficients"));
  EXPECT_TRUE(contains(rejection([] { check_zonal_emission_profile(std::vector<double>(17, 0.1)); }), "1 to 16"));
  EXPECT_TRUE(contains(rejection([] { check_zonal_emission_profile({1.0, std::nan("")}); }), "coefficient 1 is not finite"));
  // 0.2 - cos theta is negative for cos theta > 0.2.
  EXPECT_TRUE(contains(rejection([] { check_zonal_emission_profile({0.2, -1.0}); }), "negative"));
  // P_2 alone: -0.5 at cos theta = 0.
  EXPECT_TRUE(contains(rejection([] { check_zonal_emission_profile({0.0, 0.0, 1.0}); }), "cos theta = 0"));
}

TEST(HomogeneousMedium, AcceptsEachPhaseFunction) {
  const HomogeneousMedium fog = make_homogeneous_medium(0.3, glm::dvec3(0.9), PhaseFunctionKind::isotropic, 0.0);
  EXPECT_EQ(fog.extinction, 0.3);
  EXPECT_EQ(make_homogeneous_medium(1.0, glm::dvec3(1.0), PhaseFunctionKind::henyey_greenstein, 0.6).phase_parameter, 0.6);
  EXPECT_EQ(make_homogeneous_medium(1.0, glm::dvec3(0.0), PhaseFunctionKind::schlick, -0.4).phase,
            PhaseFunctionKind::schlick);
  EXPECT_EQ(parse_phase_function_kind("henyey-greenstein"), PhaseFunctionKind::henyey_greenstein);
}

TEST(HomogeneousMedium, RejectsBadValues) {
  const glm::dvec3 albedo(0.5);
  EXPECT_TRUE(contains(rejection([&] { make_homogeneous_medium(0.0, albedo, PhaseFunctionKind::isotropic, 0.0); }), "> 0"));
  EXPECT_TRUE(contains(rejection([&] {
                         make_homogeneous_medium(std::numeric_limits<double>::infinity(), albedo,
                                                 PhaseFunctionKind::isotropic, 0.0);
                       }),
                       "finite"));
  EXPECT_TRUE(contains(rejection([&] {
                         make_homogeneous_medium(1.0, glm::dvec3(0.5, 1.5, 0.5), PhaseFunctionKind::isotropic, 0.0);
                       }),
                       "albedo channel 1"));
  EXPECT_TRUE(contains(rejection([&] { make_homogeneous_medium(1.0, albedo, PhaseFunctionKind::henyey_greenstein, 1.0); }),
                       "g = 1"));
  EXPECT_TRUE(contains(rejection([&] { make_homogeneous_medium(1.0, albedo, PhaseFunctionKind::schlick, -1.5); }),
                       "k = -1.5"));
  EXPECT_TRUE(contains(rejection([&] { make_homogeneous_medium(1.0, albedo, PhaseFunctionKind::isotropic, 0.2); }),
                       "no parameter"));
  EXPECT_TRUE(contains(rejection([] { parse_phase_function_kind("rayleigh"); }), "isotropic, henyey-greenstein, schlick"));
}

}  // namespace
}  // namespace shclip::host
