// A TriangleBvh (triangle_bvh.h) flattened for a shader that traverses it: the layout that
// host/monte_carlo/shaders/triangle_bvh_visibility.glsl reads from two std430 arrays of vec4.
//
//   nodes      two vec4 per node, node 0 the root: (lower.xyz, first), (upper.xyz, count).
//              count > 0: a leaf with the triangles first .. first + count - 1 of `triangles`;
//              count = 0: an interior node whose children are nodes first and first + 1.
//              first and count are stored as floats (exact below 2^24, checked).
//   triangles  three vec4 per triangle, in the leaves' order: the vertices (xyz, w = 0).
//
// The boxes are the BVH's, rounded outwards to float and padded by kGpuBoxPadding of the box's
// largest coordinate magnitude (at least 1): a float slab test rounds its products to ~6e-8
// relative, so without the padding it could reject a box that a ray grazes and the triangle test
// would hit. Coordinates are rounded to float (a shader's precision); the traversal's own rules
// (edges, ends of the segment) are in the GLSL file.
#pragma once

#include <vector>

#include "scene.h"
#include "triangle_bvh.h"

namespace shclip::host {

inline constexpr double kGpuBoxPadding = 1e-5;
// The traversal's stack (SHCLIP_VISIBILITY_STACK_SIZE in the GLSL): a tree deeper than this is
// rejected. The any-hit traversal pops one node and pushes at most two, so it holds at most
// depth + 1 entries; a median-split tree of n triangles is about log2(n / 4) + 1 deep.
inline constexpr int kGpuBvhStackSize = 32;

struct TriangleBvhGpuLayout {
  std::vector<float> nodes;      // 8 floats per node
  std::vector<float> triangles;  // 12 floats per triangle
  int node_count = 0;
  int triangle_count = 0;
};

// Throws InvalidInput when the tree is deeper than kGpuBvhStackSize - 1 or has 2^24 nodes or more.
TriangleBvhGpuLayout make_triangle_bvh_gpu_layout(const TriangleBvh& bvh);

// Every mesh triangle of the scene as an occluder for shadow rays: no back-face culling (a
// triangle blocks light from either side, whatever its material's sidedness). The lights' own
// polygons are not meshes and are not included.
std::vector<BvhTriangle> scene_occluder_triangles(const Scene& scene);

}  // namespace shclip::host
