#include "reference_renderer.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <string>

#include "camera_rays.h"
#include "emitter_visibility.h"
#include "medium_scattering.h"
#include "parallel_rows.h"
#include "portal_integral.h"
#include "render_plan.h"
#include "scene_effects.h"
#include "shclip/errors.h"

namespace shclip::host {
namespace {

// A material as the reference integrates it (polygon_light_integral.h).
struct PixelMaterial {
  GgxMaterial<long double> material;
  int phong_exponent = 0;
};

// The BRDF parameters of every material a surface pixel uses; throws for a G-buffer that does not
// match its size or the scene, and for a used material the reference cannot integrate.
std::vector<PixelMaterial> checked_materials(const GBuffer& gbuffer, const Scene& scene, ReferenceBrdf brdf) {
  const std::size_t pixels = static_cast<std::size_t>(std::max(gbuffer.width, 0)) *
                             static_cast<std::size_t>(std::max(gbuffer.height, 0));
  if (gbuffer.width <= 0 || gbuffer.height <= 0 || gbuffer.hit.size() != pixels || gbuffer.position.size() != pixels ||
      gbuffer.normal.size() != pixels || gbuffer.material_index.size() != pixels ||
      gbuffer.view_direction.size() != pixels || gbuffer.distance.size() != pixels) {
    throw InvalidInput("G-buffer of " + std::to_string(gbuffer.width) + " x " + std::to_string(gbuffer.height) +
                       " pixels whose arrays do not all hold one value per pixel");
  }
  std::vector<bool> used(scene.materials.size(), false);
  for (std::size_t pixel = 0; pixel < pixels; ++pixel) {
    if (!gbuffer.hit[pixel]) continue;
    const std::int32_t index = gbuffer.material_index[pixel];
    if (index < 0 || static_cast<std::size_t>(index) >= scene.materials.size()) {
      throw InvalidInput("G-buffer pixel " + std::to_string(pixel) + ": material index " + std::to_string(index) +
                         " is not one of the scene's " + std::to_string(scene.materials.size()) + " materials");
    }
    used[static_cast<std::size_t>(index)] = true;
  }
  std::vector<PixelMaterial> materials(scene.materials.size());
  for (std::size_t i = 0; i < materials.size(); ++i) {
    if (used[i])
      materials[i] = {reference_brdf_material(scene.materials[i], brdf), phong_integer_exponent(scene.materials[i])};
  }
  return materials;
}

// The sum over the scene's lights, in their order, at a surface pixel of the G-buffer.
LightIntegral shade_surface_pixel(const Scene& scene, const GBuffer& gbuffer, std::size_t pixel,
                                  const PixelMaterial& material, ReferenceBrdf brdf,
                                  const ground_truth::QuadratureOptions& quadrature, const PortalLighting& portals,
                                  const ground_truth::QuadratureOptions& portal_quadrature) {
  const ShadingPoint point{glm::dvec3(gbuffer.position[pixel]), glm::dvec3(gbuffer.normal[pixel]),
                           glm::dvec3(gbuffer.view_direction[pixel]), material.material, brdf,
                           material.phong_exponent};
  LightIntegral sum;
  for (const PolygonLight& light : scene.lights) {
    const LightIntegral integral = integrate_polygon_light(light, point, quadrature);
    // In a medium, the light reaching the point is attenuated as at the polygon centre.
    const double transmittance = scene.medium ? light_transmittance_at_centre(*scene.medium, light, point.position) : 1.0;
    sum.radiance += transmittance * integral.radiance;
    sum.error_estimate += transmittance * integral.error_estimate;
    sum.integrand_evaluations += integral.integrand_evaluations;
  }
  if (!scene.portals.empty()) {  // the environment through the portals (portal_integral.h)
    const LightIntegral integral = integrate_portals(scene, portals, point, portal_quadrature);
    sum.radiance += integral.radiance;
    sum.error_estimate += integral.error_estimate;
    sum.integrand_evaluations += integral.integrand_evaluations;
  }
  return sum;
}

double largest_channel(const RgbImage& image, std::size_t pixel) {
  const float* value = &image.values[pixel * 3];
  return std::max({value[0], value[1], value[2]});
}

}  // namespace

ReferenceRender render_reference(const Scene& scene, const GBuffer& gbuffer, const ReferenceRenderOptions& options) {
  // An effect this renderer cannot draw yet is an error, never ignored (render_plan.h).
  make_renderer_plan(derive_scene_features(scene), reference_renderer_features(), "the CPU reference renderer");
  const PortalLighting portals = prepare_portal_lighting(scene, options.environment_order);
  const std::vector<PixelMaterial> materials = checked_materials(gbuffer, scene, options.brdf);
  const PrimaryRays rays(scene.camera, gbuffer.width, gbuffer.height);
  const AxisAlignedBox region = medium_region(scene);

  ReferenceRender render;
  render.radiance = RgbImage(gbuffer.width, gbuffer.height);
  const std::size_t pixels = gbuffer.hit.size();
  render.pixel_kind.assign(pixels, PixelKind::background);
  render.error_estimate.assign(pixels, 0.0f);
  render.integrand_evaluations.assign(pixels, 0.0f);
  std::vector<long long> evaluations(pixels, 0);

  const auto shade_row = [&](int y) {
    for (int x = 0; x < gbuffer.width; ++x) {
      const std::size_t pixel = gbuffer.pixel_index(x, y);
      const double surface_distance =
          gbuffer.hit[pixel] ? static_cast<double>(gbuffer.distance[pixel]) : std::numeric_limits<double>::infinity();
      glm::dvec3 radiance(0.0);
      const Ray ray = rays.ray_through_pixel(x, y);
      double end_distance = surface_distance;  // where the eye ray stops, in metres
      const auto emitter = nearest_visible_emitter(scene.lights, ray, surface_distance);
      if (emitter) end_distance = emitter->t * glm::length(ray.direction);
      if (emitter) {
        const PolygonLight& light = scene.lights[static_cast<std::size_t>(emitter->light_index)];
        radiance = light.radiance;
        // A band-limited emitter's radiance towards the camera (-ray direction).
        if (!light.emission_profile.empty())
          radiance *= evaluate_zonal_emission_profile(
              light.emission_profile, -glm::dot(glm::normalize(ray.direction), light.front_normal));
        render.pixel_kind[pixel] = PixelKind::emitter;
      } else if (gbuffer.hit[pixel]) {
        const LightIntegral shading = shade_surface_pixel(
            scene, gbuffer, pixel, materials[static_cast<std::size_t>(gbuffer.material_index[pixel])], options.brdf,
            options.quadrature, portals, options.portal_quadrature);
        radiance = shading.radiance;
        render.pixel_kind[pixel] = PixelKind::surface;
        render.error_estimate[pixel] = static_cast<float>(shading.error_estimate);
        evaluations[pixel] = shading.integrand_evaluations;
        render.integrand_evaluations[pixel] = static_cast<float>(shading.integrand_evaluations);
      }
      if (scene.medium) {
        // The medium (medium_scattering.h): the radiance attenuated along the eye ray's part inside
        // the medium's region, plus what that part scatters towards the camera.
        const glm::dvec3 direction = glm::normalize(ray.direction);
        if (const auto segment = ray_segment_in_box(region, ray.origin, direction, end_distance)) {
          radiance *= std::exp(-scene.medium->extinction * (segment->exit - segment->enter));
          const InscatteredRadiance scattered =
              inscattered_radiance(scene, *scene.medium, ray.origin, direction, *segment, options.medium, &portals);
          radiance += scattered.radiance;
          render.error_estimate[pixel] += static_cast<float>(scattered.error_estimate);
          evaluations[pixel] += scattered.integrand_evaluations;
          render.integrand_evaluations[pixel] = static_cast<float>(evaluations[pixel]);
        }
      }
      for (int c = 0; c < 3; ++c) render.radiance.at(x, y, c) = static_cast<float>(radiance[c]);
    }
  };
  for_each_row_in_parallel(gbuffer.height, options.thread_count, shade_row, options.progress);

  // The statistics, in pixel order (independent of the threads).
  for (std::size_t pixel = 0; pixel < pixels; ++pixel) {
    render.surface_pixels += render.pixel_kind[pixel] == PixelKind::surface;
    render.emitter_pixels += render.pixel_kind[pixel] == PixelKind::emitter;
    render.total_integrand_evaluations += evaluations[pixel];
    const double error = render.error_estimate[pixel];
    render.max_error_estimate = std::max(render.max_error_estimate, error);
    const double largest = largest_channel(render.radiance, pixel);
    if (largest > 0.0) render.max_relative_error_estimate = std::max(render.max_relative_error_estimate, error / largest);
  }
  return render;
}

ReferenceRender render_reference(const Scene& scene, int width, int height, const ReferenceRenderOptions& options) {
  GBufferOptions gbuffer_options;
  gbuffer_options.thread_count = options.thread_count;
  return render_reference(scene, render_gbuffer(scene, width, height, gbuffer_options), options);
}

FinerQuadratureCheck check_against_finer_quadrature(const Scene& scene, const GBuffer& gbuffer,
                                                    const ReferenceRender& render, int pixel_count,
                                                    const ground_truth::QuadratureOptions& finer, int thread_count,
                                                    ReferenceBrdf brdf) {
  if (scene.medium)
    throw InvalidInput("the check against the finer quadrature covers scenes without a medium only");
  const std::vector<PixelMaterial> materials = checked_materials(gbuffer, scene, brdf);
  const PortalLighting portals = prepare_portal_lighting(scene);
  std::vector<std::size_t> surface;
  std::size_t worst = 0;
  double worst_relative = -1.0;
  for (std::size_t pixel = 0; pixel < render.pixel_kind.size(); ++pixel) {
    if (render.pixel_kind[pixel] != PixelKind::surface) continue;
    surface.push_back(pixel);
    const double largest = largest_channel(render.radiance, pixel);
    const double relative = largest > 0.0 ? render.error_estimate[pixel] / largest : 0.0;
    if (relative > worst_relative) {
      worst_relative = relative;
      worst = pixel;
    }
  }
  std::vector<std::size_t> chosen;
  const std::size_t wanted = std::min(surface.size(), static_cast<std::size_t>(std::max(pixel_count, 0)));
  for (std::size_t i = 0; i < wanted; ++i) chosen.push_back(surface[i * surface.size() / wanted]);
  if (wanted > 0 && std::find(chosen.begin(), chosen.end(), worst) == chosen.end()) chosen.back() = worst;

  std::vector<LightIntegral> fine(chosen.size());
  const auto shade = [&](int i) {
    const std::size_t pixel = chosen[static_cast<std::size_t>(i)];
    fine[static_cast<std::size_t>(i)] = shade_surface_pixel(
        scene, gbuffer, pixel, materials[static_cast<std::size_t>(gbuffer.material_index[pixel])], brdf, finer, portals,
        finer_portal_quadrature_options());
  };
  for_each_row_in_parallel(static_cast<int>(chosen.size()), thread_count, shade, {});

  FinerQuadratureCheck check;
  check.pixels_checked = static_cast<int>(chosen.size());
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    const std::size_t pixel = chosen[i];
    const double largest = largest_channel(render.radiance, pixel);
    bool outside = false;
    for (int c = 0; c < 3; ++c) {
      const double value = fine[i].radiance[c];
      const double difference = std::fabs(render.radiance.values[pixel * 3 + static_cast<std::size_t>(c)] - value);
      // float keeps 24 bits: the stored value is within 2^-24 |value| of the double one.
      const double bound = render.error_estimate[pixel] + fine[i].error_estimate + std::fabs(value) / (1 << 24);
      check.max_difference = std::max(check.max_difference, difference);
      if (largest > 0.0) check.max_relative_difference = std::max(check.max_relative_difference, difference / largest);
      if (bound > 0.0) check.max_difference_over_estimates = std::max(check.max_difference_over_estimates, difference / bound);
      outside = outside || difference > bound;
    }
    check.pixels_outside_estimates += outside;
  }
  return check;
}

RgbImage error_estimate_image(const ReferenceRender& render) {
  RgbImage image(render.radiance.width, render.radiance.height);
  for (std::size_t pixel = 0; pixel < render.error_estimate.size(); ++pixel) {
    const double largest = largest_channel(render.radiance, pixel);
    image.values[pixel * 3 + 0] = render.error_estimate[pixel];
    image.values[pixel * 3 + 1] = largest > 0.0 ? static_cast<float>(render.error_estimate[pixel] / largest) : 0.0f;
    image.values[pixel * 3 + 2] = render.integrand_evaluations[pixel];
  }
  return image;
}

}  // namespace shclip::host
