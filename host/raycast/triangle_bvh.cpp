#include "triangle_bvh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include <glm/common.hpp>

#include "shclip/errors.h"

namespace shclip::host {
namespace {

constexpr double kBoxPadding = 1e-9;  // relative to the box's largest coordinate magnitude
constexpr int kStackSize = 64;

struct RaySlabs {
  glm::dvec3 origin;
  glm::dvec3 inverse_direction;
  std::array<bool, 3> parallel;  // direction component is zero
};

RaySlabs make_slabs(const Ray& ray) {
  RaySlabs slabs;
  slabs.origin = ray.origin;
  for (int axis = 0; axis < 3; ++axis) {
    slabs.parallel[axis] = ray.direction[axis] == 0.0;
    slabs.inverse_direction[axis] = slabs.parallel[axis] ? 0.0 : 1.0 / ray.direction[axis];
  }
  return slabs;
}

// The entry parameter of the ray into the box within [t_near, t_far], or a negative-length
// interval (returns false) when it misses. Kay & Kajiya's slab test.
bool enter_box(const RaySlabs& slabs, const glm::dvec3& lower, const glm::dvec3& upper, double t_near, double t_far,
               double* entry) {
  for (int axis = 0; axis < 3; ++axis) {
    if (slabs.parallel[axis]) {
      if (slabs.origin[axis] < lower[axis] || slabs.origin[axis] > upper[axis]) return false;
      continue;
    }
    double t0 = (lower[axis] - slabs.origin[axis]) * slabs.inverse_direction[axis];
    double t1 = (upper[axis] - slabs.origin[axis]) * slabs.inverse_direction[axis];
    if (t0 > t1) std::swap(t0, t1);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
    if (t_near > t_far) return false;
  }
  *entry = t_near;
  return true;
}

// Whether `candidate` is nearer than the best so far: smaller t, or equal t and lower index.
bool is_nearer(const BvhHit& candidate, const std::optional<BvhHit>& best) {
  return !best || candidate.hit.t < best->hit.t ||
         (candidate.hit.t == best->hit.t && candidate.triangle_index < best->triangle_index);
}

glm::dvec3 centroid(const BvhTriangle& triangle) { return (triangle.v0 + triangle.v1 + triangle.v2) / 3.0; }

}  // namespace

TriangleBvh::TriangleBvh(std::vector<BvhTriangle> triangles) : triangles_(std::move(triangles)) {
  if (triangles_.size() >= (std::size_t{1} << 31)) throw InvalidInput("too many triangles for the BVH");
  for (const BvhTriangle& triangle : triangles_) {
    for (const glm::dvec3& vertex : {triangle.v0, triangle.v1, triangle.v2}) {
      if (!std::isfinite(vertex.x) || !std::isfinite(vertex.y) || !std::isfinite(vertex.z)) {
        throw InvalidInput("a BVH triangle vertex is not finite");
      }
    }
  }
  triangle_order_.resize(triangles_.size());
  for (std::uint32_t i = 0; i < triangle_order_.size(); ++i) triangle_order_[i] = i;
  if (triangles_.empty()) return;
  nodes_.reserve(2 * (triangles_.size() / kMaximumLeafTriangles + 1));
  nodes_.emplace_back();
  build(0, 0, static_cast<std::uint32_t>(triangles_.size()), 1);
}

void TriangleBvh::build(std::uint32_t node_index, std::uint32_t begin, std::uint32_t end, int depth) {
  depth_ = std::max(depth_, depth);
  glm::dvec3 lower(INFINITY), upper(-INFINITY), centroid_lower(INFINITY), centroid_upper(-INFINITY);
  for (std::uint32_t i = begin; i < end; ++i) {
    const BvhTriangle& triangle = triangles_[triangle_order_[i]];
    lower = glm::min(lower, glm::min(triangle.v0, glm::min(triangle.v1, triangle.v2)));
    upper = glm::max(upper, glm::max(triangle.v0, glm::max(triangle.v1, triangle.v2)));
    centroid_lower = glm::min(centroid_lower, centroid(triangle));
    centroid_upper = glm::max(centroid_upper, centroid(triangle));
  }
  const double magnitude = std::max({1.0, std::abs(lower.x), std::abs(lower.y), std::abs(lower.z), std::abs(upper.x),
                                     std::abs(upper.y), std::abs(upper.z)});
  nodes_[node_index].lower = lower - glm::dvec3(kBoxPadding * magnitude);
  nodes_[node_index].upper = upper + glm::dvec3(kBoxPadding * magnitude);
  if (end - begin <= static_cast<std::uint32_t>(kMaximumLeafTriangles) || depth >= kStackSize - 1) {
    nodes_[node_index].first = begin;
    nodes_[node_index].count = end - begin;
    return;
  }
  const glm::dvec3 extent = centroid_upper - centroid_lower;
  const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
  const std::uint32_t middle = begin + (end - begin) / 2;
  // (centroid, index) is a strict total order, so the split does not depend on the sort's internals.
  std::nth_element(triangle_order_.begin() + begin, triangle_order_.begin() + middle, triangle_order_.begin() + end,
                   [this, axis](std::uint32_t a, std::uint32_t b) {
                     const double ca = centroid(triangles_[a])[axis];
                     const double cb = centroid(triangles_[b])[axis];
                     return ca < cb || (ca == cb && a < b);
                   });
  const auto left = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  nodes_.emplace_back();
  nodes_[node_index].first = left;
  nodes_[node_index].count = 0;
  build(left, begin, middle, depth + 1);
  build(left + 1, middle, end, depth + 1);
}

std::optional<BvhHit> TriangleBvh::intersect(const Ray& ray) const {
  std::optional<BvhHit> best;
  if (nodes_.empty()) return best;
  const RaySlabs slabs = make_slabs(ray);
  struct Entry {
    std::uint32_t node;
    double entry;
  };
  std::array<Entry, kStackSize> stack;
  int stack_size = 0;
  double root_entry = 0.0;
  if (!enter_box(slabs, nodes_[0].lower, nodes_[0].upper, ray.t_min, ray.t_max, &root_entry)) return best;
  stack[stack_size++] = {0, root_entry};
  while (stack_size > 0) {
    const Entry entry = stack[--stack_size];
    // Equal t can still win on a lower index, so only boxes entered strictly later are skipped.
    if (best && entry.entry > best->hit.t) continue;
    const Node& node = nodes_[entry.node];
    if (node.count > 0) {
      Ray clipped = ray;
      if (best) clipped.t_max = best->hit.t;
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
        const std::uint32_t index = triangle_order_[i];
        const BvhTriangle& triangle = triangles_[index];
        if (const auto hit = intersect_ray_triangle(clipped, triangle.v0, triangle.v1, triangle.v2,
                                                    triangle.cull_back_face)) {
          const BvhHit candidate{*hit, index};
          if (is_nearer(candidate, best)) {
            best = candidate;
            clipped.t_max = hit->t;
          }
        }
      }
      continue;
    }
    const double t_far = best ? best->hit.t : ray.t_max;
    double entries[2];
    bool entered[2];
    for (int child = 0; child < 2; ++child) {
      const Node& child_node = nodes_[node.first + static_cast<std::uint32_t>(child)];
      entered[child] = enter_box(slabs, child_node.lower, child_node.upper, ray.t_min, t_far, &entries[child]);
    }
    // Push the farther child first so the nearer one is popped next.
    const int nearer = entered[0] && entered[1] ? (entries[1] < entries[0] ? 1 : 0) : (entered[0] ? 0 : 1);
    for (const int child : {1 - nearer, nearer}) {
      if (entered[child]) stack[stack_size++] = {node.first + static_cast<std::uint32_t>(child), entries[child]};
    }
  }
  return best;
}

std::optional<BvhHit> TriangleBvh::intersect_brute_force(const Ray& ray) const {
  std::optional<BvhHit> best;
  for (std::uint32_t index = 0; index < triangles_.size(); ++index) {
    const BvhTriangle& triangle = triangles_[index];
    if (const auto hit = intersect_ray_triangle(ray, triangle.v0, triangle.v1, triangle.v2, triangle.cull_back_face)) {
      const BvhHit candidate{*hit, index};
      if (is_nearer(candidate, best)) best = candidate;
    }
  }
  return best;
}

}  // namespace shclip::host
