#include "material_order.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "shclip/errors.h"

namespace shclip::host {
namespace {

constexpr const char* kHeader =
    "roughness_index,roughness,order,rms_error_f0_part,rms_f0_part,rms_error_constant_part,rms_constant_part,"
    "rms_error_diffuse_part,rms_diffuse_part";

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  for (std::string field; std::getline(stream, field, ',');) fields.push_back(field);
  return fields;
}

double parse_number(const std::string& text, const std::string& where) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value) || value < 0)
    throw InvalidInput(where + ": '" + text + "' is not a finite number >= 0");
  return value;
}

}  // namespace

MaterialOrderTable MaterialOrderTable::load(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw InvalidInput(path + ": cannot open the material order table");
  std::string line;
  if (!std::getline(file, line) || line != kHeader)
    throw InvalidInput(path + ": line 1: expected the header '" + std::string(kHeader) + "'");
  MaterialOrderTable table;
  int line_number = 1;
  int node = -1, previous_order = 0;
  while (std::getline(file, line)) {
    ++line_number;
    if (line.empty()) continue;
    const std::string where = path + ": line " + std::to_string(line_number);
    const std::vector<std::string> fields = split(line);
    if (fields.size() != 9) throw InvalidInput(where + ": expected 9 fields, found " + std::to_string(fields.size()));
    std::array<double, 9> values{};
    for (int k = 0; k < 9; ++k) values[k] = parse_number(fields[k], where);
    const int index = static_cast<int>(values[0]), order = static_cast<int>(values[2]);
    if (values[0] != index || values[2] != order) throw InvalidInput(where + ": the index and the order are integers");
    if (order == 1) {
      if (node >= 0 && previous_order != table.maximum_order_)
        throw InvalidInput(where + ": roughness node " + std::to_string(node) + " stops at order " +
                           std::to_string(previous_order));
      if (index != node + 1) throw InvalidInput(where + ": expected roughness node " + std::to_string(node + 1));
      if (node >= 0 && !(values[1] > table.roughness_.back()))
        throw InvalidInput(where + ": the roughness nodes must increase");
      if (values[1] > 1) throw InvalidInput(where + ": a roughness above 1");
      ++node;
      table.roughness_.push_back(values[1]);
    } else if (node < 0 || index != node || order != previous_order + 1 ||
               (node > 0 && order > table.maximum_order_)) {
      throw InvalidInput(where + ": expected roughness node " + std::to_string(std::max(node, 0)) + ", order " +
                         std::to_string(previous_order + 1));
    }
    if (node == 0) table.maximum_order_ = order;
    previous_order = order;
    table.rows_.push_back({{values[3], values[5], values[7]}, {values[4], values[6], values[8]}});
  }
  if (node < 1) throw InvalidInput(path + ": the table needs at least two roughness nodes");
  if (previous_order != table.maximum_order_)
    throw InvalidInput(path + ": the last roughness node stops at order " + std::to_string(previous_order));
  return table;
}

MaterialOrderTable MaterialOrderTable::load_default() {
  return load(std::string(SHCLIP_ASSETS_DIRECTORY) + "/brdf_sh/material_order_errors.csv");
}

double MaterialOrderTable::node_error(int node, const std::array<double, 3>& f0, const std::array<double, 3>& albedo,
                                      int order) const {
  const Row& row = rows_[static_cast<std::size_t>(node) * maximum_order_ + order - 1];
  double worst = 0;
  for (int c = 0; c < 3; ++c) {
    const double error = f0[c] * row.error[0] + row.error[1] + albedo[c] * row.error[2];
    const double truth = std::sqrt(f0[c] * f0[c] * row.truth[0] * row.truth[0] + row.truth[1] * row.truth[1] +
                                   albedo[c] * albedo[c] * row.truth[2] * row.truth[2]);
    // truth > 0: the constant part B is positive at every node.
    worst = std::max(worst, error / truth);
  }
  return worst;
}

double MaterialOrderTable::estimated_error(const std::array<double, 3>& specular_f0,
                                           const std::array<double, 3>& diffuse_albedo, double roughness,
                                           int order) const {
  if (order < 1 || order > maximum_order_)
    throw InvalidInput("material order: order " + std::to_string(order) + " outside 1.." +
                       std::to_string(maximum_order_));
  if (!std::isfinite(roughness) || roughness < 0 || roughness > 1)
    throw InvalidInput("material order: roughness " + std::to_string(roughness) + " outside [0, 1]");
  for (int c = 0; c < 3; ++c)
    if (!std::isfinite(specular_f0[c]) || specular_f0[c] < 0 || !std::isfinite(diffuse_albedo[c]) ||
        diffuse_albedo[c] < 0)
      throw InvalidInput("material order: F0 and albedo must be finite and >= 0");
  // The nodes bracketing the roughness (clamped to the first and last, as the BRDF table's lookup).
  const auto upper = std::lower_bound(roughness_.begin(), roughness_.end(), roughness);
  if (upper == roughness_.begin()) return node_error(0, specular_f0, diffuse_albedo, order);
  if (upper == roughness_.end())
    return node_error(static_cast<int>(roughness_.size()) - 1, specular_f0, diffuse_albedo, order);
  const int above = static_cast<int>(upper - roughness_.begin());
  if (*upper == roughness) return node_error(above, specular_f0, diffuse_albedo, order);
  return std::max(node_error(above - 1, specular_f0, diffuse_albedo, order),
                  node_error(above, specular_f0, diffuse_albedo, order));
}

MaterialOrderChoice MaterialOrderTable::choose(const std::array<double, 3>& specular_f0,
                                               const std::array<double, 3>& diffuse_albedo, double roughness,
                                               double budget, int maximum_order) const {
  if (!std::isfinite(budget) || budget <= 0)
    throw InvalidInput("material order: the error budget must be a finite number > 0");
  if (maximum_order < 1 || maximum_order > maximum_order_)
    throw InvalidInput("material order: maximum order " + std::to_string(maximum_order) + " outside 1.." +
                       std::to_string(maximum_order_));
  MaterialOrderChoice best;
  for (int order = 1; order <= maximum_order; ++order) {
    const double error = estimated_error(specular_f0, diffuse_albedo, roughness, order);
    if (error <= budget) return {order, error, true};
    if (best.order == 0 || error < best.estimated_error) best = {order, error, false};
  }
  return best;
}

}  // namespace shclip::host
