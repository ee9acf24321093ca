// Nearest-hit ray queries against a Scene's triangles: a TriangleBvh over every mesh triangle in
// world space (double), and what a shading point needs from a hit.
//
// Sidedness follows glTF materials: back faces of single-sided materials are culled (as a
// rasteriser with back-face culling does); a back face of a double-sided material is hit with its
// normals reversed (glTF 2.0, "material.doubleSided").
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "ray.h"
#include "scene.h"
#include "triangle_bvh.h"

namespace shclip::host {

struct SceneHit {
  double t = 0.0;
  glm::dvec3 position{0.0};         // barycentric interpolation of the triangle's corners
  glm::dvec3 shading_normal{0.0};   // interpolated vertex normals, unit, towards the side hit
  glm::dvec3 geometric_normal{0.0}; // unit, towards the side hit
  int mesh_index = 0;
  int triangle_index = 0;           // within the mesh
  std::uint32_t scene_triangle_index = 0;  // meshes' triangles in order
  int material_index = 0;
  bool front_face = true;
};

class SceneRayCaster {
 public:
  explicit SceneRayCaster(const Scene& scene);  // keeps a reference: the scene must outlive it

  std::optional<SceneHit> intersect(const Ray& ray) const;
  const TriangleBvh& bvh() const { return bvh_; }

 private:
  struct TriangleSource {
    int mesh_index;
    int triangle_index;
  };

  const Scene& scene_;
  std::vector<TriangleSource> sources_;
  TriangleBvh bvh_;
};

}  // namespace shclip::host
