// shclip_gpu_compute: answers integration queries with the GLSL library's compute shader
// (glsl/examples/integrate_queries.comp) on OpenGL 4.5 (EGL) or Vulkan 1.1.
//
//   QueryBatch      validates queries on the host exactly like the CPU float path (same messages:
//                   it calls make_spherical_polygon<float> and friends) and packs the valid ones
//                   into the shader's std430 buffers; after a dispatch it exposes the results.
//   ComputeBackend  one compute context with the shader compiled for one integrator; run() is one
//                   dispatch for the whole batch (one invocation per query).
//
// Everything is float: the shader's precision.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "shclip/polygon_integrator.h"
#include "shclip/zonal_lobes.h"

namespace shclip::gpu {

// The SHCLIP_MAX_ORDER the shaders are compiled for (the generated tables' limit).
inline constexpr int kShaderMaxOrder = SHCLIP_GPU_MAX_ORDER;
// The shader's workgroup size (local_size_x of integrate_queries.comp).
inline constexpr int kWorkgroupSize = 64;

// One query, in double as parsed (the host rounds to float as the CPU float backend does).
struct QueryInput {
  struct Lobe {
    LobeKind kind = LobeKind::clamped_cosine;
    std::array<double, 3> axis{};
    double exponent = 1;
    double g = 0;
  };
  std::span<const std::array<double, 3>> polygon;
  int order = 0;
  bool has_coefficients = false;
  std::span<const double> coefficients;  // order^2 values when has_coefficients
  std::optional<std::array<double, 3>> normal;
  std::optional<Lobe> lobe;
};

// std430 layout of `struct Query` in integrate_queries.comp (576 bytes).
struct alignas(16) PackedQuery {
  float vertices[32][4];
  float normal[4];
  float lobe_axis[4];
  std::int32_t vertex_count;
  std::int32_t order;
  std::int32_t flags;
  std::int32_t coefficient_offset;
  std::int32_t lobe_kind;
  float lobe_exponent;
  float lobe_asymmetry;
  std::int32_t result_offset;
};
static_assert(sizeof(PackedQuery) == 576, "std430 Query is 576 bytes");

inline constexpr std::int32_t kFlagClipToNormal = 1;
inline constexpr std::int32_t kFlagHasCoefficients = 2;
inline constexpr std::int32_t kFlagHasLobe = 4;

class QueryBatch {
 public:
  // backend_name appears in the error for an order above kShaderMaxOrder ("gl", "vulkan").
  explicit QueryBatch(std::string backend_name = "gpu");

  void clear();
  // Validates `query` like the CPU backend in float; on success packs it and returns its index in
  // the batch, else returns -1 with `error` set (the CPU backend's message for the same input).
  int add(const QueryInput& query, std::string& error);
  // Packs a raw query as is, without validation (tests of the shader's bad-input handling).
  int add_packed(const PackedQuery& query, std::span<const float> coefficients = {});

  std::size_t size() const { return query_count_; }
  int max_order() const { return max_order_; }
  // The most vertices any query of the batch has (3 when empty).
  int max_vertex_count() const { return max_vertex_count_; }
  bool empty() const { return query_count_ == 0; }

  // Binding 0: 16-byte header (query_count, 3 pads) and the packed queries.
  std::span<const std::byte> query_buffer() const;
  // Binding 1: the SH vectors (never empty: one padding float).
  std::span<const float> coefficient_buffer() const;
  // Binding 2: the results, sized by the queries; a backend's run() fills it.
  std::span<float> result_buffer() { return results_; }
  std::span<const float> result_buffer() const { return results_; }

  // Results of query i after a run: its order^2 basis integrals, the SH vector's integral, the
  // lobe's integral and the solid angle after clipping.
  const PackedQuery& packed(std::size_t i) const;
  std::span<const float> basis(std::size_t i) const;
  float coefficient_integral(std::size_t i) const;
  float lobe_integral(std::size_t i) const;
  float solid_angle(std::size_t i) const;

 private:
  int add_packed_validated(PackedQuery& packed);

  std::string backend_name_;
  std::vector<std::byte> queries_;  // header + PackedQuery[]
  std::vector<float> coefficients_;
  std::vector<float> results_;
  std::size_t query_count_ = 0;
  int max_order_ = 1;
  int max_vertex_count_ = 3;
};

class ComputeBackend {
 public:
  virtual ~ComputeBackend() = default;
  // e.g. "OpenGL 4.5 (Core Profile) Mesa 22.3.6 on llvmpipe (LLVM 15.0.6, 256 bits)".
  virtual const std::string& device_description() const = 0;
  // Seconds spent creating the context, and compiling shaders so far (all tiers; lazily).
  virtual double setup_seconds() const = 0;
  virtual double compile_seconds() const = 0;
  // One dispatch for every query of the batch; fills batch.result_buffer(). Throws
  // std::runtime_error on a driver failure.
  virtual void run(QueryBatch& batch) = 0;
};

// nullptr with `error` set when no context can be created (no driver, no device, a shader that
// fails to compile).
std::unique_ptr<ComputeBackend> make_gl_compute_backend(IntegrationMethod method, std::string& error);
std::unique_ptr<ComputeBackend> make_vulkan_compute_backend(IntegrationMethod method, std::string& error);
// The same queries answered by a FRAGMENT shader (glsl/examples/integrate_queries.frag: one
// fragment per query in a 64-pixel-wide target, one full-screen draw per batch) on OpenGL: the
// library as a renderer's lighting pass calls it. For the fragment-stage parity test.
std::unique_ptr<ComputeBackend> make_gl_fragment_backend(IntegrationMethod method, std::string& error);
// The same fragment shader on Vulkan (the same target, one draw per batch, results written to the
// storage buffer; needs the device feature fragmentStoresAndAtomics). Mesa's lavapipe compiles a
// fragment shader without the LLVM coroutine its compute shaders become, so this is the Vulkan
// backend whose compile finishes on a CPU driver (glsl/README.md).
// Its device_description() ends in " (fragment shader)".
std::unique_ptr<ComputeBackend> make_vulkan_fragment_backend(IntegrationMethod method, std::string& error);
// Vulkan as the CLI (--backend vulkan) and the stability table take it: the compute backend, but
// on a CPU driver (lavapipe) the fragment backend, since the compute pipeline's 32-vertex tiers
// compile there for over 20 minutes each (1,312 CPU s at order 4; the order-8, 8-vertex tier
// takes minutes either way: glsl/README.md). The environment variable SHCLIP_VULKAN_QUERY_STAGE (compute or
// fragment) overrides the choice; another value is an error.
std::unique_ptr<ComputeBackend> make_vulkan_backend(IntegrationMethod method, std::string& error);

// A compiled variant of integrate_queries.comp: its SHCLIP_MAX_ORDER and SHCLIP_MAX_POLYGON_VERTICES.
// Compile time in a CPU driver (llvmpipe, lavapipe) grows with both, so the backends compile the
// smallest variant that covers a batch (its largest order and vertex count) on first use, and keep
// it: order tiers 8, 16, 24; vertex tiers 8 and 32 (QUERY_MAX_VERTICES).
struct ShaderTier {
  int max_order = 8;
  int max_vertices = 8;
  auto operator<=>(const ShaderTier&) const = default;
};
ShaderTier shader_tier(int order, int vertex_count);
// The OpenGL GLSL source of integrate_queries.comp, includes resolved, with the defines for the
// method and the tier, then driver_defines, inserted after #version.
std::string gl_integrate_queries_source(IntegrationMethod method, ShaderTier tier = {kShaderMaxOrder, 32},
                                        const std::string& driver_defines = "");
// The same for integrate_queries.frag.
std::string gl_integrate_queries_fragment_source(IntegrationMethod method, ShaderTier tier,
                                                 const std::string& driver_defines = "");

// True for Mesa's CPU drivers (llvmpipe, lavapipe, softpipe), from a device description (GL_RENDERER
// or the Vulkan device name, as the backends' device_description() gives it).
bool is_cpu_driver(const std::string& device_description);
// The GLSL defines a driver needs, after the library's own: for a CPU driver, a loop budget for the
// small-polygon rule (SHCLIP_SMALL_POLYGON_LOOP_BUDGET, glsl/shclip/small_polygon_cubature.glsl) of
// half the driver's 65535 loop iterations per shader invocation (the rest for the boundary
// formulas and the other code of the group's invocations), shared by the
// `integrations_per_invocation` polygon integrations one invocation makes (>= 1); nothing for
// other drivers.
std::string driver_defines(const std::string& device_description, int integrations_per_invocation = 1);
// That budget: 65535 / (2 x integrations_per_invocation).
int cpu_driver_loop_budget(int integrations_per_invocation);
// The same with `defines` (full "#define ..." lines) inserted after the #version line of `source`.
std::string insert_after_version(const std::string& source, const std::string& defines);
// The shader stage that answers the queries: integrate_queries.comp or integrate_queries.frag.
enum class QueryShaderStage { compute, fragment };
// The SPIR-V words of integrate_queries.comp (or .frag) for Vulkan, for a tier shader_tier() returns.
std::span<const std::uint32_t> vulkan_integrate_queries_spirv(IntegrationMethod method, ShaderTier tier,
                                                              QueryShaderStage stage = QueryShaderStage::compute);
// The fragment backend's vertex shader (full_screen_triangle.vert): one triangle over the target.
std::span<const std::uint32_t> vulkan_full_screen_triangle_spirv();

}  // namespace shclip::gpu
