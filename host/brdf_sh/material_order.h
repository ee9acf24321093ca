// The SH order per material from an error budget (issue 7: "pick the SH order per material from an
// error budget (a documented default; the lowest order that meets it, from a table the bench tool
// produces)").
//
// The table (assets/brdf_sh/material_order_errors.csv, written by tools/bench's
// shclip-bench-material-order-table, whose header comment defines it): for each roughness node r_j
// of the BRDF SH table and each order N = 1..16, the RMS error E_P(j, N) over a fixed set of 32
// light configurations (4 view angles x 8 square lights of 0.235 sr, on and off the specular
// peak) of the `sh` method's order-N integral of each BRDF part P against the ground truth, and
// the RMS T_P(j) of the truth, for P = A (the F0-linear GGX part), B (the constant Fresnel part)
// and C (the Lambert lobe max(0, cos) / pi) of host/brdf_sh/brdf_sh_table.h.
//
// A material (per channel: F0 f, diffuse albedo d, roughness r) shades f A + B + d C. Its
// estimated relative error at order N is the bound
//   e(N) = (f E_A + E_B + d E_C) / sqrt(f^2 T_A^2 + T_B^2 + d^2 T_C^2),
// an upper bound of the relative RMS error of f A + B + d C over the configurations: the
// numerator bounds the RMS of the sum of the errors (the triangle inequality), and since the
// three integrals are >= 0 the RMS of their sum is at least the denominator. The largest value
// over the three colour channels is taken, and for a roughness between two nodes the larger of
// the two nodes' bounds (the table's lookup interpolates between them).
//
// The order for a budget b is the lowest N in 1..maximum_order with e(N) <= b. The errors are not
// monotonic in N (the truncated expansion of a lobe that is zero below the horizon rings), so a
// looser budget never gives a higher order, but a higher order may have a larger error. When no
// order meets the budget (narrow glossy lobes: e stays above 0.1 at every order up to 16 for
// r < 0.2, docs/brdf-sh-table.md explains why), the order with the smallest e is chosen and
// `meets_budget` is false.
#pragma once
#include <array>
#include <string>
#include <vector>

namespace shclip::host {

// The default error budget of shclip-render --order auto: 5% relative RMS error (bound above).
inline constexpr double kDefaultMaterialErrorBudget = 0.05;

struct MaterialOrderChoice {
  int order = 0;
  double estimated_error = 0;  // e(order)
  bool meets_budget = false;
};

class MaterialOrderTable {
 public:
  // Reads the CSV. Throws InvalidInput naming the file and the problem (it cannot be opened, a
  // header or row is malformed, a value is not finite or negative, rows are missing or out of
  // order: every roughness node needs the orders 1..N, the nodes increasing).
  static MaterialOrderTable load(const std::string& path);
  // The committed table (assets/brdf_sh/material_order_errors.csv).
  static MaterialOrderTable load_default();

  int maximum_order() const { return maximum_order_; }
  const std::vector<double>& roughness_nodes() const { return roughness_; }

  // e(order) of a material (see above). Throws InvalidInput for an order outside
  // 1..maximum_order(), a non-finite or negative input, or a roughness outside [0, 1].
  double estimated_error(const std::array<double, 3>& specular_f0, const std::array<double, 3>& diffuse_albedo,
                         double roughness, int order) const;
  // The lowest order in 1..maximum_order (<= maximum_order()) meeting the budget (> 0), or the
  // order with the smallest error when none does. Throws InvalidInput for a bad budget or
  // maximum_order, and as estimated_error.
  MaterialOrderChoice choose(const std::array<double, 3>& specular_f0, const std::array<double, 3>& diffuse_albedo,
                             double roughness, double budget, int maximum_order) const;

 private:
  struct Row {
    std::array<double, 3> error, truth;  // parts A, B, C
  };
  double node_error(int node, const std::array<double, 3>& f0, const std::array<double, 3>& albedo, int order) const;
  std::vector<double> roughness_;  // the nodes, increasing
  int maximum_order_ = 0;
  std::vector<Row> rows_;  // node-major: rows_[node * maximum_order_ + order - 1]
};

}  // namespace shclip::host
