// shclip-render G-buffer pass, fragment stage: four float render targets per pixel.
//   0: world position xyz, w = pixel kind (0 background, 1 surface, 2 emitter)
//   1: shading normal xyz (interpolated, unit, reversed on the back face of a double-sided
//      material, as the CPU G-buffer of host/raycast does), w = material index
//   2: surface: diffuse albedo rgb, w = perceptual roughness; emitter: its radiance rgb
//   3: surface: specular F0 rgb, w = Phong exponent
// Single-sided materials and one-sided lights are drawn with back-face culling, so a pixel sees
// exactly what the ray caster and host/reference/emitter_visibility.h see.
#version 450
#extension GL_GOOGLE_include_directive : require

layout(location = 0) in vec3 world_position;
layout(location = 1) in vec3 world_normal;

#if defined(SHCLIP_RENDER_VULKAN)
// Vulkan: the uniforms below as one push-constant block, shared with gbuffer.vert.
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
uniform int pixel_kind;         // 1 surface, 2 emitter
uniform int material_index;
uniform int double_sided;       // 1: back faces are lit with the reversed normal
uniform vec3 diffuse_color;     // surface: diffuse albedo; emitter: radiance
uniform float roughness;
uniform vec3 specular_f0;
uniform float phong_exponent;
#endif
#if defined(SHCLIP_FEATURE_EMITTERS) && !defined(SHCLIP_RENDER_VULKAN)
// A band-limited emitter (host/features, OpenGL only): its radiance towards the camera is scaled
// by its profile sum_l a_l P_l(cos), cos between the light's front normal and the direction to the
// camera; a count of 0 (surfaces, uniform lights) leaves it alone.
uniform vec3 camera_position;
uniform vec3 emitter_normal;
uniform int emission_profile_count;
uniform float emission_profile[16];
#include "legendre_series.glsl"
#endif

layout(location = 0) out vec4 position_and_kind;
layout(location = 1) out vec4 normal_and_material;
layout(location = 2) out vec4 diffuse_and_roughness;
layout(location = 3) out vec4 specular_and_exponent;

void main() {
  vec3 normal = world_normal;
  float normal_length = length(normal);
  normal = normal_length > 0.0 ? normal / normal_length : vec3(0.0, 0.0, 1.0);
  if (double_sided != 0 && !gl_FrontFacing) normal = -normal;
  position_and_kind = vec4(world_position, float(pixel_kind));
  normal_and_material = vec4(normal, float(material_index));
  diffuse_and_roughness = vec4(diffuse_color, roughness);
#if defined(SHCLIP_FEATURE_EMITTERS) && !defined(SHCLIP_RENDER_VULKAN)
  if (emission_profile_count > 0) {
    float x = dot(normalize(camera_position - world_position), emitter_normal);
    diffuse_and_roughness.rgb *= legendre_series(emission_profile, emission_profile_count, x);
  }
#endif
  specular_and_exponent = vec4(specular_f0, phong_exponent);
}
