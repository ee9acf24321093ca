// Tests of the reference's portals: the generic directional-radiance integral against a polygon
// light (a constant environment), a known SH environment against the SH product route (the
// environment's product matrix, Belcour et al. 2018, Eq. 13-14, times the cosine's SH vector,
// integrated by the library's polygon projection), one-sidedness, a rendered portal scene.
#include "portal_integral.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "environment_projection.h"
#include "gltf_scene_loader.h"
#include "reference_renderer.h"
#include "shclip/horizon_clipping.h"
#include "shclip/polygon_integrator.h"
#include "shclip/spherical_harmonic_product.h"
#include "shclip/spherical_polygon.h"

namespace shclip::host {
namespace {

using glm::dvec3;

// A 1 m x 0.8 m window in the plane y = 1.5, facing down (counter-clockwise seen from below).
const std::vector<dvec3> kWindow = {{-0.5, 1.5, -0.4}, {0.5, 1.5, -0.4}, {0.5, 1.5, 0.4}, {-0.5, 1.5, 0.4}};

ShadingPoint floor_point(dvec3 position, dvec3 normal, GgxMaterial<long double> material,
                         ReferenceBrdf brdf = ReferenceBrdf::ggx) {
  ShadingPoint point;
  point.position = position;
  point.normal = normal;
  point.view_direction = dvec3(0.3, 1.0, 0.8);
  point.material = material;
  point.brdf = brdf;
  return point;
}

GgxMaterial<long double> glossy_material() {
  GgxMaterial<long double> material;
  material.alpha = 0.2L;
  material.f0 = {0.5L, 0.4L, 0.3L};
  material.diffuse_albedo = {0.3L, 0.5L, 0.7L};
  return material;
}

// A constant environment L through the window is a diffuse light of radiance L with the
// window's polygon: the same integrand, value for value.
TEST(PortalIntegral, AConstantEnvironmentIsADiffuseLightOfTheSamePolygon) {
  const dvec3 radiance(1.5, 2.0, 0.7);
  const PolygonLight light = make_polygon_light("window", kWindow, radiance, false);
  for (const dvec3& position : {dvec3(0.0, 0.0, 0.0), dvec3(1.3, 0.2, -0.7), dvec3(-2.0, 1.0, 0.5)})
    for (const dvec3& normal : {dvec3(0, 1, 0), glm::normalize(dvec3(0.6, 1.0, -0.2))}) {
      const ShadingPoint point = floor_point(position, normal, glossy_material());
      const LightIntegral expected = integrate_polygon_light(light, point);
      const LightIntegral integral = integrate_directional_radiance_over_polygon(
          light.vertices, light.front_normal, point, [&](const dvec3&) { return radiance; });
      ASSERT_GT(expected.radiance.x, 0.0);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(integral.radiance[c], expected.radiance[c], 1e-12 * expected.radiance[c]);
    }
  // Behind the window's plane (above it) nothing comes through: a portal is one-sided.
  const ShadingPoint above = floor_point({0.0, 2.0, 0.0}, {0, -1, 0}, glossy_material());
  EXPECT_EQ(integrate_directional_radiance_over_polygon(kWindow, light.front_normal, above,
                                                        [&](const dvec3&) { return radiance; })
                .radiance,
            dvec3(0.0));
}

// A Lambert surface (the phong BRDF with f0 = 0: albedo / pi exactly) under an order-4 SH
// environment: the integrand (albedo / pi) (n . l) L(l) is band-limited to order 5, so its
// integral over the clipped window is exactly sum_k g_k p_k with g = (L) c the environment's
// product matrix times the SH vector c of n . l, and p the window's basis integrals (world frame).
TEST(PortalIntegral, AShEnvironmentMatchesTheShProductRoute) {
  const int order = 4;
  std::mt19937 generator(17);
  std::uniform_real_distribution<double> value(-0.4, 0.4);
  EnvironmentProjection environment{order, std::vector<glm::dvec3>(16)};
  for (glm::dvec3& c : environment.coefficients) c = {value(generator), value(generator), value(generator)};
  environment.coefficients[0] += dvec3(6.0);
  GgxMaterial<long double> lambert;
  lambert.f0 = {0.0L, 0.0L, 0.0L};
  lambert.diffuse_albedo = {0.8L, 0.6L, 0.4L};
  // The second point's horizon crosses the window, so the clipping is exercised.
  const std::pair<dvec3, dvec3> cases[] = {{dvec3(0.1, 0.0, 0.2), glm::normalize(dvec3(0.3, 1.0, 0.2))},
                                           {dvec3(0.2, 0.5, 0.0), glm::normalize(dvec3(1.0, 0.3, 0.0))}};
  for (const auto& [position, normal] : cases) {
    const ShadingPoint point = floor_point(position, normal, lambert, ReferenceBrdf::phong);
    const LightIntegral integral = integrate_directional_radiance_over_polygon(
        kWindow, dvec3(0, -1, 0), point, [&](const dvec3& w) { return environment.radiance(w); },
        reference_quadrature_options());
    // The SH route.
    const double zonal[2] = {0.0, 1.0};  // P_1(n . l) = n . l
    std::vector<double> cosine(4);
    rotated_zonal_coefficients<double>(zonal, 2, Vector3<double>(normal.x, normal.y, normal.z), cosine.data());
    std::vector<Vector3<double>> directions;
    for (const dvec3& vertex : kWindow) directions.emplace_back(vertex.x - position.x, vertex.y - position.y, vertex.z - position.z);
    const SphericalPolygon<double> visible = clip_polygon_to_hemisphere(
        make_spherical_polygon<double>(std::span<const Vector3<double>>(directions)), Vector3<double>(normal.x, normal.y, normal.z));
    const int product_order = order + 1;
    std::vector<double> basis(static_cast<std::size_t>(product_order * product_order));
    project_polygon_onto_spherical_harmonics(visible, product_order, basis.data());
    for (int c = 0; c < 3; ++c) {
      const std::vector<double> matrix =
          spherical_harmonic_product_matrix(projection_channel(environment, c), order, product_order, 2);
      double expected = 0;
      for (std::size_t k = 0; k < basis.size(); ++k)
        for (std::size_t i = 0; i < cosine.size(); ++i) expected += matrix[k * 4 + i] * cosine[i] * basis[k];
      expected *= static_cast<double>(lambert.diffuse_albedo[c]) / std::numbers::pi;
      std::printf("point (%g, %g, %g) channel %d: quadrature %.12g, SH product route %.12g\n", position.x, position.y,
                  position.z, c, integral.radiance[c], expected);
      ASSERT_GT(expected, 0.0);
      EXPECT_NEAR(integral.radiance[c], expected, 1e-8 * expected);
    }
  }
}

// portal_window (the sky through a skylight) rendered by the reference: its portal pixels against
// the finer quadrature (finer_portal_quadrature_options), the map's bilinear radiance only
// continuous, so the accuracy is what the looser portal tolerance reaches.
TEST(PortalIntegral, ThePortalSceneAgreesWithTheFinerQuadrature) {
  const Scene scene = load_gltf_scene(std::string(SHCLIP_SCENES_DIRECTORY) + "/portal_window.gltf").scene;
  const GBuffer gbuffer = render_gbuffer(scene, 32, 18);
  const ReferenceRender render = render_reference(scene, gbuffer);
  const FinerQuadratureCheck check = check_against_finer_quadrature(scene, gbuffer, render, 6);
  std::printf("%d surface pixels, max relative error estimate %.3g; against the finer quadrature on %d: max "
              "relative difference %.3g, %d outside the estimates\n",
              render.surface_pixels, render.max_relative_error_estimate, check.pixels_checked,
              check.max_relative_difference, check.pixels_outside_estimates);
  EXPECT_GT(render.surface_pixels, 300);
  EXPECT_EQ(check.pixels_checked, 6);
  // Measured: estimates up to 1.51e-5 of a pixel, differences up to 5.2e-6, none outside the
  // estimates.
  EXPECT_LT(render.max_relative_error_estimate, 3e-5);
  EXPECT_LT(check.max_relative_difference, 2e-5);
  EXPECT_EQ(check.pixels_outside_estimates, 0);
}

}  // namespace
}  // namespace shclip::host
