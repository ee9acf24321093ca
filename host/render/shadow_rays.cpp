#include "shadow_rays.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "gpu_compute.h"
#include "shclip/errors.h"

namespace shclip::host {

TriangleBvhGpuLayout make_shadow_ray_bvh(const Scene& scene) {
  return make_triangle_bvh_gpu_layout(TriangleBvh(scene_occluder_triangles(scene)));
}

double shadow_ray_epsilon(const Scene& scene) {
  glm::dvec3 lower(INFINITY), upper(-INFINITY);
  const auto include = [&](const glm::dvec3& point) {
    lower = glm::min(lower, point);
    upper = glm::max(upper, point);
  };
  for (const TriangleMesh& mesh : scene.meshes)
    for (const glm::vec3& position : mesh.positions) include(glm::dvec3(position));
  for (const PolygonLight& light : scene.lights)
    for (const glm::dvec3& vertex : light.vertices) include(vertex);
  const double diagonal = lower.x <= upper.x ? glm::length(upper - lower) : 0.0;
  return std::max(1e-6, kShadowRayEpsilonFraction * diagonal);
}

int shadow_ray_max_steps(int light_count, int samples_per_frame, bool cpu_driver) {
  if (!cpu_driver || light_count <= 0) return kShadowRayMaximumSteps;
  const long long rays = 2LL * light_count * std::max(1, samples_per_frame);
  const long long budget = gpu::cpu_driver_loop_budget(2);
  const long long steps = budget / rays;
  if (steps < kShadowRayMinimumSteps) {
    const long long most = std::max(1LL, budget / (2LL * light_count * kShadowRayMinimumSteps));
    throw InvalidInput("shadows on a CPU driver: " + std::to_string(samples_per_frame) + " samples per frame x " +
                       std::to_string(light_count) + " lights leave each shadow ray " + std::to_string(steps) +
                       " of the driver's loop iterations (at least " + std::to_string(kShadowRayMinimumSteps) +
                       " needed); at most " + std::to_string(most) + " samples per frame for this scene");
  }
  return static_cast<int>(std::min<long long>(steps, kShadowRayMaximumSteps));
}

}  // namespace shclip::host
