#include "triangle_bvh_gpu_layout.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "shclip/errors.h"

namespace shclip::host {
namespace {

constexpr double kLargestExactFloatInteger = 16777216.0;  // 2^24

// The float nearest to `value` towards -infinity (lower = true) or +infinity.
float round_outwards(double value, bool lower) {
  const float rounded = static_cast<float>(value);
  if (lower && static_cast<double>(rounded) > value) return std::nextafter(rounded, -INFINITY);
  if (!lower && static_cast<double>(rounded) < value) return std::nextafter(rounded, INFINITY);
  return rounded;
}

}  // namespace

TriangleBvhGpuLayout make_triangle_bvh_gpu_layout(const TriangleBvh& bvh) {
  if (bvh.depth() > kGpuBvhStackSize - 1)
    throw InvalidInput("the scene's BVH is " + std::to_string(bvh.depth()) + " levels deep; the shader's traversal stack holds " +
                       std::to_string(kGpuBvhStackSize - 1) + " levels");
  if (static_cast<double>(bvh.nodes().size()) >= kLargestExactFloatInteger ||
      static_cast<double>(bvh.triangles().size()) >= kLargestExactFloatInteger)
    throw InvalidInput("the scene has too many triangles for the shader's BVH layout (at most 2^24 nodes and triangles)");
  TriangleBvhGpuLayout layout;
  layout.node_count = static_cast<int>(bvh.nodes().size());
  layout.triangle_count = static_cast<int>(bvh.triangles().size());
  layout.nodes.reserve(bvh.nodes().size() * 8);
  for (const TriangleBvh::Node& node : bvh.nodes()) {
    double magnitude = 1.0;
    for (int axis = 0; axis < 3; ++axis)
      magnitude = std::max({magnitude, std::abs(node.lower[axis]), std::abs(node.upper[axis])});
    const double padding = kGpuBoxPadding * magnitude;
    for (int axis = 0; axis < 3; ++axis) layout.nodes.push_back(round_outwards(node.lower[axis] - padding, true));
    layout.nodes.push_back(static_cast<float>(node.first));
    for (int axis = 0; axis < 3; ++axis) layout.nodes.push_back(round_outwards(node.upper[axis] + padding, false));
    layout.nodes.push_back(static_cast<float>(node.count));
  }
  layout.triangles.reserve(bvh.triangles().size() * 12);
  for (const std::uint32_t index : bvh.triangle_order()) {
    const BvhTriangle& triangle = bvh.triangles()[index];
    for (const glm::dvec3& vertex : {triangle.v0, triangle.v1, triangle.v2}) {
      for (int axis = 0; axis < 3; ++axis) layout.triangles.push_back(static_cast<float>(vertex[axis]));
      layout.triangles.push_back(0.0f);
    }
  }
  return layout;
}

std::vector<BvhTriangle> scene_occluder_triangles(const Scene& scene) {
  std::vector<BvhTriangle> triangles;
  triangles.reserve(scene.triangle_count());
  for (const TriangleMesh& mesh : scene.meshes)
    for (const glm::uvec3& triangle : mesh.triangles)
      triangles.push_back({glm::dvec3(mesh.positions.at(triangle.x)), glm::dvec3(mesh.positions.at(triangle.y)),
                           glm::dvec3(mesh.positions.at(triangle.z)), false});
  return triangles;
}

}  // namespace shclip::host
