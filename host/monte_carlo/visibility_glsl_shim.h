// shaders/triangle_bvh_visibility.glsl compiled as C++ (visibility_glsl_shim.cpp, with
// tests/glsl/glsl_cpp_shim.h), for the tests: the shader's shadow-ray traversal over a BVH laid out
// by host/raycast/triangle_bvh_gpu_layout.h. Not thread-safe (the GLSL reads its buffers as
// globals, set per call).
#pragma once

#include <array>
#include <memory>

#include "triangle_bvh_gpu_layout.h"

namespace visibility_glsl {

using Float3 = std::array<float, 3>;

struct VisibilityQuery {
  bool occluded = false;
  bool exhausted = false;
  int steps = 0;
};

// The layout as the shader's two buffers.
class GlslVisibility {
 public:
  explicit GlslVisibility(const shclip::host::TriangleBvhGpuLayout& layout);
  ~GlslVisibility();
  // shclip_trace_visibility(origin, direction, t_min, t_max) with SHCLIP_VISIBILITY_MAX_STEPS = max_steps.
  VisibilityQuery trace(const Float3& origin, const Float3& direction, float t_min, float t_max, int max_steps) const;

 private:
  struct Buffers;
  std::unique_ptr<Buffers> buffers_;
};

}  // namespace visibility_glsl
