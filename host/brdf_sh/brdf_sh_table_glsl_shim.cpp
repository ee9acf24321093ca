// Compiles glsl/shclip/brdf_sh_table.glsl as C++ (tests/glsl/glsl_cpp_shim.h) in namespace
// glsl_brdf_sh::glsl, with the table buffer read from a plain array, and exposes the wrappers of
// brdf_sh_table_glsl_shim.h. Built with -fsingle-precision-constant -ffp-contract=off like the other
// shim instances.
#include "brdf_sh_table_glsl_shim.h"

#include <algorithm>

#include "glsl_cpp_shim.h"

#define SHCLIP_MAX_ORDER 16

namespace glsl_brdf_sh {
namespace {
const float* table_values = nullptr;
}
namespace glsl {
using namespace shclip_glsl_shim;
#define SHCLIP_BRDF_SH_TABLE_FETCH(index) table_values[index]
#define in
#define out
#define inout
#include "shclip/brdf_sh_table.glsl"
#undef in
#undef out
#undef inout
}  // namespace glsl

int max_order() { return SHCLIP_MAX_ORDER; }
int value_count() { return SHCLIP_BRDF_SH_TABLE_VALUE_COUNT; }
void set_table(const float* values) { table_values = values; }

void coefficients(float roughness, float cos_theta_view, int order, float* f0_part, float* constant_part,
                  float* diffuse_part) {
  glsl::shclip_brdf_sh_coefficients(roughness, cos_theta_view, order, f0_part, constant_part, diffuse_part);
}

void integrate_parts(const float* basis_integrals, float roughness, float cos_theta_view, int order, float result[3]) {
  float basis[SHCLIP_MAX_COEFFICIENT_COUNT];
  std::copy(basis_integrals, basis_integrals + SHCLIP_MAX_COEFFICIENT_COUNT, basis);
  const glsl::vec3 parts = glsl::shclip_brdf_sh_integrate_parts(basis, roughness, cos_theta_view, order);
  result[0] = parts.x;
  result[1] = parts.y;
  result[2] = parts.z;
}

}  // namespace glsl_brdf_sh
