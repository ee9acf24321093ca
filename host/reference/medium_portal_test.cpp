// Portals in a medium in the CPU reference (medium_scattering.h, portal_integral.h; Belcour et al.
// 2018, Sec. 5.1, Eq. 16): the environment seen through a portal, scattered along the eye rays and
// attenuated to the surfaces as at the portal's centre, against independent routes:
//   - a constant environment through a one-sided portal is a one-sided diffuse light of that
//     radiance over the same polygon in the same medium (the same quadratures, value for value);
//   - an order-3 SH environment: Phi_P by the SH product route, the phase lobe's SH vector about
//     the eye ray times the environment's (the triple products of shclip/spherical_harmonic_product.h)
//     integrated by the library's polygon projection, sharing no code with the quadrature;
//   - one-sidedness.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>
#include <random>
#include <span>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "environment_map.h"
#include "environment_projection.h"
#include "gltf_scene_loader.h"
#include "image_files.h"
#include "medium_scattering.h"
#include "portal_integral.h"
#include "reference_renderer.h"
#include "shclip/polygon_integrator.h"
#include "shclip/spherical_harmonic_product.h"
#include "shclip/spherical_polygon.h"
#include "shclip/zonal_lobes.h"

namespace shclip::host {
namespace {

using glm::dvec3;

// fog_quad (one one-sided 1 m x 1 m quad light over a floor, in fog) and the same scene with the
// light replaced by a portal of the same polygon showing `environment_path`.
struct LightAndPortalScenes {
  Scene light, portal;
};
LightAndPortalScenes fog_light_and_portal_scenes(const HomogeneousMedium& medium) {
  LightAndPortalScenes scenes;
  scenes.light = load_gltf_scene(std::string(SHCLIP_SCENES_DIRECTORY) + "/fog_quad.gltf").scene;
  scenes.light.medium = medium;
  EXPECT_EQ(scenes.light.lights.size(), 1u);
  EXPECT_FALSE(scenes.light.lights[0].two_sided);
  scenes.portal = scenes.light;
  PolygonPortal portal;
  portal.name = "window";
  portal.vertices = scenes.light.lights[0].vertices;
  portal.front_normal = scenes.light.lights[0].front_normal;
  portal.environment_path = "in memory";
  scenes.portal.lights.clear();
  scenes.portal.portals.push_back(portal);
  return scenes;
}

// A lighting of one portal by one environment: a constant map of `radiance`, or an SH projection.
PortalLighting constant_lighting(const dvec3& radiance) {
  RgbImage image(8, 4);
  for (std::size_t i = 0; i < image.values.size(); ++i) image.values[i] = static_cast<float>(radiance[i % 3]);
  PortalLighting lighting;
  lighting.environments.maps.push_back(make_environment_map(image, "constant"));
  lighting.environments.map_of_portal = {0};
  return lighting;
}

// A constant environment L through the portal equals the diffuse light of radiance L: in-scattered
// radiance along eye rays to 1e-12 (relative), and rendered images (surface: the portal's
// attenuated integral; medium: in-scattering) pixel for pixel to float rounding. Henyey-Greenstein
// g = 0.7 makes the light's phase integral take the ground truth's quadrature (not the library's
// order-40 route), and the light's quadratures are given the portals' tolerance, so both sides run
// the same quadratures on the same integrand up to the factor L.
TEST(MediumPortal, AConstantEnvironmentIsADiffuseLightOfTheSamePolygonInTheSameMedium) {
  const HomogeneousMedium medium = make_homogeneous_medium(0.3, dvec3(0.8, 0.6, 0.9), PhaseFunctionKind::henyey_greenstein, 0.7);
  ASSERT_FALSE(phase_integral_uses_library(medium));
  LightAndPortalScenes scenes = fog_light_and_portal_scenes(medium);
  const dvec3 radiance(1.5, 2.0, 0.75);  // exact in float (the map's pixels)
  scenes.light.lights[0].radiance = radiance;
  const PortalLighting lighting = constant_lighting(radiance);
  MediumQuadratureOptions options;
  options.distance_panels = 8;
  options.angular = options.portal_angular;
  const AxisAlignedBox region = medium_region(scenes.light);
  int compared = 0;
  for (const dvec3& origin : {dvec3(0.0, 0.5, 3.0), dvec3(1.0, 1.0, 1.0)})
    for (const dvec3& target : {dvec3(0.0, 0.0, 0.0), dvec3(0.3, 1.6, 0.2), dvec3(-2.0, 0.1, -3.0)}) {
      const dvec3 direction = glm::normalize(target - origin);
      const auto segment = ray_segment_in_box(region, origin, direction, glm::length(target - origin));
      ASSERT_TRUE(segment.has_value());
      const InscatteredRadiance expected = inscattered_radiance(scenes.light, medium, origin, direction, *segment, options);
      const InscatteredRadiance through_portal =
          inscattered_radiance(scenes.portal, medium, origin, direction, *segment, options, &lighting);
      ASSERT_GT(expected.radiance.y, 0.0);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(through_portal.radiance[c], expected.radiance[c], 1e-12 * expected.radiance[c]) << c;
      ++compared;
    }
  EXPECT_EQ(compared, 6);

  // Rendered at 12 x 7: the portal scene's pixels equal the light scene's except where the camera
  // sees the light (camera rays do not see portals). The renderer loads the map from its file.
  const std::string map_path = testing::TempDir() + "/medium_portal_constant.exr";
  write_exr_image(map_path, lighting.environments.maps[0].image);
  scenes.portal.portals[0].environment_path = map_path;
  ReferenceRenderOptions render_options;
  render_options.medium = options;
  render_options.quadrature = render_options.portal_quadrature;
  const ReferenceRender light_image = render_reference(scenes.light, 12, 7, render_options);
  const ReferenceRender portal_image = render_reference(scenes.portal, 12, 7, render_options);
  int surface = 0, background = 0;
  for (std::size_t pixel = 0; pixel < light_image.pixel_kind.size(); ++pixel) {
    if (light_image.pixel_kind[pixel] == PixelKind::emitter) continue;
    EXPECT_EQ(portal_image.pixel_kind[pixel], light_image.pixel_kind[pixel]);
    surface += light_image.pixel_kind[pixel] == PixelKind::surface;
    background += light_image.pixel_kind[pixel] == PixelKind::background;
    for (int c = 0; c < 3; ++c) {
      const float expected = light_image.radiance.values[pixel * 3 + static_cast<std::size_t>(c)];
      EXPECT_NEAR(portal_image.radiance.values[pixel * 3 + static_cast<std::size_t>(c)], expected, 2e-7f * expected)
          << "pixel " << pixel << " channel " << c;
    }
  }
  EXPECT_GT(surface, 20);
  EXPECT_GT(background, 0);
}

// An order-3 SH environment through a 1 m x 0.8 m window (y = 1.5, facing down): Phi_P by the
// reference's quadrature (tightened to the surfaces' tolerance) against the SH product route: the
// Henyey-Greenstein lobe (g = 0.2) truncated at order 14 (its moments g^l: the tail below 1e-9 of
// the lobe), rotated to the eye ray's direction, times the environment (an order-16 product, exact),
// integrated over the window by the library's projection. A point above the window sees nothing.
TEST(MediumPortal, AnShEnvironmentMatchesTheShProductRoute) {
  const int environment_order = 3, phase_order = 14, product_order = phase_order + environment_order - 1;
  const HomogeneousMedium medium = make_homogeneous_medium(0.2, dvec3(0.8), PhaseFunctionKind::henyey_greenstein, 0.2);
  Scene scene;
  PolygonPortal window;
  window.name = "window";
  window.vertices = {{-0.5, 1.5, -0.4}, {0.5, 1.5, -0.4}, {0.5, 1.5, 0.4}, {-0.5, 1.5, 0.4}};
  window.front_normal = {0.0, -1.0, 0.0};
  scene.portals.push_back(window);
  std::mt19937 generator(23);
  std::uniform_real_distribution<double> value(-0.5, 0.5);
  EnvironmentProjection environment{environment_order, std::vector<dvec3>(9)};
  for (dvec3& c : environment.coefficients) c = {value(generator), value(generator), value(generator)};
  environment.coefficients[0] += dvec3(5.0);
  PortalLighting lighting;
  lighting.environments.map_of_portal = {0};
  lighting.environment_order = environment_order;
  lighting.projections = {environment};

  std::vector<double> lobe(phase_order);
  zonal_lobe_coefficients(phase_lobe_shape(medium), phase_order, lobe.data());
  for (int l = 0; l < phase_order; ++l) lobe[static_cast<std::size_t>(l)] *= std::sqrt((2.0 * l + 1.0) / (4.0 * std::numbers::pi));
  const std::pair<dvec3, dvec3> cases[] = {{dvec3(0.1, 0.0, 0.2), glm::normalize(dvec3(0.3, 1.0, 0.2))},
                                           {dvec3(0.9, 1.2, -0.3), glm::normalize(dvec3(-1.0, 0.1, 0.4))},
                                           {dvec3(-0.2, 1.45, 0.1), glm::normalize(dvec3(0.0, -1.0, 0.3))}};
  for (const auto& [point, direction] : cases) {
    const PortalPhaseIntegral quadrature =
        portal_phase_integral(medium, scene, lighting, 0, point, direction, reference_quadrature_options());
    std::vector<double> phase(static_cast<std::size_t>(phase_order * phase_order));
    rotated_zonal_coefficients<double>(lobe.data(), phase_order, Vector3<double>(direction.x, direction.y, direction.z),
                                       phase.data());
    std::vector<Vector3<double>> vertices;
    for (const dvec3& v : window.vertices) vertices.emplace_back(v.x - point.x, v.y - point.y, v.z - point.z);
    std::vector<double> basis(static_cast<std::size_t>(product_order * product_order));
    project_polygon_onto_spherical_harmonics(make_spherical_polygon<double>(std::span<const Vector3<double>>(vertices)),
                                             product_order, basis.data());
    for (int c = 0; c < 3; ++c) {
      const std::vector<double> channel = projection_channel(environment, c);
      std::vector<double> product(basis.size());
      multiply_spherical_harmonics(phase.data(), phase_order, channel.data(), environment_order, product.data(),
                                   product_order);
      double expected = 0.0;
      for (std::size_t k = 0; k < basis.size(); ++k) expected += product[k] * basis[k];
      std::printf("point (%g, %g, %g) channel %d: quadrature %.12g, SH product route %.12g\n", point.x, point.y, point.z,
                  c, quadrature.value[c], expected);
      ASSERT_GT(expected, 0.0);
      EXPECT_NEAR(quadrature.value[c], expected, 1e-8 * expected);
    }
  }
  // One-sided: above the window (behind its plane) nothing comes through.
  EXPECT_EQ(portal_phase_integral(medium, scene, lighting, 0, {0.0, 2.0, 0.0}, {0.0, -1.0, 0.0}).value, dvec3(0.0));
}

}  // namespace
}  // namespace shclip::host
