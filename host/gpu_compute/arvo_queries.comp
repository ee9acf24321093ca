// Test shader of arvo_loop_limit_test: one Phong polygon-light query per invocation, answered by
// glsl/shclip/arvo_phong.glsl (shclip_integrate_phong_over_polygon_light, automatic route). The
// workgroup is 8 wide, llvmpipe's SIMD width at 256 bits, so queries 8k..8k+7 share one SIMD
// group and its loop-iteration counter (glsl/README.md, "CPU drivers stop loops after 65535
// iterations").
#version 450
#extension GL_GOOGLE_include_directive : require

// A renderer light has at most 8 vertices; the default 32 costs llvmpipe compile time.
#define SHCLIP_MAX_POLYGON_VERTICES 8
#include "shclip/arvo_phong.glsl"

layout(local_size_x = 8) in;

struct ArvoQuery {
  vec4 vertices[4];  // xyz: a quad light in the shading frame
  vec4 normal;       // xyz
  vec4 reflected;    // xyz: the Phong lobe's axis
  int exponent;
  int pad0, pad1, pad2;
};
layout(std430, binding = 0) readonly buffer Queries { ArvoQuery queries[]; };
// x: brdf_times_cosine, y: cosine_power, z: the route (SHCLIP_AXIAL_MOMENT_*).
layout(std430, binding = 1) writeonly buffer Results { vec4 results[]; };

void main() {
  int i = int(gl_GlobalInvocationID.x);
  vec3 vertices[SHCLIP_MAX_POLYGON_VERTICES];
  for (int k = 0; k < SHCLIP_MAX_POLYGON_VERTICES; ++k) vertices[k] = k < 4 ? queries[i].vertices[k].xyz : vec3(0.0);
  ShclipPolygon light = shclip_make_polygon(vertices, 4);
  ShclipPhongPolygonLightIntegrals phong = shclip_integrate_phong_over_polygon_light(
      light, queries[i].normal.xyz, queries[i].reflected.xyz, queries[i].exponent, false);
  results[i] = vec4(phong.brdf_times_cosine, phong.cosine_power, float(phong.method_used), 0.0);
}
