#include "scene_ray_caster.h"

#include <glm/geometric.hpp>

namespace shclip::host {
namespace {

std::vector<BvhTriangle> scene_triangles(const Scene& scene) {
  std::vector<BvhTriangle> triangles;
  triangles.reserve(scene.triangle_count());
  for (const TriangleMesh& mesh : scene.meshes) {
    const bool cull = !scene.materials.at(static_cast<std::size_t>(mesh.material_index)).double_sided;
    for (const glm::uvec3& corners : mesh.triangles) {
      triangles.push_back({glm::dvec3(mesh.positions.at(corners.x)), glm::dvec3(mesh.positions.at(corners.y)),
                           glm::dvec3(mesh.positions.at(corners.z)), cull});
    }
  }
  return triangles;
}

}  // namespace

SceneRayCaster::SceneRayCaster(const Scene& scene) : scene_(scene), bvh_(scene_triangles(scene)) {
  sources_.reserve(scene.triangle_count());
  for (std::size_t mesh = 0; mesh < scene.meshes.size(); ++mesh) {
    for (std::size_t triangle = 0; triangle < scene.meshes[mesh].triangles.size(); ++triangle) {
      sources_.push_back({static_cast<int>(mesh), static_cast<int>(triangle)});
    }
  }
}

std::optional<SceneHit> SceneRayCaster::intersect(const Ray& ray) const {
  const std::optional<BvhHit> bvh_hit = bvh_.intersect(ray);
  if (!bvh_hit) return std::nullopt;
  const TriangleSource source = sources_[bvh_hit->triangle_index];
  const TriangleMesh& mesh = scene_.meshes[static_cast<std::size_t>(source.mesh_index)];
  const glm::uvec3 corners = mesh.triangles[static_cast<std::size_t>(source.triangle_index)];
  const BvhTriangle& triangle = bvh_.triangles()[bvh_hit->triangle_index];
  const double u = bvh_hit->hit.u, v = bvh_hit->hit.v, w = 1.0 - u - v;

  SceneHit hit;
  hit.t = bvh_hit->hit.t;
  hit.position = w * triangle.v0 + u * triangle.v1 + v * triangle.v2;
  hit.front_face = bvh_hit->hit.front_face;
  const double side = hit.front_face ? 1.0 : -1.0;
  hit.geometric_normal = side * glm::normalize(glm::cross(triangle.v1 - triangle.v0, triangle.v2 - triangle.v0));
  const glm::dvec3 interpolated = w * glm::dvec3(mesh.normals[corners.x]) + u * glm::dvec3(mesh.normals[corners.y]) +
                                  v * glm::dvec3(mesh.normals[corners.z]);
  const double length = glm::length(interpolated);
  // Opposite vertex normals can cancel; the face's own normal is then the only sensible choice.
  hit.shading_normal = length > 1e-12 ? side * interpolated / length : hit.geometric_normal;
  hit.mesh_index = source.mesh_index;
  hit.triangle_index = source.triangle_index;
  hit.scene_triangle_index = bvh_hit->triangle_index;
  hit.material_index = mesh.material_index;
  return hit;
}

}  // namespace shclip::host
