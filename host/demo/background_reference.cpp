#include "background_reference.h"

#include <chrono>
#include <exception>
#include <utility>

#include "reference_renderer.h"

namespace shclip::host {
namespace {

// Thrown by the progress callback to stop a cancelled render.
struct ReferenceCancelled {};

bool cameras_equal(const Camera& first, const Camera& second) {
  return first.camera_to_world == second.camera_to_world &&
         first.vertical_field_of_view == second.vertical_field_of_view && first.near_plane == second.near_plane &&
         first.far_plane == second.far_plane;
}

bool materials_equal(const Material& first, const Material& second) {
  return first.base_color == second.base_color && first.metallic == second.metallic &&
         first.roughness == second.roughness && first.double_sided == second.double_sided &&
         first.diffuse_color == second.diffuse_color && first.specular_f0 == second.specular_f0 &&
         first.ggx_alpha == second.ggx_alpha && first.phong_exponent == second.phong_exponent;
}

bool lights_equal(const PolygonLight& first, const PolygonLight& second) {
  return first.vertices == second.vertices && first.radiance == second.radiance && first.two_sided == second.two_sided;
}

template <typename Item, typename Equal>
bool all_equal(const std::vector<Item>& first, const std::vector<Item>& second, Equal equal) {
  if (first.size() != second.size()) return false;
  for (std::size_t i = 0; i < first.size(); ++i)
    if (!equal(first[i], second[i])) return false;
  return true;
}

}  // namespace

bool reference_inputs_equal(const Scene& first, const Scene& second) {
  return cameras_equal(first.camera, second.camera) && all_equal(first.materials, second.materials, materials_equal) &&
         all_equal(first.lights, second.lights, lights_equal);
}

// What the render thread and the demo share; the thread keeps it alive while it runs.
struct BackgroundReference::Job {
  Scene scene;
  int width = 0, height = 0;
  ReferenceBrdf brdf = ReferenceBrdf::ggx;
  std::atomic<bool> cancelled{false};
  std::atomic<int> rows_finished{0};
  mutable std::mutex mutex;  // guards the fields below
  BackgroundReferenceState state = BackgroundReferenceState::rendering;
  std::optional<RgbImage> image;
  std::string error;
  double seconds = 0;
};

BackgroundReference::~BackgroundReference() { cancel(); }

void BackgroundReference::join() {
  if (thread_.joinable()) thread_.join();
}

void BackgroundReference::request(const Scene& scene, int width, int height, ReferenceBrdf brdf, int thread_count) {
  cancel();
  auto job = std::make_shared<Job>();
  job->scene = scene;
  job->width = width;
  job->height = height;
  job->brdf = brdf;
  job_ = job;
  thread_ = std::thread([job, thread_count] {
    const auto start = std::chrono::steady_clock::now();
    ReferenceRenderOptions options;
    options.thread_count = thread_count;
    options.brdf = job->brdf;
    options.progress = [&job](int finished, int) {
      job->rows_finished = finished;
      if (job->cancelled) throw ReferenceCancelled{};
    };
    try {
      ReferenceRender render = render_reference(job->scene, job->width, job->height, options);
      const std::lock_guard lock(job->mutex);
      job->image = std::move(render.radiance);
      job->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      job->state = BackgroundReferenceState::finished;
    } catch (const ReferenceCancelled&) {
      const std::lock_guard lock(job->mutex);
      job->state = BackgroundReferenceState::none;
    } catch (const std::exception& failure) {
      const std::lock_guard lock(job->mutex);
      job->error = failure.what();
      job->state = BackgroundReferenceState::failed;
    }
  });
}

void BackgroundReference::cancel() {
  if (job_) job_->cancelled = true;
  join();
  if (job_) {
    const std::lock_guard lock(job_->mutex);
    if (job_->state == BackgroundReferenceState::rendering) job_->state = BackgroundReferenceState::none;
  }
}

void BackgroundReference::wait() { join(); }

BackgroundReferenceState BackgroundReference::state() const {
  if (!job_) return BackgroundReferenceState::none;
  const std::lock_guard lock(job_->mutex);
  return job_->state;
}

double BackgroundReference::progress() const {
  if (!job_) return 0.0;
  return static_cast<double>(job_->rows_finished) / job_->height;
}

std::optional<RgbImage> BackgroundReference::image() const {
  if (!job_) return std::nullopt;
  const std::lock_guard lock(job_->mutex);
  return job_->image;
}

std::string BackgroundReference::error() const {
  if (!job_) return "";
  const std::lock_guard lock(job_->mutex);
  return job_->error;
}

double BackgroundReference::seconds() const {
  if (!job_) return 0.0;
  const std::lock_guard lock(job_->mutex);
  return job_->seconds;
}

bool BackgroundReference::is_current_for(const Scene& scene, int width, int height, ReferenceBrdf brdf) const {
  return state() == BackgroundReferenceState::finished && was_requested_for(scene, width, height, brdf);
}

bool BackgroundReference::was_requested_for(const Scene& scene, int width, int height, ReferenceBrdf brdf) const {
  if (!job_) return false;
  return job_->width == width && job_->height == height && job_->brdf == brdf && reference_inputs_equal(job_->scene, scene);
}

}  // namespace shclip::host
