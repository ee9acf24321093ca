// The stability suite's GPU columns: the GLSL library's query shader (glsl/examples/
// integrate_queries.comp, with the Legendre integrator and with the ZHF one) on this machine's
// OpenGL and Vulkan drivers,
// through host/gpu_compute's backends (Vulkan: gpu::make_vulkan_backend, which on lavapipe answers
// in the fragment shader integrate_queries.frag), with the loop budget those backends give CPU
// drivers (SHCLIP_SMALL_POLYGON_LOOP_BUDGET, glsl/README.md). Every case and order is answered in one
// dispatch per backend, up front (one shader compile per backend); each case's queries start a
// new SIMD group of 8 invocations (padded), so no case shares a group's loop counter with another
// (in a compute dispatch; the fragment shader's pixels are grouped by the rasteriser, whose blocks
// span rows, so there the budget alone keeps each invocation within the driver's limit).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "testing/stability_cases.h"

namespace shclip::testing {

inline constexpr const char* kGlslOnOpenGlLegendreName = "glsl on opengl, legendre";
inline constexpr const char* kGlslOnVulkanLegendreName = "glsl on vulkan, legendre";
inline constexpr const char* kGlslOnOpenGlZhfName = "glsl on opengl, zhf";
inline constexpr const char* kGlslOnVulkanZhfName = "glsl on vulkan, zhf";

// True for the four names above.
bool is_gpu_column_name(const std::string& name);
// True for the two Legendre ones (the float Legendre target applies to them; the ZHF columns show
// where that route breaks down, as its C++ and GLSL-as-C++ columns do).
bool is_gpu_legendre_column_name(const std::string& name);

struct GpuStabilityOptions {
  // The largest order run (1..24, the shaders' SHCLIP_MAX_ORDER): the shader is compiled for the
  // smallest order tier (8, 16, 24) that covers it, and a CPU driver's compile time grows with it.
  int max_order = 16;
  bool run = true;  // false: the columns are listed as not run (with the reason)
  bool opengl = true, vulkan = true;  // which backends run (the other is listed as not run)
  bool show_progress = false;
};

// The GLSL-on-OpenGL and GLSL-on-Vulkan columns, Legendre then ZHF (one dispatch, and one shader
// compile, each), for `cases` (those passing `case_filter`, if set), float, orders 1..max_order. A
// backend that cannot start (no driver, no device, a build without host/gpu_compute) gives a column
// marked not run with the reason; its device otherwise goes in StabilityIntegrator::device.
std::vector<StabilityIntegrator> gpu_stability_integrators(const std::vector<StabilityCase>& cases,
                                                           const std::function<bool(const StabilityCase&)>& case_filter,
                                                           const GpuStabilityOptions& options);

// True for a GPU column that ran on one of Mesa's CPU drivers (llvmpipe, lavapipe), from its device.
bool is_cpu_driver_column(const StabilityIntegrator& integrator);

}  // namespace shclip::testing
