// shclip-bench-material-order-table: what each SH order costs in accuracy, per material roughness,
// for the `sh` shading method; the table from which the renderers pick a material's SH order for an
// error budget (host/brdf_sh/material_order.h; issue 7: "the lowest order that meets it, from a
// table the bench tool produces").
//
//   shclip-bench-material-order-table [--threads T] [--rows J0,J1,...] [--output FILE]
//
// writes assets/brdf_sh/material_order_errors.csv (or FILE, or stdout with --output -). For every
// roughness node r_j of the BRDF SH table (assets/brdf_sh/ggx_sh_table.bin, host/brdf_sh) and every
// order N = 1..16, over a fixed set of light configurations (below), the root-mean-square error of
// the order-N SH integral of each BRDF part against the ground truth, and the RMS of the ground
// truth itself:
//   part A = D G2 (1 - w) / (4 cos_o) cos_i  (the F0-linear GGX part), B = D G2 w / (4 cos_o) cos_i
//   (the constant Fresnel part), C = max(0, cos_i) / pi (the Lambert lobe), as the table defines
//   them (host/brdf_sh/brdf_sh_table.h). A material (f0, albedo, r) shades f0 A + B + albedo C.
// The SH integral is the renderer's: the table's bilinear lookup at (r_j, cos theta_v) truncated to
// order N, integrated over the light clipped to the horizon by the Legendre integrator (double);
// the ground truth is ground_truth.h's adaptive quadrature (long double, relative tolerance 1e-10).
//
// Light configurations: view angles theta_v of 0, 25, 50 and 70 degrees; for each, 8 square
// lights (side 1 at distance 2, 0.235 sr; tools/generate_brdf_sh_table's square_light) centred on
// the mirror direction and on the directions at polar angles 0, 35 and 65 degrees and azimuths 0,
// 90 and 180 degrees (the view at azimuth 0), so 32 configurations per roughness: on and off the
// specular peak, near the normal and near the horizon.
//
// CSV columns: roughness_index, roughness, order, then for each part P in (f0_part, constant_part,
// diffuse_part) rms_error_P (the RMS over the configurations of |SH_N - truth|) and rms_P (the RMS
// of the truth; the same for every order of a row). Values are printed with 4 significant digits,
// so the output does not depend on the last bits of the platform's arithmetic.
// The ctest material_order_table_up_to_date (label unit) checks the committed file against this output.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <mutex>
#include <numbers>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "brdf_sh_projection.h"
#include "brdf_sh_table.h"
#include "shclip/ggx_brdf.h"
#include "shclip/ground_truth.h"
#include "shclip/vector3.h"

namespace {

using shclip::Vector3;
using shclip::host::BrdfShTable;

constexpr int kMaximumOrder = 16;
constexpr double kViewAngleDegrees[] = {0, 25, 50, 70};
constexpr double kLightPolarDegrees[] = {0, 35, 65};
constexpr double kLightAzimuthDegrees[] = {0, 90, 180};

double radians(double degrees) { return degrees * std::numbers::pi / 180; }

// The light centres of one view: the mirror direction, then the polar/azimuth grid (one centre at
// polar 0).
std::vector<Vector3<double>> light_centres(double cos_theta_view) {
  std::vector<Vector3<double>> centres = {shclip::brdf_sh::mirror_direction(cos_theta_view)};
  for (double polar : kLightPolarDegrees)
    for (double azimuth : kLightAzimuthDegrees) {
      if (polar == 0 && azimuth != 0) continue;
      const double theta = radians(polar), phi = radians(azimuth);
      centres.push_back({std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)});
    }
  return centres;
}

// The ground truth of the integrals of A and B (one call) and of C over the light.
struct PartIntegrals {
  double f0_part = 0, constant_part = 0, diffuse_part = 0;
};
PartIntegrals ground_truth(const std::vector<Vector3<double>>& light, const Vector3<double>& centre, double alpha,
                           double cos_theta_view) {
  using Long = long double;
  std::vector<Vector3<Long>> vertices;
  for (const Vector3<double>& v : light) vertices.push_back({v.x, v.y, v.z});
  const Vector3<Long> apex(centre.x, centre.y, centre.z);
  const Long c = cos_theta_view;
  const Vector3<Long> view{std::sqrt(std::fmax(Long(0), 1 - c * c)), 0, c};
  shclip::ground_truth::QuadratureOptions options;
  options.relative_tolerance = 1e-10L;
  options.max_depth = 16;
  const auto specular = shclip::ground_truth::integrate_over_polygon(
      vertices, apex, 2,
      [&](const Vector3<Long>& l, Long* values) {
        const shclip::GgxSpecularParts<Long> parts = shclip::ggx_cosine_weighted_specular_parts(Long(alpha), view, l);
        values[0] = parts.f0_part;
        values[1] = parts.constant_part;
      },
      options);
  const auto diffuse = shclip::ground_truth::integrate_over_polygon(
      vertices, apex, 1,
      [&](const Vector3<Long>& l, Long* values) { values[0] = std::fmax(Long(0), l.z) / std::numbers::pi_v<Long>; },
      options);
  return {static_cast<double>(specular.values[0]), static_cast<double>(specular.values[1]),
          static_cast<double>(diffuse.values[0])};
}

// One roughness row: per order, the sums of squared errors of the three parts, and the sums of
// squared truths.
struct RowSums {
  std::vector<double> squared_error[3];  // per part, per order (index order - 1)
  double squared_truth[3] = {0, 0, 0};
  int configurations = 0;
};

RowSums measure_row(const BrdfShTable& table, int roughness_index) {
  const double roughness = table.grid().roughness(roughness_index);
  const double alpha = roughness * roughness;
  RowSums sums;
  for (auto& errors : sums.squared_error) errors.assign(kMaximumOrder, 0.0);
  for (double view_degrees : kViewAngleDegrees) {
    const double cos_theta_view = std::cos(radians(view_degrees));
    const shclip::host::BrdfShCoefficients coefficients = table.lookup(roughness, cos_theta_view, kMaximumOrder);
    const std::vector<double>* parts[3] = {&coefficients.f0_part, &coefficients.constant_part,
                                           &coefficients.diffuse_part};
    for (const Vector3<double>& centre : light_centres(cos_theta_view)) {
      const std::vector<Vector3<double>> light = shclip::brdf_sh::square_light(centre);
      const PartIntegrals truth = ground_truth(light, centre, alpha, cos_theta_view);
      const double truths[3] = {truth.f0_part, truth.constant_part, truth.diffuse_part};
      for (int p = 0; p < 3; ++p) {
        sums.squared_truth[p] += truths[p] * truths[p];
        for (int order = 1; order <= kMaximumOrder; ++order) {
          const double error =
              shclip::brdf_sh::polygon_integral_of_expansion(light, *parts[p], order) - truths[p];
          sums.squared_error[p][order - 1] += error * error;
        }
      }
      ++sums.configurations;
    }
  }
  return sums;
}

std::string significant(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

int usage(const char* message) {
  if (message) std::fprintf(stderr, "shclip-bench-material-order-table: %s\n", message);
  std::fprintf(stderr,
               "usage: shclip-bench-material-order-table [--threads T] [--rows J0,J1,...] [--output FILE|-]\n"
               "  writes the per-roughness, per-order error table of the sh method (default output:\n"
               "  assets/brdf_sh/material_order_errors.csv); see tools/bench/README.md\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string output = std::string(SHCLIP_SOURCE_DIR) + "/assets/brdf_sh/material_order_errors.csv";
  std::vector<int> rows;
  std::string rows_text;
  for (int k = 1; k < argc; ++k) {
    const std::string argument = argv[k];
    if (argument == "--help" || argument == "-h") return usage(nullptr), 0;
    if (k + 1 >= argc) return usage(("missing value after " + argument).c_str());
    const std::string value = argv[++k];
    if (argument == "--threads") {
      threads = std::atoi(value.c_str());
      if (threads < 1) return usage("--threads needs a positive integer");
    } else if (argument == "--output") {
      output = value;
    } else if (argument == "--rows") {
      rows_text = value;
    } else {
      return usage(("unknown option " + argument).c_str());
    }
  }
  try {
    const BrdfShTable table = BrdfShTable::load(std::string(SHCLIP_SOURCE_DIR) + "/assets/brdf_sh/ggx_sh_table.bin");
    const int row_count = table.grid().roughness_count;
    if (rows_text.empty()) {
      for (int j = 0; j < row_count; ++j) rows.push_back(j);
    } else {
      std::stringstream list(rows_text);
      for (std::string item; std::getline(list, item, ',');) {
        char* end = nullptr;
        const long j = std::strtol(item.c_str(), &end, 10);
        if (item.empty() || *end != '\0' || j < 0 || j >= row_count)
          return usage(("--rows: '" + item + "' is not a roughness index 0.." + std::to_string(row_count - 1)).c_str());
        rows.push_back(static_cast<int>(j));
      }
    }
    if (table.order() < kMaximumOrder) throw std::runtime_error("the BRDF SH table's order is below 16");

    const auto start = std::chrono::steady_clock::now();
    std::vector<RowSums> results(rows.size());
    std::atomic<int> next = 0, done = 0;
    std::mutex mutex;
    std::exception_ptr failure;
    auto worker = [&] {
      try {
        for (int k; (k = next++) < static_cast<int>(rows.size());) {
          results[k] = measure_row(table, rows[k]);
          const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          std::lock_guard<std::mutex> lock(mutex);
          std::fprintf(stderr, "shclip-bench-material-order-table: roughness row %d done, %d/%zu (%.0f s)\n", rows[k],
                       ++done, rows.size(), seconds);
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        next = static_cast<int>(rows.size());
      }
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (std::thread& thread : pool) thread.join();
    if (failure) std::rethrow_exception(failure);

    std::ostringstream csv;
    csv << "roughness_index,roughness,order,rms_error_f0_part,rms_f0_part,rms_error_constant_part,rms_constant_part,"
           "rms_error_diffuse_part,rms_diffuse_part\n";
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const RowSums& sums = results[k];
      const double n = sums.configurations;
      for (int order = 1; order <= kMaximumOrder; ++order) {
        csv << rows[k] << ',' << significant(table.grid().roughness(rows[k])) << ',' << order;
        for (int p = 0; p < 3; ++p)
          csv << ',' << significant(std::sqrt(sums.squared_error[p][order - 1] / n)) << ','
              << significant(std::sqrt(sums.squared_truth[p] / n));
        csv << '\n';
      }
    }
    if (output == "-") {
      std::cout << csv.str();
    } else {
      std::ofstream file(output);
      if (!(file << csv.str())) throw std::runtime_error("cannot write " + output);
      std::fprintf(stderr, "shclip-bench-material-order-table: wrote %s\n", output.c_str());
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "shclip-bench-material-order-table: %s\n", error.what());
    return 1;
  }
  return 0;
}
