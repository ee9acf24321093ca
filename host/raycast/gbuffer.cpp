#include "gbuffer.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "camera_rays.h"

namespace shclip::host {

GBuffer render_gbuffer(const Scene& scene, const SceneRayCaster& ray_caster, int width, int height,
                       const GBufferOptions& options) {
  const PrimaryRays rays(scene.camera, width, height);
  GBuffer gbuffer;
  gbuffer.width = width;
  gbuffer.height = height;
  const std::size_t pixel_count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  gbuffer.hit.assign(pixel_count, 0);
  gbuffer.position.assign(pixel_count, glm::vec3(0.0f));
  gbuffer.normal.assign(pixel_count, glm::vec3(0.0f));
  gbuffer.material_index.assign(pixel_count, -1);
  gbuffer.view_direction.assign(pixel_count, glm::vec3(0.0f));
  gbuffer.distance.assign(pixel_count, 0.0f);

  const auto render_row = [&](int y) {
    for (int x = 0; x < width; ++x) {
      const Ray ray = rays.ray_through_pixel(x, y);
      const std::size_t pixel = gbuffer.pixel_index(x, y);
      gbuffer.view_direction[pixel] = glm::vec3(-ray.direction);
      if (const std::optional<SceneHit> hit = ray_caster.intersect(ray)) {
        gbuffer.hit[pixel] = 1;
        gbuffer.position[pixel] = glm::vec3(hit->position);
        gbuffer.normal[pixel] = glm::vec3(hit->shading_normal);
        gbuffer.material_index[pixel] = hit->material_index;
        gbuffer.distance[pixel] = static_cast<float>(hit->t);
      }
    }
  };

  int thread_count = options.thread_count > 0 ? options.thread_count
                                              : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  thread_count = std::min(thread_count, height);
  std::atomic<int> next_row{0};
  std::mutex progress_mutex;
  int rows_finished = 0;
  std::exception_ptr failure;
  const auto worker = [&] {
    try {
      for (int y = next_row++; y < height; y = next_row++) {
        render_row(y);
        const std::lock_guard lock(progress_mutex);
        ++rows_finished;
        if (options.progress) options.progress(rows_finished, height);
      }
    } catch (...) {
      const std::lock_guard lock(progress_mutex);
      if (!failure) failure = std::current_exception();
      next_row = height;  // stop the other workers
    }
  };
  std::vector<std::thread> threads;
  for (int i = 1; i < thread_count; ++i) threads.emplace_back(worker);
  worker();  // the calling thread is one of the workers
  for (std::thread& thread : threads) thread.join();
  if (failure) std::rethrow_exception(failure);
  return gbuffer;
}

GBuffer render_gbuffer(const Scene& scene, int width, int height, const GBufferOptions& options) {
  const SceneRayCaster ray_caster(scene);
  return render_gbuffer(scene, ray_caster, width, height, options);
}

}  // namespace shclip::host
