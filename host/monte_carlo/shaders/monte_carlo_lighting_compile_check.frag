#version 450
// Compile check of monte_carlo_lighting.glsl (host/monte_carlo/CMakeLists.txt): a minimal lighting
// pass that calls the estimator, so that glslangValidator checks it for Vulkan and OpenGL.
#extension GL_GOOGLE_include_directive : require
#if defined(SHCLIP_MC_INTEGRAND) && SHCLIP_MC_INTEGRAND != 0
// Shadowed (1) or the occluded residual (2): shadow rays through triangle_bvh_visibility.glsl.
layout(std430, binding = 1) readonly buffer Nodes {
  vec4 shclip_bvh_nodes[];
};
layout(std430, binding = 2) readonly buffer Triangles {
  vec4 shclip_bvh_triangles[];
};
layout(binding = 3, std140) uniform Visibility {
  int shclip_bvh_node_count;
  float visibility_epsilon;
};
#include "shaders/triangle_bvh_visibility.glsl"
float shclip_mc_segment_visibility(vec3 origin, vec3 direction, float t_max) {
  return shclip_trace_visibility(origin, direction, 0.0, t_max).occluded ? 0.0 : 1.0;
}
#define SHCLIP_MC_VISIBILITY_EPSILON visibility_epsilon
#endif
#include "shaders/monte_carlo_lighting.glsl"

layout(location = 0) in vec3 world_position;
layout(location = 1) in vec3 world_normal;
layout(location = 0) out vec4 color;

layout(binding = 0, std140) uniform Light {
  vec4 vertices[SHCLIP_MC_MAX_LIGHT_VERTICES];
  vec4 radiance_and_count;  // xyz radiance, w vertex count
  vec4 camera_position;     // w: two-sided (1) or not (0)
  uvec4 frame_and_samples;  // x frame, y sample count
} light;

void main() {
  vec3 vertices[SHCLIP_MC_MAX_LIGHT_VERTICES];
  for (int i = 0; i < SHCLIP_MC_MAX_LIGHT_VERTICES; ++i) vertices[i] = light.vertices[i].xyz;
  ShclipGgxMaterial material = shclip_ggx_material_from_metallic_roughness(vec3(0.8), 0.0, 0.5);
  uvec3 seed = uvec3(uvec2(gl_FragCoord.xy), light.frame_and_samples.x);
  vec3 estimate = shclip_mc_estimate_polygon_light(
      world_position, world_normal, light.camera_position.xyz - world_position, material, vertices,
      int(light.radiance_and_count.w), light.radiance_and_count.xyz, light.camera_position.w > 0.5, seed,
      int(light.frame_and_samples.y));
  color = vec4(estimate, 1.0);
}
