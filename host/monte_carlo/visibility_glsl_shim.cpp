// Compiles shaders/triangle_bvh_visibility.glsl as C++ (tests/glsl/glsl_cpp_shim.h) inside
// namespace visibility_glsl::glsl, its storage buffers and step bound as globals. Built with
// -fsingle-precision-constant and -ffp-contract=off, like the other shim instances.
#include "visibility_glsl_shim.h"

#include <vector>

#include "glsl_cpp_shim.h"

namespace visibility_glsl {
namespace glsl {
using namespace shclip_glsl_shim;

const vec4* shclip_bvh_nodes = nullptr;
const vec4* shclip_bvh_triangles = nullptr;
int shclip_bvh_node_count = 0;
int visibility_max_steps = 256;

#define SHCLIP_VISIBILITY_MAX_STEPS visibility_max_steps
#include "shaders/triangle_bvh_visibility.glsl"

std::vector<vec4> to_vec4(const std::vector<float>& values) {
  std::vector<vec4> result(values.size() / 4);
  for (std::size_t i = 0; i < result.size(); ++i)
    result[i] = vec4(values[4 * i], values[4 * i + 1], values[4 * i + 2], values[4 * i + 3]);
  return result;
}
}  // namespace glsl

struct GlslVisibility::Buffers {
  std::vector<glsl::vec4> nodes, triangles;
  int node_count = 0;
};

GlslVisibility::GlslVisibility(const shclip::host::TriangleBvhGpuLayout& layout) : buffers_(std::make_unique<Buffers>()) {
  buffers_->nodes = glsl::to_vec4(layout.nodes);
  buffers_->triangles = glsl::to_vec4(layout.triangles);
  buffers_->node_count = layout.node_count;
}

GlslVisibility::~GlslVisibility() = default;

VisibilityQuery GlslVisibility::trace(const Float3& origin, const Float3& direction, float t_min, float t_max,
                                      int max_steps) const {
  glsl::shclip_bvh_nodes = buffers_->nodes.data();
  glsl::shclip_bvh_triangles = buffers_->triangles.data();
  glsl::shclip_bvh_node_count = buffers_->node_count;
  glsl::visibility_max_steps = max_steps;
  const glsl::ShclipVisibilityQuery query =
      glsl::shclip_trace_visibility(glsl::vec3(origin[0], origin[1], origin[2]),
                                    glsl::vec3(direction[0], direction[1], direction[2]), t_min, t_max);
  glsl::shclip_bvh_nodes = glsl::shclip_bvh_triangles = nullptr;
  return {query.occluded, query.exhausted, query.steps};
}

}  // namespace visibility_glsl
