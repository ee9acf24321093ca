// The OpenGL deferred renderer of shclip-render: a headless OpenGL 4.5 core context (EGL,
// host/gpu_compute/gl_context.h), the scene's meshes uploaded once, and per frame
//   1. a G-buffer pass: every mesh rasterised with the camera's OpenGL matrices
//      (host/scene/camera.h) into four float targets (shaders/gbuffer.frag: world position and
//      pixel kind, shading normal and material index, diffuse albedo and roughness, F0 and Phong
//      exponent), the emitter polygons drawn too (ear-clipped, one-sided ones with back-face
//      culling) so that a pixel seeing a light's lit face carries its radiance;
//   2. a lighting pass: a full-screen triangle (shaders/lighting.frag) that sums over the lights
//      (a std430 buffer) with the chosen method, into an RGBA32F target read back as an RgbImage.
// The G-buffer matches host/raycast/gbuffer.h pixel for pixel: the same matrices, pixel centres
// at (x + 0.5, y + 0.5), back faces of single-sided materials culled, normals reversed on back
// faces of double-sided ones, and image row 0 at the top (the GL rows are flipped on readback).
//
// The mc method is progressive: frame k writes the running mean of frames 0..k (each frame
// mc_samples_per_frame estimator iterations per pixel and light, seeded by the frame index), the
// lighting shader reading the previous mean from a second RGBA32F target (ping-pong), so a render
// of K frames returns the K-frame mean without a readback per frame.
//
// Each (method, order) is a compile-time variant of the lighting shader (#defines, with the
// scene's feature #defines from its render plan: lighting_shader_variant.h), compiled on first use
// and cached; `sh` and `sh-legendre` are compiled with SHCLIP_MAX_ORDER = order exactly.
// A scene with a medium (host/scene: SHCLIP_medium) adds
//   3. a ray-march pass (shaders/ray_march.frag; mc samples the in-scattering): per pixel, the lighting
//      pass's radiance attenuated along the eye ray's part in the medium's region plus the single
//      scattering of the lights along it, by a midpoint rule of medium_march_steps() steps, the
//      phase lobe integrated over each light's polygon at the render's SH order; the lighting
//      pass then attenuates each light's contribution from its centre (host/reference/README.md,
//      "The medium"). With shadows the march adds the in-scattering's occluded residual, one
//      sample per step and source, its running mean over frames in a second target (ping-pong).
// Times come from GL timer queries (GL_TIME_ELAPSED around the lighting pass, GL_TIMESTAMP
// counters around the whole frame) and from the CPU clock around each frame (glFinish included).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "environment_projection.h"  // kDefaultEnvironmentOrder
#include "gl_context.h"
#include "medium_region.h"
#include "render_plan.h"
#include "rgb_image.h"
#include "scene.h"
#include "shading_method.h"

namespace shclip::host {

// Orders the SH methods accept: 1 to the BRDF table's order.
inline constexpr int kMinimumShOrder = 1;
inline constexpr int kMaximumShOrder = 16;

// The ray-march pass's steps along each eye ray (a midpoint rule, deterministic).
inline constexpr int kDefaultMediumMarchSteps = 64;

// The steps a render takes: `requested`, and on a CPU driver (whose loop counter stops every loop
// of an invocation after 65535 iterations, glsl/README.md) at most as many as keep the march's
// estimated loop iterations, light_count x (max_vertices x (order + 10) + 2 order + 32) a step, plus
// for the portals (their projection at portal_order P and the product's sum) portal_count x
// (max_vertices x (P + 10) + P^2 + 32), or with the ZHF projection (sh: 2P - 1 lobe directions)
// portal_count x ((2P - 1) (max_vertices x (P + 6) + P + 4) + P^2 + 32), within half of it (the
// other half is the small-polygon rule's budget); at least 1. (The ZHF estimate is an upper guess:
// on portal_fog_room at orders 4 and 3, 64 steps gave sh a background error of 0.23 against
// sh-legendre's 0.0023, the loop counter exhausted; 40 steps, what it now allows, 0.0025.)
// With shadows (shadow_ray_steps > 0, the march's bound on a shadow ray's nodes) each step adds
// per source (light or portal) one residual sample, (light_count + portal_count) x
// (shadow_ray_steps + 8 max_vertices + order + 16), and per portal its environment's radiance
// along the sample, portal_count x M (2M - 1) for the environment's order M. mc (monte_carlo)
// has no SH terms and samples every step: the per-source term without the order, shadow_ray_steps
// 0 when unshadowed.
int medium_march_steps_for_driver(int requested, int light_count, int max_vertices, int order, bool cpu_driver,
                                  int portal_count = 0, int portal_order = 0, bool zhf_projection = false,
                                  int shadow_ray_steps = 0, int environment_order = 0, bool monte_carlo = false);

struct GlDeferredRendererOptions {
  std::string brdf_sh_table_path;  // assets/brdf_sh/ggx_sh_table.bin (empty: the built-in path)
  std::string ltc_table_path;      // assets/ltc/ggx_ltc_64x64.csv (empty: the built-in path)
  // A scene with portals: the order M of the environments' SH projection (1..16); the polygon is
  // projected to order + M - 1 (shaders/portal_lighting.glsl).
  int environment_order = kDefaultEnvironmentOrder;
  // Draw the scene's shadows (its features have `shadows`) with the methods that can
  // (draws_shadows: mc shadowed; sh and sh-legendre by control variates, progressive like mc);
  // false (the default): every method unshadowed, as before (the goldens and the unshadowed
  // reference's tests). shadow_rays.h has the design.
  bool shadows = false;
  // Per-material SH orders of the sh methods (host/brdf_sh/material_order.h picks them from an
  // error budget; shclip-render --order auto): one per scene material, each in 1..16, a surface of
  // material k integrated at min(material_orders[k], the render's order). Empty (the default):
  // every surface at the render's order. With emitters or portals, order n is the BRDF's: the
  // product with the order-M emission or environment is projected to n + M - 1, as a render at
  // order n does (lighting.frag). ltc, arvo and mc ignore them.
  std::vector<int> material_orders;
};

// One pixel of the GPU G-buffer as read back (for tests and debugging).
enum class GpuPixelKind : int { background = 0, surface = 1, emitter = 2 };
struct GpuGBuffer {
  int width = 0, height = 0;
  std::vector<GpuPixelKind> kind;       // per pixel, index y * width + x, row 0 at the top
  std::vector<glm::vec3> position;      // world space (surface pixels)
  std::vector<glm::vec3> normal;        // unit shading normal (surface pixels)
  std::vector<int> material_index;      // -1 off surfaces
};

struct GlFrameTimes {
  double frame_milliseconds = 0;     // GPU: G-buffer + lighting (+ ray-march) (GL_TIMESTAMP counters)
  double lighting_milliseconds = 0;  // GPU: the lighting pass (GL_TIME_ELAPSED)
  double wall_milliseconds = 0;      // CPU clock: draw calls to glFinish
};

struct GlRenderResult {
  RgbImage radiance;                // linear RGB, row 0 at the top
  std::vector<GlFrameTimes> frames;  // one per rendered frame
  double compile_seconds = 0;       // shader compilation of this call (0 when the variant was cached)
  // Medians over the frames.
  double median_frame_milliseconds() const;
  double median_lighting_milliseconds() const;
  double median_wall_milliseconds() const;
};

class GlDeferredRenderer {
 public:
  // A renderer of the scene at width x height. Throws std::runtime_error with the EGL or OpenGL
  // error when no context can be created (no fallback), InvalidInput for a bad size or a light
  // that cannot be triangulated, NotImplementedYet (render_plan.h) for a scene that marks an effect
  // it cannot draw yet, and the table loaders' errors for a missing table file.
  GlDeferredRenderer(const Scene& scene, int width, int height, const GlDeferredRendererOptions& options = {});
  ~GlDeferredRenderer();
  GlDeferredRenderer(const GlDeferredRenderer&) = delete;
  GlDeferredRenderer& operator=(const GlDeferredRenderer&) = delete;

  // "OpenGL <version> on <renderer>".
  const std::string& device_description() const;

  // Whether render(method, ...) draws shadows: the option is on, the scene has `shadows`, and the
  // method is sh, sh-legendre or mc (ltc and arvo stay unshadowed). With shadows, sh and
  // sh-legendre are progressive: the image is the running mean of the frames' control-variate
  // estimates (set_monte_carlo_samples_per_frame and set_monte_carlo_first_frame apply to them).
  bool draws_shadows(ShadingMethod method) const;
  // False in the build without the scene effects (shclip-render-polygon-lights,
  // SHCLIP_RENDER_EFFECTS=0 in gl_deferred_renderer.cpp), which draws polygon-light scenes only:
  // shadows are dropped from its plan, and every other effect is an error.
  static bool built_with_effects();

  // Renders `frames` frames (>= 1) with the method; the image is the last one's, for mc the mean
  // of the `frames` progressive frames (the same random numbers on every call). The
  // order is used by sh and sh-legendre (kMinimumShOrder..kMaximumShOrder, else InvalidInput) and
  // ignored by the others. A newly compiled variant first draws one untimed frame (a driver may
  // finish compiling at the first draw). A scene with band-limited emitters is drawn by sh and
  // sh-legendre (the polygon projected to order + M - 1, M the profiles' order) and mc (each
  // sample times the profile); ltc and arvo throw NotImplementedYet for it. So is a scene with
  // portals (the environment projected to the options' environment_order M once, when the renderer
  // is made; mc's samples carry that projection's radiance, so mc converges to the same integral
  // as the sh methods' portal term). A scene with a medium is drawn by sh, sh-legendre and mc
  // (its ray march samples the in-scattering with the exact phase function).
  // With shadows (draws_shadows) the surfaces' terms are shadowed, in a medium too (attenuated
  // like the unshadowed ones); the ray-march pass's in-scattering stays unshadowed.
  GlRenderResult render(ShadingMethod method, int order, int frames = 1);

  // mc: estimator iterations per pixel, per light, per frame (>= 1, else InvalidInput; default
  // 1). Each iteration takes one light sample and one BRDF sample.
  void set_monte_carlo_samples_per_frame(int samples);
  int monte_carlo_samples_per_frame() const { return monte_carlo_samples_per_frame_; }
  // mc: the random numbers' frame index of a render's first frame (>= 0, default 0); frame k of a
  // render uses first_frame + k. Renders whose frame ranges do not overlap are independent.
  void set_monte_carlo_first_frame(int first_frame);

  // A scene with a medium: the ray-march pass's requested steps (>= 1, else InvalidInput; default
  // kDefaultMediumMarchSteps), and those the last render took (medium_march_steps_for_driver).
  void set_medium_march_steps(int steps);
  int medium_march_steps() const { return medium_march_steps_; }
  int last_medium_march_steps() const { return last_medium_march_steps_; }

  // Runs the G-buffer pass alone and reads it back.
  GpuGBuffer render_gbuffer();

  // Re-uploads the scene's lights to the lighting pass (the interactive demo, host/demo, edits
  // their radiance). Materials, the camera and the medium's values are read from the scene at every frame and need no
  // call; the lights' geometry and count must not change (InvalidInput if the count did).
  void update_lights();

 private:
  struct MeshBuffers {
    unsigned vertex_array = 0, vertex_buffer = 0, index_buffer = 0;
    int index_count = 0;
    int material_index = 0;
  };
  unsigned lighting_program(ShadingMethod method, int order, double& compile_seconds);
  // plan_, without shadows for a method that does not draw them.
  RenderPlan method_plan(ShadingMethod method) const;
  void draw_gbuffer();
  // monte_carlo_frame: the mc frame index (the other methods ignore it).
  void draw_lighting(unsigned program, int monte_carlo_frame = 0);
  unsigned ray_march_program(ShadingMethod method, int order, int steps, double& compile_seconds);
  // sampled: the variant with a sampled part (the occluded residual with shadows, mc's
  // in-scattering); monte_carlo_frame: the progressive frame index (its running mean).
  // A width_ x height_ render target, nearest-filtered (texelFetch; no mipmaps, so it is complete).
  void make_render_target(unsigned& texture, unsigned internal_format, unsigned format);
  void draw_ray_march(unsigned program, int order, int steps, bool sampled, int monte_carlo_frame = 0);
  RgbImage read_radiance();

  std::unique_ptr<gpu::GlContext> context_;
  const Scene& scene_;
  int width_ = 0, height_ = 0;
  std::vector<MeshBuffers> meshes_;
  std::vector<MeshBuffers> lights_;  // emitter triangles; material_index = light index
  unsigned gbuffer_program_ = 0;
  unsigned gbuffer_framebuffer_ = 0, lighting_framebuffer_ = 0;
  unsigned gbuffer_textures_[4] = {0, 0, 0, 0};
  unsigned depth_texture_ = 0, radiance_texture_ = 0;
  // mc's previous running mean; swapped with radiance_texture_ before each mc frame (ping-pong).
  unsigned monte_carlo_history_texture_ = 0;
  int monte_carlo_samples_per_frame_ = 1, monte_carlo_first_frame_ = 0;
  unsigned light_buffer_ = 0, brdf_sh_buffer_ = 0;
  unsigned ltc_textures_[2] = {0, 0};
  unsigned empty_vertex_array_ = 0;
  unsigned queries_[3] = {0, 0, 0};  // frame start, frame end (timestamps), lighting (elapsed)
  std::map<std::pair<ShadingMethod, int>, unsigned> lighting_programs_;
  // The medium (plan_ has medium): the ray-march target and its programs per (method, order, steps).
  unsigned medium_framebuffer_ = 0, medium_texture_ = 0;
  // The march's sampled part's mean (shadows, mc), [0] this frame's target, [1] the previous frames'.
  unsigned medium_residual_textures_[2] = {0, 0};
  std::map<std::tuple<ShadingMethod, int, int>, unsigned> ray_march_programs_;
  int medium_march_steps_ = kDefaultMediumMarchSteps, last_medium_march_steps_ = 0;
  AxisAlignedBox medium_region_;
  RenderPlan plan_;              // the scene's features: the lighting shader's feature #defines
  // Band-limited emitters (plan_ has emitters): the profiles' order M, the per-light profiles
  // (lighting.frag's EmissionProfile), and per SH order the triple-product table: its buffer, its
  // length and, for per-material orders, the length of its prefix of results k < n^2 per n.
  int emission_order_ = 1;
  unsigned emission_profile_buffer_ = 0;
  struct TripleProductBuffer {
    unsigned buffer = 0;
    int count = 0;
    std::vector<int> count_below_order;  // [n]: entries with result k < n^2, n = 0..order
  };
  std::map<int, TripleProductBuffer> triple_product_buffers_;
  // Portals (plan_ has portals; portal_render_data.h): the portals and the environments' lobe
  // weights; emission_order_ is then at least the environment order.
  unsigned portal_buffer_ = 0, environment_weight_buffer_ = 0;
  int environment_order_ = 0;  // the lobe weights' order M (0: no portals)
  // Portals in a medium: per phase order the ray march's table H (ray_march.frag) and its length.
  std::map<int, std::pair<unsigned, int>> portal_phase_product_buffers_;
  // Shadows (plan_ has shadows): the occluders' BVH (shaders/lighting_shadows.glsl, bindings 6, 7).
  unsigned shadow_bvh_buffers_[2] = {0, 0};
  int shadow_bvh_node_count_ = 0;
  float shadow_ray_epsilon_ = 0.0f;
  int shadow_ray_max_steps_ = 0;  // of the render in progress
  int current_order_ = 0;        // the order of the render in progress
  std::string brdf_sh_defines_;  // brdf_sh_table.glsl's grid macros, from the loaded table
  int brdf_sh_order_ = 0;
  // GlDeferredRendererOptions::material_orders (lighting.frag's MaterialShOrders, binding 8); 0
  // when every surface takes the render's order.
  unsigned material_order_buffer_ = 0;
};

}  // namespace shclip::host
