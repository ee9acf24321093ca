// The GLSL integrators of the stability suite: the GLSL library compiled as C++ on the CPU (its own
// float arithmetic, through the shim in tests/glsl), and the GPU columns (GLSL on OpenGL and
// Vulkan), which are listed but not run here.
#pragma once

#include <vector>

#include "testing/stability_cases.h"

namespace shclip::testing {

// The name of the GLSL-as-C++ Legendre integrator (the float Legendre target applies to it).
inline constexpr const char* kGlslAsCppLegendreName = "glsl as c++, legendre";

// True when this build compiled the GLSL library as C++ (GCC: it needs -fsingle-precision-constant).
bool glsl_as_cpp_available();

// The GLSL-as-C++ integrators (Legendre and ZHF routes, float, orders 1..24), when available, then
// the GLSL-on-OpenGL and GLSL-on-Vulkan columns, marked not run.
std::vector<StabilityIntegrator> glsl_stability_integrators();

}  // namespace shclip::testing
