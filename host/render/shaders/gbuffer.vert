// shclip-render G-buffer pass, vertex stage: world-space meshes (and the emitter polygons,
// triangulated on the host) through the camera's OpenGL view-projection matrix
// (host/scene/camera.h), the same matrices the CPU ray caster derives its rays from.
#version 450

layout(location = 0) in vec3 vertex_position;  // world space
layout(location = 1) in vec3 vertex_normal;    // world space (unused for emitters)

#if defined(SHCLIP_RENDER_VULKAN)
// Vulkan: the uniforms of both stages are one push-constant block (the same in gbuffer.frag).
layout(push_constant) uniform GbufferParameters {
  mat4 view_projection;
  vec3 diffuse_color;
  float roughness;
  vec3 specular_f0;
  float phong_exponent;
  int pixel_kind;
  int material_index;
  int double_sided;
};
#else
uniform mat4 view_projection;
#endif

layout(location = 0) out vec3 world_position;
layout(location = 1) out vec3 world_normal;

void main() {
  world_position = vertex_position;
  world_normal = vertex_normal;
  gl_Position = view_projection * vec4(vertex_position, 1.0);
}
