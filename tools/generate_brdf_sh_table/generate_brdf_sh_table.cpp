// shclip-generate-brdf-sh-table: projects the cosine-weighted GGX BRDF of ggx_brdf.h onto SH over
// the (roughness, view angle) grid of host/brdf_sh/brdf_sh_table.h and writes the table and its
// report.
//
//   shclip-generate-brdf-sh-table [--output FILE] [--report FILE] [--threads T]
//
// Defaults: the committed files, assets/brdf_sh/ggx_sh_table.bin and docs/brdf-sh-table.md in the
// source tree, and 2 threads. The cells are independent (brdf_sh_projection.h), so the output does
// not depend on the number of threads. Besides the table the tool measures, for the report: the
// projection error estimate of every cell, the quadrature's convergence on a few hard cells, the
// rule's error on the diffuse lobe (against the analytic coefficients), the bilinear interpolation
// error at the centres of the grid cells, and the truncation error of the order-N expansions over
// the hemisphere and over two square lights (against the ground truth of ground_truth.h).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <mutex>
#include <numbers>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "brdf_sh_projection.h"
#include "brdf_sh_table.h"
#include "shclip/spherical_harmonics.h"

namespace {

using shclip::Vector3;
using shclip::brdf_sh::GeneratedCell;
using shclip::host::BrdfShGrid;
using shclip::host::BrdfShPart;
using shclip::host::BrdfShTable;
using shclip::host::kBrdfShTableOrder;

constexpr int kOrder = kBrdfShTableOrder;
// The orders of the truncation tables.
const std::vector<int> kReportOrders = {1, 2, 3, 4, 6, 8, 10, 12, 16};
// The view node of the polygon study (theta_v = 45.6 degrees on the committed grid).
constexpr int kPolygonViewIndex = 32;
// The off-specular light is centred this far (degrees) from the mirror direction, out of the
// plane of incidence.
constexpr double kOffSpecularAngleDegrees = 35;

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

// Runs task(k) for k in [0, count) on `threads` threads, printing progress to stderr; rethrows the
// first exception.
template <typename Task>
void run_in_parallel(int count, int threads, const std::string& what, Task&& task) {
  const auto start = std::chrono::steady_clock::now();
  std::atomic<int> next = 0, done = 0;
  std::mutex mutex;
  std::exception_ptr failure;
  auto worker = [&] {
    try {
      for (int k; (k = next++) < count;) {
        task(k);
        const int finished = ++done;
        if (finished % std::max(1, count / 16) == 0 || finished == count) {
          const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          std::lock_guard<std::mutex> lock(mutex);
          std::fprintf(stderr, "shclip-generate-brdf-sh-table: %s %d/%d (%.0f s, about %.0f s left)\n", what.c_str(),
                       finished, count, seconds, seconds / finished * (count - finished));
        }
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!failure) failure = std::current_exception();
      next = count;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (std::thread& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);
}

// The order^2 coefficients of A + B (F = 1) stored in a cell of the table, widened to double.
std::vector<double> stored_specular_sum(const BrdfShTable& table, int j, int i) {
  std::vector<double> sum(kOrder * kOrder, 0.0);
  const auto a = table.cell(j, i, BrdfShPart::f0_part), b = table.cell(j, i, BrdfShPart::constant_part);
  for (int band = 0; band < kOrder; ++band)
    for (int m = 0; m <= band; ++m)
      sum[shclip::spherical_harmonic_index(band, m)] = static_cast<double>(a[shclip::host::brdf_sh_packed_index(band, m)]) +
                                                        b[shclip::host::brdf_sh_packed_index(band, m)];
  return sum;
}

std::vector<double> stored_diffuse(const BrdfShTable& table) {
  std::vector<double> diffuse(kOrder * kOrder, 0.0);
  for (int band = 0; band < kOrder; ++band) diffuse[shclip::spherical_harmonic_index(band, 0)] = table.diffuse_zonal()[band];
  return diffuse;
}

double hemisphere_truth(const std::vector<double>& coefficients) {
  return std::sqrt(4 * std::numbers::pi) * coefficients[0];
}

// One test light of the polygon study, and what it measures for one lobe.
struct TestLight {
  std::string title, description;
  std::vector<Vector3<double>> vertices;
  Vector3<double> apex;    // the ground truth's fan apex: the light's centre
  bool relative_to_truth;  // errors over the ground truth, else over the lobe's hemisphere integral
};
struct LightResult {
  double truth = 0, truth_error = 0;
  std::vector<double> errors;  // per report order
};

// |order-N integral over the light - truth| / normaliser for every report order.
std::vector<double> expansion_errors(const TestLight& light, const std::vector<double>& coefficients, double truth,
                                     double normaliser) {
  std::vector<double> errors;
  for (int order : kReportOrders)
    errors.push_back(
        std::fabs(shclip::brdf_sh::polygon_integral_of_expansion(light.vertices, coefficients, order) - truth) /
        normaliser);
  return errors;
}

LightResult study_light(const TestLight& light, const std::vector<double>& coefficients, double alpha,
                        double cos_view, const shclip::brdf_sh::PartWeights& weights, double hemisphere_integral) {
  const auto truth = shclip::brdf_sh::ground_truth_cell_integral(light.vertices, light.apex, alpha, cos_view, weights);
  return {truth.value, truth.error_estimate,
          expansion_errors(light, coefficients, truth.value, light.relative_to_truth ? truth.value : hemisphere_integral)};
}

struct RowStudy {
  double worst_projection_error = 0;
  double worst_interpolation_error[3] = {0, 0, 0};  // orders 4, 8, 16
  double worst_interpolation_error_off_grazing[3] = {0, 0, 0};  // the same for theta_v < kGrazingDegrees
  std::vector<double> worst_hemisphere_error;        // per report order, over the row's view nodes
  LightResult lights[2];
};
const int kInterpolationOrders[3] = {4, 8, 16};
// The interpolation error of glossy lobes peaks in the last view intervals (the horizon cuts the lobe
// there); the report also gives it for the cell centres below this angle.
constexpr double kGrazingDegrees = 85;

std::string interpolation_cell(const RowStudy& study, int n) {
  return format("%.1e", study.worst_interpolation_error[n]) + " (" +
         format("%.1e", study.worst_interpolation_error_off_grazing[n]) + ")";
}

std::string order_header(const std::string& first_columns, int first_column_count) {
  std::string text = "| " + first_columns;
  for (int order : kReportOrders) text += " | N = " + std::to_string(order);
  text += " |\n|";
  for (int k = 0; k < first_column_count + static_cast<int>(kReportOrders.size()); ++k) text += "---:|";
  return text + "\n";
}

std::string order_row(const std::string& first_cells, const std::vector<double>& values) {
  std::string text = "| " + first_cells;
  for (double value : values) text += " | " + format("%.2e", value);
  return text + " |\n";
}

struct Options {
  std::string output = SHCLIP_SOURCE_DIR "/assets/brdf_sh/ggx_sh_table.bin";
  std::string report = SHCLIP_SOURCE_DIR "/docs/brdf-sh-table.md";
  int threads = 2;
  std::string command = "shclip-generate-brdf-sh-table";  // as the report quotes it
};

void print_help(const Options& defaults) {
  std::printf(
      "usage: shclip-generate-brdf-sh-table [--output FILE] [--report FILE] [--threads T]\n"
      "Projects shclip's GGX BRDF (cpu_reference/include/shclip/ggx_brdf.h) onto spherical harmonics\n"
      "of order %d over a 32 x 64 (roughness, view angle) grid and writes the table (default: %s;\n"
      "format: host/brdf_sh/brdf_sh_table.h) and its report (default: %s): grid, layout, per-cell\n"
      "projection error, interpolation error and the truncation error of the order-N expansions.\n"
      "--threads T: worker threads (default 2); the output does not depend on it. Progress goes to\n"
      "stderr. Takes about 15 to 25 minutes on 2 cores.\n",
      kOrder, defaults.output.c_str(), defaults.report.c_str());
}

// Fills options from the command line; returns the exit code when the program should stop
// instead (0 after --help, 2 for bad usage).
std::optional<int> parse_options(int argc, char** argv, Options& options) {
  for (int k = 1; k < argc; ++k) {
    const std::string flag = argv[k];
    if (flag == "--help" || flag == "-h") {
      print_help(options);
      return 0;
    }
    std::string* path = flag == "--output" ? &options.output : flag == "--report" ? &options.report : nullptr;
    if (path == nullptr && flag != "--threads") {
      std::fprintf(stderr, "shclip-generate-brdf-sh-table: unknown option %s (see --help)\n", flag.c_str());
      return 2;
    }
    if (k + 1 == argc) {
      std::fprintf(stderr, "shclip-generate-brdf-sh-table: %s needs a value\n", flag.c_str());
      return 2;
    }
    const std::string value = argv[++k];
    if (path != nullptr) {
      *path = value;
      options.command += " " + flag + " " + value;
    } else {
      options.threads = std::max(1, std::atoi(value.c_str()));
    }
  }
  return std::nullopt;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  if (const std::optional<int> exit_code = parse_options(argc, argv, options)) return *exit_code;
  const std::string& output = options.output;
  const std::string& report = options.report;
  const int threads = options.threads;
  const std::string& command = options.command;
  const auto start_time = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count(); };
  try {
    const BrdfShGrid grid;
    const int rows = grid.roughness_count, columns = grid.view_count;
    const int packed = shclip::host::brdf_sh_packed_count(kOrder);

    // 1. The cells.
    std::vector<GeneratedCell> cells(rows * columns);
    run_in_parallel(rows * columns, threads, "cells", [&](int k) {
      cells[k] = shclip::brdf_sh::generate_cell(grid, k / columns, k % columns, kOrder);
    });
    const double table_seconds = elapsed();
    std::vector<float> diffuse;
    for (double c : shclip::brdf_sh::diffuse_zonal_coefficients(kOrder)) diffuse.push_back(static_cast<float>(c));
    std::vector<float> values;
    values.reserve(static_cast<std::size_t>(rows) * columns * 2 * packed);
    for (const GeneratedCell& cell : cells) {
      values.insert(values.end(), cell.f0_part.begin(), cell.f0_part.end());
      values.insert(values.end(), cell.constant_part.begin(), cell.constant_part.end());
    }
    const BrdfShTable table(grid, kOrder, diffuse, values);
    table.write(output);
    std::fprintf(stderr, "shclip-generate-brdf-sh-table: wrote %s (%.0f s)\n", output.c_str(), table_seconds);

    // 2. Bilinear interpolation error at the centres of the grid cells (refinement 1).
    std::vector<double> interpolation_error((rows - 1) * (columns - 1) * 3, 0.0);
    run_in_parallel((rows - 1) * (columns - 1), threads, "interpolation check", [&](int k) {
      const int j = k / (columns - 1), i = k % (columns - 1);
      const double roughness = grid.roughness_at(j + 0.5);
      const double cos_view = grid.cos_theta_view_at(i + 0.5);
      const auto direct = shclip::brdf_sh::project_specular_parts(roughness * roughness, cos_view, kOrder, 1);
      const auto looked_up = table.lookup(roughness, cos_view, kOrder);
      const double scale = direct.f0_part[0] + direct.constant_part[0];
      for (int n = 0; n < 3; ++n) {
        double worst = 0;
        for (int index = 0; index < kInterpolationOrders[n] * kInterpolationOrders[n]; ++index)
          worst = std::max(worst, std::fabs(looked_up.f0_part[index] + looked_up.constant_part[index] -
                                            direct.f0_part[index] - direct.constant_part[index]));
        interpolation_error[k * 3 + n] = worst / scale;
      }
    });

    // 3. Convergence of the quadrature on hard and easy cells, against refinement 4.
    const int convergence_cells[][2] = {{0, 0}, {0, kPolygonViewIndex}, {0, columns - 1}, {8, columns - 1},
                                        {16, kPolygonViewIndex}, {rows - 1, columns - 1}};
    const int convergence_count = static_cast<int>(std::size(convergence_cells));
    std::vector<double> convergence(convergence_count * 3);
    run_in_parallel(convergence_count, threads, "convergence study", [&](int k) {
      const double roughness = grid.roughness(convergence_cells[k][0]);
      const double cos_view = grid.cos_theta_view(convergence_cells[k][1]);
      const auto reference = shclip::brdf_sh::project_specular_parts(roughness * roughness, cos_view, kOrder, 4);
      for (int refinement = 1; refinement <= 3; ++refinement) {
        const auto s = shclip::brdf_sh::project_specular_parts(roughness * roughness, cos_view, kOrder, refinement);
        double worst = 0;
        for (int index = 0; index < kOrder * kOrder; ++index)
          worst = std::max({worst, std::fabs(s.f0_part[index] - reference.f0_part[index]) / reference.f0_part[0],
                            std::fabs(s.constant_part[index] - reference.constant_part[index]) /
                                reference.constant_part[0]});
        convergence[k * 3 + refinement - 1] = worst;
      }
    });

    // 4. The rule on the diffuse lobe, against the analytic coefficients.
    const std::vector<double> analytic = shclip::brdf_sh::diffuse_zonal_coefficients(kOrder);
    double worst_diffuse_rule_error = 0;
    for (const auto& c : convergence_cells) {
      const double roughness = grid.roughness(c[0]);
      const std::vector<double> projected = shclip::brdf_sh::project_function_on_lobe_quadrature(
          roughness * roughness, grid.cos_theta_view(c[1]), kOrder, shclip::brdf_sh::kTableRefinement,
          [](const Vector3<double>& l) { return std::fmax(0.0, l.z) / std::numbers::pi; });
      for (int band = 0; band < kOrder; ++band)
        for (int m = -band; m <= band; ++m) {
          const double expected = m == 0 ? analytic[band] : 0.0;
          worst_diffuse_rule_error =
              std::max(worst_diffuse_rule_error,
                       std::fabs(projected[shclip::spherical_harmonic_index(band, m)] - expected) / analytic[0]);
        }
    }

    // 5. Truncation: hemisphere (every view node) and two square lights (view node kPolygonViewIndex).
    std::vector<RowStudy> studies(rows);
    const double polygon_cos_view = grid.cos_theta_view(kPolygonViewIndex);
    const Vector3<double> mirror = shclip::brdf_sh::mirror_direction(polygon_cos_view);
    const double off_angle = kOffSpecularAngleDegrees * std::numbers::pi / 180;
    const Vector3<double> off_centre = mirror * std::cos(off_angle) + Vector3<double>(0, 1, 0) * std::sin(off_angle);
    const TestLight lights[2] = {
        {"Over a square light on the mirror direction",
         "View node i = " + std::to_string(kPolygonViewIndex) + " (theta_v = " +
             format("%.2f", std::acos(polygon_cos_view) * 180 / std::numbers::pi) +
             " degrees); a square of side 1 at distance 2 centred on the mirror direction (0.235 sr). "
             "|SH integral - ground truth| / ground truth; the ground truth (ground_truth.h, adaptive, long double) "
             "and its error estimate in the first columns.",
         shclip::brdf_sh::square_light(mirror), mirror, true},
        {"Over a square light off the mirror direction",
         "The same square centred " + format("%.0f", kOffSpecularAngleDegrees) +
             " degrees from the mirror direction, out of the plane of incidence. |SH integral - ground truth| / "
             "the lobe's integral over the hemisphere (the error as a fraction of the lobe's energy; for C the "
             "absolute error, C's hemisphere integral being 1).",
         shclip::brdf_sh::square_light(off_centre), normalize(off_centre), false}};
    run_in_parallel(rows, threads, "truncation study", [&](int j) {
      RowStudy& study = studies[j];
      const double roughness = grid.roughness(j);
      const double alpha = roughness * roughness;
      for (int i = 0; i < columns; ++i) {
        study.worst_projection_error = std::max(study.worst_projection_error, cells[j * columns + i].projection_error_estimate);
        if (i < columns - 1 && j < rows - 1) {
          const bool off_grazing =
              std::acos(grid.cos_theta_view_at(i + 0.5)) < kGrazingDegrees * std::numbers::pi / 180;
          for (int n = 0; n < 3; ++n) {
            const double error = interpolation_error[(j * (columns - 1) + i) * 3 + n];
            study.worst_interpolation_error[n] = std::max(study.worst_interpolation_error[n], error);
            if (off_grazing)
              study.worst_interpolation_error_off_grazing[n] =
                  std::max(study.worst_interpolation_error_off_grazing[n], error);
          }
        }
      }
      study.worst_hemisphere_error.assign(kReportOrders.size(), 0.0);
      for (int i = 0; i < columns; ++i) {
        const std::vector<double> c = stored_specular_sum(table, j, i);
        const double truth = hemisphere_truth(c);
        for (std::size_t n = 0; n < kReportOrders.size(); ++n)
          study.worst_hemisphere_error[n] = std::max(
              study.worst_hemisphere_error[n],
              std::fabs(shclip::brdf_sh::hemisphere_integral_of_expansion(c, kReportOrders[n]) - truth) / truth);
      }
      const std::vector<double> c = stored_specular_sum(table, j, kPolygonViewIndex);
      for (int k = 0; k < 2; ++k)
        study.lights[k] = study_light(lights[k], c, alpha, polygon_cos_view, {1, 1, 0}, hemisphere_truth(c));
    });
    // The diffuse lobe (view-independent).
    const std::vector<double> diffuse_coefficients = stored_diffuse(table);
    // z / pi: equal to C on the upper hemisphere, band-limited (order 2).
    std::vector<double> linear_coefficients(kOrder * kOrder, 0.0);
    linear_coefficients[shclip::spherical_harmonic_index(1, 0)] = std::sqrt(4 * std::numbers::pi / 3) / std::numbers::pi;
    std::vector<double> diffuse_hemisphere, linear_hemisphere;
    for (int order : kReportOrders) {
      diffuse_hemisphere.push_back(
          std::fabs(shclip::brdf_sh::hemisphere_integral_of_expansion(diffuse_coefficients, order) - 1.0));
      linear_hemisphere.push_back(
          std::fabs(shclip::brdf_sh::hemisphere_integral_of_expansion(linear_coefficients, order) - 1.0));
    }
    LightResult diffuse_lights[2], linear_lights[2];
    for (int k = 0; k < 2; ++k) {
      diffuse_lights[k] = study_light(lights[k], diffuse_coefficients, 1, polygon_cos_view, {0, 0, 1}, 1.0);
      linear_lights[k] = diffuse_lights[k];
      linear_lights[k].errors = expansion_errors(lights[k], linear_coefficients, diffuse_lights[k].truth,
                                                 lights[k].relative_to_truth ? diffuse_lights[k].truth : 1.0);
    }
    const double seconds = elapsed();

    // The report.
    std::string text;
    text += "# The BRDF's SH coefficient table (the `sh` method)\n\n";
    text += "Generated by `" + command + " --threads " + std::to_string(threads) +
            "` (tools/generate_brdf_sh_table); do not edit, rerun the command. It projected the " +
            std::to_string(rows * columns) + " cells of `assets/brdf_sh/ggx_sh_table.bin` in " +
            format("%.0f", table_seconds) + " s and made the checks below in " + format("%.0f", seconds - table_seconds) +
            " s more (wall time, " + std::to_string(threads) + " threads).\n\n";
    text += "## What a cell holds\n\n"
            "In the shading frame (normal +z, view v = (sin theta_v, 0, cos theta_v)), the BRDF of "
            "`cpu_reference/include/shclip/ggx_brdf.h` times cos_i is f0 A(l) + B(l) + albedo C(l) with\n"
            "A = D G2 (1 - w) / (4 cos_o), B = D G2 w / (4 cos_o), w = (1 - h.v)^5, C = max(0, l.z) / pi, "
            "all 0 below the horizon. A cell stores the SH coefficients c_lm = integral over the upper "
            "hemisphere of A y_lm and of B y_lm for l < " + std::to_string(kOrder) +
            " and m >= 0 (the lobes are even in y, so the m < 0 coefficients vanish; "
            "`brdf_sh_projection_test` checks it against the ground truth). C is zonal and view-independent: "
            "its analytic coefficients (`shclip::zonal_lobe_coefficients`, clamped cosine, / pi) are stored once.\n\n";
    text += "## Grid\n\n" + std::to_string(rows) + " x " + std::to_string(columns) +
            " nodes. Roughness (glTF's perceptual roughness, alpha = r^2) node j = 0.." + std::to_string(rows - 1) +
            ": r_j = (s_min + (1 - s_min) j/" + std::to_string(rows - 1) + ")^2, s_min = sqrt(r_min), r_min = " +
            format("%.9g", grid.minimum_roughness) +
            " (uniform in sqrt(r) = alpha^(1/4): the step in r grows like sqrt(r), dense at the glossy end). View node i = 0.." +
            std::to_string(columns - 1) +
            ": theta_i = theta_max i/" + std::to_string(columns - 1) + ", theta_max = acos(" +
            format("%.9g", grid.minimum_cos_theta_view) + ") = " + format("%.4f", grid.maximum_view_angle() * 180 / std::numbers::pi) +
            " degrees. The lookup clamps r to [r_min, 1] and cos theta_v to [cos_min, 1] (0 below the horizon) and "
            "interpolates bilinearly in (j, i) = (" + std::to_string(rows - 1) + " (sqrt(r) - s_min) / (1 - s_min), " +
            std::to_string(columns - 1) + " acos(cos theta_v) / theta_max).\n\n";
    text += "Roughness nodes:";
    for (int j = 0; j < rows; ++j) text += (j ? ", " : " ") + format("%.4f", grid.roughness(j));
    text += ".\n\nView angles (degrees):";
    for (int i = 0; i < columns; ++i)
      text += (i ? ", " : " ") + format("%.2f", std::acos(grid.cos_theta_view(i)) * 180 / std::numbers::pi);
    text += ".\n\n";
    text += "## Layout\n\n"
            "`ggx_sh_table.bin`, little-endian: a 64-byte header (magic `SHCLIPSH`, version 1, header size, J, I, "
            "order N, parts per cell 2, r_min and cos_min as float32, the value count, zeros), then float32 values: "
            "the N zonal coefficients of C (c_l of y_l0), then cell (j, i) at offset N + (j I + i) 2P, P = N(N+1)/2: "
            "P coefficients of A, then P of B, each in the packed order p(l, m) = l(l+1)/2 + m, 0 <= m <= l (the "
            "first n(n+1)/2 are the order-n prefix). " + std::to_string(rows * columns * 2 * packed + kOrder) +
            " values, " + std::to_string(64 + 4 * (rows * columns * 2 * packed + kOrder)) +
            " bytes. The GPU buffer of `glsl/shclip/brdf_sh_table.glsl` is these values after the header "
            "(`BrdfShTable::gpu_buffer_values()`); its header comment documents the binding. Reader and lookup: "
            "`host/brdf_sh/brdf_sh_table.h`.\n\n";
    text += "## Projection\n\n"
            "Product Gauss-Legendre quadrature in half-vector space (`tools/generate_brdf_sh_table/"
            "brdf_sh_projection.h`): the GGX importance map tan theta_h = alpha tan t spreads even the narrowest lobe "
            "over t in [0, pi/2); t is split where the horizon starts and stops cutting the azimuth range "
            "(theta_h = pi/4 -+ theta_v/2), phi runs over [0, phi_max(t)] (the lobes are even in y: half the range, "
            "weights doubled); every interval is a composite rule of 8 equal panels plus panels halving over its "
            "last quarter towards each end with a boundary layer (20 levels), 8 x refinement points per panel. "
            "The table uses refinement 2. The per-cell error estimate below is max_i |c_i(2) - c_i(1)| / c_00(2) "
            "(over A and B), an upper bound of refinement 1's error; the convergence study shows refinement 2 "
            "at the rounding floor of the double sums.\n\n";
    text += "Convergence: max over the 256 coefficients of A and of B of |c_i(refinement k) - c_i(refinement 4)| "
            "/ c_00(refinement 4).\n\n| j | i | roughness | cos theta_v | k = 1 | k = 2 | k = 3 |\n"
            "|---:|---:|---:|---:|---:|---:|---:|\n";
    for (int k = 0; k < convergence_count; ++k)
      text += "| " + std::to_string(convergence_cells[k][0]) + " | " + std::to_string(convergence_cells[k][1]) + " | " +
              format("%.4f", grid.roughness(convergence_cells[k][0])) + " | " +
              format("%.5f", grid.cos_theta_view(convergence_cells[k][1])) + " | " + format("%.2e", convergence[k * 3]) +
              " | " + format("%.2e", convergence[k * 3 + 1]) + " | " + format("%.2e", convergence[k * 3 + 2]) + " |\n";
    text += "\nThe same rule applied to the diffuse lobe C at these " + std::to_string(convergence_count) +
            " cells (refinement 2) reproduces its analytic coefficients (and 0 for m != 0) to " +
            format("%.2e", worst_diffuse_rule_error) + " of c_00: the rule integrates broad functions too.\n\n";
    double overall_projection = 0;
    for (const GeneratedCell& cell : cells) overall_projection = std::max(overall_projection, cell.projection_error_estimate);
    text += "## Errors per roughness row\n\n"
            "Projection: the largest per-cell estimate of the row. Interpolation: the table's bilinear lookup at "
            "the centres of the grid cells (half-way in j and in i) against a direct projection there, max over "
            "the first N^2 coefficients of A + B of |error| / c_00, the worst centre of the row, and in brackets "
            "the worst centre with theta_v < " + format("%.0f", kGrazingDegrees) +
            " degrees (glossy lobes change fastest where the horizon cuts them). Albedo: the integral of A + B "
            "(F = 1) over the hemisphere.\n\n"
            "| j | roughness | alpha | albedo, theta_v = 0 | albedo, last view node | projection | interpolation N = 4 | "
            "N = 8 | N = 16 |\n|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (int j = 0; j < rows; ++j) {
      const double r = grid.roughness(j);
      const RowStudy& s = studies[j];
      text += "| " + std::to_string(j) + " | " + format("%.4f", r) + " | " + format("%.3g", r * r) + " | " +
              format("%.4f", hemisphere_truth(stored_specular_sum(table, j, 0))) + " | " +
              format("%.4f", hemisphere_truth(stored_specular_sum(table, j, columns - 1))) + " | " +
              format("%.1e", s.worst_projection_error) + " | " +
              (j < rows - 1 ? interpolation_cell(s, 0) + " | " + interpolation_cell(s, 1) + " | " +
                                  interpolation_cell(s, 2)
                            : std::string("- | - | -")) +
              " |\n";
    }
    text += "\nLargest projection error estimate over all cells: " + format("%.1e", overall_projection) +
            " (float32 storage rounds at 6e-8).\n\n";
    text += "## Truncation: what the order-N expansion loses\n\n"
            "The SH method integrates the order-N expansion sum_{i < N^2} c_i y_i over the light polygon clipped to "
            "the horizon. The expansion of a lobe that is 0 below the horizon rings (and leaks below it), so even "
            "over the whole hemisphere it does not give the lobe's integral. Coefficients: the stored (float) "
            "table cells, A + B (F = 1).\n\n";
    text += "### Over the hemisphere\n\n|integral of the expansion over z >= 0 - true integral| / true integral, the "
            "worst of the row's " + std::to_string(columns) + " view nodes.\n\n";
    text += order_header("j | roughness", 2);
    for (int j = 0; j < rows; ++j)
      text += order_row(std::to_string(j) + " | " + format("%.4f", grid.roughness(j)), studies[j].worst_hemisphere_error);
    text += order_row("diffuse C | -", diffuse_hemisphere);
    text += order_row("z / pi | -", linear_hemisphere);
    for (int k = 0; k < 2; ++k) {
      text += "\n### " + lights[k].title + "\n\n" + lights[k].description + "\n\n";
      text += order_header("j | roughness | ground truth | its error", 4);
      auto truth_cells = [](const LightResult& result) {
        return format("%.6g", result.truth) + " | " + format("%.1e", result.truth_error);
      };
      for (int j = 0; j < rows; ++j)
        text += order_row(std::to_string(j) + " | " + format("%.4f", grid.roughness(j)) + " | " +
                              truth_cells(studies[j].lights[k]),
                          studies[j].lights[k].errors);
      text += order_row("diffuse C | - | " + truth_cells(diffuse_lights[k]), diffuse_lights[k].errors);
      text += order_row("z / pi | - | - | -", linear_lights[k].errors);
    }
    text += "\nThe rows `z / pi` integrate the order-2 expansion of z / pi (c_10 = sqrt(4 pi / 3) / pi, the rest 0), "
            "which equals C on the upper hemisphere: a renderer that clips to the horizon can use it instead of C's "
            "clamped-cosine coefficients and lose nothing to truncation in the diffuse term (N = 1 drops it).\n";
    std::ofstream report_file(report);
    report_file << text;
    if (!report_file) throw std::runtime_error("cannot write the report " + report);
    std::fprintf(stderr, "shclip-generate-brdf-sh-table: wrote %s and %s (%.0f s)\n", output.c_str(), report.c_str(),
                 seconds);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "shclip-generate-brdf-sh-table: %s\n", error.what());
    return 1;
  }
  return 0;
}
