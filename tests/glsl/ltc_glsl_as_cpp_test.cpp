// glsl/shclip/ggx_brdf.glsl and glsl/shclip/ltc.glsl compiled as C++ (ltc_glsl_shim.cpp) against
// the C++ reference in float: the shaders are a line-by-line port, so on the same float inputs
// they agree to float rounding (the only differing operation is shclip_atan2, 1.5 ulp, against
// std::atan2). Also: bad input gives 0, never NaN, and the texture coordinates the host samples.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "ltc_glsl_shim.h"
#include "shclip/ggx_brdf.h"
#include "shclip/ltc.h"
#include "shclip/spherical_polygon.h"
#include "testing/random_polygons.h"

namespace {

using shclip::Vector3;
constexpr float kEpsilon = std::numeric_limits<float>::epsilon();

const shclip::LtcTable& committed_table() {
  static const shclip::LtcTable table = shclip::load_ltc_table(SHCLIP_LTC_TABLE_PATH);
  return table;
}

// |a - b| in units of float epsilon relative to `scale`.
double epsilons(double a, double b, double scale) { return std::fabs(a - b) / (kEpsilon * scale); }

Vector3<float> random_upper_direction(shclip::testing::SplitMix64& random) {
  Vector3<double> u = shclip::testing::random_unit_vector(random);
  if (u.z < 0) u.z = -u.z;
  return Vector3<float>(normalize(Vector3<double>(u.x, u.y, std::fmax(u.z, 0.01))));
}

TEST(LtcGlslAsCpp, BrdfMatchesTheReference) {
  shclip::testing::SplitMix64 random(31);
  double worst = 0;
  for (int k = 0; k < 20000; ++k) {
    const float alpha = static_cast<float>(std::exp(random.uniform(std::log(1e-3), 0.0)));
    const Vector3<float> v = random_upper_direction(random), l = random_upper_direction(random);
    const float view[3] = {v.x, v.y, v.z}, light[3] = {l.x, l.y, l.z};
    const Vector3<float> h = normalize(v + l);
    const float half_vector[3] = {h.x, h.y, h.z};
    const float d = shclip::ggx_normal_distribution(alpha, h);
    worst = std::fmax(worst, epsilons(glsl_ltc::normal_distribution(alpha, half_vector), d, d));
    const float g1 = shclip::ggx_smith_masking(alpha, v);
    worst = std::fmax(worst, epsilons(glsl_ltc::smith_masking(alpha, view), g1, g1));
    const float g2 = shclip::ggx_height_correlated_masking_shadowing(alpha, v, l);
    worst = std::fmax(worst, epsilons(glsl_ltc::masking_shadowing(alpha, view, light), g2, g2));
    const float w = shclip::schlick_fresnel_weight(dot(h, v));
    EXPECT_EQ(glsl_ltc::schlick_fresnel_weight(dot(h, v)), w);
    const shclip::GgxSpecularParts<float> parts = shclip::ggx_cosine_weighted_specular_parts(alpha, v, l);
    float f0_part = 0, constant_part = 0;
    glsl_ltc::specular_parts(alpha, view, light, &f0_part, &constant_part);
    const double lobe = parts.f0_part + parts.constant_part;
    worst = std::fmax(worst, epsilons(f0_part, parts.f0_part, lobe));
    worst = std::fmax(worst, epsilons(constant_part, parts.constant_part, lobe));
    const float specular = shclip::ggx_specular_brdf(alpha, 0.3f, v, l);
    worst = std::fmax(worst, epsilons(glsl_ltc::specular_brdf(alpha, 0.3f, view, light), specular, specular));
    // The whole BRDF through the glTF mapping.
    const float base[3] = {static_cast<float>(random.uniform()), static_cast<float>(random.uniform()),
                           static_cast<float>(random.uniform())};
    const float metallic = static_cast<float>(random.uniform()), roughness = std::sqrt(alpha);
    const shclip::GgxMaterial<float> material =
        shclip::ggx_material_from_metallic_roughness(Vector3<float>(base[0], base[1], base[2]), metallic, roughness);
    const glsl_ltc::Material glsl_material = glsl_ltc::material_from_metallic_roughness(base, metallic, roughness);
    ASSERT_EQ(glsl_material.alpha, material.alpha);
    for (int c = 0; c < 3; ++c) {
      ASSERT_EQ(glsl_material.f0[c], material.f0[c]);
      ASSERT_EQ(glsl_material.diffuse_albedo[c], material.diffuse_albedo[c]);
    }
    const Vector3<float> f = shclip::evaluate_brdf(material, v, l);
    float rgb[3];
    glsl_ltc::evaluate_brdf(glsl_material, view, light, rgb);
    for (int c = 0; c < 3; ++c) worst = std::fmax(worst, epsilons(rgb[c], f[c], f[c]));
  }
  std::printf("GGX BRDF, GLSL as C++ against the C++ float reference: worst %.2f float epsilons (relative)\n", worst);
  EXPECT_LE(worst, 1.0);
}

TEST(LtcGlslAsCpp, ShadingFrameMatchesTheReference) {
  shclip::testing::SplitMix64 random(32);
  double worst = 0;
  for (int k = 0; k < 5000; ++k) {
    const Vector3<float> n(shclip::testing::random_unit_vector(random) * 1.7);
    const Vector3<float> v = k % 10 == 0 ? n * 0.5f : Vector3<float>(shclip::testing::random_unit_vector(random));
    const shclip::ShadingFrame<float> frame = shclip::make_shading_frame(n, v);
    const float normal[3] = {n.x, n.y, n.z}, view[3] = {v.x, v.y, v.z};
    float axes[9];
    const float cos_theta_view = glsl_ltc::shading_frame(normal, view, axes);
    worst = std::fmax(worst, epsilons(cos_theta_view, frame.cos_theta_view, 1));
    const Vector3<float> reference[3] = {frame.tangent, frame.bitangent, frame.normal};
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) worst = std::fmax(worst, epsilons(axes[3 * a + c], reference[a][c], 1));
  }
  std::printf("shading frame: worst %.2f float epsilons\n", worst);
  EXPECT_LE(worst, 1.0);
}

struct FloatPolygon {
  std::vector<float> xyz;
  std::vector<Vector3<float>> vertices;
};

// Random polygons of 3..8 vertices in an open hemisphere (no crowns), coordinates float-exact.
std::vector<FloatPolygon> random_float_polygons(int count, std::uint64_t seed) {
  shclip::testing::SplitMix64 random(seed);
  std::vector<FloatPolygon> polygons;
  while (static_cast<int>(polygons.size()) < count) {
    const shclip::testing::TestPolygon polygon = shclip::testing::random_test_polygon(random, true);
    if (polygon.kind == "crown") continue;
    FloatPolygon p;
    for (const Vector3<double>& v : polygon.vertices) {
      p.vertices.push_back(Vector3<float>(v));
      p.xyz.insert(p.xyz.end(), {float(v.x), float(v.y), float(v.z)});
    }
    polygons.push_back(p);
  }
  return polygons;
}

glsl_ltc::Coefficients to_glsl(const shclip::LtcCoefficients<float>& c) {
  return {c.m00, c.m02, c.m11, c.m20, c.magnitude, c.fresnel};
}

TEST(LtcGlslAsCpp, LtcIntegralsMatchTheReference) {
  shclip::testing::SplitMix64 random(33);
  double worst_form_factor = 0, worst_distribution = 0, worst_shading = 0;
  for (const FloatPolygon& polygon : random_float_polygons(3000, 34)) {
    const int count = static_cast<int>(polygon.vertices.size());
    const shclip::SphericalPolygon<float> p = shclip::make_spherical_polygon<float>(polygon.vertices);
    const float form_factor = shclip::polygon_clamped_cosine_form_factor(p);
    worst_form_factor =
        std::fmax(worst_form_factor, epsilons(glsl_ltc::form_factor(polygon.xyz.data(), count), form_factor, 1));
    // A random cell of the table, in float (every roughness, the floors included).
    const shclip::LtcCoefficients<float> c =
        committed_table().lookup(static_cast<float>(random.uniform()), static_cast<float>(random.uniform()));
    const float distribution = shclip::integrate_ltc_distribution_over_polygon(p, c);
    worst_distribution = std::fmax(
        worst_distribution, epsilons(glsl_ltc::ltc_distribution_integral(polygon.xyz.data(), count, to_glsl(c)),
                                     distribution, 1));
    for (const bool two_sided : {false, true}) {
      const float specular = shclip::integrate_ltc_over_polygon(
          p, c, 0.04f, two_sided ? shclip::LightSidedness::two_sided : shclip::LightSidedness::one_sided);
      worst_shading = std::fmax(
          worst_shading, epsilons(glsl_ltc::ltc_integral(polygon.xyz.data(), count, to_glsl(c), 0.04f, two_sided),
                                  specular, c.magnitude));
    }
    const float base[3] = {0.8f, 0.3f, 0.1f};
    const shclip::GgxMaterial<float> material =
        shclip::ggx_material_from_metallic_roughness(Vector3<float>(base[0], base[1], base[2]), 0.5f, 0.5f);
    const Vector3<float> rgb =
        shclip::integrate_brdf_over_polygon_with_ltc(p, c, material, shclip::LightSidedness::two_sided);
    float glsl_rgb[3];
    glsl_ltc::brdf_integral(polygon.xyz.data(), count, to_glsl(c),
                            glsl_ltc::material_from_metallic_roughness(base, 0.5f, 0.5f), true, glsl_rgb);
    for (int k = 0; k < 3; ++k) worst_shading = std::fmax(worst_shading, epsilons(glsl_rgb[k], rgb[k], 1));
  }
  std::printf("LTC, GLSL as C++ against the C++ float reference, in float epsilons of 1 (of the magnitude for the\n"
              "specular integral): form factor %.2f, LTC distribution %.2f, shading %.2f\n",
              worst_form_factor, worst_distribution, worst_shading);
  EXPECT_LE(worst_form_factor, 3.0);
  EXPECT_LE(worst_distribution, 3.0);
  EXPECT_LE(worst_shading, 3.0);
}

TEST(LtcGlslAsCpp, BadInputGivesZeroNeverNan) {
  const glsl_ltc::Coefficients valid = to_glsl(committed_table().lookup(0.5f, 0.7f));
  const float nan = std::numeric_limits<float>::quiet_NaN(), infinity = std::numeric_limits<float>::infinity();
  const std::vector<std::vector<float>> bad_polygons = {
      {0, 0, 1, nan, 0, 1, 0, 1, 1},                 // a NaN vertex
      {0, 0, 1, infinity, 0, 1, 0, 1, 1},            // an infinite vertex
      {0, 0, 1, 0, 0, 0, 0, 1, 1},                   // a zero vertex
      {0, 0, 1, 0, 0, -1, 0, 1, 1},                  // antipodal consecutive vertices
  };
  for (const std::vector<float>& xyz : bad_polygons) {
    EXPECT_EQ(glsl_ltc::form_factor(xyz.data(), 3), 0.0f);
    EXPECT_EQ(glsl_ltc::ltc_integral(xyz.data(), 3, valid, 0.04f, true), 0.0f);
  }
  const std::vector<float> two = {0, 0, 1, 1, 0, 1};
  EXPECT_EQ(glsl_ltc::ltc_integral(two.data(), 2, valid, 0.04f, true), 0.0f);
  std::vector<float> nine;
  for (int k = 0; k < 9; ++k) nine.insert(nine.end(), {std::cos(k * 0.7f), std::sin(k * 0.7f), 2.0f});
  EXPECT_EQ(glsl_ltc::max_polygon_vertices(), 8);
  EXPECT_EQ(glsl_ltc::ltc_integral(nine.data(), 9, valid, 0.04f, true), 0.0f);  // over SHCLIP_MAX_POLYGON_VERTICES
  // Degenerate polygons: all vertices equal, and vertices on one great circle: zero area.
  const std::vector<float> point = {0.3f, 0.2f, 1, 0.3f, 0.2f, 1, 0.3f, 0.2f, 1};
  EXPECT_EQ(glsl_ltc::ltc_integral(point.data(), 3, valid, 0.04f, true), 0.0f);
  const std::vector<float> arc = {1, 0, 1, 0.5f, 0, 1, -0.25f, 0, 1, 0.1f, 0, 1};
  const float on_arc = glsl_ltc::ltc_integral(arc.data(), 4, valid, 0.04f, true);
  EXPECT_TRUE(std::isfinite(on_arc));
  EXPECT_LE(std::fabs(on_arc), 1e-7f);
  // Invalid coefficients.
  const std::vector<float> triangle = {-0.2f, -0.2f, 1, 0, 0.2f, 1, 0.2f, 0, 1};  // its front faces the centre
  EXPECT_GT(glsl_ltc::ltc_integral(triangle.data(), 3, valid, 0.04f, false), 0.0f);
  for (const glsl_ltc::Coefficients& bad :
       {glsl_ltc::Coefficients{nan, 0, 1, 0, 0.5f, 0.1f}, glsl_ltc::Coefficients{1, 0, infinity, 0, 0.5f, 0.1f},
        glsl_ltc::Coefficients{1, 2, 1, 1, 0.5f, 0.1f}, glsl_ltc::Coefficients{1, 0, 1, 0, nan, 0.1f}}) {
    EXPECT_EQ(glsl_ltc::ltc_integral(triangle.data(), 3, bad, 0.04f, false), 0.0f);
    float rgb[3];
    glsl_ltc::brdf_integral(triangle.data(), 3, bad, glsl_ltc::Material{0.25f, {0.04f, 0.04f, 0.04f}, {0.5f, 0.5f, 0.5f}},
                            false, rgb);
    // The specular term is dropped, the (exact) diffuse one kept.
    for (float value : rgb) EXPECT_EQ(value, 0.5f * glsl_ltc::form_factor(triangle.data(), 3));
  }
  EXPECT_EQ(glsl_ltc::ltc_integral(triangle.data(), 3, valid, nan, false), 0.0f);
  // The BRDF: bad alpha, NaN directions, directions below the horizon.
  const float up[3] = {0, 0, 1}, tilted[3] = {0.6f, 0, 0.8f}, below[3] = {0.6f, 0, -0.8f}, bad[3] = {nan, 0, 1};
  for (const float alpha : {0.0f, -0.5f, nan, infinity}) {
    EXPECT_EQ(glsl_ltc::specular_brdf(alpha, 0.04f, up, tilted), 0.0f);
    EXPECT_EQ(glsl_ltc::normal_distribution(alpha, up), 0.0f);
    EXPECT_EQ(glsl_ltc::masking_shadowing(alpha, up, tilted), 0.0f);
  }
  EXPECT_EQ(glsl_ltc::specular_brdf(0.3f, 0.04f, bad, tilted), 0.0f);
  EXPECT_EQ(glsl_ltc::specular_brdf(0.3f, 0.04f, up, below), 0.0f);
  EXPECT_EQ(glsl_ltc::smith_masking(0.3f, bad), 0.0f);
  const float nan_color[3] = {nan, 0.5f, 2.0f};
  const glsl_ltc::Material clamped = glsl_ltc::material_from_metallic_roughness(nan_color, nan, 2.0f);
  EXPECT_EQ(clamped.alpha, 1.0f);
  EXPECT_EQ(clamped.diffuse_albedo[0], 0.0f);
  EXPECT_EQ(clamped.diffuse_albedo[2], 1.0f);
  float axes[9];
  const float zero[3] = {0, 0, 0};
  EXPECT_EQ(glsl_ltc::shading_frame(zero, up, axes), 0.0f);
  for (float value : axes) EXPECT_TRUE(std::isfinite(value));
}

TEST(LtcGlslAsCpp, TextureCoordinatesAndTexels) {
  // Grid node k / 63 falls on the centre of texel k; outside the grid the coordinates clamp.
  for (int k = 0; k < 64; ++k) {
    float uv[2];
    const float s = static_cast<float>(shclip::ltc_grid_view_coordinate(k));
    glsl_ltc::table_uv(static_cast<float>(shclip::ltc_grid_roughness(k)), 1 - s * s, uv);
    EXPECT_NEAR(uv[0], (k + 0.5f) / 64, 2e-7f) << k;
    EXPECT_NEAR(uv[1], (k + 0.5f) / 64, 1e-5f) << k;  // sqrt(1 - (1 - s^2)) in float
  }
  float uv[2];
  glsl_ltc::table_uv(-1, 2, uv);
  EXPECT_EQ(uv[0], 0.5f / 64);
  EXPECT_EQ(uv[1], 0.5f / 64);
  glsl_ltc::table_uv(7, -3, uv);
  EXPECT_EQ(uv[0], 63.5f / 64);
  EXPECT_EQ(uv[1], 63.5f / 64);
  const float matrix_texel[4] = {1, 2, 3, 4}, albedo_texel[4] = {0.5f, 0.25f, 0, 0};
  const glsl_ltc::Coefficients c = glsl_ltc::coefficients_from_texels(matrix_texel, albedo_texel);
  EXPECT_EQ(c.m00, 1);
  EXPECT_EQ(c.m02, 2);
  EXPECT_EQ(c.m11, 3);
  EXPECT_EQ(c.m20, 4);
  EXPECT_EQ(c.magnitude, 0.5f);
  EXPECT_EQ(c.fresnel, 0.25f);
}

}  // namespace
