// The demo's reference image: the exact CPU reference (host/reference, adaptive quadrature)
// rendered for a snapshot of the scene in a background thread, so the window stays interactive.
//
// A request copies the scene (camera, materials, lights: what the user edits) and starts the
// render; a newer request cancels a running one (the progress callback throws after the row in
// flight, which host/reference/parallel_rows.cpp rethrows, ending the thread early). The image is
// the reference "for" its snapshot: it is current while the scene shown equals the snapshot
// (same camera, materials, lights and BRDF: reference_inputs_equal) and stale after any edit.
// The reference is exact, not a running estimate: once finished it has converged.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "polygon_light_integral.h"
#include "rgb_image.h"
#include "scene.h"

namespace shclip::host {

// Whether two scenes give the same reference image: equal cameras (transform and projection),
// materials and lights (vertices, radiance, sidedness). Meshes are not compared (the demo never
// edits them).
bool reference_inputs_equal(const Scene& first, const Scene& second);

enum class BackgroundReferenceState { none, rendering, finished, failed };

class BackgroundReference {
 public:
  BackgroundReference() = default;
  ~BackgroundReference();  // cancels and joins a running render
  BackgroundReference(const BackgroundReference&) = delete;
  BackgroundReference& operator=(const BackgroundReference&) = delete;

  // Starts rendering the reference of `scene` (copied) at width x height with `brdf` on
  // thread_count threads (>= 1), cancelling any earlier request.
  void request(const Scene& scene, int width, int height, ReferenceBrdf brdf, int thread_count);
  // Cancels a running render (its state becomes none); nothing happens when none runs.
  void cancel();
  // Blocks until the running render, if any, has ended.
  void wait();

  BackgroundReferenceState state() const;
  // Rows finished / rows of the running or last render (0 before any).
  double progress() const;
  // The finished image, or nothing.
  std::optional<RgbImage> image() const;
  // The failure's message (state failed).
  std::string error() const;
  // Seconds the finished render took.
  double seconds() const;
  // Whether the last request was for `scene` at width x height with `brdf` (whatever its state).
  bool was_requested_for(const Scene& scene, int width, int height, ReferenceBrdf brdf) const;
  // Whether a finished image is the reference of `scene` at width x height with `brdf`.
  bool is_current_for(const Scene& scene, int width, int height, ReferenceBrdf brdf) const;

 private:
  struct Job;
  void join();
  std::shared_ptr<Job> job_;
  std::thread thread_;
};

}  // namespace shclip::host
