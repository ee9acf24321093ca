// What the OpenGL and the Vulkan deferred renderers upload from a Scene, packed alike for the same
// shaders (shaders/gbuffer.vert, shaders/lighting.frag): interleaved meshes, the triangulated
// emitters, the lights in lighting.frag's std430 layout, the LTC textures and the tables' files;
// and the checks and G-buffer decoding both renderers share.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "brdf_sh_table.h"
#include "gl_deferred_renderer.h"  // GlDeferredRendererOptions, GpuGBuffer
#include "scene.h"
#include "shading_method.h"
#include "shclip/ltc.h"

namespace shclip::host {

// std430 `struct RenderLight` of shaders/lighting.frag.
struct alignas(16) PackedRenderLight {
  float vertices[8][4];
  float radiance[4];
  std::int32_t vertex_count;
  std::int32_t two_sided;
  std::int32_t padding[2];
};
static_assert(sizeof(PackedRenderLight) == 160, "std430 RenderLight is 160 bytes");

// A triangle list as both renderers' vertex input reads it: interleaved position + normal (six
// floats a vertex), 32-bit indices.
struct InterleavedMesh {
  std::vector<float> vertices;
  std::vector<std::uint32_t> indices;
};
InterleavedMesh interleave_triangle_mesh(const TriangleMesh& mesh);
// The emitter of a polygon light: its vertices (rounded to float) with its front normal, in the
// triangles of triangulate_polygon_light.
InterleavedMesh interleave_light_emitter(const PolygonLight& light);

// The lights in the std430 layout (at most 8 vertices each); one zero light when there are none
// (a buffer needs a size; the shader's light_count is 0).
std::vector<PackedRenderLight> pack_render_lights(const std::vector<PolygonLight>& lights);

// The two LTC textures, kLtcTableSize x kLtcTableSize RGBA each (texel x = roughness index, y =
// view index: glsl/shclip/ltc.glsl): the matrix texture (m00, m02, m11, m20), then the albedo
// texture (magnitude, fresnel, 0, 0).
std::vector<float> ltc_texture_texels(const LtcTable& table);

// The tables the lighting pass reads, from the options' paths or the assets' defaults (the BRDF
// SH table first: a missing file fails before the LTC table is read).
struct RenderTables {
  std::string brdf_sh_table_path;
  BrdfShTable brdf_sh_table;
  LtcTable ltc_table;
};
RenderTables load_render_tables(const GlDeferredRendererOptions& options);

// Throws InvalidInput for an order outside 1..min(kMaximumShOrder, brdf_sh_order) (methods with an
// order) or fewer than one frame.
void check_render_request(ShadingMethod method, int order, int frames, int brdf_sh_order);

// Appends one pixel decoded from the G-buffer's first two targets (RGBA: position + kind, normal +
// material index).
void append_gbuffer_pixel(GpuGBuffer& gbuffer, const float* position_kind, const float* normal_material);

}  // namespace shclip::host
