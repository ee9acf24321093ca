// The deferred G-buffer of the `reference` method, ray cast on the CPU: one primary ray per pixel
// centre (camera_rays.h) against the scene's BVH (scene_ray_caster.h). Per pixel, row 0 at the
// top, index y * width + x:
//   hit              1 where the ray met a surface, 0 elsewhere (then the other fields are zero,
//                    material_index is -1, view_direction is still set)
//   position         world-space hit point
//   normal           shading normal (interpolated vertex normals), unit, towards the viewer's side
//                    for double-sided materials
//   material_index   into Scene::materials
//   view_direction   unit vector from the hit point towards the camera (-ray direction)
//   distance         distance from the camera position to the hit point
// Deterministic: each pixel depends only on its own ray, so the thread count does not change a bit.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <glm/vec3.hpp>

#include "scene.h"
#include "scene_ray_caster.h"

namespace shclip::host {

struct GBuffer {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> hit;
  std::vector<glm::vec3> position;
  std::vector<glm::vec3> normal;
  std::vector<std::int32_t> material_index;
  std::vector<glm::vec3> view_direction;
  std::vector<float> distance;

  std::size_t pixel_index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
  }
};

struct GBufferOptions {
  int thread_count = 2;  // std::thread workers; <= 0 means std::thread::hardware_concurrency()
  // Called after each finished row with (rows finished, total rows), from the worker threads but
  // never concurrently and with a rising count; may be empty.
  std::function<void(int, int)> progress;
};

GBuffer render_gbuffer(const Scene& scene, const SceneRayCaster& ray_caster, int width, int height,
                       const GBufferOptions& options = {});
// The same, building the BVH first.
GBuffer render_gbuffer(const Scene& scene, int width, int height, const GBufferOptions& options = {});

}  // namespace shclip::host
