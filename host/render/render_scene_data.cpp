#include "render_scene_data.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>

#include "light_polygon_triangulation.h"
#include "shclip/errors.h"

#ifndef SHCLIP_ASSETS_DIRECTORY
#error "SHCLIP_ASSETS_DIRECTORY must name the repository's assets/ folder"
#endif

namespace shclip::host {

InterleavedMesh interleave_triangle_mesh(const TriangleMesh& mesh) {
  InterleavedMesh interleaved;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3 p = mesh.positions[i], n = mesh.normals[i];
    interleaved.vertices.insert(interleaved.vertices.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
  }
  for (const glm::uvec3& triangle : mesh.triangles)
    interleaved.indices.insert(interleaved.indices.end(), {triangle.x, triangle.y, triangle.z});
  return interleaved;
}

InterleavedMesh interleave_light_emitter(const PolygonLight& light) {
  InterleavedMesh interleaved;
  for (const glm::dvec3& v : light.vertices) {
    const glm::dvec3 n = light.front_normal;
    interleaved.vertices.insert(interleaved.vertices.end(),
                                {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z),
                                 static_cast<float>(n.x), static_cast<float>(n.y), static_cast<float>(n.z)});
  }
  for (const std::array<int, 3>& triangle : triangulate_polygon_light(light))
    for (int corner : triangle) interleaved.indices.push_back(static_cast<std::uint32_t>(corner));
  return interleaved;
}

std::vector<PackedRenderLight> pack_render_lights(const std::vector<PolygonLight>& lights) {
  std::vector<PackedRenderLight> packed_lights;
  for (const PolygonLight& light : lights) {
    PackedRenderLight packed{};
    for (std::size_t k = 0; k < light.vertices.size() && k < 8; ++k)
      for (int c = 0; c < 3; ++c) packed.vertices[k][c] = static_cast<float>(light.vertices[k][c]);
    for (int c = 0; c < 3; ++c) packed.radiance[c] = static_cast<float>(light.radiance[c]);
    packed.vertex_count = static_cast<std::int32_t>(light.vertices.size());
    packed.two_sided = light.two_sided ? 1 : 0;
    packed_lights.push_back(packed);
  }
  if (packed_lights.empty()) packed_lights.push_back(PackedRenderLight{});
  return packed_lights;
}

std::vector<float> ltc_texture_texels(const LtcTable& table) {
  const std::size_t texels = static_cast<std::size_t>(kLtcTableSize) * kLtcTableSize;
  std::vector<float> values(texels * 4 * 2, 0.0f);
  for (const LtcTableCell& cell : table.cells()) {
    const std::size_t texel = static_cast<std::size_t>(cell.view_index * kLtcTableSize + cell.roughness_index) * 4;
    const LtcCoefficients<double>& c = cell.coefficients;
    values[texel] = static_cast<float>(c.m00);
    values[texel + 1] = static_cast<float>(c.m02);
    values[texel + 2] = static_cast<float>(c.m11);
    values[texel + 3] = static_cast<float>(c.m20);
    values[texels * 4 + texel] = static_cast<float>(c.magnitude);
    values[texels * 4 + texel + 1] = static_cast<float>(c.fresnel);
  }
  return values;
}

RenderTables load_render_tables(const GlDeferredRendererOptions& options) {
  const std::string assets = SHCLIP_ASSETS_DIRECTORY;
  const std::string brdf_path =
      options.brdf_sh_table_path.empty() ? assets + "/brdf_sh/ggx_sh_table.bin" : options.brdf_sh_table_path;
  BrdfShTable brdf_table = BrdfShTable::load(brdf_path);
  LtcTable ltc_table =
      load_ltc_table(options.ltc_table_path.empty() ? assets + "/ltc/ggx_ltc_64x64.csv" : options.ltc_table_path);
  return {brdf_path, std::move(brdf_table), std::move(ltc_table)};
}

void check_render_request(ShadingMethod method, int order, int frames, int brdf_sh_order) {
  const int maximum_order = std::min(kMaximumShOrder, brdf_sh_order);
  if (shading_method_uses_order(method) && (order < kMinimumShOrder || order > maximum_order))
    throw InvalidInput("order " + std::to_string(order) + " for " + shading_method_name(method) + " (1 to " +
                       std::to_string(maximum_order) + ")");
  if (frames < 1) throw InvalidInput("frame count " + std::to_string(frames) + " (at least 1)");
}

void append_gbuffer_pixel(GpuGBuffer& gbuffer, const float* position_kind, const float* normal_material) {
  const int kind = static_cast<int>(position_kind[3] + 0.5f);
  gbuffer.kind.push_back(static_cast<GpuPixelKind>(std::clamp(kind, 0, 2)));
  gbuffer.position.emplace_back(position_kind[0], position_kind[1], position_kind[2]);
  gbuffer.normal.emplace_back(normal_material[0], normal_material[1], normal_material[2]);
  gbuffer.material_index.push_back(kind == 1 ? static_cast<int>(normal_material[3] + 0.5f) : -1);
}

}  // namespace shclip::host
