// Tests of the shared BRDF (ggx_brdf.h): the rewritten formulas against their textbook forms,
// reciprocity, positivity and the bounds of the masking functions, the normalisation of D and
// the projected-area identity of Smith's G1 (integrated by the independent ground truth), energy
// conservation, the F0 split and the LTC table's albedo parts, the glTF mapping and the shading
// frame.
#include "shclip/ggx_brdf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include "shclip/errors.h"
#include "shclip/ground_truth.h"
#include "shclip/horizon_clipping.h"
#include "shclip/ltc.h"
#include "shclip/spherical_polygon.h"
#include "testing/random_polygons.h"

namespace shclip {
namespace {

using Long = long double;
constexpr Long kPi = std::numbers::pi_v<long double>;

// A random unit direction strictly above the horizon (z >= 0.02).
Vector3<double> random_upper_direction(testing::SplitMix64& random) {
  while (true) {
    const Vector3<double> u = testing::random_unit_vector(random);
    if (u.z >= 0.02) return u;
    if (u.z <= -0.02) return {u.x, u.y, -u.z};
  }
}

double random_alpha(testing::SplitMix64& random) { return std::exp(random.uniform(std::log(1e-3), 0.0)); }

TEST(GgxBrdf, DistributionMatchesTheTextbookForm) {
  testing::SplitMix64 random(1);
  for (int k = 0; k < 2000; ++k) {
    const Long alpha = random_alpha(random);
    const Vector3<Long> h(random_upper_direction(random));
    const Long cos_h = h.z, tan_squared = (1 - cos_h * cos_h) / (cos_h * cos_h);
    // Walter et al. 2007, eq. 33.
    const Long textbook = alpha * alpha / (kPi * std::pow(cos_h, 4) * std::pow(alpha * alpha + tan_squared, 2));
    EXPECT_NEAR(ggx_normal_distribution(alpha, h) / textbook, 1, 1e-12L) << "alpha " << alpha;
    // Any positive length of h.
    EXPECT_NEAR(ggx_normal_distribution(alpha, h * Long(3.5)) / textbook, 1, 1e-12L);
  }
  EXPECT_EQ(ggx_normal_distribution(0.3, Vector3<double>(0, 1, 0)), 0.0);
  EXPECT_EQ(ggx_normal_distribution(0.3, Vector3<double>(0, 0.6, -0.8)), 0.0);
}

TEST(GgxBrdf, SmithFunctionsMatchTheTextbookForms) {
  testing::SplitMix64 random(2);
  for (int k = 0; k < 2000; ++k) {
    const Long alpha = random_alpha(random);
    const Vector3<Long> o(random_upper_direction(random)), i(random_upper_direction(random));
    auto textbook_lambda = [&](const Vector3<Long>& w) {
      const Long tan_squared = (1 - w.z * w.z) / (w.z * w.z);
      return (std::sqrt(1 + alpha * alpha * tan_squared) - 1) / 2;
    };
    const Long lambda_o = textbook_lambda(o), lambda_i = textbook_lambda(i);
    EXPECT_NEAR(ggx_smith_lambda(alpha, o), lambda_o, 1e-12L * (1 + lambda_o));
    EXPECT_NEAR(ggx_smith_masking(alpha, o), 1 / (1 + lambda_o), 1e-12L);
    EXPECT_NEAR(ggx_height_correlated_masking_shadowing(alpha, o, i), 1 / (1 + lambda_o + lambda_i), 1e-12L);
  }
  EXPECT_EQ(ggx_smith_masking(0.5, Vector3<double>(1, 0, 0)), 0.0);
  EXPECT_EQ(ggx_smith_lambda(0.5, Vector3<double>(0.6, 0, -0.8)), std::numeric_limits<double>::infinity());
}

TEST(GgxBrdf, IsReciprocalAndPositiveAboveTheHorizonOnly) {
  testing::SplitMix64 random(3);
  const GgxMaterial<double> material{0.1, {0.04, 0.5, 0.9}, {0.2, 0.4, 0.6}};
  for (int k = 0; k < 5000; ++k) {
    GgxMaterial<double> m = material;
    m.alpha = random_alpha(random);
    const Vector3<double> o = random_upper_direction(random), i = random_upper_direction(random);
    const Vector3<double> forward = evaluate_brdf(m, o, i), backward = evaluate_brdf(m, i, o);
    for (int c = 0; c < 3; ++c) {
      EXPECT_GT(forward[c], 0);
      EXPECT_NEAR(forward[c], backward[c], 1e-13 * forward[c]) << "alpha " << m.alpha;
    }
    const double specular = ggx_specular_brdf(m.alpha, 0.3, o, i);
    EXPECT_GT(specular, 0);
    EXPECT_NEAR(specular, ggx_specular_brdf(m.alpha, 0.3, i, o), 1e-13 * specular);
    // G1(o) G1(i) <= G2 <= min(G1(o), G1(i)) <= 1 (height correlation only raises the separable form).
    const double g1_o = ggx_smith_masking(m.alpha, o), g1_i = ggx_smith_masking(m.alpha, i);
    const double g2 = ggx_height_correlated_masking_shadowing(m.alpha, o, i);
    EXPECT_GT(g2, 0);
    EXPECT_LE(g1_o * g1_i, g2 * (1 + 1e-15));
    EXPECT_LE(g2, std::fmin(g1_o, g1_i) * (1 + 1e-15));
    EXPECT_LE(std::fmax(g1_o, g1_i), 1.0);
    // Below the horizon: nothing.
    const Vector3<double> below(i.x, i.y, -i.z);
    const Vector3<double> zero = evaluate_brdf(m, o, below);
    EXPECT_EQ(zero.x, 0.0);
    EXPECT_EQ(ggx_specular_brdf(m.alpha, 0.3, below, o), 0.0);
    EXPECT_EQ(ggx_height_correlated_masking_shadowing(m.alpha, o, below), 0.0);
  }
}

TEST(GgxBrdf, TheF0SplitReassemblesTheBrdf) {
  testing::SplitMix64 random(4);
  for (int k = 0; k < 5000; ++k) {
    const double alpha = random_alpha(random), f0 = random.uniform(0, 1);
    const Vector3<double> o = random_upper_direction(random), i = random_upper_direction(random);
    const GgxSpecularParts<double> parts = ggx_cosine_weighted_specular_parts(alpha, o, i);
    const double specular_times_cos = ggx_specular_brdf(alpha, f0, o, i) * i.z;
    EXPECT_NEAR(f0 * parts.f0_part + parts.constant_part, specular_times_cos, 1e-13 * specular_times_cos);
    // F = 1 is A + B; A is the (1 - w) part, B the w part, w = (1 - h.o)^5.
    const double w = schlick_fresnel_weight(dot(normalize(o + i), o));
    EXPECT_NEAR(parts.constant_part, w * (parts.f0_part + parts.constant_part),
                1e-13 * (parts.f0_part + parts.constant_part));
    // The whole BRDF: diffuse / pi + specular, per channel.
    const GgxMaterial<double> material{alpha, {f0, 0.5 * f0, 1.0}, {0.3, 0.0, 0.8}};
    const Vector3<double> f = evaluate_brdf(material, o, i);
    for (int c = 0; c < 3; ++c) {
      const double expected = material.diffuse_albedo[c] / std::numbers::pi + ggx_specular_brdf(alpha, material.f0[c], o, i);
      EXPECT_NEAR(f[c], expected, 1e-13 * expected);
    }
  }
  EXPECT_EQ(schlick_fresnel_weight(1.0), 0.0);
  EXPECT_EQ(schlick_fresnel_weight(0.0), 1.0);
  EXPECT_EQ(schlick_fresnel_weight(-0.5), 1.0);
  EXPECT_DOUBLE_EQ(schlick_fresnel_weight(0.5), 1.0 / 32);
}

// The upper hemisphere for the ground truth, as five convex pieces: a spherical square cap around
// the pole (corners at polar angle cap_polar) and four quadrilaterals from its edges down to the
// horizon, each counter-clockwise seen from the centre and clipped to the hemisphere of
// `plane_normal`. The pole, where D peaks for small alpha, then lies inside a piece rather than
// at a corner of one (the adaptive quadrature resolves an interior peak by subdivision), and the
// clipping keeps each piece's integrand smooth (no kink of a max(0, ...)). A cap about the size of
// the peak keeps the quadrature's round-off guard (relative to the largest |f| seen) from
// accepting the peak's pieces too early.
Long integrate_over_upper_hemisphere(const Vector3<double>& plane_normal, const ground_truth::Integrand& f,
                                     Long* error_estimate, double cap_polar = 0.5) {
  auto at = [](double polar, double azimuth) {
    return Vector3<double>(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), std::cos(polar));
  };
  const double quarter = std::numbers::pi / 2, cap = cap_polar;
  std::vector<std::vector<Vector3<double>>> pieces(1);
  for (int k = 0; k < 4; ++k) {
    const double azimuth = quarter / 2 - k * quarter, next = azimuth - quarter;  // decreasing: counter-clockwise
    pieces[0].push_back(at(cap, azimuth));
    pieces.push_back({at(cap, next), at(cap, azimuth), at(quarter, azimuth), at(quarter, next)});
  }
  Long sum = 0;
  *error_estimate = 0;
  for (const std::vector<Vector3<double>>& piece : pieces) {
    std::vector<Vector3<double>> vertices = piece;
    if (determinant(vertices[0], vertices[1], vertices[2]) > 0) vertices.assign(piece.rbegin(), piece.rend());
    const SphericalPolygon<double> clipped =
        clip_polygon_to_hemisphere(make_spherical_polygon<double>(vertices), plane_normal);
    if (clipped.empty()) continue;
    std::vector<ground_truth::Direction> clipped_vertices;
    ground_truth::Direction centroid;
    for (int k = 0; k < clipped.size; ++k) {
      clipped_vertices.push_back(normalize(ground_truth::Direction(clipped[k])));
      centroid += clipped_vertices.back();
    }
    // Off-centre, so that the pole is not a corner of the cap's fan either.
    const ground_truth::Direction apex = normalize(centroid + ground_truth::Direction(0.013L, 0.007L, 0));
    ground_truth::QuadratureOptions options;
    options.relative_tolerance = 1e-14L;
    const ground_truth::QuadratureResult result =
        ground_truth::integrate_over_polygon(clipped_vertices, apex, 1, f, options);
    sum += result.values[0];
    *error_estimate += result.error_estimate;
  }
  return sum;
}

TEST(GgxBrdf, HemispherePiecesCoverTheHemisphereOnce) {
  Long error = 0;
  const Long area = integrate_over_upper_hemisphere({0, 0, 1}, [](const ground_truth::Direction&, Long* v) { v[0] = 1; },
                                                    &error);
  EXPECT_NEAR(area, 2 * kPi, 1e-15L);
  const Long half = integrate_over_upper_hemisphere({1, 0, 0}, [](const ground_truth::Direction&, Long* v) { v[0] = 1; },
                                                    &error);
  EXPECT_NEAR(half, kPi, 1e-15L);
}

// Heitz 2014: the projected area of the microfacets is that of the geometric surface,
// integral of D(h) h_z = 1.
TEST(GgxBrdf, DistributionIsNormalisedOverTheHemisphere) {
  for (const Long alpha : {0.02L, 0.1L, 0.35L, 0.7L, 1.0L, 1.6L}) {
    Long error = 0;
    const Long integral = integrate_over_upper_hemisphere({0, 0, 1}, [alpha](const ground_truth::Direction& h, Long* v) {
      v[0] = ggx_normal_distribution(alpha, h) * h.z;
    }, &error, std::fmin(0.5, 4 * static_cast<double>(alpha)));
    EXPECT_NEAR(integral, 1, 1e-11L) << "alpha " << alpha;
    EXPECT_LT(error, 1e-11L);
  }
}

// Heitz 2014, with Smith's masking: the projected area of the visible microfacets towards
// o is o's projected area, G1(o) * integral of max(0, o.h) D(h) = cos theta_o. Together with the
// previous test, this is the "weak white furnace test" of the Smith G1 the BRDF uses.
TEST(GgxBrdf, SmithMaskingSatisfiesTheProjectedAreaIdentity) {
  for (const Long alpha : {0.05L, 0.3L, 0.8L, 1.4L}) {
    for (const double theta : {0.0, 0.6, 1.2, 1.5}) {
      const Vector3<double> view(std::sin(theta), 0, std::cos(theta));
      const ground_truth::Direction o(view);
      Long error = 0;
      const Long visible = integrate_over_upper_hemisphere(view, [&](const ground_truth::Direction& h, Long* v) {
        v[0] = std::fmax(dot(o, h), Long(0)) * ggx_normal_distribution(alpha, h);
      }, &error, std::fmin(0.5, 4 * static_cast<double>(alpha)));
      EXPECT_NEAR(ggx_smith_masking(alpha, o) * visible, o.z, 1e-11L) << "alpha " << alpha << " theta " << theta;
      EXPECT_LT(error, 1e-11L);
    }
  }
}

// Height-correlated masking-shadowing conserves energy: the directional albedo with F = 1 is at
// most 1, and tends to 1 for a smooth surface seen from above (almost no masking).
TEST(GgxBrdf, DirectionalAlbedoIsAtMostOne) {
  for (const Long alpha : {0.05L, 0.3L, 1.0L}) {
    for (const double theta : {0.0, 0.8, 1.4}) {
      const ground_truth::Direction o(std::sin(theta), 0, std::cos(theta));
      Long error = 0;
      const Long albedo = integrate_over_upper_hemisphere({0, 0, 1}, [&](const ground_truth::Direction& l, Long* v) {
        const GgxSpecularParts<Long> parts = ggx_cosine_weighted_specular_parts(alpha, o, l);
        v[0] = parts.f0_part + parts.constant_part;
      }, &error);
      EXPECT_GT(albedo, 0);
      EXPECT_LE(albedo, 1 + error);
      if (alpha == 0.05L && theta == 0.0) {
        EXPECT_GT(albedo, 0.99L);
      }
    }
  }
}

// The LTC table's magnitude and Fresnel parts (computed by tools/fit_ltc's half-vector
// quadrature) are the integrals of A + B and of B over the hemisphere, by the ground truth. (Not
// at the last view node, cos theta_v = 0.001: there the lobe's boundary layer at the horizon
// limits the ground truth to ~1e-7; ltc_fit_test checks that quadrature's convergence instead.)
TEST(GgxBrdf, LtcTableHoldsTheDirectionalAlbedoAndFresnelPart) {
  const LtcTable table = load_ltc_table(SHCLIP_LTC_TABLE_PATH);
  for (const auto& [j, i] : std::vector<std::pair<int, int>>{{20, 0}, {20, 40}, {35, 61}, {50, 25}, {63, 0}, {63, 62}}) {
    const LtcTableCell& cell = table.cell(j, i);
    const Long alpha = cell.alpha;
    const ground_truth::Direction o(std::sqrt(1 - cell.cos_theta_view * cell.cos_theta_view), 0, cell.cos_theta_view);
    Long error = 0;
    const auto parts = [&](const ground_truth::Direction& l) { return ggx_cosine_weighted_specular_parts(alpha, o, l); };
    const Long magnitude = integrate_over_upper_hemisphere({0, 0, 1}, [&](const ground_truth::Direction& l, Long* v) {
      v[0] = parts(l).f0_part + parts(l).constant_part;
    }, &error);
    EXPECT_LT(error, 1e-10L);
    const Long fresnel = integrate_over_upper_hemisphere({0, 0, 1}, [&](const ground_truth::Direction& l, Long* v) {
      v[0] = parts(l).constant_part;
    }, &error);
    EXPECT_LT(error, 1e-10L);
    EXPECT_NEAR(cell.coefficients.magnitude, static_cast<double>(magnitude), 1e-9) << j << ", " << i;
    EXPECT_NEAR(cell.coefficients.fresnel, static_cast<double>(fresnel), 1e-9) << j << ", " << i;
  }
}

TEST(GgxBrdf, GltfMetallicRoughnessMapping) {
  const Vector3<double> base(0.5, 0.2, 0.9);
  const GgxMaterial<double> material = ggx_material_from_metallic_roughness(base, 0.25, 0.6);
  EXPECT_DOUBLE_EQ(material.alpha, 0.36);
  for (int c = 0; c < 3; ++c) {
    EXPECT_DOUBLE_EQ(material.f0[c], 0.04 * 0.75 + base[c] * 0.25);  // mix(0.04, base, metallic)
    EXPECT_DOUBLE_EQ(material.diffuse_albedo[c], base[c] * 0.75);
  }
  const GgxMaterial<double> metal = ggx_material_from_metallic_roughness(base, 1.0, 1.0);
  EXPECT_EQ(metal.f0, base);
  EXPECT_EQ(metal.diffuse_albedo, Vector3<double>(0, 0, 0));
  EXPECT_THROW(ggx_material_from_metallic_roughness(base, 0.5, 0.0), InvalidInput);
  EXPECT_THROW(ggx_material_from_metallic_roughness(base, 1.5, 0.5), InvalidInput);
  EXPECT_THROW(ggx_material_from_metallic_roughness(Vector3<double>(0.5, std::nan(""), 0.5), 0.5, 0.5), InvalidInput);
  EXPECT_THROW(ggx_normal_distribution(0.0, Vector3<double>(0, 0, 1)), InvalidInput);
  EXPECT_THROW(ggx_specular_brdf(std::nan(""), 0.5, Vector3<double>(0, 0, 1), Vector3<double>(0, 0, 1)), InvalidInput);
  try {
    ggx_smith_masking(-1.0, Vector3<double>(0, 0, 1));
    FAIL() << "no exception";
  } catch (const InvalidInput& error) {
    EXPECT_NE(std::string(error.what()).find("alpha"), std::string::npos) << error.what();
  }
}

TEST(GgxBrdf, ShadingFramePutsTheViewInTheXzPlane) {
  testing::SplitMix64 random(5);
  for (int k = 0; k < 1000; ++k) {
    const Vector3<double> normal = testing::random_unit_vector(random) * 2.5;
    const Vector3<double> view = k % 10 == 0 ? normal * 0.7 : testing::random_unit_vector(random);
    const ShadingFrame<double> frame = make_shading_frame(normal, view);
    const double tolerance = 16 * std::numeric_limits<double>::epsilon();
    EXPECT_NEAR(length(frame.tangent), 1, tolerance);
    EXPECT_NEAR(length(frame.bitangent), 1, tolerance);
    EXPECT_NEAR(dot(frame.tangent, frame.normal), 0, tolerance);
    EXPECT_NEAR(dot(frame.bitangent, frame.normal), 0, tolerance);
    EXPECT_NEAR(determinant(frame.tangent, frame.bitangent, frame.normal), 1, tolerance);  // right-handed
    const Vector3<double> local = frame.to_local(normalize(view));
    EXPECT_NEAR(local.y, 0, tolerance);
    EXPECT_GE(local.x, -tolerance);
    EXPECT_NEAR(local.z, frame.cos_theta_view, tolerance);
    EXPECT_NEAR(frame.cos_theta_view, dot(normalize(normal), normalize(view)), tolerance);
  }
  EXPECT_THROW(make_shading_frame(Vector3<double>(0, 0, 0), Vector3<double>(0, 0, 1)), InvalidInput);
  EXPECT_THROW(make_shading_frame(Vector3<double>(0, 0, 1), Vector3<double>(std::numeric_limits<double>::infinity(), 0, 1)), InvalidInput);
}

}  // namespace
}  // namespace shclip
