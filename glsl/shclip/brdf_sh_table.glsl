// shclip GLSL library: the BRDF's SH coefficient table of the `sh` method, looked up from a buffer.
// The table, its grid and its file format are documented in host/brdf_sh/brdf_sh_table.h (the C++
// loader and reference lookup) and docs/brdf-sh-table.md (generated with it by
// tools/generate_brdf_sh_table).
//
// What it gives. In the shading frame (normal +z, view in the xz-plane with x >= 0: ggx_brdf.glsl's
// shclip_make_shading_frame), the cosine-weighted BRDF is f0 A + B + albedo C with
//   A = D G2 (1 - w) / (4 cos_o),  B = D G2 w / (4 cos_o),  w = (1 - h.v)^5,  C = max(0, l.z) / pi.
// shclip_brdf_sh_coefficients returns their order-N SH coefficients (index l (l + 1) + m, N^2 each)
// interpolated bilinearly for a (roughness, cos theta_view); shclip_integrate_spherical_harmonics_
// over_polygon (shclip.glsl) then integrates each over the light polygon expressed in the shading
// frame and clipped to the horizon. Faster: project the polygon once
// (shclip_project_polygon_onto_spherical_harmonics) and call shclip_brdf_sh_integrate_parts, which
// returns (integral of A, of B, of C) from the basis integrals with no array writes at all; then
// radiance = emission * (f0 * x + y + albedo * z) per channel.
//
// The buffer the host builds: the float32 values of assets/brdf_sh/ggx_sh_table.bin after its
// 64-byte header, in file order (shclip::host::BrdfShTable::gpu_buffer_values()), as a std430
// `float[]` storage buffer:
//   value k < N_table                     the zonal coefficient c_k of C (of y_k0)
//   value N_table + (j I + i) 2 P + p     coefficient p of A at node (roughness j, view i)
//   value N_table + (j I + i) 2 P + P + p coefficient p of B
// with N_table = SHCLIP_BRDF_SH_TABLE_ORDER, I = SHCLIP_BRDF_SH_TABLE_VIEW_COUNT,
// P = N_table (N_table + 1) / 2 and the packed index p = l (l + 1) / 2 + m (0 <= m <= l; m < 0 is 0).
// By default this file declares the buffer itself at SHCLIP_BRDF_SH_TABLE_BINDING (default 0;
// descriptor set 0 under Vulkan). To read the values from elsewhere (a texture buffer, another
// block), define SHCLIP_BRDF_SH_TABLE_FETCH(index) before including it; then nothing is declared.
//
// Grid (the committed table's defaults; a host loading another table defines the macros to match the
// file's header): roughness node j at r_j = (s_min + (1 - s_min) j / (J - 1))^2, s_min = sqrt(r_min)
// (alpha = r^2), view node i at theta_i = acos(cos_min) i / (I - 1). The lookup clamps r to [r_min, 1] and cos theta_view to
// [cos_min, 1]; for cos theta_view <= 0 (view below the horizon, where the BRDF is 0), a non-finite
// argument or an order outside 1..min(SHCLIP_MAX_ORDER, SHCLIP_BRDF_SH_TABLE_ORDER) every result
// is 0 (the functions never give NaN).
//
// Written for software shader compilers (llvmpipe, lavapipe): loops run to runtime bounds (the
// order), with no return, break or continue inside them, and each output entry is written once.
#include "constants.glsl"
#include "math.glsl"

#ifndef SHCLIP_BRDF_SH_TABLE_ROUGHNESS_COUNT
#define SHCLIP_BRDF_SH_TABLE_ROUGHNESS_COUNT 32
#endif
#ifndef SHCLIP_BRDF_SH_TABLE_VIEW_COUNT
#define SHCLIP_BRDF_SH_TABLE_VIEW_COUNT 64
#endif
#ifndef SHCLIP_BRDF_SH_TABLE_ORDER
#define SHCLIP_BRDF_SH_TABLE_ORDER 16
#endif
#ifndef SHCLIP_BRDF_SH_TABLE_MINIMUM_ROUGHNESS
#define SHCLIP_BRDF_SH_TABLE_MINIMUM_ROUGHNESS 0.05
#endif
#ifndef SHCLIP_BRDF_SH_TABLE_MINIMUM_COS_THETA_VIEW
#define SHCLIP_BRDF_SH_TABLE_MINIMUM_COS_THETA_VIEW 0.00390625
#endif
// Packed coefficients per part and cell, and the buffer's length in floats.
#define SHCLIP_BRDF_SH_TABLE_PACKED_COUNT (SHCLIP_BRDF_SH_TABLE_ORDER * (SHCLIP_BRDF_SH_TABLE_ORDER + 1) / 2)
#define SHCLIP_BRDF_SH_TABLE_VALUE_COUNT                                                                   \
  (SHCLIP_BRDF_SH_TABLE_ORDER + SHCLIP_BRDF_SH_TABLE_ROUGHNESS_COUNT * SHCLIP_BRDF_SH_TABLE_VIEW_COUNT * 2 * \
                                    SHCLIP_BRDF_SH_TABLE_PACKED_COUNT)

#ifndef SHCLIP_BRDF_SH_TABLE_FETCH
#ifndef SHCLIP_BRDF_SH_TABLE_BINDING
#define SHCLIP_BRDF_SH_TABLE_BINDING 0
#endif
layout(std430, binding = SHCLIP_BRDF_SH_TABLE_BINDING) readonly buffer ShclipBrdfShTableBuffer {
  float shclip_brdf_sh_table_values[];
};
#define SHCLIP_BRDF_SH_TABLE_FETCH(index) shclip_brdf_sh_table_values[index]
#endif

// The four table cells around a (roughness, cos theta_view) and their bilinear weights (all 0 for
// invalid input), and the weight of the diffuse part (1, or 0 for invalid input).
#ifndef SHCLIP_BRDF_SH_FOOTPRINT
#define SHCLIP_BRDF_SH_FOOTPRINT
struct ShclipBrdfShFootprint {
  int offset00;  // buffer offset of cell (j, i); 10 = (j + 1, i), 01 = (j, i + 1), 11 = (j + 1, i + 1)
  int offset10;
  int offset01;
  int offset11;
  float weight00;
  float weight10;
  float weight01;
  float weight11;
  float diffuse_weight;
};

ShclipBrdfShFootprint shclip_brdf_sh_table_footprint(float roughness, float cos_theta_view) {
  bool valid = shclip_is_finite(roughness) && shclip_is_finite(cos_theta_view) && cos_theta_view > 0.0;
  float minimum_roughness = SHCLIP_BRDF_SH_TABLE_MINIMUM_ROUGHNESS;
  float minimum_cos = SHCLIP_BRDF_SH_TABLE_MINIMUM_COS_THETA_VIEW;
  float r = valid ? clamp(roughness, minimum_roughness, 1.0) : 1.0;
  float c = valid ? clamp(cos_theta_view, minimum_cos, 1.0) : 1.0;
  float last_roughness = float(SHCLIP_BRDF_SH_TABLE_ROUGHNESS_COUNT - 1);
  float last_view = float(SHCLIP_BRDF_SH_TABLE_VIEW_COUNT - 1);
  // Fractional node indices: uniform in sqrt(r), uniform in theta_v.
  float root_minimum = sqrt(minimum_roughness);
  float x = clamp(last_roughness * (sqrt(r) - root_minimum) / (1.0 - root_minimum), 0.0, last_roughness);
  float y = clamp(last_view * shclip_acos(c) / shclip_acos(minimum_cos), 0.0, last_view);
  int j = min(int(floor(x)), SHCLIP_BRDF_SH_TABLE_ROUGHNESS_COUNT - 2);
  int i = min(int(floor(y)), SHCLIP_BRDF_SH_TABLE_VIEW_COUNT - 2);
  float fx = x - float(j);
  float fy = y - float(i);
  float scale = valid ? 1.0 : 0.0;
  int cell_size = 2 * SHCLIP_BRDF_SH_TABLE_PACKED_COUNT;
  int row = SHCLIP_BRDF_SH_TABLE_VIEW_COUNT * cell_size;
  ShclipBrdfShFootprint footprint;
  footprint.offset00 = SHCLIP_BRDF_SH_TABLE_ORDER + j * row + i * cell_size;
  footprint.offset10 = footprint.offset00 + row;
  footprint.offset01 = footprint.offset00 + cell_size;
  footprint.offset11 = footprint.offset00 + row + cell_size;
  footprint.weight00 = scale * (1.0 - fx) * (1.0 - fy);
  footprint.weight10 = scale * fx * (1.0 - fy);
  footprint.weight01 = scale * (1.0 - fx) * fy;
  footprint.weight11 = scale * fx * fy;
  footprint.diffuse_weight = scale;
  return footprint;
}

// The bilinear mix of value `offset` (a packed index, + P for the B part) of the four cells.
float shclip_brdf_sh_table_interpolate(ShclipBrdfShFootprint footprint, int offset) {
  return footprint.weight00 * SHCLIP_BRDF_SH_TABLE_FETCH(footprint.offset00 + offset) +
         footprint.weight10 * SHCLIP_BRDF_SH_TABLE_FETCH(footprint.offset10 + offset) +
         footprint.weight01 * SHCLIP_BRDF_SH_TABLE_FETCH(footprint.offset01 + offset) +
         footprint.weight11 * SHCLIP_BRDF_SH_TABLE_FETCH(footprint.offset11 + offset);
}

// The number of bands to read: order, or 0 when it is outside 1..min(SHCLIP_MAX_ORDER, table order).
int shclip_brdf_sh_table_band_count(int order) {
  bool valid = order >= 1 && order <= SHCLIP_MAX_ORDER && order <= SHCLIP_BRDF_SH_TABLE_ORDER;
  return valid ? order : 0;
}
#endif

// The order-N coefficients of A (f0_part), B (constant_part) and C (diffuse_part) at
// (roughness, cos theta_view): entries 0 .. N^2 - 1 are written (0 for m < 0, and for C for m != 0);
// the rest of the arrays is left as it was. All 0 for invalid input; nothing written for an invalid
// order.
#ifndef SHCLIP_BRDF_SH_COEFFICIENTS
#define SHCLIP_BRDF_SH_COEFFICIENTS
void shclip_brdf_sh_coefficients(float roughness, float cos_theta_view, int order,
                                 out float f0_part[SHCLIP_MAX_COEFFICIENT_COUNT],
                                 out float constant_part[SHCLIP_MAX_COEFFICIENT_COUNT],
                                 out float diffuse_part[SHCLIP_MAX_COEFFICIENT_COUNT]) {
  ShclipBrdfShFootprint footprint = shclip_brdf_sh_table_footprint(roughness, cos_theta_view);
  int bands = shclip_brdf_sh_table_band_count(order);
  for (int band = 0; band < bands; ++band) {
    for (int m = -band; m <= band; ++m) {
      int index = band * (band + 1) + m;
      int packed_index = band * (band + 1) / 2 + (m < 0 ? -m : m);
      float keep = m < 0 ? 0.0 : 1.0;
      f0_part[index] = keep * shclip_brdf_sh_table_interpolate(footprint, packed_index);
      constant_part[index] = keep * shclip_brdf_sh_table_interpolate(footprint, packed_index + SHCLIP_BRDF_SH_TABLE_PACKED_COUNT);
      diffuse_part[index] = m == 0 ? footprint.diffuse_weight * SHCLIP_BRDF_SH_TABLE_FETCH(band) : 0.0;
    }
  }
}
#endif

// (integral of A, integral of B, integral of C) over the polygon whose order-N basis integrals are
// basis_integrals (shclip_project_polygon_onto_spherical_harmonics of the polygon in the shading
// frame, clipped to the horizon): sum over i < N^2 of coefficient_i * basis_integrals[i], the m < 0
// terms skipped (their coefficients are 0). vec3(0) for invalid input.
#ifndef SHCLIP_BRDF_SH_INTEGRATE_PARTS
#define SHCLIP_BRDF_SH_INTEGRATE_PARTS
vec3 shclip_brdf_sh_integrate_parts(float basis_integrals[SHCLIP_MAX_COEFFICIENT_COUNT], float roughness,
                                    float cos_theta_view, int order) {
  ShclipBrdfShFootprint footprint = shclip_brdf_sh_table_footprint(roughness, cos_theta_view);
  int bands = shclip_brdf_sh_table_band_count(order);
  float f0_integral = 0.0;
  float constant_integral = 0.0;
  float diffuse_integral = 0.0;
  for (int band = 0; band < bands; ++band) {
    int zonal_index = band * (band + 1);
    diffuse_integral += footprint.diffuse_weight * SHCLIP_BRDF_SH_TABLE_FETCH(band) * basis_integrals[zonal_index];
    int packed_start = band * (band + 1) / 2;
    for (int m = 0; m <= band; ++m) {
      float basis = basis_integrals[zonal_index + m];
      f0_integral += shclip_brdf_sh_table_interpolate(footprint, packed_start + m) * basis;
      constant_integral +=
          shclip_brdf_sh_table_interpolate(footprint, packed_start + m + SHCLIP_BRDF_SH_TABLE_PACKED_COUNT) * basis;
    }
  }
  return vec3(f0_integral, constant_integral, diffuse_integral);
}
#endif
