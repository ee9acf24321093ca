// The scene every renderer of the host draws: triangle meshes in world space with per-vertex
// normals, their materials, polygon lights and one camera. Meshes are float (as in the glTF
// buffers and on the GPU); lights and the camera are double (as parsed from the JSON, for the CPU
// reference integrators).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "camera.h"
#include "material.h"
#include "polygon_light.h"
#include "scene_effects.h"

namespace shclip::host {

struct TriangleMesh {
  std::string name;              // "<mesh name or index>/<primitive index>"
  std::vector<glm::vec3> positions;  // world space
  std::vector<glm::vec3> normals;    // world space, unit, one per position
  // Vertex indices, counter-clockwise seen from the front face in world space (the loader
  // reverses triangles of nodes whose transform mirrors, as glTF prescribes).
  std::vector<glm::uvec3> triangles;
  int material_index = 0;        // into Scene::materials
};

struct Scene {
  std::string source;  // the file it was loaded from (for messages)
  std::vector<TriangleMesh> meshes;
  std::vector<Material> materials;
  std::vector<PolygonLight> lights;
  std::vector<PolygonPortal> portals;          // SHCLIP_portal nodes (scene_effects.h)
  std::optional<HomogeneousMedium> medium;      // the file's SHCLIP_medium, if any
  Camera camera;

  std::size_t triangle_count() const;
};

}  // namespace shclip::host
