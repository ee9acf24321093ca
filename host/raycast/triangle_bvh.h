// A bounding volume hierarchy over triangles for nearest-hit ray queries: binary, axis-aligned
// boxes, built by median split (the triangles are split in half by centroid along the longest axis
// of their centroids' box) down to kMaximumLeafTriangles per leaf.
//
// The nearest hit is the one with the smallest t; among equal t the lowest triangle index wins,
// so intersect() returns exactly what intersect_brute_force() (every triangle tested) returns:
// boxes are padded by a relative 1e-9 so that rounding in the box test never rejects a triangle
// the triangle test would hit. Immutable after construction; queries may run on many threads.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "ray.h"
#include "ray_triangle_intersection.h"

namespace shclip::host {

struct BvhTriangle {
  glm::dvec3 v0, v1, v2;
  bool cull_back_face = false;
};

struct BvhHit {
  TriangleHit hit;
  std::uint32_t triangle_index = 0;  // into the vector given to the constructor
};

class TriangleBvh {
 public:
  static constexpr int kMaximumLeafTriangles = 4;

  explicit TriangleBvh(std::vector<BvhTriangle> triangles);

  std::optional<BvhHit> intersect(const Ray& ray) const;
  std::optional<BvhHit> intersect_brute_force(const Ray& ray) const;

  struct Node {
    glm::dvec3 lower{0.0};
    glm::dvec3 upper{0.0};
    std::uint32_t first = 0;  // leaf: first entry of triangle_order_; interior: left child (right = left + 1)
    std::uint32_t count = 0;  // leaf: triangle count (> 0); interior: 0
  };

  const std::vector<BvhTriangle>& triangles() const { return triangles_; }
  std::size_t node_count() const { return nodes_.size(); }
  int depth() const { return depth_; }
  // The tree as built (node 0 the root; empty without triangles) and the permutation its leaves
  // index: leaf triangle i of a node is triangles()[triangle_order()[first + i]]. For flattening
  // the tree into other layouts (triangle_bvh_gpu_layout.h).
  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<std::uint32_t>& triangle_order() const { return triangle_order_; }

 private:
  void build(std::uint32_t node_index, std::uint32_t begin, std::uint32_t end, int depth);

  std::vector<BvhTriangle> triangles_;
  std::vector<std::uint32_t> triangle_order_;
  std::vector<Node> nodes_;
  int depth_ = 0;
};

}  // namespace shclip::host
