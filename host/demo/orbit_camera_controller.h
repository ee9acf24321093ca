// The demo's orbit camera: the scene's camera turned about a pivot point on its own view axis.
//
//   pivot     the point of the initial view axis nearest the centre of the scene's bounding box
//             (at least kMinimumPivotDistance in front of the camera), so an unmoved controller
//             gives the scene's camera exactly and orbiting keeps the scene in view;
//   yaw       a rotation about the world's up axis (+Y, glTF) through the pivot;
//   pitch     a rotation about the horizontal axis perpendicular to the initial view direction,
//             applied before the yaw; limited so that the view direction stays within
//             kMaximumElevationDegrees of the horizon (no flip over the pole);
//   distance  the camera's distance to the pivot, a factor of the initial one in
//             [kMinimumZoom, kMaximumZoom] (zoom).
// The camera stays rigid: its axes are the initial ones rotated by the same rotation, and the
// projection parameters (field of view, near and far planes) are the scene camera's.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "camera.h"
#include "scene.h"

namespace shclip::host {

inline constexpr double kMinimumPivotDistance = 0.1;
inline constexpr double kMaximumElevationDegrees = 85.0;
inline constexpr double kMinimumZoom = 0.05;
inline constexpr double kMaximumZoom = 20.0;

class OrbitCameraController {
 public:
  // Orbits `initial` about the pivot found from the scene's meshes (the camera's position when the
  // scene has no meshes is replaced by a point kMinimumPivotDistance ahead).
  OrbitCameraController(const Camera& initial, const Scene& scene);

  // Adds to the yaw and the pitch (degrees; positive yaw turns the camera to its right around the
  // pivot, positive pitch moves it up so that it looks down). The pitch is clamped (see above).
  void orbit(double yaw_degrees, double pitch_degrees);
  // Multiplies the distance to the pivot by `factor` (> 0; < 1 moves closer), clamped.
  void zoom(double factor);
  // Back to the scene's camera.
  void reset();

  Camera camera() const;
  glm::dvec3 pivot() const { return pivot_; }
  double yaw_degrees() const { return yaw_degrees_; }
  double pitch_degrees() const { return pitch_degrees_; }
  double zoom_factor() const { return zoom_; }

 private:
  Camera initial_;
  glm::dvec3 pivot_{0.0};
  glm::dvec3 pitch_axis_{1.0, 0.0, 0.0};
  double initial_elevation_degrees_ = 0.0;
  double yaw_degrees_ = 0.0, pitch_degrees_ = 0.0, zoom_ = 1.0;
};

}  // namespace shclip::host
