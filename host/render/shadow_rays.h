// The shadow rays of the OpenGL lighting pass (SHCLIP_FEATURE_SHADOWS, shaders/lighting_shadows.glsl):
// what the renderer uploads and the two settings it passes as uniforms.
//
// Design (host/features/README.md, "Shadows"): visibility is traced on the GPU, in the lighting
// shader, against a BVH built on the host (host/raycast/triangle_bvh.h) and flattened into two
// storage buffers (host/raycast/triangle_bvh_gpu_layout.h), because every frame of `mc` and of the
// control variates needs new rays for new samples, where a CPU ray tracer would need the samples
// read back and the visibilities uploaded each frame.
#pragma once

#include "scene.h"
#include "triangle_bvh_gpu_layout.h"

namespace shclip::host {

// The scene's occluders (every mesh triangle, either side) as the shader's BVH layout.
TriangleBvhGpuLayout make_shadow_ray_bvh(const Scene& scene);

// The shadow rays' epsilon (visibility_epsilon): kShadowRayEpsilonFraction of the diagonal of the
// box bounding the scene's meshes and lights (at least 1e-6 of a unit). A segment starts that far
// from the point along its normal and ends that far (in t) before the light's plane.
inline constexpr double kShadowRayEpsilonFraction = 1e-4;
double shadow_ray_epsilon(const Scene& scene);

// Nodes a shadow ray may visit (visibility_max_steps; a ray that needs more counts as unblocked).
// Elsewhere kShadowRayMaximumSteps. On a CPU driver (llvmpipe: all loops of an invocation share
// 65535 iterations, glsl/README.md) the 2 x lights x samples rays of a pixel share a quarter of
// them (gpu::cpu_driver_loop_budget(2): the small-polygon rule has half, the boundary formulas and
// the estimator the rest): the bound is that share over the rays, at most kShadowRayMaximumSteps;
// below kShadowRayMinimumSteps it throws InvalidInput naming the most samples per frame the scene
// allows.
inline constexpr int kShadowRayMaximumSteps = 1024;
inline constexpr int kShadowRayMinimumSteps = 64;
int shadow_ray_max_steps(int light_count, int samples_per_frame, bool cpu_driver);

// The ray-march pass's shadow rays (one per step and source): kShadowRayMinimumSteps nodes each on
// a CPU driver, whose loop budget the march's steps share (medium_march_steps_for_driver counts
// them), else kShadowRayMaximumSteps.
inline int medium_shadow_ray_max_steps(bool cpu_driver) {
  return cpu_driver ? kShadowRayMinimumSteps : kShadowRayMaximumSteps;
}

}  // namespace shclip::host
