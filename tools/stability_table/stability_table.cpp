// shclip-stability-table: runs the stability suite (cpu_reference/testing/stability_cases.h) with
// every CPU integrator, float and double, and the GLSL library compiled as C++, and writes
// docs/stability.md (readable tables, the targets' pass/fail) and docs/stability.csv (one row per
// case, integrator, precision and order); then the baselines' part (Arvo, LTC:
// cpu_reference/testing/baseline_stability.h), a section of docs/stability.md and
// docs/stability-baselines.csv.
//
//   shclip-stability-table [--markdown FILE] [--csv FILE] [--threads T] [--cases SUBSTRING]
//                          [--gpu-max-order N] [--gpu-backends gl|vulkan|gl,vulkan] [--no-gpu]
// The GPU columns (GLSL on OpenGL and Vulkan) run where a driver starts (gpu_integrators.h);
// elsewhere they are listed as not run, with the reason.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "baseline_report.h"
#include "glsl_baselines.h"
#include "glsl_integrators.h"
#include "report_format.h"
#include "shclip/ltc.h"
#include "gpu_integrators.h"
#include "shclip/polygon_integrator.h"
#include "testing/stability_cases.h"

namespace {

using namespace shclip::testing;

// The GPU columns' default largest order: the float target's 16. The shaders go to 24, but a CPU
// driver's compile grows with the order tier: llvmpipe takes ~13 minutes for the order-16,
// 32-vertex tier of integrate_queries.comp without its disk cache.
constexpr int kDefaultGpuMaxOrder = 16;

// The order ranges shown per precision.
std::vector<int> ranges_for(const std::string& precision) {
  return precision == "double" ? std::vector<int>{16, 30, 40} : std::vector<int>{16, 24, 40};
}

// The bound a target puts on this integrator for this case at orders <= its max order, if any.
const StabilityTarget* target_for(const std::vector<StabilityTarget>& targets, const StabilityIntegrator& integrator) {
  for (const StabilityTarget& t : targets)
    if (t.integrator == integrator.name && t.precision == integrator.precision) return &t;
  return nullptr;
}

struct TargetOutcome {
  const StabilityTarget* target = nullptr;
  bool met = true;
  double worst_ratio = 0;  // max error / bound
  std::string worst_case;
  double worst_error = 0;
  std::string failing_cases;  // every case above the bound, with its error
};

std::vector<TargetOutcome> evaluate_targets(const StabilitySuite& suite, const std::vector<StabilityTarget>& targets) {
  std::vector<TargetOutcome> outcomes;
  for (const StabilityTarget& target : targets) {
    TargetOutcome outcome;
    outcome.target = &target;
    const int index = suite.index_of(target.integrator, target.precision);
    if (index < 0) continue;
    for (const StabilityCaseResult& result : suite.results) {
      const auto& series = result.measurements[index];
      const double error = max_error_up_to(series, target.max_order);
      const double bound = target.bound(*result.stability_case);
      if (error / bound > outcome.worst_ratio) {
        outcome.worst_ratio = error / bound;
        outcome.worst_case = result.stability_case->name;
        outcome.worst_error = error;
      }
      if (!(error <= bound) || any_failure_up_to(series, target.max_order)) {
        outcome.met = false;
        outcome.failing_cases +=
            (outcome.failing_cases.empty() ? "" : ", ") + result.stability_case->name + " (" + format_error(error) + ")";
      }
    }
    outcomes.push_back(outcome);
  }
  return outcomes;
}

// Where the GPU columns ran, and what a CPU driver's loop budget costs there.
std::string gpu_section(const StabilitySuite& suite) {
  std::ostringstream out;
  out << "GPU columns:\n\n";
  bool any_cpu_driver = false;
  for (const StabilityIntegrator& integrator : suite.integrators) {
    if (!is_gpu_column_name(integrator.name)) continue;
    out << "- `" << integrator.name << "`, orders 1.." << integrator.max_order << ": "
        << (integrator.not_run_reason.empty() ? integrator.device : integrator.not_run_reason) << "\n";
    any_cpu_driver = any_cpu_driver || is_cpu_driver_column(integrator);
  }
  if (any_cpu_driver) {
    out << "\nOn Mesa's CPU drivers (llvmpipe, lavapipe) every loop of a shader invocation shares one budget of "
           "65535 iterations (glsl/README.md, \"CPU drivers stop loops after 65535 iterations\"), so the "
           "backends compile the shader with SHCLIP_SMALL_POLYGON_LOOP_BUDGET = 32767: a polygon whose "
           "small-polygon or thin-polygon rule would take more loop iterations than that takes the boundary "
           "formulas instead, with their float error (~eps / r for a polygon of angular size r). A GPU driver has "
           "no such limit and takes the rule everywhere (the GLSL-as-C++ column shows what the rule gives). Since "
           "the rule sums its nodes four at a time (small_polygon_cubature.glsl), the Legendre columns here get "
           "the rule's accuracy on every case at orders 1..16: they match the GLSL-as-C++ Legendre column to "
           "rounding, no case near the boundary formulas' figures (the ZHF columns show that route's breakdown, "
           "as its GLSL-as-C++ column does). A CPU driver "
           "compiles the order-16, 32-vertex query shader slowly (llvmpipe ~13 minutes without its disk cache): "
           "`--gpu-backends` picks the columns run, `--gpu-max-order` their orders. On lavapipe the Vulkan columns "
           "answer the same queries in a fragment shader (glsl/examples/integrate_queries.frag; their device lines "
           "say so), since lavapipe compiles the compute shader for over 20 minutes per 32-vertex tier "
           "(glsl/README.md, \"Vulkan (lavapipe): where the time goes\"); on llvmpipe the OpenGL compute and "
           "fragment shaders agree bit for bit (tests/parity).\n";
    const char* gallivm_perf = std::getenv("GALLIVM_PERF");
    if (gallivm_perf != nullptr && std::string(gallivm_perf).find("nopt") != std::string::npos)
      out << "\nThis run set **GALLIVM_PERF=nopt** (Mesa's switch that turns LLVM's optimisation passes off in "
             "llvmpipe and lavapipe) for quick shader compiles; the GPU parity set's figures do not change under "
             "it (README, \"GPU parity\"), and the times above are not representative.\n";
  }
  out << "\n";
  return out.str();
}

std::string markdown(const StabilitySuite& suite, const std::vector<StabilityTarget>& targets) {
  std::ostringstream out;
  out << "# Numerical stability suite\n\n"
         "Generated by `shclip-stability-table` (tools/stability_table; `cmake --build build --target "
         "shclip-regenerate-stability-table` rewrites this file and docs/stability.csv); the test "
         "`stability_test` (label `stability`) recomputes every figure and asserts the targets. The "
         "cases are defined in cpu_reference/testing/stability_cases.cpp.\n\n"
         "Error of a case at order N = max over the N^2 basis integrals of |value - reference| / Omega, "
         "Omega the solid angle of the region integrated (for a grazing-lobe case: the lobe integral's "
         "error over Omega). Zero-area cases (marked `abs`) use the absolute error. The reference is "
         "the independent ground truth (adaptive quadrature in long double, ground_truth.h) at order "
         "40; every vertex coordinate is exactly representable in float, so float and double integrate "
         "the same polygon. Horizon cases are clipped first (in double, then rounded to float); a case "
         "clipped away entirely is clipped by each integrator in its own precision.\n\n"
         "Integrators: the C++ reference's public route (`legendre`: boundary formulas or the small-polygon and "
         "thin-polygon rules), Legendre by boundary formulas only, the ZHF route unguarded (boundary formulas) and "
         "through the public route (guarded), each in float and double; the GLSL library compiled as C++ (its "
         "own float arithmetic, tests/glsl shim, SHCLIP_MAX_ORDER 24); and the same GLSL on this machine's "
         "OpenGL and Vulkan drivers (tools/stability_table/gpu_integrators.h: glsl/examples/integrate_queries.comp "
         "through host/gpu_compute's backends, one dispatch per backend, each case's queries in SIMD groups of "
         "their own). The LTC and Arvo baselines (Phong exponents up to 1e4, GGX roughness down to 0.01) "
         "integrate other functions than the SH basis: their cases, errors and targets are in the last section, "
         "[Baselines](#baselines-arvos-phong-moments-and-ltc).\n\n";
  out << gpu_section(suite);

  // Targets.
  out << "## Targets\n\n| target | integrator | result | cases above the target | worst case | its error |\n"
         "|---|---|---|---|---|---|\n";
  for (const TargetOutcome& o : evaluate_targets(suite, targets))
    out << "| " << o.target->description << " | " << o.target->integrator << " " << o.target->precision << " | "
        << (o.met ? "met" : "**not met**") << " | " << (o.failing_cases.empty() ? "none" : o.failing_cases) << " | "
        << o.worst_case << " | " << format_error(o.worst_error) << " |\n";
  out << "\nThe last gaps were in `polygon_solid_angle` (solid_angle.cpp and its GLSL port), which every boundary "
         "route takes Omega from: an exact hemisphere (vertices on one great circle) got a fan of degenerate "
         "triangles (Omega = 0 instead of 2 pi) until a polygon in no open hemisphere took its fan's apex from its "
         "vector area; a triangle with an edge of pi - 1e-5 rad lost float digits (5.9e-4) in the Van "
         "Oosterom-Strackee denominator until nearly antipodal vertices went to Girard's excess with accurate cross "
         "products.\n";
  out << "\nNo NaN or Inf (and no rejection of these valid cases), per integrator, every order:\n\n"
         "| integrator | precision | non-finite or rejected |\n|---|---|---|\n";
  for (size_t i = 0; i < suite.integrators.size(); ++i) {
    const StabilityIntegrator& integrator = suite.integrators[i];
    std::string failures;
    if (!integrator.not_run_reason.empty()) {
      failures = integrator.not_run_reason;
    } else {
      for (const StabilityCaseResult& r : suite.results)
        if (any_failure_up_to(r.measurements[i], 1000)) failures += (failures.empty() ? "" : ", ") + r.stability_case->name;
      if (failures.empty()) failures = "none";
    }
    out << "| " << integrator.name << " | " << integrator.precision << " | " << failures << " |\n";
  }

  // Cases.
  out << "\n## Cases\n\n| case | category | description | Omega (sr) | reference error estimate / Omega |\n"
         "|---|---|---|---|---|\n";
  for (const StabilityCaseResult& r : suite.results) {
    const StabilityCase& c = *r.stability_case;
    char omega[32];
    std::snprintf(omega, sizeof omega, "%.3g", r.reference.solid_angle);
    out << "| " << c.name << " | " << c.category << (c.thin_sliver ? " (thin)" : "") << " | " << c.description
        << " | " << omega << " | " << format_error(r.reference.relative_error_estimate) << (c.zero_area ? " abs" : "")
        << " |\n";
  }

  // Per case, one table per precision.
  for (const std::string precision : {"double", "float"}) {
    const std::vector<int> ranges = ranges_for(precision);
    std::string range_text;
    for (int r : ranges) range_text += (range_text.empty() ? "N <= " : " / N <= ") + std::to_string(r);
    out << "\n## " << (precision == "double" ? "Double" : "Float") << " precision: max error over " << range_text
        << "\n\nBold: above the target that applies to the column. `NaN` marks a non-finite value or a rejection. "
           "`n/a`: the entry point does not exist for the case (boundary formulas of one lobe).\n\n| case |";
    std::vector<size_t> columns;
    for (size_t i = 0; i < suite.integrators.size(); ++i)
      if (suite.integrators[i].precision == precision) columns.push_back(i);
    for (size_t i : columns) out << " " << suite.integrators[i].name << " |";
    out << "\n|---|";
    for (size_t k = 0; k < columns.size(); ++k) out << "---|";
    out << "\n";
    for (const StabilityCaseResult& r : suite.results) {
      const StabilityCase& c = *r.stability_case;
      out << "| " << c.name << (c.zero_area ? " (abs)" : "") << " |";
      for (size_t i : columns) {
        const StabilityIntegrator& integrator = suite.integrators[i];
        const auto& series = r.measurements[i];
        if (!integrator.not_run_reason.empty()) {
          out << " not run |";
          continue;
        }
        if (series.empty()) {
          out << " n/a |";
          continue;
        }
        const StabilityTarget* target = target_for(targets, integrator);
        std::string cell;
        for (int range : ranges) {
          if (range > integrator.max_order) continue;
          const double error = max_error_up_to(series, range);
          const bool fails = target && range == target->max_order &&
                             (!(error <= target->bound(c)) || any_failure_up_to(series, range));
          std::string text = format_error(error);
          if (any_failure_up_to(series, range)) text += " NaN";
          if (fails) text = "**" + text + "**";
          cell += (cell.empty() ? "" : " / ") + text;
        }
        out << " " << cell << " |";
      }
      out << "\n";
    }
  }

  // Per order: where each integrator breaks.
  out << "\n## Per order: where each route breaks down\n\nMax error at each order over the cases that judge "
         "an order limit (`judges_order_limits`: not tiny, thin or zero-area, not a lobe case, and with the "
         "Legendre result at order 1 within the precision's target, which leaves out the cases whose solid angle "
         "is wrong at every order: ";
  for (const std::string precision : {"double", "float"}) {
    std::string excluded;
    for (const StabilityCaseResult& r : suite.results) {
      const StabilityCase& c = *r.stability_case;
      if (c.thin_sliver || c.zero_area || c.lobe || std::fabs(r.reference.solid_angle) < 1e-3) continue;
      if (!judges_order_limits(suite, r, precision)) excluded += (excluded.empty() ? "" : ", ") + c.name;
    }
    out << precision << ": " << (excluded.empty() ? "none" : excluded) << (precision == "double" ? "; " : "). ");
  }
  out << "The ZHF route's error grows with the order (its monomial weights grow fast); the public ZHF route "
         "falls back to Legendre above `max_stable_order` (polygon_integrator.h: ";
  out << shclip::max_stable_order<double>(shclip::IntegrationMethod::zonal_harmonic_factorization) << " in double, "
      << shclip::max_stable_order<float>(shclip::IntegrationMethod::zonal_harmonic_factorization)
      << " in float): the last order before the ZHF column exceeds 1e-10 (double), or, in float, the order "
         "before the last one within 1e-4 (one order of margin). In float the C++ route keeps its cosine-power "
         "moments in compensated (float-float) arithmetic (zonal_integrals.h), which is why it stays within 1e-4 "
         "to order 28; the GLSL port (column `glsl as c++, zhf`) computes them in plain float and crosses 1e-4 "
         "at order 10.\n\n| order |";
  std::vector<size_t> run;
  for (size_t i = 0; i < suite.integrators.size(); ++i)
    if (suite.integrators[i].not_run_reason.empty()) run.push_back(i);
  for (size_t i : run) out << " " << suite.integrators[i].name << " " << suite.integrators[i].precision << " |";
  out << "\n|---|";
  for (size_t k = 0; k < run.size(); ++k) out << "---|";
  out << "\n";
  for (int order = 1; order <= kStabilityMaxOrderDouble; ++order) {
    out << "| " << order << " |";
    for (size_t i : run) {
      if (order > suite.integrators[i].max_order) {
        out << " |";
        continue;
      }
      double worst = 0;
      for (const StabilityCaseResult& r : suite.results) {
        if (!judges_order_limits(suite, r, suite.integrators[i].precision)) continue;
        for (const StabilityMeasurement& m : r.measurements[i])
          if (m.order == order) worst = std::fmax(worst, m.error);
      }
      out << " " << format_error(worst) << " |";
    }
    out << "\n";
  }

  // How the targets are met.
  out << "\n## Mechanisms\n\n"
         "- **Tiny polygons** (boundary formulas sum edge terms ~perimeter to ~area): the small-polygon rule, a "
         "6 x 6 Gauss-Legendre rule on the fan triangles (small_polygon_cubature.h), for (N + 4) r <= 0.8 (double) "
         "or <= 4 (float), r the radius about the first vertex; in float a split into 4 up to 8.\n"
         "- **Slivers and thin polygons** (a vertex 1e-6 rad from the opposite edge; a light seen from just off "
         "its plane): edge terms ~L sum to ~L w, so boundary formulas lose ~8 eps / w (the 'boundary formulas "
         "only' columns). The thin-polygon rule cuts each fan triangle into pieces of longest chord <= "
         "threshold / (N + 4), each within the small-polygon bound (needles into strips across them, slivers at "
         "the foot of their third vertex, fat pieces by bisection: ~2 L (N + 4) / threshold pieces for a length L), "
         "when the width "
         "w = 4 Omega / perimeter predicts a boundary error above 1e-12 (double) or 1e-5 (float) and at most "
         "256 pieces are needed. The fan triangles' orientation (the cubature's Jacobian) is a triple product "
         "with terms ~L^2 against a result ~L w: it is formed in a wider type on the CPU (double for float, long "
         "double for double) and error-free (TwoSum, TwoProduct, compensated sum) in the GLSL port.\n"
         "- **The ZHF route** (the paper's): unstable with the order by construction; measured here unguarded "
         "(boundary formulas) and through the public route, which falls back to Legendre above "
         "`max_stable_order`.\n";
  return out.str();
}

std::string csv(const StabilitySuite& suite) {
  std::ostringstream out;
  out << "case,category,thin_sliver,zero_area,solid_angle,integrator,precision,order,error,non_finite,rejected\n";
  char number[32];
  for (const StabilityCaseResult& r : suite.results) {
    const StabilityCase& c = *r.stability_case;
    for (size_t i = 0; i < suite.integrators.size(); ++i)
      for (const StabilityMeasurement& m : r.measurements[i]) {
        std::snprintf(number, sizeof number, "%.17g", r.reference.solid_angle);
        out << c.name << "," << c.category << "," << (c.thin_sliver ? 1 : 0) << "," << (c.zero_area ? 1 : 0) << ","
            << number << ",\"" << suite.integrators[i].name << "\"," << suite.integrators[i].precision << ","
            << m.order << ",";
        std::snprintf(number, sizeof number, "%.3e", m.error);
        out << number << "," << (m.non_finite ? 1 : 0) << "," << (m.rejected.empty() ? 0 : 1) << "\n";
      }
  }
  return out.str();
}

bool write_file(const std::string& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary);
  file << text;
  return bool(file);
}

}  // namespace

int main(int argc, char** argv) {
  std::string markdown_path = SHCLIP_SOURCE_DIR "/docs/stability.md";
  std::string csv_path = SHCLIP_SOURCE_DIR "/docs/stability.csv";
  std::string baseline_csv_path = SHCLIP_SOURCE_DIR "/docs/stability-baselines.csv";
  std::string ltc_table_path = SHCLIP_SOURCE_DIR "/assets/ltc/ggx_ltc_64x64.csv";
  StabilitySuiteOptions options;
  options.show_progress = true;
  GpuStabilityOptions gpu_options;
  gpu_options.max_order = kDefaultGpuMaxOrder;
  std::string case_filter;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "shclip-stability-table: %s needs a value\n", flag.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (flag == "--markdown") markdown_path = value();
    else if (flag == "--csv") csv_path = value();
    else if (flag == "--baseline-csv") baseline_csv_path = value();
    else if (flag == "--ltc-table") ltc_table_path = value();
    else if (flag == "--threads") options.threads = std::atoi(value().c_str());
    else if (flag == "--cases") case_filter = value();
    else if (flag == "--gpu-max-order") {
      gpu_options.max_order = std::atoi(value().c_str());
      if (gpu_options.max_order < 1 || gpu_options.max_order > kStabilityMaxOrderFloat) {
        std::fprintf(stderr, "shclip-stability-table: --gpu-max-order must be 1..%d\n", kStabilityMaxOrderFloat);
        return 2;
      }
    } else if (flag == "--no-gpu") {
      gpu_options.run = false;
    } else if (flag == "--gpu-backends") {
      const std::string list = value();
      gpu_options.opengl = list == "gl" || list == "gl,vulkan" || list == "vulkan,gl";
      gpu_options.vulkan = list == "vulkan" || list == "gl,vulkan" || list == "vulkan,gl";
      if (!gpu_options.opengl && !gpu_options.vulkan) {
        std::fprintf(stderr, "shclip-stability-table: --gpu-backends takes gl, vulkan or gl,vulkan, not '%s'\n",
                     list.c_str());
        return 2;
      }
    }
    else if (flag == "--help" || flag == "-h") {
      std::printf(
          "usage: shclip-stability-table [--markdown FILE] [--csv FILE] [--baseline-csv FILE] [--ltc-table FILE]\n"
          "                              [--threads T] [--cases SUBSTRING]\n"
          "                              [--gpu-max-order N] [--gpu-backends gl|vulkan|gl,vulkan] [--no-gpu]\n"
          "Runs the numerical stability suite: every named hard case (cpu_reference/testing/stability_cases.h)\n"
          "against the ground truth, with every CPU integrator (Legendre and ZHF, float and double, the public\n"
          "route and boundary formulas only) at orders 1..40 (float and double), and the GLSL library (1..24)\n"
          "compiled as C++. Writes a Markdown report (default %s/docs/stability.md) and a CSV of every\n"
          "case/integrator/precision/order (default %s/docs/stability.csv). Then the baselines (Arvo's Phong\n"
          "moments, n up to 1e4, and LTC, roughness down to 0.01: cpu_reference/testing/baseline_stability.h),\n"
          "a section of the report and their own CSV. Progress goes to stderr.\n"
          "  --baseline-csv FILE the baselines' CSV (default docs/stability-baselines.csv)\n"
          "  --ltc-table FILE   the LTC table the baselines look up (default assets/ltc/ggx_ltc_64x64.csv)\n"
          "  --threads T        worker threads (default: one per hardware thread)\n"
          "  --cases SUBSTRING  only the cases whose name contains SUBSTRING (for quick looks)\n"
          "  --gpu-max-order N  the GPU columns (GLSL on OpenGL and Vulkan, Legendre) at orders 1..N (default %d;\n"
          "                     1..24; a CPU driver's shader compile grows with the order tier 8, 16, 24)\n"
          "  --gpu-backends L   which GPU columns run: gl, vulkan or gl,vulkan (default; the other is listed\n"
          "                     as not run)\n"
          "  --no-gpu           list the GPU columns as not run (they run where a driver starts)\n",
          SHCLIP_SOURCE_DIR, SHCLIP_SOURCE_DIR, kDefaultGpuMaxOrder);
      return 0;
    } else {
      std::fprintf(stderr, "shclip-stability-table: unknown option %s (see --help)\n", flag.c_str());
      return 2;
    }
  }
  if (!case_filter.empty())
    options.case_filter = [case_filter](const StabilityCase& c) { return c.name.find(case_filter) != std::string::npos; };
  std::vector<StabilityIntegrator> integrators = cpu_stability_integrators();
  for (StabilityIntegrator& integrator : glsl_stability_integrators()) integrators.push_back(std::move(integrator));
  const std::vector<StabilityCase> cases = stability_cases();
  gpu_options.show_progress = true;
  for (StabilityIntegrator& integrator : gpu_stability_integrators(cases, options.case_filter, gpu_options))
    integrators.push_back(std::move(integrator));
  std::vector<std::string> glsl_legendre_names;
  if (glsl_as_cpp_available()) glsl_legendre_names.push_back(kGlslAsCppLegendreName);
  for (const StabilityIntegrator& integrator : integrators)
    if (integrator.not_run_reason.empty() && is_gpu_legendre_column_name(integrator.name))
      glsl_legendre_names.push_back(integrator.name);
  const StabilitySuite suite = run_stability_suite(cases, std::move(integrators), options);
  const std::vector<StabilityTarget> targets = stability_targets(glsl_legendre_names);
  std::fprintf(stderr, "shclip-stability-table: the baselines (Arvo, LTC)\n");
  std::vector<BaselineIntegrator> baseline_integrators = cpu_baseline_integrators();
  for (BaselineIntegrator& integrator : glsl_baseline_integrators()) baseline_integrators.push_back(std::move(integrator));
  BaselineSuite baselines;
  try {
    baselines = run_baseline_suite(baseline_cases(shclip::load_ltc_table(ltc_table_path)),
                                   std::move(baseline_integrators), options.threads);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "shclip-stability-table: %s\n", error.what());
    return 1;
  }
  if (!write_file(markdown_path, markdown(suite, targets) + "\n" + baseline_markdown(baselines)) ||
      !write_file(csv_path, csv(suite)) || !write_file(baseline_csv_path, baseline_csv(baselines))) {
    std::fprintf(stderr, "shclip-stability-table: cannot write %s, %s or %s\n", markdown_path.c_str(),
                 csv_path.c_str(), baseline_csv_path.c_str());
    return 1;
  }
  std::fprintf(stderr, "shclip-stability-table: %zu cases in %.1f s and %zu baseline cases in %.1f s; wrote %s, %s and %s\n",
               suite.cases.size(), suite.seconds, baselines.cases.size(), baselines.seconds, markdown_path.c_str(),
               csv_path.c_str(), baseline_csv_path.c_str());
  for (const BaselineTargetOutcome& o : evaluate_baseline_targets(baselines))
    std::fprintf(stderr, "  %s %s: %s: %s\n", o.integrator->name.c_str(), o.integrator->precision.c_str(),
                 o.description.c_str(), o.met ? "met" : "NOT MET");
  for (const TargetOutcome& o : evaluate_targets(suite, targets))
    std::fprintf(stderr, "  %s (%s %s): %s (worst %s: %.2g)\n", o.target->description.c_str(),
                 o.target->integrator.c_str(), o.target->precision.c_str(), o.met ? "met" : "NOT MET",
                 o.worst_case.c_str(), o.worst_error);
  return 0;
}
