// The medium's CPU reference (medium_scattering.h, reference_renderer.h) against independent
// computations on the fog scene (assets/scenes/fog_quad.gltf: one 1 m x 1 m quad light 1.5 m over
// an 8 m x 8 m floor, Henyey-Greenstein fog with g = 0.5, extinction 0.15 / m, albedo 0.8):
//   - brute force: a midpoint rule of 4000 steps along the ray and, at each step, the light's
//     solid angle integrated as an AREA integral over the quad (p(w . d) cos_light / r^2 dA,
//     composite 4-point Gauss-Legendre on 16 x 16 panels; near the light, in polar coordinates
//     about the foot of the perpendicular), sharing no code with the reference's routes;
//   - the library's SH route (shclip::integrate_zonal_lobe_over_polygon, order 40 in double,
//     the route the OpenGL renderer runs in float) for the phase integral at single points;
//   - the zero-extinction limit: the no-medium image.
#include "medium_scattering.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "camera_rays.h"
#include "gbuffer.h"
#include "gltf_scene_loader.h"
#include "reference_renderer.h"
#include "shclip/polygon_integrator.h"
#include "shclip/spherical_polygon.h"

namespace shclip::host {
namespace {

const std::string kScenes = SHCLIP_SCENES_DIRECTORY;

Scene fog_scene() { return load_gltf_scene(kScenes + "/fog_quad.gltf").scene; }

// The 4-point Gauss-Legendre rule on [0, 1] (the test's own copy of the closed form).
void gauss_rule(double nodes[4], double weights[4]) {
  const double a = std::sqrt(3.0 / 7.0 - 2.0 / 7.0 * std::sqrt(1.2)), b = std::sqrt(3.0 / 7.0 + 2.0 / 7.0 * std::sqrt(1.2));
  const double wa = (18.0 + std::sqrt(30.0)) / 36.0, wb = (18.0 - std::sqrt(30.0)) / 36.0;
  const double x[4] = {-b, -a, a, b}, w[4] = {wb, wa, wa, wb};
  for (int i = 0; i < 4; ++i) {
    nodes[i] = 0.5 * (x[i] + 1.0);
    weights[i] = 0.5 * w[i];
  }
}

// Integral over the quad light (a parallelogram v0 + u (v1 - v0) + v (v3 - v0)) of p(w . d) times
// the light's transmittance (exact: exp(-sigma_t r); else at the centre), as an area integral.
double area_phase_integral(const HomogeneousMedium& medium, const PolygonLight& light, const glm::dvec3& x,
                           const glm::dvec3& d, bool exact) {
  const glm::dvec3 origin = light.vertices[0], edge_u = light.vertices[1] - origin, edge_v = light.vertices[3] - origin;
  const double area = glm::length(glm::cross(edge_u, edge_v));
  constexpr int kPanels = 16;
  double nodes[4], weights[4];
  gauss_rule(nodes, weights);
  double sum = 0.0;
  for (int pu = 0; pu < kPanels; ++pu)
    for (int pv = 0; pv < kPanels; ++pv)
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          const double u = (pu + nodes[i]) / kPanels, v = (pv + nodes[j]) / kPanels;
          const glm::dvec3 y = origin + u * edge_u + v * edge_v;
          const double r = glm::length(y - x);
          const glm::dvec3 w = (y - x) / r;
          const double solid_angle_per_area = std::fabs(glm::dot(light.front_normal, w)) / (r * r);
          const double transmittance = std::exp(-medium.extinction * (exact ? r : glm::length(x - light.centroid)));
          sum += weights[i] * weights[j] * area / (kPanels * kPanels) * solid_angle_per_area *
                 phase_function(medium, glm::dot(w, d)) * transmittance;
        }
  return sum;
}

// The same in polar coordinates about the foot f of the perpendicular from x on the light's plane,
// for f inside the (convex) light: w = cos(theta) (-m) + sin(theta) u(phi), dw = sin(theta) dtheta
// dphi, theta from 0 to atan(rho(phi) / h), rho(phi) the distance from f to the outline along u(phi);
// phi split at the vertices' angles (rho has kinks there). Accurate however close x is to the light
// (where the area integral's 1/r^2 peak defeats a fixed rule).
double polar_phase_integral(const HomogeneousMedium& medium, const PolygonLight& light, const glm::dvec3& x,
                            const glm::dvec3& d, bool exact, const glm::dvec3& facing, double height) {
  const glm::dvec3 foot = x - height * facing;
  const glm::dvec3 e1 = glm::normalize(light.vertices[1] - light.vertices[0]), e2 = glm::cross(facing, e1);
  std::vector<double> angles;
  for (const glm::dvec3& v : light.vertices) angles.push_back(std::atan2(glm::dot(v - foot, e2), glm::dot(v - foot, e1)));
  std::sort(angles.begin(), angles.end());
  angles.push_back(angles.front() + 2.0 * std::numbers::pi);
  const auto outline_distance = [&](const glm::dvec3& u) {
    double nearest = 1e30;
    for (std::size_t k = 0; k < light.vertices.size(); ++k) {
      const glm::dvec3 a = light.vertices[k] - foot, b = light.vertices[(k + 1) % light.vertices.size()] - foot;
      // Solve rho u = a + s (b - a) in the plane (2 x 2, by the basis).
      const double ax = glm::dot(a, e1), ay = glm::dot(a, e2), bx = glm::dot(b, e1), by = glm::dot(b, e2);
      const double ux = glm::dot(u, e1), uy = glm::dot(u, e2);
      const double determinant = ux * (ay - by) - uy * (ax - bx);
      if (determinant == 0.0) continue;
      const double rho = (ax * (ay - by) - ay * (ax - bx)) / determinant;
      const double s = (ux * ay - uy * ax) / determinant;
      if (rho > 0.0 && s >= -1e-12 && s <= 1.0 + 1e-12) nearest = std::min(nearest, rho);
    }
    return nearest;
  };
  double nodes[4], weights[4];
  gauss_rule(nodes, weights);
  constexpr int kPanels = 8;
  double sum = 0.0;
  for (std::size_t sector = 0; sector + 1 < angles.size(); ++sector) {
    const double phi_width = angles[sector + 1] - angles[sector];
    for (int pp = 0; pp < kPanels; ++pp)
      for (int i = 0; i < 4; ++i) {
        const double phi = angles[sector] + (pp + nodes[i]) / kPanels * phi_width;
        const glm::dvec3 u = std::cos(phi) * e1 + std::sin(phi) * e2;
        const double theta_max = std::atan2(outline_distance(u), height);
        for (int pt = 0; pt < kPanels; ++pt)
          for (int j = 0; j < 4; ++j) {
            const double theta = (pt + nodes[j]) / kPanels * theta_max;
            const glm::dvec3 w = std::cos(theta) * (-facing) + std::sin(theta) * u;
            const double r = height / std::cos(theta);
            const double transmittance = std::exp(-medium.extinction * (exact ? r : glm::length(x - light.centroid)));
            sum += weights[i] * phi_width / kPanels * weights[j] * theta_max / kPanels * std::sin(theta) *
                   phase_function(medium, glm::dot(w, d)) * transmittance;
          }
      }
  }
  return sum;
}

// The brute-force phase integral: polar about the foot point where it lies inside the light (within
// 0.05 m of the plane), else the area integral.
double brute_force_phase_integral(const HomogeneousMedium& medium, const PolygonLight& light, const glm::dvec3& x,
                                  const glm::dvec3& d, bool exact) {
  const double side = glm::dot(light.front_normal, x - light.centroid);
  if (side <= 0.0 && !light.two_sided) return 0.0;
  const glm::dvec3 facing = side > 0.0 ? light.front_normal : -light.front_normal;
  const glm::dvec3 foot = x - std::fabs(side) * facing;
  bool inside = true;
  for (std::size_t k = 0; k < light.vertices.size(); ++k) {
    const glm::dvec3 a = light.vertices[k], b = light.vertices[(k + 1) % light.vertices.size()];
    inside = inside && glm::dot(glm::cross(b - a, foot - a), light.front_normal) >= 0.0;
  }
  if (inside && std::fabs(side) < 0.05) return polar_phase_integral(medium, light, x, d, exact, facing, std::fabs(side));
  return area_phase_integral(medium, light, x, d, exact);
}

// The in-scattered radiance along [a, b] of the ray by the midpoint rule (4000 steps).
glm::dvec3 brute_force_inscattering(const Scene& scene, const glm::dvec3& o, const glm::dvec3& d, double a, double b,
                                    bool exact) {
  const HomogeneousMedium& medium = *scene.medium;
  constexpr int kSteps = 4000;
  const double step = (b - a) / kSteps;
  glm::dvec3 sum(0.0);
  for (int i = 0; i < kSteps; ++i) {
    const double s = (i + 0.5) * step;
    const glm::dvec3 x = o + (a + s) * d;
    for (const PolygonLight& light : scene.lights)
      sum += medium.albedo * medium.extinction * light.radiance * (step * std::exp(-medium.extinction * s)) *
             brute_force_phase_integral(medium, light, x, d, exact);
  }
  return sum;
}

// The exit distance of the ray from the fog scene's box [-4, 4] x [0, 1.5] x [-4, 4] (the camera is
// inside it), written out for this scene.
double exit_from_fog_box(const glm::dvec3& o, const glm::dvec3& d) {
  const double lower[3] = {-4.0, 0.0, -4.0}, upper[3] = {4.0, 1.5, 4.0};
  double exit = 1e30;
  for (int k = 0; k < 3; ++k) {
    if (d[k] > 0.0) exit = std::min(exit, (upper[k] - o[k]) / d[k]);
    if (d[k] < 0.0) exit = std::min(exit, (lower[k] - o[k]) / d[k]);
  }
  return exit;
}

TEST(MediumScattering, TheFogSceneFillsItsBoundingBox) {
  const Scene scene = fog_scene();
  ASSERT_TRUE(scene.medium.has_value());
  const AxisAlignedBox box = medium_region(scene);
  EXPECT_EQ(box.lower, glm::dvec3(-4.0, 0.0, -4.0));
  EXPECT_EQ(box.upper, glm::dvec3(4.0, 1.5, 4.0));
  const auto segment = ray_segment_in_box(box, glm::dvec3(0.0, 1.0, 3.5), glm::dvec3(0.0, 1.0, 0.0), 100.0);
  ASSERT_TRUE(segment.has_value());
  EXPECT_DOUBLE_EQ(segment->enter, 0.0);
  EXPECT_DOUBLE_EQ(segment->exit, 0.5);
  EXPECT_FALSE(ray_segment_in_box(box, glm::dvec3(0.0, 2.0, 0.0), glm::dvec3(0.0, 1.0, 0.0), 100.0).has_value());
  const auto outside = ray_segment_in_box(box, glm::dvec3(0.0, 1.0, 10.0), glm::dvec3(0.0, 0.0, -1.0), 7.0);
  ASSERT_TRUE(outside.has_value());
  EXPECT_DOUBLE_EQ(outside->enter, 6.0);
  EXPECT_DOUBLE_EQ(outside->exit, 7.0);
}

// Phi by the ground truth's quadrature of the exact phase function against the library's SH route
// at order 40 in double, where the truncation (g^40 = 9e-13 for HG, less for Schlick k = 0.5) is
// below the comparison's 1e-9.
TEST(MediumScattering, ThePhaseIntegralMatchesTheLibrarysZonalLobeIntegral) {
  Scene scene = fog_scene();
  const PolygonLight& light = scene.lights.at(0);
  const glm::dvec3 points[] = {{0.0, 0.5, 0.0}, {1.2, 1.0, 2.0}, {-0.3, 1.4, 0.2}, {2.0, 0.1, -3.0}};
  const glm::dvec3 directions[] = {glm::normalize(glm::dvec3(0.0, 1.0, 0.1)), glm::normalize(glm::dvec3(-0.4, -0.2, -1.0)),
                                   glm::normalize(glm::dvec3(0.3, 0.1, -0.5)), glm::normalize(glm::dvec3(0.0, 0.0, 1.0))};
  const HomogeneousMedium media[] = {
      *scene.medium, make_homogeneous_medium(0.15, glm::dvec3(0.8), PhaseFunctionKind::schlick, 0.5),
      make_homogeneous_medium(0.15, glm::dvec3(0.8), PhaseFunctionKind::isotropic, 0.0)};
  for (const HomogeneousMedium& medium : media)
    for (int i = 0; i < 4; ++i) {
      std::vector<Vector3<double>> vertices;
      for (const glm::dvec3& vertex : light.vertices) {
        const glm::dvec3 relative = vertex - points[i];
        vertices.push_back({relative.x, relative.y, relative.z});
      }
      const SphericalPolygon<double> polygon = make_spherical_polygon<double>(vertices);
      const Vector3<double> axis{directions[i].x, directions[i].y, directions[i].z};
      const double library = integrate_zonal_lobe_over_polygon(polygon, phase_lobe_shape(medium), axis, 40);
      // exact_light_transmittance in a medium of extinction 0 is the quadrature of the phase alone.
      HomogeneousMedium clear = medium;
      clear.extinction = 0.0;
      MediumQuadratureOptions quadrature_options;
      quadrature_options.exact_light_transmittance = true;
      const PhaseIntegral quadrature = light_phase_integral(clear, light, points[i], directions[i], quadrature_options);
      const PhaseIntegral reference = light_phase_integral(medium, light, points[i], directions[i]);
      EXPECT_TRUE(phase_integral_uses_library(medium));
      EXPECT_EQ(reference.value, library);
      EXPECT_EQ(reference.integrand_evaluations, 0);
      EXPECT_NEAR(quadrature.value, library, 1e-9 * std::fabs(library) + 1e-14) << "point " << i;
      EXPECT_GT(quadrature.value, 0.0);
    }
  // A narrower lobe than order 40 resolves goes to the quadrature.
  EXPECT_FALSE(phase_integral_uses_library(make_homogeneous_medium(0.1, glm::dvec3(1.0), PhaseFunctionKind::henyey_greenstein, 0.8)));
  // Behind the one-sided light: nothing.
  EXPECT_EQ(light_phase_integral(*scene.medium, light, glm::dvec3(0.0, 2.0, 0.0), glm::dvec3(0.0, -1.0, 0.0)).value, 0.0);
}

struct PixelCase {
  int x, y;
  const char* what;
};

// Reference pixels of the fog scene against the brute force: a floor pixel (T_view T_centre times
// the no-medium surface value plus the brute-force in-scattering), a pixel seeing the light
// (T_view L_e plus in-scattering up to it), and background pixels (in-scattering up to the box's
// exit). Relative agreement 2e-5 (the brute force's midpoint and area rules reach ~1e-6 here).
TEST(MediumScattering, TheReferenceMatchesABruteForceComputation) {
  const Scene scene = fog_scene();
  Scene clear = scene;
  clear.medium.reset();
  const int width = 64, height = 36;
  const GBuffer gbuffer = render_gbuffer(scene, width, height);
  const ReferenceRender fog = render_reference(scene, gbuffer);
  const ReferenceRender no_fog = render_reference(clear, gbuffer);
  const PrimaryRays rays(scene.camera, width, height);
  const PolygonLight& light = scene.lights[0];
  const PixelCase cases[] = {{32, 33, "floor"}, {12, 25, "floor, side"}, {32, 2, "background above"},
                             {2, 18, "background, left"}};
  int emitter_x = -1, emitter_y = -1;
  for (int y = 0; y < height && emitter_x < 0; ++y)
    for (int x = 0; x < width && emitter_x < 0; ++x)
      if (fog.pixel_kind[gbuffer.pixel_index(x, y)] == PixelKind::emitter) emitter_x = x, emitter_y = y;
  ASSERT_GE(emitter_x, 0) << "no pixel sees the light";
  std::vector<PixelCase> all(std::begin(cases), std::end(cases));
  all.push_back({emitter_x, emitter_y, "the light"});
  for (const PixelCase& c : all) {
    const std::size_t pixel = gbuffer.pixel_index(c.x, c.y);
    const Ray ray = rays.ray_through_pixel(c.x, c.y);
    const glm::dvec3 d = glm::normalize(ray.direction);
    double end = exit_from_fog_box(ray.origin, d);
    glm::dvec3 expected(0.0);
    if (fog.pixel_kind[pixel] == PixelKind::surface) {
      end = gbuffer.distance[pixel];
      const glm::dvec3 x = glm::dvec3(gbuffer.position[pixel]);
      for (int k = 0; k < 3; ++k)
        expected[k] = no_fog.radiance.at(c.x, c.y, k) * std::exp(-scene.medium->extinction * glm::length(x - light.centroid));
    } else if (fog.pixel_kind[pixel] == PixelKind::emitter) {
      end = glm::dot(light.centroid - ray.origin, light.front_normal) / glm::dot(d, light.front_normal);
      expected = light.radiance;
    } else {
      ASSERT_EQ(no_fog.radiance.at(c.x, c.y, 0), 0.0f) << c.what;
    }
    expected *= std::exp(-scene.medium->extinction * end);
    const glm::dvec3 scattered = brute_force_inscattering(scene, ray.origin, d, 0.0, end, false);
    expected += scattered;
    ASSERT_GT(scattered.x, 0.0) << c.what;
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(fog.radiance.at(c.x, c.y, k), expected[k], 2e-5 * expected[k])
          << c.what << " (" << c.x << ", " << c.y << ") channel " << k << ", in-scattering " << scattered[k];
  }
}

// Eq. 15 as written (the transmittance of each direction) against the brute force with exp(-sigma_t
// r), and what the paper's approximation (the transmittance at the polygon centre) costs on the fog
// scene's in-scattering: printed, and asserted below 2% (relative RMSE over the image; measured
// 0.0107 at 32 x 18).
TEST(MediumScattering, TheExactLightTransmittanceAndWhatTheCentreApproximationCosts) {
  const Scene scene = fog_scene();
  const int width = 16, height = 9;
  const GBuffer gbuffer = render_gbuffer(scene, width, height);
  // The adaptive quadrature of every Phi is the cost here: a looser tolerance (1e-6) than the
  // reference's, fewer panels (16), far below the 1% measured.
  ReferenceRenderOptions exact_options;
  exact_options.medium.distance_panels = 16;
  exact_options.medium.angular = {1e-6L, 8};
  ReferenceRenderOptions centre_options = exact_options;
  exact_options.medium.exact_light_transmittance = true;
  const ReferenceRender exact = render_reference(scene, gbuffer, exact_options);
  const ReferenceRender centre = render_reference(scene, gbuffer, centre_options);
  const PrimaryRays rays(scene.camera, width, height);
  const int x = 8, y = 0;  // background above the light: in-scattering only
  ASSERT_EQ(exact.pixel_kind[gbuffer.pixel_index(x, y)], PixelKind::background);
  const Ray ray = rays.ray_through_pixel(x, y);
  const glm::dvec3 d = glm::normalize(ray.direction);
  const glm::dvec3 expected = brute_force_inscattering(scene, ray.origin, d, 0.0, exit_from_fog_box(ray.origin, d), true);
  EXPECT_NEAR(exact.radiance.at(x, y, 0), expected.x, 1e-4 * expected.x);
  // The approximation's cost, on the pixels' in-scattering (the surfaces' centre transmittance is
  // the same approximation in both).
  double squared_difference = 0.0, squared_value = 0.0, largest = 0.0;
  for (std::size_t i = 0; i < exact.radiance.values.size(); ++i) {
    const double difference = centre.radiance.values[i] - exact.radiance.values[i];
    squared_difference += difference * difference;
    squared_value += static_cast<double>(exact.radiance.values[i]) * exact.radiance.values[i];
    if (exact.radiance.values[i] > 0.0f) largest = std::max(largest, std::fabs(difference) / exact.radiance.values[i]);
  }
  const double relative_rmse = std::sqrt(squared_difference / squared_value);
  std::printf("fog_quad 16x9: transmittance at the centre vs per direction: relative RMSE %.3g, largest relative "
              "difference %.3g\n", relative_rmse, largest);
  RecordProperty("centre_transmittance_relative_rmse", std::to_string(relative_rmse));
  EXPECT_LT(relative_rmse, 0.02);
  EXPECT_GT(relative_rmse, 1e-4);  // the approximation is not exact: the test would notice a mix-up
}

// The zero-extinction limit: extinction 1e-9 / m gives the no-medium image (to 1e-6 of each pixel
// plus 1e-7 absolute: the in-scattering and the attenuation are ~1e-9 of the radiance).
TEST(MediumScattering, VanishingExtinctionGivesTheImageWithoutMedium) {
  Scene scene = fog_scene();
  Scene clear = scene;
  clear.medium.reset();
  scene.medium->extinction = 1e-9;
  const ReferenceRender thin = render_reference(scene, 16, 9);
  const ReferenceRender none = render_reference(clear, 16, 9);
  double largest = 0.0;
  for (float value : none.radiance.values) largest = std::max(largest, static_cast<double>(value));
  ASSERT_GT(largest, 0.0);
  for (std::size_t i = 0; i < none.radiance.values.size(); ++i)
    EXPECT_NEAR(thin.radiance.values[i], none.radiance.values[i], 1e-6 * none.radiance.values[i] + 1e-7) << i;
}

TEST(MediumScattering, TheFinerQuadratureCheckRejectsAMedium) {
  const Scene scene = fog_scene();
  const GBuffer gbuffer = render_gbuffer(scene, 4, 2);
  const ReferenceRender render = render_reference(scene, gbuffer);
  EXPECT_THROW(check_against_finer_quadrature(scene, gbuffer, render, 2), InvalidInput);
  ReferenceRenderOptions options;
  options.medium.distance_panels = 0;
  EXPECT_THROW(render_reference(scene, gbuffer, options), InvalidInput);
}

}  // namespace
}  // namespace shclip::host
