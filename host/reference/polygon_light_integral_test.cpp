// Tests of the reference's per-point light integral: the Lambert part against Lambert's closed form
// (whole and horizon-clipped lights), glossy points against a finer quadrature, sidedness, lights
// below the horizon, a view below the horizon, and bad input.
#include "polygon_light_integral.h"
#include "reference_renderer.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "reference_test_support.h"
#include "shclip/arvo_phong.h"
#include "shclip/errors.h"
#include "shclip/polygon_integrator.h"
#include "shclip/spherical_harmonic_product.h"
#include "shclip/spherical_polygon.h"

namespace shclip::host {
namespace {

using glm::dvec3;

const dvec3 kRadiance(10.0, 9.5, 9.0);

// A 1 m x 0.6 m quad light in the plane z = height, facing down (counter-clockwise seen from below).
PolygonLight ceiling_quad(double height, double x_offset = 0.0, bool two_sided = false) {
  return make_polygon_light("quad",
                            {{x_offset - 0.5, -0.3, height}, {x_offset - 0.5, 0.3, height},
                             {x_offset + 0.5, 0.3, height}, {x_offset + 0.5, -0.3, height}},
                            kRadiance, two_sided);
}

PolygonLight reversed_light(const PolygonLight& light, bool two_sided) {
  std::vector<dvec3> vertices = light.vertices;
  std::reverse(vertices.begin(), vertices.end());
  return make_polygon_light(light.name + " reversed", vertices, light.radiance, two_sided);
}

ShadingPoint point_at(const dvec3& position, const dvec3& normal, const dvec3& view, const Material& material) {
  return {position, normal, view, reference_brdf_material(material)};
}

// Checks that the difference between the integrals with a grey and a black base colour (only the
// Lambert term differs) is base_colour / pi * L * (Lambert's projected solid angle of `polygon`),
// within the two error estimates (and the rounding of the double results).
void expect_lambert_part(const PolygonLight& light, const dvec3& position, const dvec3& normal, const dvec3& view,
                         const std::vector<dvec3>& visible_polygon) {
  const float albedo = 0.8f;
  const LightIntegral grey = integrate_polygon_light(light, point_at(position, normal, view, testing::grey_dielectric(albedo, 0.6f)));
  const LightIntegral black = integrate_polygon_light(light, point_at(position, normal, view, testing::grey_dielectric(0.0f, 0.6f)));
  const double form_factor = testing::projected_solid_angle(visible_polygon, position, normal);
  ASSERT_GT(form_factor, 0.0);
  for (int c = 0; c < 3; ++c) {
    const double expected = albedo / std::numbers::pi * light.radiance[c] * form_factor;
    const double tolerance = grey.error_estimate + black.error_estimate + 1e-14 * grey.radiance[c];
    EXPECT_NEAR(grey.radiance[c] - black.radiance[c], expected, tolerance) << "channel " << c;
  }
  // The estimates are small: the stated accuracy of the reference (README.md).
  EXPECT_LE(grey.error_estimate, testing::kLargestRelativeErrorEstimate * grey.radiance.r);
}

TEST(PolygonLightIntegral, LambertPartMatchesLambertsFormulaForLightsAboveTheHorizon) {
  const dvec3 up(0, 0, 1);
  expect_lambert_part(ceiling_quad(2.0), dvec3(0.0), up, dvec3(0.3, 0.1, 1.0), ceiling_quad(2.0).vertices);
  expect_lambert_part(ceiling_quad(1.0, 1.5), dvec3(0.0), up, dvec3(-0.6, 0.2, 0.5), ceiling_quad(1.0, 1.5).vertices);
  // A tilted normal, the light still wholly above the tangent plane.
  const dvec3 tilted = glm::normalize(dvec3(0.3, -0.2, 1.0));
  expect_lambert_part(ceiling_quad(0.7, 0.4), dvec3(0.1, 0.0, 0.0), tilted, dvec3(0.0, 0.4, 1.0),
                      ceiling_quad(0.7, 0.4).vertices);
}

// A band-limited emitter (profile E about the light's normal): the Lambert part, grey minus
// black, is albedo / pi * L * integral over the light of E(-l . n_light) cos(theta); with the light
// above the horizon cos(theta) = z = sqrt(4 pi / 3) y_10 is band-limited, so the integral is the SH
// product of z and E (shclip/spherical_harmonic_product.h) against the polygon's basis integrals:
// an independent route to the reference's quadrature.
TEST(PolygonLightIntegral, ABandLimitedEmitterMatchesTheShProductOfCosineAndProfile) {
  const std::vector<double> profile = {1.0, 0.9, 0.35};  // >= 0 on the front hemisphere
  for (const double x_offset : {0.0, 1.2}) {
    PolygonLight light = ceiling_quad(1.0, x_offset);
    light.emission_profile = profile;
    const dvec3 position(0.0), normal(0, 0, 1), view(0.3, 0.1, 1.0);
    const float albedo = 0.8f;
    const LightIntegral grey = integrate_polygon_light(light, point_at(position, normal, view, testing::grey_dielectric(albedo, 0.6f)));
    const LightIntegral black = integrate_polygon_light(light, point_at(position, normal, view, testing::grey_dielectric(0.0f, 0.6f)));

    const int emission_order = 3, product_order = emission_order + 1;
    std::vector<double> cosine(4, 0.0);
    cosine[2] = std::sqrt(4.0 * std::numbers::pi / 3.0);
    std::vector<double> emission(9), product(16), basis(16);
    const Vector3<double> axis{-light.front_normal.x, -light.front_normal.y, -light.front_normal.z};
    rotated_zonal_coefficients(profile.data(), emission_order, axis, emission.data());
    multiply_spherical_harmonics(cosine.data(), 2, emission.data(), emission_order, product.data(), product_order);
    std::vector<Vector3<double>> directions;
    for (const dvec3& v : light.vertices) directions.push_back({v.x - position.x, v.y - position.y, v.z - position.z});
    project_polygon_onto_spherical_harmonics(make_spherical_polygon<double>(directions), product_order, basis.data());
    double integral = 0.0;
    for (int k = 0; k < 16; ++k) integral += product[static_cast<std::size_t>(k)] * basis[static_cast<std::size_t>(k)];
    for (int c = 0; c < 3; ++c) {
      const double expected = albedo / std::numbers::pi * light.radiance[c] * integral;
      EXPECT_NEAR(grey.radiance[c] - black.radiance[c], expected,
                  grey.error_estimate + black.error_estimate + 1e-12 * expected)
          << "offset " << x_offset << ", channel " << c;
    }
    // The profile matters: the uniform light gives another value.
    const LightIntegral uniform = integrate_polygon_light(ceiling_quad(1.0, x_offset), point_at(position, normal, view, testing::grey_dielectric(albedo, 0.6f)));
    EXPECT_GT(std::abs(uniform.radiance.r - grey.radiance.r), 0.1 * grey.radiance.r);
  }
}

TEST(PolygonLightIntegral, LambertPartMatchesLambertsFormulaForALightCutByTheHorizon) {
  // A wall light in the plane x = 1 facing -x (towards the point), reaching from z = -0.5 to 0.7:
  // the part below the point's tangent plane z = 0 is cut off.
  const PolygonLight wall = make_polygon_light(
      "wall", {{1.0, -0.4, -0.5}, {1.0, -0.4, 0.7}, {1.0, 0.4, 0.7}, {1.0, 0.4, -0.5}}, kRadiance, false);
  const dvec3 position(0.0), normal(0, 0, 1);
  ASSERT_GT(glm::dot(wall.front_normal, position - wall.centroid), 0.0);
  expect_lambert_part(wall, position, normal, dvec3(-0.5, 0.1, 0.8), testing::clip_planar_polygon(wall.vertices, position, normal));
  // And with a tilted normal, the cut then runs diagonally across the light.
  const dvec3 tilted = glm::normalize(dvec3(-0.2, 0.3, 1.0));
  expect_lambert_part(wall, position, tilted, dvec3(-0.5, 0.1, 0.8), testing::clip_planar_polygon(wall.vertices, position, tilted));
}

// Glossy and rough points of both kinds against the same integral with a 1000 times tighter
// tolerance and a deeper subdivision limit: the difference stays within the stated accuracy, and
// the error estimates within the stated bound.
TEST(PolygonLightIntegral, AgreesWithAFinerQuadratureOnGlossyPoints) {
  const ground_truth::QuadratureOptions finer = finer_quadrature_options();
  const std::vector<Material> materials = {
      make_metallic_roughness_material("silver", glm::vec3(0.95f, 0.93f, 0.88f), 1.0f, 0.1f, false),
      make_metallic_roughness_material("gold", glm::vec3(1.0f, 0.766f, 0.336f), 1.0f, 0.3f, false),
      make_metallic_roughness_material("plastic", glm::vec3(0.15f, 0.25f, 0.8f), 0.0f, 0.5f, false)};
  const PolygonLight light = ceiling_quad(2.0, 0.3);
  // Views that put the mirror direction inside the light, on its edge and outside it.
  const std::vector<dvec3> views = {{-0.3, 0.0, 2.0}, {-0.5, 0.3, 2.0}, {0.8, 0.0, 1.0}, {0.0, -1.0, 0.2}};
  for (const Material& material : materials) {
    for (const dvec3& view : views) {
      const ShadingPoint point = point_at(dvec3(0.0), dvec3(0, 0, 1), view, material);
      const LightIntegral reference = integrate_polygon_light(light, point);
      const LightIntegral fine = integrate_polygon_light(light, point, finer);
      ASSERT_GT(reference.radiance.r, 0.0);
      const double largest = std::max({fine.radiance.r, fine.radiance.g, fine.radiance.b});
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(reference.radiance[c], fine.radiance[c], testing::kStatedRelativeAccuracy * largest)
            << material.name << ", view " << view.x << " " << view.y << " " << view.z << ", channel " << c;
      }
      EXPECT_LE(reference.error_estimate, testing::kLargestRelativeErrorEstimate * largest) << material.name;
      EXPECT_LE(fine.error_estimate, 1e-3 * testing::kStatedRelativeAccuracy * largest) << material.name;
    }
  }
}

TEST(PolygonLightIntegral, OneSidedLightsGiveZeroFromBehindAndTwoSidedOnesTheFacingOrientation) {
  const Material material = testing::grey_dielectric(0.5f, 0.4f);
  // The point above a floor light facing down: it sees the light's back.
  const PolygonLight one_sided = ceiling_quad(-1.0);
  const ShadingPoint above = point_at(dvec3(0.2, 0.0, 0.0), dvec3(0, 0, -1), dvec3(0.3, 0.0, -1.0), material);
  const LightIntegral back = integrate_polygon_light(one_sided, above);
  EXPECT_EQ(back.radiance, dvec3(0.0));
  EXPECT_EQ(back.integrand_evaluations, 0);
  // The same light two-sided: exactly what a one-sided light with the reversed vertex order (whose
  // front faces the point) gives.
  const LightIntegral two_sided = integrate_polygon_light(ceiling_quad(-1.0, 0.0, true), above);
  const LightIntegral facing = integrate_polygon_light(reversed_light(one_sided, false), above);
  EXPECT_GT(two_sided.radiance.r, 0.0);
  EXPECT_EQ(two_sided.radiance, facing.radiance);
  // From the front, one- and two-sided lights agree exactly.
  const ShadingPoint below = point_at(dvec3(0.2, 0.0, -2.0), dvec3(0, 0, 1), dvec3(0.3, 0.0, 1.0), material);
  EXPECT_EQ(integrate_polygon_light(one_sided, below).radiance,
            integrate_polygon_light(ceiling_quad(-1.0, 0.0, true), below).radiance);
  // Mirror symmetry: the back of the two-sided light seen from `above` is the mirror image of its
  // front seen from `below` (the configuration reflected in the plane z = -1).
  const LightIntegral front = integrate_polygon_light(one_sided, below);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(two_sided.radiance[c], front.radiance[c], two_sided.error_estimate + front.error_estimate);
}

TEST(PolygonLightIntegral, LightsBelowTheHorizonOrEdgeOnGiveZero) {
  const Material material = testing::grey_dielectric(0.5f, 0.4f);
  // A light under the surface, facing up towards the point: wholly below its horizon.
  const LightIntegral below = integrate_polygon_light(
      reversed_light(ceiling_quad(-1.0), false), point_at(dvec3(0.0), dvec3(0, 0, 1), dvec3(0, 0.2, 1), material));
  EXPECT_EQ(below.radiance, dvec3(0.0));
  EXPECT_EQ(below.integrand_evaluations, 0);
  // A light whose plane holds the point (seen edge-on, zero solid angle).
  const LightIntegral edge_on =
      integrate_polygon_light(ceiling_quad(0.0, 3.0, true), point_at(dvec3(0.0), dvec3(0, 1, 0), dvec3(0, 1, 1), material));
  EXPECT_EQ(edge_on.radiance, dvec3(0.0));
}

TEST(PolygonLightIntegral, AViewBelowTheHorizonGivesZero) {
  // With interpolated normals the view can fall below the shading normal's horizon: the shared
  // BRDF is 0 there.
  const LightIntegral result = integrate_polygon_light(
      ceiling_quad(2.0), point_at(dvec3(0.0), dvec3(0, 0, 1), dvec3(1.0, 0.0, -0.01), testing::grey_dielectric(0.5f, 0.4f)));
  EXPECT_EQ(result.radiance, dvec3(0.0));
  EXPECT_EQ(result.integrand_evaluations, 0);
}

TEST(PolygonLightIntegral, RejectsBadNormalsViewsAndMirrorMaterials) {
  const ShadingPoint good = point_at(dvec3(0.0), dvec3(0, 0, 1), dvec3(0, 0, 1), testing::grey_dielectric(0.5f, 0.4f));
  ShadingPoint bad = good;
  bad.normal = dvec3(0.0);
  EXPECT_THROW(integrate_polygon_light(ceiling_quad(2.0), bad), InvalidInput);
  bad = good;
  bad.view_direction = dvec3(NAN, 0, 1);
  EXPECT_THROW(integrate_polygon_light(ceiling_quad(2.0), bad), InvalidInput);
  try {
    reference_brdf_material(make_metallic_roughness_material("mirror", glm::vec3(1.0f), 1.0f, 0.0f, false));
    FAIL() << "a roughness-0 material was accepted";
  } catch (const InvalidInput& error) {
    EXPECT_NE(std::string(error.what()).find("material 'mirror'"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("roughness"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace shclip::host

namespace shclip::host {
namespace {

// The phong BRDF against Arvo's closed form (cpu_reference/arvo_phong.h, an independent method):
// f0 times the Phong lobe's brdf_times_cosine plus the Lambert part (the n = 0 lobe is Lambert's
// 1/pi), per channel, for exponents from broad to sharp, with the light whole and cut by the horizon.
TEST(PolygonLightIntegral, PhongBrdfMatchesArvosClosedForm) {
  const Material material = make_metallic_roughness_material("phong", glm::vec3(0.9f, 0.5f, 0.2f), 0.3f, 0.0f, false, 40.0f);
  const GgxMaterial<long double> parameters = reference_brdf_material(material, ReferenceBrdf::phong);
  for (const int exponent : {0, 1, 10, 100, 1000})
    for (const dvec3 position : {dvec3(0.2, 0.1, 0.0), dvec3(0.0, 0.0, 0.9)}) {
      const PolygonLight light = ceiling_quad(1.0, 0.3);
      const dvec3 normal = glm::normalize(dvec3(0.3, 0.0, 1.0));
      // The view whose mirror direction points at the light's centre (a peak on the light).
      const dvec3 to_light = glm::normalize(light.centroid - position);
      const dvec3 view = 2.0 * glm::dot(to_light, normal) * normal - to_light;
      ShadingPoint point{position, normal, view, parameters, ReferenceBrdf::phong, exponent};
      const LightIntegral reference = integrate_polygon_light(light, point);

      std::vector<Vector3<double>> directions;
      for (const dvec3& v : light.vertices) directions.emplace_back(v.x - position.x, v.y - position.y, v.z - position.z);
      const auto polygon = make_spherical_polygon<double>(std::span<const Vector3<double>>(directions));
      const Vector3<double> n(normal.x, normal.y, normal.z);
      const dvec3 mirror = 2.0 * glm::dot(view, normal) * normal - view;
      const Vector3<double> r(mirror.x, mirror.y, mirror.z);
      const double lobe = integrate_phong_over_polygon_light(polygon, n, r, exponent, LightSidedness::one_sided)
                              .brdf_times_cosine;
      const double lambert = integrate_phong_over_polygon_light(polygon, n, n, 0, LightSidedness::one_sided)
                                 .brdf_times_cosine;
      ASSERT_GT(reference.radiance.r, 0.0);
      for (int c = 0; c < 3; ++c) {
        const double expected = light.radiance[c] * (static_cast<double>(parameters.f0[c]) * lobe +
                                                     static_cast<double>(parameters.diffuse_albedo[c]) * lambert);
        EXPECT_NEAR(reference.radiance[c], expected, reference.error_estimate + 1e-9 * expected)
            << "n = " << exponent << ", channel " << c << ", z = " << position.z;
      }
    }
}

}  // namespace
}  // namespace shclip::host
