// The GLSL baselines of the stability suite: glsl/shclip/arvo_phong.glsl and ltc.glsl compiled as
// C++ on the CPU (their own float arithmetic, through the shims in tests/glsl).
#pragma once

#include <vector>

#include "testing/baseline_stability.h"

namespace shclip::testing {

// "glsl as c++, arvo" (the automatic route) and "glsl as c++, ltc", float, when this build
// compiles the GLSL library as C++ (glsl_as_cpp_available); else none.
std::vector<BaselineIntegrator> glsl_baseline_integrators();

}  // namespace shclip::testing
