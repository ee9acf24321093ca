// The GLSL integrators of the stability suite run on the CPU: the GLSL library compiled as C++ (its
// own float arithmetic, through the shim in tests/glsl). The GPU columns: gpu_integrators.h.
#pragma once

#include <vector>

#include "testing/stability_cases.h"

namespace shclip::testing {

// The name of the GLSL-as-C++ Legendre integrator (the float Legendre target applies to it).
inline constexpr const char* kGlslAsCppLegendreName = "glsl as c++, legendre";

// True when this build compiled the GLSL library as C++ (GCC: it needs -fsingle-precision-constant).
bool glsl_as_cpp_available();

// The GLSL-as-C++ integrators (Legendre and ZHF routes, float, orders 1..24), when available.
std::vector<StabilityIntegrator> glsl_stability_integrators();

}  // namespace shclip::testing
