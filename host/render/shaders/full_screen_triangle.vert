// One triangle covering the viewport, from gl_VertexID alone (no vertex buffer).
#version 450
#if defined(SHCLIP_RENDER_VULKAN)
#define gl_VertexID gl_VertexIndex  // Vulkan GLSL's name for it
#endif

void main() {
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
