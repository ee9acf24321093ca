// The BRDF's spherical-harmonic coefficient table of the `sh` shading method: its grid, its file
// format, the loader and the bilinear lookup (the GLSL twin is glsl/shclip/brdf_sh_table.glsl; the
// generator is tools/generate_brdf_sh_table, whose report is docs/brdf-sh-table.md).
//
// What a cell holds. In the shading frame (normal +z, view v = (sin theta_v, 0, cos theta_v) in the
// xz-plane, cpu_reference/include/shclip/ggx_brdf.h) the BRDF of ggx_brdf.h, times cos_i, is
//   f(l) cos_i = f0 A(l) + B(l) + diffuse_albedo C(l),
//   A = D G2 (1 - w) / (4 cos_o),  B = D G2 w / (4 cos_o),  w = (1 - h.v)^5,  C = max(0, l.z) / pi,
// all zero below the horizon (l.z <= 0). A cell stores, for one (roughness, theta_v), the SH
// coefficients c_lm = integral over the upper hemisphere of A y_lm (and of B), l < order. The view
// lies in the xz-plane, so A and B are even in y and their coefficients with m < 0 vanish: only
// m >= 0 is stored. C does not depend on the cell: it is zonal (only m = 0), its analytic
// coefficients (shclip::zonal_lobe_coefficients of the clamped cosine, divided by pi) are stored
// once. A renderer integrates the order-N expansions over the light polygon (in the shading frame,
// clipped to the horizon) and forms f0 * A + B + albedo * C per colour channel.
//
// Grid (BrdfShGrid). Roughness is glTF's perceptual roughness r, alpha = r^2. Node j = 0..J-1 sits at
//   r_j = (s_min + (1 - s_min) j / (J - 1))^2,  s_min = sqrt(r_min)
// (uniform in sqrt(r) = alpha^(1/4): the step in r grows like sqrt(r), dense at the glossy end), view
// node i = 0..I-1 at the angle
//   theta_i = theta_max i / (I - 1),  theta_max = acos(cos_min)     (uniform in theta_v),
// so node 0 is normal incidence and node I-1 has cos theta_v = cos_min (ggx_brdf.h is 0 at
// cos theta_v = 0). The lookup clamps r to [r_min, 1] and cos theta_v to [cos_min, 1], and
// interpolates bilinearly in the fractional indices (x, y) = ((J-1)(sqrt(r) - s_min) / (1 - s_min),
// (I-1) acos(cos theta_v) / theta_max). r_min and cos_min are float values (the file stores them as
// float32) and every computation takes them as that float widened to double. Why these spacings:
// the bilinear error in the view direction dominates for glossy lobes (their coefficients follow
// y_lm of the mirror direction, which oscillates in theta_v at band l), the error in roughness for
// rough ones; docs/brdf-sh-table.md measures both.
//
// File (all little-endian): a 64-byte header, then value_count float32 values.
//   bytes  0..7   magic "SHCLIPSH"
//          8..11  uint32 format version (1)
//         12..15  uint32 header size in bytes (64)
//         16..19  uint32 roughness node count J
//         20..23  uint32 view node count I
//         24..27  uint32 order N (bands l < N)
//         28..31  uint32 parts per cell (2: A then B)
//         32..35  float32 r_min
//         36..39  float32 cos_min
//         40..43  uint32 value_count = N + J I 2 P, with P = N (N + 1) / 2
//         44..63  zero
//   values: first the N zonal coefficients of C (c_l of y_l0), then cell (j, i) at offset
//   N + (j I + i) 2 P: its P coefficients of A, then its P coefficients of B, each in the packed
//   order p(l, m) = l (l + 1) / 2 + m for 0 <= m <= l (so the first n (n + 1) / 2 entries are the
//   order-n prefix). The GPU buffer of glsl/shclip/brdf_sh_table.glsl is exactly these values.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace shclip::host {

// The packed index of (band, m), 0 <= m <= band: band (band + 1) / 2 + m.
constexpr int brdf_sh_packed_index(int band, int m) { return band * (band + 1) / 2 + m; }
// How many packed coefficients an order-N expansion has: N (N + 1) / 2.
constexpr int brdf_sh_packed_count(int order) { return order * (order + 1) / 2; }

// The grid of the table (see the header comment for the formulas).
struct BrdfShGrid {
  int roughness_count = 32;
  int view_count = 64;
  float minimum_roughness = 0.05f;
  float minimum_cos_theta_view = 1.0f / 256.0f;

  // Node coordinates. Throws InvalidInput for an index outside the grid.
  double roughness(int roughness_index) const;
  double cos_theta_view(int view_index) const;
  // The same at a fractional index in [0, J-1] or [0, I-1] (the inverses of the coordinates below;
  // InvalidInput outside).
  double roughness_at(double roughness_coordinate) const;
  double cos_theta_view_at(double view_coordinate) const;
  // theta_max = acos(cos_min).
  double maximum_view_angle() const;
  // The fractional node indices of a roughness and a cos theta_view, clamped to the grid as above.
  // Throws InvalidInput for a non-finite argument.
  double roughness_coordinate(double roughness) const;
  double view_coordinate(double cos_theta_view) const;
  // Throws InvalidInput unless both counts are >= 2, r_min is in (0, 1) and cos_min in (0, 1).
  void validate() const;
};

// The grid and order of the committed table (assets/brdf_sh/ggx_sh_table.bin).
inline constexpr int kBrdfShTableOrder = 16;

// Which of the two stored parts of a cell.
enum class BrdfShPart { f0_part = 0, constant_part = 1 };

// Interpolated coefficients, order^2 each at the shared index l (l + 1) + m (m < 0 entries are 0).
struct BrdfShCoefficients {
  int order = 0;
  std::vector<double> f0_part;        // A
  std::vector<double> constant_part;  // B
  std::vector<double> diffuse_part;   // C = max(0, z) / pi
};

class BrdfShTable {
 public:
  // A table from its parts: diffuse_zonal has order values, cell_values J I 2 P values in the file's
  // order. Throws InvalidInput for a bad grid, order outside 1..40, wrong sizes or a non-finite value.
  BrdfShTable(const BrdfShGrid& grid, int order, std::vector<float> diffuse_zonal, std::vector<float> cell_values);

  // Reads a table file. Throws InvalidInput naming the file and the problem: it cannot be opened,
  // it is shorter than its header, the magic, version, header size or parts count is wrong, the
  // counts are inconsistent with its length, or a value is not finite.
  static BrdfShTable load(const std::string& path);
  // The same from the bytes of a file; `source` names it in messages.
  static BrdfShTable parse(std::span<const std::byte> bytes, const std::string& source);

  // The file's bytes, and writing them (throws InvalidInput if the file cannot be written).
  std::vector<std::byte> serialize() const;
  void write(const std::string& path) const;

  const BrdfShGrid& grid() const { return grid_; }
  int order() const { return order_; }

  // The stored packed coefficients of one part of node (roughness_index, view_index).
  std::span<const float> cell(int roughness_index, int view_index, BrdfShPart part) const;
  // The zonal coefficients of C (order values).
  std::span<const float> diffuse_zonal() const;

  // The order-N coefficients at (roughness, cos theta_view), bilinear in the grid coordinates.
  // 1 <= order <= order() (else InvalidInput); non-finite arguments throw InvalidInput; for
  // cos theta_view <= 0 (view at or below the horizon, where the BRDF is 0) every part is 0.
  BrdfShCoefficients lookup(double roughness, double cos_theta_view, int order) const;

  // What the GPU buffer holds (glsl/shclip/brdf_sh_table.glsl): the diffuse coefficients then the
  // cells, as in the file after its header.
  const std::vector<float>& gpu_buffer_values() const { return values_; }

 private:
  BrdfShGrid grid_;
  int order_ = 0;
  std::vector<float> values_;
};

}  // namespace shclip::host
