#include "gl_deferred_renderer.h"

// SHCLIP_RENDER_EFFECTS (1 unless the build says 0): 0 compiles this renderer without the scene
// effects (band-limited emitters, portals, a medium, shadows): their buffers, passes, uniforms and
// checks below are left out, and the plan of a scene that calls for one fails. That build is
// shclip-render-polygon-lights (CMakeLists.txt), against which the benchmark compares the frame
// time of an effect-free scene (issue 7: the effect-capable build must cost it nothing).
#ifndef SHCLIP_RENDER_EFFECTS
#define SHCLIP_RENDER_EFFECTS 1
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <map>
#include <string>
#include <utility>

#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include "brdf_sh_table.h"
#include "gpu_compute.h"
#include "lighting_shader_variant.h"
#include "render_scene_data.h"
#if SHCLIP_RENDER_EFFECTS
#include "portal_render_data.h"
#include "shadow_rays.h"
#include "shclip/spherical_harmonic_product.h"
#endif
#include "shclip/errors.h"
#include "shclip/ltc.h"
#include "shclip/zonal_lobes.h"

// The shaders of host/render/shaders/, includes resolved at build time (CMakeLists.txt).
namespace shclip::gpu {
extern const char kRenderGbufferVertexSource[];
extern const char kRenderGbufferFragmentSource[];
extern const char kRenderFullScreenTriangleSource[];
}  // namespace shclip::gpu

namespace shclip::host {
namespace {

constexpr int kGbufferTargetCount = 4;

std::string float_literal(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.9g", value);
  std::string text = buffer;
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

#if SHCLIP_RENDER_EFFECTS  // the effects' tables (triple products, the portals' phase products)
// The bits of a float, for a std430 table of 32-bit words.
std::int32_t float_bits(float value) {
  std::int32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

// A GL_STATIC_DRAW storage buffer of the words (one zero entry of 4 words when there are none, so
// that the binding is valid).
unsigned static_storage_buffer(const gpu::GlFunctions& gl, std::vector<std::int32_t> words) {
  if (words.empty()) words.resize(4, 0);
  unsigned buffer = 0;
  gl.GenBuffers(1, &buffer);
  gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, buffer);
  gl.BufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(words.size() * sizeof(std::int32_t)), words.data(),
                GL_STATIC_DRAW);
  gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  return buffer;
}
#endif

}  // namespace

int medium_march_steps_for_driver(int requested, int light_count, int max_vertices, int order, bool cpu_driver,
                                  int portal_count, int portal_order, bool zhf_projection, int shadow_ray_steps,
                                  int environment_order, bool monte_carlo) {
  if (!cpu_driver || light_count + portal_count <= 0) return std::max(1, requested);
  // Half of the CPU drivers' 65535 loop iterations (gpu::cpu_driver_loop_budget with one integration).
  const long long budget = gpu::cpu_driver_loop_budget(1);
  const long long sh_terms =
      monte_carlo ? 0LL
                  : static_cast<long long>(light_count) * (max_vertices * (order + 10) + 2 * order + 32) +
                        static_cast<long long>(portal_count) *
                            ((zhf_projection ? (2 * portal_order - 1) * (max_vertices * (portal_order + 6) + portal_order + 4)
                                             : max_vertices * (portal_order + 10)) +
                             portal_order * portal_order + 32);
  const long long sampled_part =
      shadow_ray_steps > 0 || monte_carlo
          ? static_cast<long long>(light_count + portal_count) *
                    (shadow_ray_steps + 8 * max_vertices + (monte_carlo ? 0 : order) + 16) +
                static_cast<long long>(portal_count) * environment_order * (2 * environment_order - 1)
          : 0LL;
  const long long per_step = sh_terms + sampled_part;
  return static_cast<int>(std::max(1LL, std::min<long long>(requested, budget / per_step)));
}

namespace {
// GlDeferredRendererOptions::material_orders: one order in 1..maximum_order per material.
void check_material_orders(const Scene& scene, const std::vector<int>& orders, int maximum_order) {
  if (orders.empty()) return;
  if (orders.size() != scene.materials.size())
    throw InvalidInput("material orders: " + std::to_string(orders.size()) + " given for " +
                       std::to_string(scene.materials.size()) + " materials");
  for (std::size_t k = 0; k < orders.size(); ++k)
    if (orders[k] < 1 || orders[k] > maximum_order)
      throw InvalidInput("material orders: order " + std::to_string(orders[k]) + " for material " + std::to_string(k) +
                         " ('" + scene.materials[k].name + "'), outside 1.." + std::to_string(maximum_order));
}
}  // namespace

void GlDeferredRenderer::make_render_target(unsigned& texture, unsigned internal_format, unsigned format) {
  const gpu::GlFunctions& gl = context_->gl();
  gl.GenTextures(1, &texture);
  gl.BindTexture(GL_TEXTURE_2D, texture);
  gl.TexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal_format), width_, height_, 0, format, GL_FLOAT, nullptr);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

GlDeferredRenderer::GlDeferredRenderer(const Scene& scene, int width, int height,
                                       const GlDeferredRendererOptions& options)
    : scene_(scene), width_(width), height_(height) {
  if (width <= 0 || height <= 0)
    throw InvalidInput("render size " + std::to_string(width) + " x " + std::to_string(height) +
                       " (both must be positive)");
  // The effects the scene calls for: the lighting shader's feature #defines; an effect not drawn
  // yet is an error before any GL work (host/features/render_plan.h).
  SceneFeatureSet drawn = deferred_renderer_features();
  const SceneFeatureSet scene_features = derive_scene_features(scene);
#if SHCLIP_RENDER_EFFECTS
  // The OpenGL renderer also draws band-limited emitters (with the sh methods).
  drawn.add(SceneFeature::emitters);
  drawn.add(SceneFeature::medium);  // with the sh methods (render)
  drawn.add(SceneFeature::portals);  // with the sh methods (render), in a medium too
  // Shadows with sh, sh-legendre and mc (draws_shadows): of band-limited emitters (the
  // estimator's samples carry the profile) and portals (the projected environment), in a medium
  // too (the surfaces' shadowed terms attenuated as the unshadowed ones; the ray-march pass's
  // in-scattering stays unshadowed: render's comment).
  if (options.shadows && scene_features.has(SceneFeature::shadows)) drawn.add(SceneFeature::shadows);
  plan_ = make_renderer_plan(scene_features, drawn, "the OpenGL deferred renderer");
#else
  plan_ = make_renderer_plan(scene_features, drawn,
                             "the OpenGL deferred renderer built without the scene effects (SHCLIP_RENDER_EFFECTS=0)");
#endif
  check_material_orders(scene, options.material_orders, kMaximumShOrder);
#if SHCLIP_RENDER_EFFECTS
  if (plan_.features.has(SceneFeature::emitters))
    for (const PolygonLight& light : scene.lights)
      emission_order_ = std::max(emission_order_, static_cast<int>(light.emission_profile.size()));
  const bool portals = plan_.features.has(SceneFeature::portals);
  // The environment-projection pass (portal_render_data.h): once, before any GL work.
  PortalEnvironments environments;
  std::vector<float> environment_weights;
  if (portals) {
    emission_order_ = std::max(emission_order_, options.environment_order);
    environment_order_ = options.environment_order;
    environments = load_portal_environments(scene);
    environment_weights = environment_lobe_weight_texels(environments, options.environment_order);
  }
#endif
  std::string error;
  context_ = gpu::GlContext::create(error);
  if (!context_) throw std::runtime_error("no OpenGL 4.5 context: " + error);
  const gpu::GlFunctions& gl = context_->gl();

  // The tables first: a missing file fails before any GL work.
  const RenderTables tables = load_render_tables(options);
  const BrdfShTable& brdf_table = tables.brdf_sh_table;
  // brdf_sh_table.glsl's grid macros, from the file's header.
  const BrdfShGrid& grid = brdf_table.grid();
  brdf_sh_defines_ = "#define SHCLIP_BRDF_SH_TABLE_ROUGHNESS_COUNT " + std::to_string(grid.roughness_count) + "\n" +
                     "#define SHCLIP_BRDF_SH_TABLE_VIEW_COUNT " + std::to_string(grid.view_count) + "\n" +
                     "#define SHCLIP_BRDF_SH_TABLE_ORDER " + std::to_string(brdf_table.order()) + "\n" +
                     "#define SHCLIP_BRDF_SH_TABLE_MINIMUM_ROUGHNESS " + float_literal(grid.minimum_roughness) + "\n" +
                     "#define SHCLIP_BRDF_SH_TABLE_MINIMUM_COS_THETA_VIEW " +
                     float_literal(grid.minimum_cos_theta_view) + "\n";
  brdf_sh_order_ = brdf_table.order();

  // Meshes: interleaved position + normal, 32-bit indices.
  const auto upload_mesh = [&](const InterleavedMesh& interleaved, int material_index) {
    const std::vector<float>& vertices = interleaved.vertices;
    const std::vector<std::uint32_t>& indices = interleaved.indices;
    MeshBuffers mesh;
    gl.GenVertexArrays(1, &mesh.vertex_array);
    gl.GenBuffers(1, &mesh.vertex_buffer);
    gl.GenBuffers(1, &mesh.index_buffer);
    gl.BindVertexArray(mesh.vertex_array);
    gl.BindBuffer(GL_ARRAY_BUFFER, mesh.vertex_buffer);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)), vertices.data(),
                  GL_STATIC_DRAW);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.index_buffer);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
                  indices.data(), GL_STATIC_DRAW);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    gl.BindVertexArray(0);
    mesh.index_count = static_cast<int>(indices.size());
    mesh.material_index = material_index;
    return mesh;
  };
  for (const TriangleMesh& mesh : scene.meshes)
    meshes_.push_back(upload_mesh(interleave_triangle_mesh(mesh), mesh.material_index));
  for (std::size_t l = 0; l < scene.lights.size(); ++l)
    lights_.push_back(upload_mesh(interleave_light_emitter(scene.lights[l]), static_cast<int>(l)));
  const std::vector<PackedRenderLight> packed_lights = pack_render_lights(scene.lights);
  gl.GenBuffers(1, &light_buffer_);
  gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, light_buffer_);
  gl.BufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(packed_lights.size() * sizeof(PackedRenderLight)),
                packed_lights.data(), GL_STATIC_DRAW);
  if (!options.material_orders.empty()) {
    gl.GenBuffers(1, &material_order_buffer_);
    gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, material_order_buffer_);
    const std::vector<std::int32_t> orders(options.material_orders.begin(), options.material_orders.end());
    gl.BufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(orders.size() * sizeof(std::int32_t)),
                  orders.data(), GL_STATIC_DRAW);
  }
#if SHCLIP_RENDER_EFFECTS
  if (plan_.features.has(SceneFeature::emitters)) {
    // lighting.frag's std430 EmissionProfile: the front normal (vec4), then 16 Legendre
    // coefficients (a uniform light: 1, 0, ...).
    std::vector<float> profiles;
    for (const PolygonLight& light : scene.lights) {
      const std::size_t offset = profiles.size();
      profiles.resize(offset + 20, 0.0f);
      for (int c = 0; c < 3; ++c) profiles[offset + static_cast<std::size_t>(c)] = static_cast<float>(light.front_normal[c]);
      if (light.emission_profile.empty()) profiles[offset + 4] = 1.0f;
      for (std::size_t l = 0; l < light.emission_profile.size(); ++l)
        profiles[offset + 4 + l] = static_cast<float>(light.emission_profile[l]);
    }
    if (profiles.empty()) profiles.resize(20, 0.0f);
    gl.GenBuffers(1, &emission_profile_buffer_);
    gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, emission_profile_buffer_);
    gl.BufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(profiles.size() * sizeof(float)), profiles.data(),
                  GL_STATIC_DRAW);
  }
  if (portals) {
    const std::vector<PackedRenderPortal> packed_portals = pack_render_portals(scene, environments);
    gl.GenBuffers(1, &portal_buffer_);
    gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, portal_buffer_);
    gl.BufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(packed_portals.size() * sizeof(PackedRenderPortal)),
                  packed_portals.data(), GL_STATIC_DRAW);
    gl.GenBuffers(1, &environment_weight_buffer_);
    gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, environment_weight_buffer_);
    gl.BufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(environment_weights.size() * sizeof(float)),
                  environment_weights.data(), GL_STATIC_DRAW);
  }
  if (plan_.features.has(SceneFeature::shadows)) {
    // The occluders' BVH (shaders/lighting_shadows.glsl): nodes at binding 6, triangles at 7.
    TriangleBvhGpuLayout layout = make_shadow_ray_bvh(scene);
    shadow_bvh_node_count_ = layout.node_count;
    shadow_ray_epsilon_ = static_cast<float>(shadow_ray_epsilon(scene));
    for (std::vector<float>* values : {&layout.nodes, &layout.triangles})
      if (values->empty()) values->resize(4, 0.0f);  // a buffer needs a size
    gl.GenBuffers(2, shadow_bvh_buffers_);
    const std::vector<float>* values[2] = {&layout.nodes, &layout.triangles};
    for (int b = 0; b < 2; ++b) {
      gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, shadow_bvh_buffers_[b]);
      gl.BufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(values[b]->size() * sizeof(float)),
                    values[b]->data(), GL_STATIC_DRAW);
    }
  }
#endif
  const std::vector<float>& brdf_values = brdf_table.gpu_buffer_values();
  gl.GenBuffers(1, &brdf_sh_buffer_);
  gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, brdf_sh_buffer_);
  gl.BufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(brdf_values.size() * sizeof(float)),
                brdf_values.data(), GL_STATIC_DRAW);
  gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, 0);

  // The LTC table as two 64 x 64 RGBA32F textures, texel (x = roughness index, y = view index)
  // (glsl/shclip/ltc.glsl), bilinear, clamped.
  const std::vector<float> ltc_texels = ltc_texture_texels(tables.ltc_table);
  gl.GenTextures(2, ltc_textures_);
  const float* ltc_data[2] = {ltc_texels.data(), ltc_texels.data() + ltc_texels.size() / 2};
  for (int t = 0; t < 2; ++t) {
    gl.BindTexture(GL_TEXTURE_2D, ltc_textures_[t]);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, kLtcTableSize, kLtcTableSize, 0, GL_RGBA, GL_FLOAT,
                  ltc_data[t]);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }

  for (unsigned& texture : gbuffer_textures_) make_render_target(texture, GL_RGBA32F, GL_RGBA);
  make_render_target(depth_texture_, GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT);
  make_render_target(radiance_texture_, GL_RGBA32F, GL_RGBA);
  make_render_target(monte_carlo_history_texture_, GL_RGBA32F, GL_RGBA);
#if SHCLIP_RENDER_EFFECTS
  if (plan_.features.has(SceneFeature::medium)) {
    make_render_target(medium_texture_, GL_RGBA32F, GL_RGBA);
    medium_region_ = medium_region(scene);
  }
#endif
  gl.BindTexture(GL_TEXTURE_2D, 0);

  gl.GenFramebuffers(1, &gbuffer_framebuffer_);
  gl.BindFramebuffer(GL_FRAMEBUFFER, gbuffer_framebuffer_);
  GLenum draw_buffers[kGbufferTargetCount];
  for (int i = 0; i < kGbufferTargetCount; ++i) {
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + i, GL_TEXTURE_2D, gbuffer_textures_[i], 0);
    draw_buffers[i] = GL_COLOR_ATTACHMENT0 + i;
  }
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_texture_, 0);
  gl.DrawBuffers(kGbufferTargetCount, draw_buffers);
  if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("the OpenGL G-buffer framebuffer is incomplete");
  gl.GenFramebuffers(1, &lighting_framebuffer_);
  gl.BindFramebuffer(GL_FRAMEBUFFER, lighting_framebuffer_);
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, radiance_texture_, 0);
  if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("the OpenGL lighting framebuffer is incomplete");
  if (medium_texture_) {
    gl.GenFramebuffers(1, &medium_framebuffer_);
    gl.BindFramebuffer(GL_FRAMEBUFFER, medium_framebuffer_);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, medium_texture_, 0);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("the OpenGL ray-march framebuffer is incomplete");
  }
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);

  gl.GenVertexArrays(1, &empty_vertex_array_);
  gl.GenQueries(3, queries_);
  gbuffer_program_ = context_->build_program(
      {{GL_VERTEX_SHADER, gpu::kRenderGbufferVertexSource},
       {GL_FRAGMENT_SHADER, gpu::insert_after_version(gpu::kRenderGbufferFragmentSource, plan_.shader_define_block())}},
      error);
  if (!gbuffer_program_) throw std::runtime_error("the G-buffer shaders: " + error);
  context_->check_error("setting up the OpenGL deferred renderer");
}

GlDeferredRenderer::~GlDeferredRenderer() {
  if (!context_) return;
  const gpu::GlFunctions& gl = context_->gl();
  context_->make_current();
  for (const std::vector<MeshBuffers>* list : {&meshes_, &lights_})
    for (const MeshBuffers& mesh : *list) {
      gl.DeleteVertexArrays(1, &mesh.vertex_array);
      gl.DeleteBuffers(1, &mesh.vertex_buffer);
      gl.DeleteBuffers(1, &mesh.index_buffer);
    }
  for (const auto& [key, program] : lighting_programs_) gl.DeleteProgram(program);
  for (const auto& [key, program] : ray_march_programs_) gl.DeleteProgram(program);
  if (medium_framebuffer_) gl.DeleteFramebuffers(1, &medium_framebuffer_);
  if (medium_texture_) gl.DeleteTextures(1, &medium_texture_);
  if (medium_residual_textures_[0]) gl.DeleteTextures(2, medium_residual_textures_);
  if (gbuffer_program_) gl.DeleteProgram(gbuffer_program_);
  if (gbuffer_framebuffer_) gl.DeleteFramebuffers(1, &gbuffer_framebuffer_);
  if (lighting_framebuffer_) gl.DeleteFramebuffers(1, &lighting_framebuffer_);
  gl.DeleteTextures(kGbufferTargetCount, gbuffer_textures_);
  gl.DeleteTextures(1, &depth_texture_);
  gl.DeleteTextures(1, &radiance_texture_);
  gl.DeleteTextures(1, &monte_carlo_history_texture_);
  gl.DeleteTextures(2, ltc_textures_);
  if (light_buffer_) gl.DeleteBuffers(1, &light_buffer_);
  if (brdf_sh_buffer_) gl.DeleteBuffers(1, &brdf_sh_buffer_);
  if (emission_profile_buffer_) gl.DeleteBuffers(1, &emission_profile_buffer_);
  if (material_order_buffer_) gl.DeleteBuffers(1, &material_order_buffer_);
  if (shadow_bvh_buffers_[0]) gl.DeleteBuffers(2, shadow_bvh_buffers_);
  for (const auto& [order, table] : triple_product_buffers_) gl.DeleteBuffers(1, &table.buffer);
  for (const auto& [order, buffer] : portal_phase_product_buffers_) gl.DeleteBuffers(1, &buffer.first);
  if (portal_buffer_) gl.DeleteBuffers(1, &portal_buffer_);
  if (environment_weight_buffer_) gl.DeleteBuffers(1, &environment_weight_buffer_);
  if (empty_vertex_array_) gl.DeleteVertexArrays(1, &empty_vertex_array_);
  if (queries_[0]) gl.DeleteQueries(3, queries_);
}

const std::string& GlDeferredRenderer::device_description() const { return context_->description(); }

bool GlDeferredRenderer::built_with_effects() { return SHCLIP_RENDER_EFFECTS != 0; }

bool GlDeferredRenderer::draws_shadows(ShadingMethod method) const {
  return plan_.features.has(SceneFeature::shadows) &&
         (method == ShadingMethod::sh || method == ShadingMethod::sh_legendre || method == ShadingMethod::mc);
}

RenderPlan GlDeferredRenderer::method_plan(ShadingMethod method) const {
  if (draws_shadows(method) || !plan_.features.has(SceneFeature::shadows)) return plan_;
  SceneFeatureSet features = plan_.features;
  features.remove(SceneFeature::shadows);
  return make_render_plan(features);
}

unsigned GlDeferredRenderer::lighting_program(ShadingMethod method, int order, double& compile_seconds) {
  if (!shading_method_uses_order(method)) order = 0;  // one variant, whatever the order
  const auto key = std::make_pair(method, order);
  if (const auto found = lighting_programs_.find(key); found != lighting_programs_.end()) return found->second;
  const auto start = std::chrono::steady_clock::now();
  std::string error;
  const unsigned program = context_->build_program(
      {{GL_VERTEX_SHADER, gpu::kRenderFullScreenTriangleSource},
       // The sh methods' defines also carry a CPU driver's loop budget (gpu::driver_defines), shared
       // by the pixel's integrations: one per light.
       {GL_FRAGMENT_SHADER,
        lighting_shader_source(method, order,
                               brdf_sh_defines_ +
                                   gpu::driver_defines(context_->description(),
                                                       static_cast<int>(scene_.lights.size() + scene_.portals.size())),
                               method_plan(method), emission_order_,
                               material_order_buffer_ != 0 && shading_method_uses_order(method), environment_order_)}},
      error);
  if (!program)
    throw std::runtime_error(std::string("the lighting shader (") + shading_method_name(method) +
                             (order ? ", order " + std::to_string(order) : std::string()) + "): " + error);
  compile_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  lighting_programs_.emplace(key, program);
#if SHCLIP_RENDER_EFFECTS
  if ((plan_.features.has(SceneFeature::emitters) || plan_.features.has(SceneFeature::portals)) &&
      shading_method_uses_order(method) && !triple_product_buffers_.count(order)) {
    // The triple products G(k, i, j), k < order^2 (BRDF), i < (order + M - 1)^2 (polygon),
    // j < M^2 (emission or environment): lighting.frag's std430 TripleProduct (int, int, int, float).
    // The table runs in increasing k, so a surface of BRDF order n <= order (per-material orders)
    // reads its first count_below_order[n] entries: those of k < n^2, whose i are below
    // (n + M - 1)^2 (G(k, i, j) = 0 for band(i) > band(k) + band(j)), the same entries in the same
    // order as the order-n table's.
    const std::vector<SphericalHarmonicTripleProduct> table =
        spherical_harmonic_triple_products(order, order + emission_order_ - 1, emission_order_);
    std::vector<std::int32_t> words;
    TripleProductBuffer kept;
    kept.count_below_order.assign(static_cast<std::size_t>(order) + 1, 0);
    for (const SphericalHarmonicTripleProduct& entry : table) {
      // Only results with m >= 0: the BRDF table's coefficients of m < 0 are 0 (the view is in the
      // xz-plane; brdf_sh_table.glsl skips them), so those sums would never be read.
      const int band = static_cast<int>(std::sqrt(static_cast<double>(entry.result)) + 1e-9);
      if (entry.result < band * (band + 1)) continue;
      ++kept.count;
      for (int n = band + 1; n <= order; ++n) ++kept.count_below_order[static_cast<std::size_t>(n)];
      words.insert(words.end(), {entry.result, entry.first, entry.second, float_bits(static_cast<float>(entry.value))});
    }
    kept.buffer = static_storage_buffer(context_->gl(), std::move(words));
    triple_product_buffers_[order] = std::move(kept);
  }
#endif
  return program;
}

#if SHCLIP_RENDER_EFFECTS

unsigned GlDeferredRenderer::ray_march_program(ShadingMethod method, int order, int steps, double& compile_seconds) {
  const auto key = std::make_tuple(method, order, steps);
  if (const auto found = ray_march_programs_.find(key); found != ray_march_programs_.end()) return found->second;
  const auto start = std::chrono::steady_clock::now();
  std::string error;
  // The small-polygon rule's budget on a CPU driver is shared by steps x (lights + portals)
  // integrations.
  const int integrations = std::max(1, steps * static_cast<int>(scene_.lights.size() + scene_.portals.size()));
  const unsigned program = context_->build_program(
      {{GL_VERTEX_SHADER, gpu::kRenderFullScreenTriangleSource},
       {GL_FRAGMENT_SHADER, ray_march_shader_source(method, order, gpu::driver_defines(context_->description(), integrations),
                                                    environment_order_, draws_shadows(method))}},
      error);
  if (!program)
    throw std::runtime_error(std::string("the ray-march shader (") + shading_method_name(method) + ", order " +
                             std::to_string(order) + "): " + error);
  compile_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ray_march_programs_.emplace(key, program);
  if (environment_order_ > 0 && method != ShadingMethod::mc && !portal_phase_product_buffers_.count(order)) {
    // H(k, j) = sum_(l < order) c_l G(l(l+1), k, j), k < (order + M - 1)^2 (the portal's basis
    // integrals), j < M^2 (the environment): ray_march.frag's std430 PortalPhaseProduct (int, int,
    // float, int). c_l: the phase lobe's SH coefficients (shclip/zonal_lobes.h), in double.
    const int environment = environment_order_;
    std::vector<double> lobe(static_cast<std::size_t>(order));
    zonal_lobe_coefficients(phase_lobe_shape(*scene_.medium), order, lobe.data());
    std::map<std::pair<int, int>, double> sums;
    for (const SphericalHarmonicTripleProduct& entry :
         spherical_harmonic_triple_products(order, order + environment - 1, environment)) {
      const int band = static_cast<int>(std::sqrt(static_cast<double>(entry.result)) + 1e-9);
      if (entry.result != band * (band + 1)) continue;  // only the zonal (m = 0) results
      sums[{entry.first, entry.second}] += lobe[static_cast<std::size_t>(band)] * entry.value;
    }
    std::vector<std::int32_t> words;
    for (const auto& [indices, value] : sums)
      words.insert(words.end(), {indices.first, indices.second, float_bits(static_cast<float>(value)), 0});
    const int count = static_cast<int>(words.size() / 4);
    portal_phase_product_buffers_[order] = {static_storage_buffer(context_->gl(), std::move(words)), count};
  }
  return program;
}

void GlDeferredRenderer::draw_ray_march(unsigned program, int order, int steps, bool sampled, int monte_carlo_frame) {
  const gpu::GlFunctions& gl = context_->gl();
  const HomogeneousMedium& medium = *scene_.medium;
  gl.BindFramebuffer(GL_FRAMEBUFFER, medium_framebuffer_);
  if (sampled) {
    // The sampled part's running mean (shadows, mc), made by the first frame that needs it.
    if (!medium_residual_textures_[0]) {
      for (unsigned& texture : medium_residual_textures_) make_render_target(texture, GL_RGBA32F, GL_RGBA);
      gl.BindTexture(GL_TEXTURE_2D, 0);
    }
    // The sampled part's running mean (ray_march.frag, location 1): last frame's target becomes the
    // history this frame reads (frame 0 ignores it).
    std::swap(medium_residual_textures_[0], medium_residual_textures_[1]);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, medium_residual_textures_[0], 0);
    const GLenum targets[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    gl.DrawBuffers(2, targets);
  } else {
    const GLenum target = GL_COLOR_ATTACHMENT0;
    gl.DrawBuffers(1, &target);
  }
  gl.Viewport(0, 0, width_, height_);
  gl.Disable(GL_DEPTH_TEST);
  gl.Disable(GL_CULL_FACE);
  gl.UseProgram(program);
  const auto location = [&](const char* name) { return gl.GetUniformLocation(program, name); };
  gl.Uniform1i(location("light_count"), static_cast<GLint>(scene_.lights.size()));
  const glm::dvec3 eye = scene_.camera.position();
  gl.Uniform3f(location("camera_position"), static_cast<float>(eye.x), static_cast<float>(eye.y), static_cast<float>(eye.z));
  const double aspect = static_cast<double>(width_) / height_;
  const glm::mat4 inverse_view_projection(
      glm::inverse(scene_.camera.opengl_projection_matrix(aspect) * scene_.camera.view_matrix()));
  gl.UniformMatrix4fv(location("inverse_view_projection"), 1, GL_FALSE, &inverse_view_projection[0][0]);
  gl.Uniform1f(location("viewport_width"), static_cast<float>(width_));
  gl.Uniform1f(location("viewport_height"), static_cast<float>(height_));
  gl.Uniform1f(location("medium_extinction"), static_cast<float>(medium.extinction));
  const glm::dvec3 scattering = medium.albedo * medium.extinction;
  gl.Uniform3f(location("medium_scattering"), static_cast<float>(scattering.x), static_cast<float>(scattering.y),
               static_cast<float>(scattering.z));
  const glm::vec3 lower(medium_region_.lower), upper(medium_region_.upper);
  gl.Uniform3f(location("medium_region_lower"), lower.x, lower.y, lower.z);
  gl.Uniform3f(location("medium_region_upper"), upper.x, upper.y, upper.z);
  gl.Uniform1i(location("medium_march_steps"), steps);
  // w_l = c_l sqrt((2l+1)/(4 pi)): the phase lobe's zonal coefficients (shclip/zonal_lobes.h, in
  // double), rounded once.
  std::vector<double> coefficients(static_cast<std::size_t>(order));
  zonal_lobe_coefficients(phase_lobe_shape(medium), order, coefficients.data());
  std::vector<float> weights(coefficients.size());
  for (int l = 0; l < order; ++l)
    weights[static_cast<std::size_t>(l)] = static_cast<float>(
        coefficients[static_cast<std::size_t>(l)] * std::sqrt((2.0 * l + 1.0) / (4.0 * 3.14159265358979323846)));
  gl.Uniform1fv(location("phase_weights"), static_cast<GLsizei>(weights.size()), weights.data());
  // mc: the phase function itself (zonal_lobes.glsl's lobe kinds; locations -1 in the sh variants).
  const LobeShape<double> phase = phase_lobe_shape(medium);
  gl.Uniform1i(location("phase_lobe_kind"), phase.kind == LobeKind::schlick ? 3 : 2);
  gl.Uniform1f(location("phase_asymmetry"), static_cast<float>(phase.asymmetry));
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, gbuffer_textures_[0]);
  gl.ActiveTexture(GL_TEXTURE7);
  gl.BindTexture(GL_TEXTURE_2D, radiance_texture_);
  if (sampled) {
    gl.ActiveTexture(GL_TEXTURE8);
    gl.BindTexture(GL_TEXTURE_2D, medium_residual_textures_[1]);
    // The random numbers' frame (as the lighting pass's) and, with shadows, the occluders' BVH and
    // the shadow rays (shaders/lighting_shadows.glsl).
    gl.Uniform1i(location("mc_frame_index"), monte_carlo_frame);
    gl.Uniform1i(location("mc_first_frame"), monte_carlo_first_frame_);
    if (shadow_bvh_buffers_[0]) {
      gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 6, shadow_bvh_buffers_[0]);
      gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 7, shadow_bvh_buffers_[1]);
      gl.Uniform1i(location("shclip_bvh_node_count"), shadow_bvh_node_count_);
      gl.Uniform1f(location("visibility_epsilon"), shadow_ray_epsilon_);
      gl.Uniform1i(location("visibility_max_steps"),
                   medium_shadow_ray_max_steps(gpu::is_cpu_driver(context_->description())));
    }
  }
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, light_buffer_);
  if (portal_buffer_) {
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, portal_buffer_);
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, environment_weight_buffer_);
    gl.Uniform1i(location("portal_count"), static_cast<GLint>(scene_.portals.size()));
  }
  if (const auto found = portal_phase_product_buffers_.find(order); found != portal_phase_product_buffers_.end()) {
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, found->second.first);
    gl.Uniform1i(location("portal_phase_product_count"), found->second.second);
  }
  gl.BindVertexArray(empty_vertex_array_);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
  gl.BindVertexArray(0);
}
#endif  // SHCLIP_RENDER_EFFECTS: the ray-march pass

void GlDeferredRenderer::draw_gbuffer() {
  const gpu::GlFunctions& gl = context_->gl();
  gl.BindFramebuffer(GL_FRAMEBUFFER, gbuffer_framebuffer_);
  gl.Viewport(0, 0, width_, height_);
  const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f}, far_depth = 1.0f;
  for (int i = 0; i < kGbufferTargetCount; ++i) gl.ClearBufferfv(GL_COLOR, i, zero);
  gl.DepthMask(GL_TRUE);
  gl.ClearBufferfv(GL_DEPTH, 0, &far_depth);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);  // a light exactly at a surface's depth stays hidden (emitter_visibility.h: nearer)
  gl.FrontFace(GL_CCW);   // glTF front faces (and lights' fronts) are counter-clockwise
  gl.CullFace(GL_BACK);
  gl.UseProgram(gbuffer_program_);
  const double aspect = static_cast<double>(width_) / height_;
  const glm::mat4 view_projection =
      glm::mat4(scene_.camera.opengl_projection_matrix(aspect) * scene_.camera.view_matrix());
  gl.UniformMatrix4fv(gl.GetUniformLocation(gbuffer_program_, "view_projection"), 1, GL_FALSE, &view_projection[0][0]);
  const GLint kind = gl.GetUniformLocation(gbuffer_program_, "pixel_kind");
  const GLint material_index = gl.GetUniformLocation(gbuffer_program_, "material_index");
  const GLint double_sided = gl.GetUniformLocation(gbuffer_program_, "double_sided");
  const GLint diffuse = gl.GetUniformLocation(gbuffer_program_, "diffuse_color");
  const GLint roughness = gl.GetUniformLocation(gbuffer_program_, "roughness");
  const GLint specular = gl.GetUniformLocation(gbuffer_program_, "specular_f0");
  const GLint exponent = gl.GetUniformLocation(gbuffer_program_, "phong_exponent");
  const auto draw = [&](const MeshBuffers& mesh, bool cull) {
    if (cull) gl.Enable(GL_CULL_FACE);
    else gl.Disable(GL_CULL_FACE);
    gl.BindVertexArray(mesh.vertex_array);
    gl.DrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
  };
  // No emission profile on surfaces (gbuffer.frag; the uniform keeps the last emitter's count
  // from the previous frame otherwise).
  gl.Uniform1i(gl.GetUniformLocation(gbuffer_program_, "emission_profile_count"), 0);
  gl.Uniform1i(kind, static_cast<GLint>(GpuPixelKind::surface));
  for (const MeshBuffers& mesh : meshes_) {
    const Material& material = scene_.materials.at(static_cast<std::size_t>(mesh.material_index));
    gl.Uniform1i(material_index, mesh.material_index);
    gl.Uniform1i(double_sided, material.double_sided ? 1 : 0);
    gl.Uniform3f(diffuse, material.diffuse_color.x, material.diffuse_color.y, material.diffuse_color.z);
    gl.Uniform1f(roughness, material.roughness);
    gl.Uniform3f(specular, material.specular_f0.x, material.specular_f0.y, material.specular_f0.z);
    gl.Uniform1f(exponent, static_cast<float>(phong_integer_exponent(material)));  // as the Phong reference
    draw(mesh, !material.double_sided);
  }
  gl.Uniform1i(kind, static_cast<GLint>(GpuPixelKind::emitter));
  gl.Uniform1i(double_sided, 0);
  gl.Uniform1f(roughness, 0.0f);
  gl.Uniform3f(specular, 0.0f, 0.0f, 0.0f);
  gl.Uniform1f(exponent, 0.0f);
#if SHCLIP_RENDER_EFFECTS
  // Band-limited emitters' profiles (gbuffer.frag; locations -1, no-ops, without the feature).
  const glm::dvec3 eye = scene_.camera.position();
  gl.Uniform3f(gl.GetUniformLocation(gbuffer_program_, "camera_position"), static_cast<float>(eye.x),
               static_cast<float>(eye.y), static_cast<float>(eye.z));
  const GLint emitter_normal = gl.GetUniformLocation(gbuffer_program_, "emitter_normal");
  const GLint profile_count = gl.GetUniformLocation(gbuffer_program_, "emission_profile_count");
  const GLint profile = gl.GetUniformLocation(gbuffer_program_, "emission_profile");
#endif
  for (const MeshBuffers& mesh : lights_) {
    const PolygonLight& light = scene_.lights[static_cast<std::size_t>(mesh.material_index)];
    gl.Uniform1i(material_index, -1);
#if SHCLIP_RENDER_EFFECTS
    gl.Uniform3f(emitter_normal, static_cast<float>(light.front_normal.x), static_cast<float>(light.front_normal.y),
                 static_cast<float>(light.front_normal.z));
    gl.Uniform1i(profile_count, static_cast<GLint>(light.emission_profile.size()));
    if (!light.emission_profile.empty()) {
      const std::vector<float> coefficients(light.emission_profile.begin(), light.emission_profile.end());
      gl.Uniform1fv(profile, static_cast<GLsizei>(coefficients.size()), coefficients.data());
    }
#endif
    // The radiance, rounded to float exactly as the reference rounds it.
    gl.Uniform3f(diffuse, static_cast<float>(light.radiance.x), static_cast<float>(light.radiance.y),
                 static_cast<float>(light.radiance.z));
    draw(mesh, !light.two_sided);
  }
  gl.BindVertexArray(0);
  gl.Disable(GL_CULL_FACE);
  gl.Disable(GL_DEPTH_TEST);
}

void GlDeferredRenderer::draw_lighting(unsigned program, int monte_carlo_frame) {
  const gpu::GlFunctions& gl = context_->gl();
  gl.BindFramebuffer(GL_FRAMEBUFFER, lighting_framebuffer_);
  gl.Viewport(0, 0, width_, height_);
  gl.Disable(GL_DEPTH_TEST);
  gl.Disable(GL_CULL_FACE);
  gl.UseProgram(program);
  gl.Uniform1i(gl.GetUniformLocation(program, "light_count"), static_cast<GLint>(scene_.lights.size()));
  const glm::dvec3 eye = scene_.camera.position();
  gl.Uniform3f(gl.GetUniformLocation(program, "camera_position"), static_cast<float>(eye.x), static_cast<float>(eye.y),
               static_cast<float>(eye.z));
  for (int i = 0; i < kGbufferTargetCount; ++i) {
    gl.ActiveTexture(GL_TEXTURE0 + i);
    gl.BindTexture(GL_TEXTURE_2D, gbuffer_textures_[i]);
  }
  for (int t = 0; t < 2; ++t) {
    gl.ActiveTexture(GL_TEXTURE4 + t);
    gl.BindTexture(GL_TEXTURE_2D, ltc_textures_[t]);
  }
  // mc's uniforms (location -1, a no-op, in the other variants) and its previous running mean.
  gl.Uniform1i(gl.GetUniformLocation(program, "mc_frame_index"), monte_carlo_frame);
  gl.Uniform1i(gl.GetUniformLocation(program, "mc_samples_per_frame"), monte_carlo_samples_per_frame_);
  gl.Uniform1i(gl.GetUniformLocation(program, "mc_first_frame"), monte_carlo_first_frame_);
#if SHCLIP_RENDER_EFFECTS
  // Shadows (locations -1 without SHCLIP_FEATURE_SHADOWS): the BVH and the shadow rays' settings.
  if (shadow_bvh_buffers_[0]) {
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 6, shadow_bvh_buffers_[0]);
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 7, shadow_bvh_buffers_[1]);
    gl.Uniform1i(gl.GetUniformLocation(program, "shclip_bvh_node_count"), shadow_bvh_node_count_);
    gl.Uniform1f(gl.GetUniformLocation(program, "visibility_epsilon"), shadow_ray_epsilon_);
    gl.Uniform1i(gl.GetUniformLocation(program, "visibility_max_steps"), shadow_ray_max_steps_);
  }
  // The medium's extinction (location -1, a no-op, without SHCLIP_FEATURE_MEDIUM).
  gl.Uniform1f(gl.GetUniformLocation(program, "medium_extinction"),
               scene_.medium ? static_cast<float>(scene_.medium->extinction) : 0.0f);
#endif
  gl.ActiveTexture(GL_TEXTURE6);
  gl.BindTexture(GL_TEXTURE_2D, monte_carlo_history_texture_);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, brdf_sh_buffer_);
  gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, light_buffer_);
  if (material_order_buffer_) gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 8, material_order_buffer_);
#if SHCLIP_RENDER_EFFECTS
  // The emission profiles (the sh methods' SH product and the Monte Carlo estimator's samples).
  if (emission_profile_buffer_) gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, emission_profile_buffer_);
  if (const auto found = triple_product_buffers_.find(current_order_); found != triple_product_buffers_.end()) {
    const TripleProductBuffer& table = found->second;
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, table.buffer);
    gl.Uniform1i(gl.GetUniformLocation(program, "triple_product_count"), table.count);
    // Per-material orders (lighting.frag): the prefix lengths, n = 0..order (location -1 without).
    gl.Uniform1iv(gl.GetUniformLocation(program, "triple_product_count_below_order"),
                  static_cast<GLsizei>(table.count_below_order.size()), table.count_below_order.data());
  }
  if (portal_buffer_) {  // shaders/portal_lighting.glsl
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, portal_buffer_);
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, environment_weight_buffer_);
    gl.Uniform1i(gl.GetUniformLocation(program, "portal_count"), static_cast<GLint>(scene_.portals.size()));
  }
#endif
  gl.BindVertexArray(empty_vertex_array_);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
  gl.BindVertexArray(0);
}

namespace {
// Reads a width x height RGBA float attachment of the bound read framebuffer, rows flipped so
// that row 0 is the top (OpenGL's row 0 is the bottom: host/scene/camera.h).
std::vector<float> read_rgba_rows_top_down(const gpu::GlFunctions& gl, GLenum attachment, int width, int height) {
  std::vector<float> bottom_up(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  gl.ReadBuffer(attachment);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, bottom_up.data());
  std::vector<float> top_down(bottom_up.size());
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y)
    std::copy_n(bottom_up.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(height - 1 - y) * row),
                row, top_down.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * row));
  return top_down;
}
}  // namespace

RgbImage GlDeferredRenderer::read_radiance() {
  const gpu::GlFunctions& gl = context_->gl();
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, medium_framebuffer_ ? medium_framebuffer_ : lighting_framebuffer_);
  const std::vector<float> rgba = read_rgba_rows_top_down(gl, GL_COLOR_ATTACHMENT0, width_, height_);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  RgbImage image(width_, height_);
  for (std::size_t pixel = 0; pixel < rgba.size() / 4; ++pixel)
    for (int c = 0; c < 3; ++c) image.values[pixel * 3 + static_cast<std::size_t>(c)] = rgba[pixel * 4 + static_cast<std::size_t>(c)];
  return image;
}

GlRenderResult GlDeferredRenderer::render(ShadingMethod method, int order, int frames) {
  check_render_request(method, order, frames, brdf_sh_order_);
#if SHCLIP_RENDER_EFFECTS
  if (plan_.features.has(SceneFeature::emitters) && !shading_method_uses_order(method) && method != ShadingMethod::mc)
    throw NotImplementedYet(std::string("the scene calls for emitters: not implemented yet in the OpenGL deferred "
                                        "renderer's ") + shading_method_name(method) +
                            " method (band-limited emitters are drawn by sh, sh-legendre and mc)");
  if (plan_.features.has(SceneFeature::portals) && !shading_method_uses_order(method) && method != ShadingMethod::mc)
    throw NotImplementedYet(std::string("the scene calls for portals: not implemented yet in the OpenGL deferred "
                                        "renderer's ") + shading_method_name(method) +
                            " method (portals are drawn by sh, sh-legendre and mc)");
  const bool medium = plan_.features.has(SceneFeature::medium);
  if (medium && !shading_method_uses_order(method) && method != ShadingMethod::mc)
    throw NotImplementedYet(std::string("the scene calls for medium: not implemented yet in the OpenGL deferred "
                                        "renderer's ") + shading_method_name(method) +
                            " method (a medium is drawn by sh, sh-legendre and mc)");
  if (draws_shadows(method))
    shadow_ray_max_steps_ = shadow_ray_max_steps(static_cast<int>(scene_.lights.size() + scene_.portals.size()),
                                                 monte_carlo_samples_per_frame_, gpu::is_cpu_driver(context_->description()));
#endif
  current_order_ = order;
  const bool progressive = method == ShadingMethod::mc || draws_shadows(method);
  context_->make_current();
  const gpu::GlFunctions& gl = context_->gl();
  GlRenderResult result;
  bool new_variant = !lighting_programs_.count({method, shading_method_uses_order(method) ? order : 0});
  const unsigned program = lighting_program(method, order, result.compile_seconds);
#if SHCLIP_RENDER_EFFECTS
  unsigned march_program = 0;
  int march_steps = 0, march_order = 0;
  if (medium) {
    int max_vertices = 3;
    for (const PolygonLight& light : scene_.lights)
      max_vertices = std::max(max_vertices, static_cast<int>(light.vertices.size()));
    for (const PolygonPortal& portal : scene_.portals)
      max_vertices = std::max(max_vertices, static_cast<int>(portal.vertices.size()));
    const bool cpu_driver = gpu::is_cpu_driver(context_->description());
    march_order = shading_method_uses_order(method) ? order : 1;  // mc: the phase function itself
    march_steps = medium_march_steps_for_driver(
        medium_march_steps_, static_cast<int>(scene_.lights.size()), max_vertices, march_order, cpu_driver,
        environment_order_ > 0 ? static_cast<int>(scene_.portals.size()) : 0, march_order + environment_order_ - 1,
        method == ShadingMethod::sh, draws_shadows(method) ? medium_shadow_ray_max_steps(cpu_driver) : 0,
        environment_order_, method == ShadingMethod::mc);
    last_medium_march_steps_ = march_steps;
    new_variant = new_variant || !ray_march_programs_.count({method, march_order, march_steps});
    march_program = ray_march_program(method, march_order, march_steps, result.compile_seconds);
  }
#endif
  if (new_variant) {  // untimed: a driver may finish compiling at the first draw
    const auto start = std::chrono::steady_clock::now();
    draw_gbuffer();
    draw_lighting(program);
#if SHCLIP_RENDER_EFFECTS
    if (medium) draw_ray_march(march_program, march_order, march_steps, progressive);
#endif
    gl.Finish();
    result.compile_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  for (int frame = 0; frame < frames; ++frame) {
    if (progressive) {
      // Ping-pong: last frame's running mean becomes the history this frame reads, and the
      // other target receives the new mean (frame 0 ignores the history).
      std::swap(radiance_texture_, monte_carlo_history_texture_);
      gl.BindFramebuffer(GL_FRAMEBUFFER, lighting_framebuffer_);
      gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, radiance_texture_, 0);
    }
    const auto start = std::chrono::steady_clock::now();
    gl.QueryCounter(queries_[0], GL_TIMESTAMP);
    draw_gbuffer();
    gl.BeginQuery(GL_TIME_ELAPSED, queries_[2]);
    draw_lighting(program, frame);
    gl.EndQuery(GL_TIME_ELAPSED);
#if SHCLIP_RENDER_EFFECTS
    if (medium) draw_ray_march(march_program, march_order, march_steps, progressive, frame);
#endif
    gl.QueryCounter(queries_[1], GL_TIMESTAMP);
    gl.Finish();
    GLuint64 frame_start = 0, frame_end = 0, lighting = 0;
    gl.GetQueryObjectui64v(queries_[0], GL_QUERY_RESULT, &frame_start);
    gl.GetQueryObjectui64v(queries_[1], GL_QUERY_RESULT, &frame_end);
    gl.GetQueryObjectui64v(queries_[2], GL_QUERY_RESULT, &lighting);
    GlFrameTimes times;
    times.wall_milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    times.frame_milliseconds = static_cast<double>(frame_end - frame_start) * 1e-6;
    times.lighting_milliseconds = static_cast<double>(lighting) * 1e-6;
    result.frames.push_back(times);
  }
  result.radiance = read_radiance();
  context_->check_error("rendering a frame");
  return result;
}

void GlDeferredRenderer::set_monte_carlo_samples_per_frame(int samples) {
  if (samples < 1) throw InvalidInput("Monte Carlo samples per frame " + std::to_string(samples) + " (at least 1)");
  monte_carlo_samples_per_frame_ = samples;
}

void GlDeferredRenderer::set_monte_carlo_first_frame(int first_frame) {
  if (first_frame < 0) throw InvalidInput("Monte Carlo first frame " + std::to_string(first_frame) + " (at least 0)");
  monte_carlo_first_frame_ = first_frame;
}

void GlDeferredRenderer::set_medium_march_steps(int steps) {
  if (steps < 1) throw InvalidInput("medium march steps " + std::to_string(steps) + " (at least 1)");
  medium_march_steps_ = steps;
}

void GlDeferredRenderer::update_lights() {
  if (scene_.lights.size() != lights_.size())
    throw InvalidInput("the scene has " + std::to_string(scene_.lights.size()) + " lights, the renderer uploaded " +
                       std::to_string(lights_.size()));
  context_->make_current();
  const gpu::GlFunctions& gl = context_->gl();
  const std::vector<PackedRenderLight> packed_lights = pack_render_lights(scene_.lights);
  gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, light_buffer_);
  gl.BufferSubData(GL_SHADER_STORAGE_BUFFER, 0, static_cast<GLsizeiptr>(packed_lights.size() * sizeof(PackedRenderLight)),
                   packed_lights.data());
  gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  context_->check_error("updating the lights");
}

GpuGBuffer GlDeferredRenderer::render_gbuffer() {
  context_->make_current();
  const gpu::GlFunctions& gl = context_->gl();
  draw_gbuffer();
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, gbuffer_framebuffer_);
  const std::vector<float> position = read_rgba_rows_top_down(gl, GL_COLOR_ATTACHMENT0, width_, height_);
  const std::vector<float> normal = read_rgba_rows_top_down(gl, GL_COLOR_ATTACHMENT1, width_, height_);
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  context_->check_error("reading the G-buffer back");
  GpuGBuffer gbuffer;
  gbuffer.width = width_;
  gbuffer.height = height_;
  const std::size_t pixels = position.size() / 4;
  for (std::size_t p = 0; p < pixels; ++p) append_gbuffer_pixel(gbuffer, &position[p * 4], &normal[p * 4]);
  return gbuffer;
}

}  // namespace shclip::host
