#include "orbit_camera_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "shclip/errors.h"

namespace shclip::host {
namespace {

constexpr glm::dvec3 kWorldUp{0.0, 1.0, 0.0};

double degrees_to_radians(double degrees) { return degrees * 3.14159265358979323846 / 180.0; }
double radians_to_degrees(double radians) { return radians * 180.0 / 3.14159265358979323846; }

// The rotation by `degrees` about the unit `axis` (right-handed).
glm::dmat3 rotation(double degrees, const glm::dvec3& axis) {
  return glm::dmat3(glm::rotate(glm::dmat4(1.0), degrees_to_radians(degrees), axis));
}

}  // namespace

OrbitCameraController::OrbitCameraController(const Camera& initial, const Scene& scene) : initial_(initial) {
  const glm::dvec3 position = initial.position(), forward = glm::normalize(initial.forward());
  glm::dvec3 lowest(std::numeric_limits<double>::infinity()), highest(-std::numeric_limits<double>::infinity());
  for (const TriangleMesh& mesh : scene.meshes)
    for (const glm::vec3& point : mesh.positions) {
      lowest = glm::min(lowest, glm::dvec3(point));
      highest = glm::max(highest, glm::dvec3(point));
    }
  double distance = kMinimumPivotDistance;
  if (lowest.x <= highest.x) distance = std::max(kMinimumPivotDistance, glm::dot(0.5 * (lowest + highest) - position, forward));
  pivot_ = position + distance * forward;
  // The horizontal axis perpendicular to the view direction (the camera's right axis when the
  // camera looks straight up or down).
  const glm::dvec3 horizontal = glm::cross(forward, kWorldUp);
  pitch_axis_ = glm::length(horizontal) > 1e-9 ? glm::normalize(horizontal) : glm::normalize(initial.right());
  initial_elevation_degrees_ = radians_to_degrees(std::asin(std::clamp(forward.y, -1.0, 1.0)));
}

void OrbitCameraController::orbit(double yaw_degrees, double pitch_degrees) {
  if (!std::isfinite(yaw_degrees) || !std::isfinite(pitch_degrees))
    throw InvalidInput("orbit angles must be finite");
  yaw_degrees_ = std::remainder(yaw_degrees_ + yaw_degrees, 360.0);
  // Rotating about pitch_axis_ by p lowers the view direction's elevation by p degrees.
  const double lowest = initial_elevation_degrees_ - kMaximumElevationDegrees;
  const double highest = initial_elevation_degrees_ + kMaximumElevationDegrees;
  pitch_degrees_ = std::clamp(pitch_degrees_ + pitch_degrees, std::min(lowest, 0.0), std::max(highest, 0.0));
}

void OrbitCameraController::zoom(double factor) {
  if (!(factor > 0.0) || !std::isfinite(factor)) throw InvalidInput("zoom factor must be positive and finite");
  zoom_ = std::clamp(zoom_ * factor, kMinimumZoom, kMaximumZoom);
}

void OrbitCameraController::reset() {
  yaw_degrees_ = pitch_degrees_ = 0.0;
  zoom_ = 1.0;
}

Camera OrbitCameraController::camera() const {
  if (yaw_degrees_ == 0.0 && pitch_degrees_ == 0.0 && zoom_ == 1.0) return initial_;  // bit-exact
  // Positive yaw moves the camera to its right: a rotation about +up (the camera sits behind the
  // pivot). Positive pitch moves it up (looking down): a negative rotation about the horizontal
  // axis forward x up (a positive one would raise the view direction).
  const glm::dmat3 turn = rotation(yaw_degrees_, kWorldUp) * rotation(-pitch_degrees_, pitch_axis_);
  Camera camera = initial_;
  const glm::dvec3 offset = initial_.position() - pivot_;
  for (int axis = 0; axis < 3; ++axis) camera.camera_to_world[axis] = glm::dvec4(turn * glm::dvec3(initial_.camera_to_world[axis]), 0.0);
  camera.camera_to_world[3] = glm::dvec4(pivot_ + zoom_ * (turn * offset), 1.0);
  return camera;
}

}  // namespace shclip::host
