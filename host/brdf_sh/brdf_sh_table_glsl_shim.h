// Plain C++ entry points into glsl/shclip/brdf_sh_table.glsl compiled as C++
// (brdf_sh_table_glsl_shim.cpp, SHCLIP_MAX_ORDER 16, the buffer read through
// SHCLIP_BRDF_SH_TABLE_FETCH from the array given to set_table).
#pragma once

namespace glsl_brdf_sh {

int max_order();
// The buffer length the GLSL expects (SHCLIP_BRDF_SH_TABLE_VALUE_COUNT).
int value_count();
// The buffer the GLSL reads: BrdfShTable::gpu_buffer_values().data(); it must outlive the calls.
void set_table(const float* values);
// shclip_brdf_sh_coefficients into arrays of max_order()^2 floats each.
void coefficients(float roughness, float cos_theta_view, int order, float* f0_part, float* constant_part,
                  float* diffuse_part);
// shclip_brdf_sh_integrate_parts for basis integrals of max_order()^2 floats: (A, B, C).
void integrate_parts(const float* basis_integrals, float roughness, float cos_theta_view, int order, float result[3]);

}  // namespace glsl_brdf_sh
