#include "scene.h"

namespace shclip::host {

std::size_t Scene::triangle_count() const {
  std::size_t count = 0;
  for (const TriangleMesh& mesh : meshes) count += mesh.triangles.size();
  return count;
}

}  // namespace shclip::host
