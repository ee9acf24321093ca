#include "baseline_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "report_format.h"

namespace shclip::testing {

namespace {

bool failed(const BaselineMeasurement& m) { return m.non_finite || !m.rejected.empty(); }

// The rows of a kind's table: (geometry, configuration) in case order, each with its cases (one
// per parameter, in order).
struct BaselineRow {
  std::string geometry, configuration;
  std::vector<const BaselineCaseResult*> results;
};
std::vector<BaselineRow> rows_of(const BaselineSuite& suite, BaselineKind kind) {
  std::vector<BaselineRow> rows;
  for (const BaselineCaseResult& r : suite.results) {
    const BaselineCase& c = *r.baseline_case;
    if (c.kind != kind) continue;
    if (rows.empty() || rows.back().geometry != c.geometry || rows.back().configuration != c.configuration)
      rows.push_back({c.geometry, c.configuration, {}});
    rows.back().results.push_back(&r);
  }
  return rows;
}

bool above_bound(const BaselineSuite& suite, std::size_t integrator, const BaselineCaseResult& r) {
  const BaselineIntegrator& i = suite.integrators[integrator];
  const BaselineMeasurement& m = r.measurements[integrator];
  if (failed(m)) return true;
  return i.guarded && r.baseline_case->documented_limit.empty() && !(m.error <= baseline_error_bound(i, r));
}

void write_table(std::ostringstream& out, const BaselineSuite& suite, BaselineKind kind, const char* row_label,
                 const char* configuration_label) {
  const std::vector<BaselineRow> rows = rows_of(suite, kind);
  if (rows.empty()) return;
  std::vector<std::size_t> columns;
  for (std::size_t i = 0; i < suite.integrators.size(); ++i)
    if (suite.integrators[i].kind == kind) columns.push_back(i);
  std::string parameters;
  for (const BaselineCaseResult* r : rows.front().results)
    parameters += (parameters.empty() ? "" : " / ") + r->baseline_case->parameter;
  out << "Each cell: " << parameters << ".\n\n| " << row_label << " | " << configuration_label << " | exact |"
      << " cancellation |";
  for (std::size_t i : columns) out << " " << suite.integrators[i].name << " " << suite.integrators[i].precision << " |";
  out << "\n|---|---|---|" << "---|";
  for (std::size_t k = 0; k < columns.size(); ++k) out << "---|";
  out << "\n";
  for (const BaselineRow& row : rows) {
    const bool limited = !row.results.front()->baseline_case->documented_limit.empty();
    out << "| " << row.geometry << (limited ? " (documented limit)" : "") << " | " << row.configuration << " |";
    const auto joined = [&](const char* format, auto value_of) {
      std::string cell;
      for (const BaselineCaseResult* r : row.results) {
        char text[32];
        std::snprintf(text, sizeof text, format, value_of(*r));
        cell += (cell.empty() ? " " : " / ") + std::string(text);
      }
      return cell + " |";
    };
    out << joined("%.2Lg", [](const BaselineCaseResult& r) { return r.reference.value; });
    out << joined("%.2g", [](const BaselineCaseResult& r) { return r.reference.cancellation; });
    for (std::size_t i : columns) {
      std::string cell;
      for (const BaselineCaseResult* r : row.results) {
        const BaselineMeasurement& m = r->measurements[i];
        std::string text = failed(m) ? "NaN" : format_error(m.error);
        if (above_bound(suite, i, *r)) text = "**" + text + "**";
        cell += (cell.empty() ? "" : " / ") + text;
      }
      out << " " << cell << " |";
    }
    out << "\n";
  }
}

// Where an unguarded integrator's error passes 1e-2 (the digits a picture needs are gone): per
// table row, the first parameter (exponent) where it does.
std::string breakdown_summary(const BaselineSuite& suite) {
  std::string text;
  for (std::size_t i = 0; i < suite.integrators.size(); ++i) {
    const BaselineIntegrator& integrator = suite.integrators[i];
    if (integrator.guarded) continue;
    int cases = 0, broken = 0;
    std::string where;
    for (const BaselineRow& row : rows_of(suite, integrator.kind)) {
      for (const BaselineCaseResult* r : row.results) {
        ++cases;
        if (r->measurements[i].error <= 1e-2) continue;
        if (broken++ == 0 || where.rfind(row.geometry + " / " + row.configuration) == std::string::npos)
          where += (where.empty() ? "" : ", ") + row.geometry + " / " + row.configuration + " from " +
                   r->baseline_case->parameter + " (" + format_error(r->measurements[i].error) + ")";
      }
    }
    text += "- " + integrator.name + ", " + integrator.precision + ": error above 1e-2 on " + std::to_string(broken) +
            " of " + std::to_string(cases) + " cases" + (where.empty() ? "." : ": " + where + ".") + "\n";
  }
  return text;
}

}  // namespace

std::vector<BaselineTargetOutcome> evaluate_baseline_targets(const BaselineSuite& suite) {
  std::vector<BaselineTargetOutcome> outcomes;
  for (std::size_t i = 0; i < suite.integrators.size(); ++i) {
    const BaselineIntegrator& integrator = suite.integrators[i];
    BaselineTargetOutcome outcome;
    outcome.integrator = &integrator;
    outcome.description = integrator.guarded
                              ? (integrator.kind == BaselineKind::arvo_phong
                                     ? "within arvo_phong.h's documented error, and finite"
                                     : "within ltc.h's documented error, and finite")
                              : "finite (no bound: the unguarded route, shown to see where it breaks)";
    double worst_ratio = 0;
    for (const BaselineCaseResult& r : suite.results) {
      if (r.baseline_case->kind != integrator.kind) continue;
      const BaselineMeasurement& m = r.measurements[i];
      const bool bounded = integrator.guarded && r.baseline_case->documented_limit.empty();
      if (bounded) {
        const double ratio = m.error / baseline_error_bound(integrator, r);
        if (ratio > worst_ratio || outcome.worst_case.empty()) {
          worst_ratio = ratio;
          outcome.worst_case = r.baseline_case->name();
          outcome.worst_error = m.error;
          outcome.worst_bound = baseline_error_bound(integrator, r);
        }
      }
      if (failed(m) || (bounded && !(m.error <= baseline_error_bound(integrator, r)))) {
        outcome.met = false;
        outcome.failing_cases += (outcome.failing_cases.empty() ? "" : ", ") + r.baseline_case->name() + " (" +
                                 (failed(m) ? std::string("NaN") : format_error(m.error)) + ")";
      }
    }
    outcomes.push_back(outcome);
  }
  return outcomes;
}

std::string baseline_markdown(const BaselineSuite& suite) {
  std::ostringstream out;
  out << "## Baselines: Arvo's Phong moments and LTC\n\n"
         "The cases are defined in cpu_reference/testing/baseline_stability.cpp; `baseline_stability_test` (label "
         "`stability`) recomputes every figure and asserts the targets; docs/stability-baselines.csv has every "
         "value. The reference is the independent ground truth (baseline_references.h: adaptive quadrature over "
         "the region in long double). Error: relative, |value - exact| / max(|exact|, floor), floor 1e-30 in "
         "float and 1e-300 in double (below the floor a float result is round-off and underflow). Every vertex "
         "and direction is float-exact, and LTC's coefficients are the committed table's float lookup, so each "
         "precision integrates the same function.\n\n"
         "- **Arvo** (arvo_phong.h): the Phong lobe of exponent n times the receiver's cosine over a polygon light "
         "(`brdf_times_cosine`), the lobe axis at the polygon's centre (toward), a lobe width or two outside it, "
         "0.6 rad outside (far-outside), at 90 degrees (sideways: the lobe's horizon through the centre) and "
         "beyond (behind: nothing of the lobe on the light). The forward recurrence is Arvo's published "
         "method; `automatic` is the library's guarded route (the small-polygon rule, the tail series or the "
         "compensated forward recurrence, arvo_phong.h).\n"
         "- **LTC** (ltc.h): the integral of the LTC distribution over a polygon in the shading frame at "
         "roughness r (r = 0.01 lies below the table's alpha floor 1e-3, so it gets the floor cell, as a user "
         "would) and a view angle; the polygons: a 0.4 rad quad around the mirror direction, a 1e-8 sr triangle "
         "there, a quad 1e-3 rad above the horizon, a 8-gon 1e-3 rad inside the hemisphere (the GLSL LTC takes 8 vertices at most), a 1e-5 rad sliver "
         "through the mirror direction, a quad on the view's side. What LTC's distribution costs against the "
         "true GGX is not a stability question: docs/ltc-fit.md.\n\n";
  out << "### Targets\n\n| integrator | precision | target | result | cases outside it | worst case (of error / "
         "bound) | its error | its bound |\n|---|---|---|---|---|---|---|---|\n";
  for (const BaselineTargetOutcome& o : evaluate_baseline_targets(suite))
    out << "| " << o.integrator->name << " | " << o.integrator->precision << " | " << o.description << " | "
        << (o.met ? "met" : "**not met**") << " | " << (o.failing_cases.empty() ? "none" : o.failing_cases) << " | "
        << (o.worst_case.empty() ? "-" : o.worst_case) << " | "
        << (o.worst_case.empty() ? "-" : format_error(o.worst_error)) << " | "
        << (o.worst_case.empty() ? "-" : format_error(o.worst_bound)) << " |\n";
  out << "\nDocumented limits (no bound applies; the rows are marked): ";
  std::string limits;
  for (BaselineKind kind : {BaselineKind::arvo_phong, BaselineKind::ltc}) {
    const std::vector<BaselineRow> rows = rows_of(suite, kind);
    for (const BaselineRow& row : rows) {
      const std::string& limit = row.results.front()->baseline_case->documented_limit;
      if (limit.empty()) continue;
      int rows_of_geometry = 0, limited_rows = 0;
      for (const BaselineRow& other : rows)
        if (other.geometry == row.geometry) {
          ++rows_of_geometry;
          limited_rows += other.results.front()->baseline_case->documented_limit == limit;
        }
      const std::string where = limited_rows == rows_of_geometry ? row.geometry : row.geometry + " / " + row.configuration;
      if (limits.find(where + ": ") == std::string::npos) limits += (limits.empty() ? "" : "; ") + where + ": " + limit;
    }
  }
  out << (limits.empty() ? "none" : limits) << ".\n\n";
  out << "The bounds: Arvo's `automatic` route, arvo_automatic_error_bound (baseline_references.h: 2e-5 + 2.4e-7 n in "
         "float, 1e-11 + 1.5e-14 n in double, the figures arvo_phong.h documents with a margin); LTC, 512 eps x "
         "cancellation (ltc.h), the cancellation being the magnitudes of Lambert's edge terms over the result on the "
         "transformed polygon (column `cancellation`; for Arvo the column shows what the double route reports). Each "
         "bound is widened by 10x the reference's own error estimate. References whose estimate exceeds 1e-12 of "
         "their value: ";
  std::string loose;
  for (const BaselineCaseResult& r : suite.results)
    if (r.reference.relative_error_estimate > 1e-12)
      loose += (loose.empty() ? "" : ", ") + r.baseline_case->name() + " (" +
               format_error(r.reference.relative_error_estimate) + ")";
  out << (loose.empty() ? "none" : loose) << ".\n\nWhere the unguarded route breaks:\n\n" << breakdown_summary(suite);
  out << "\n### Arvo: relative error of brdf_times_cosine\n\nBold: outside the target (a guarded route above its "
         "documented bound, or any route not finite).\n\n";
  write_table(out, suite, BaselineKind::arvo_phong, "polygon", "lobe axis");
  out << "\n### LTC: relative error of the distribution's integral\n\nBold: as above.\n\n";
  write_table(out, suite, BaselineKind::ltc, "polygon", "view");
  return out.str();
}

std::string baseline_csv(const BaselineSuite& suite) {
  std::ostringstream out;
  out << "kind,geometry,configuration,parameter,integrator,precision,exact,cancellation,value,error,non_finite,"
         "rejected,documented_limit\n";
  char number[48];
  for (const BaselineCaseResult& r : suite.results) {
    const BaselineCase& c = *r.baseline_case;
    for (std::size_t i = 0; i < suite.integrators.size(); ++i) {
      if (suite.integrators[i].kind != c.kind) continue;
      const BaselineMeasurement& m = r.measurements[i];
      out << (c.kind == BaselineKind::arvo_phong ? "arvo" : "ltc") << "," << c.geometry << ",\"" << c.configuration
          << "\"," << c.parameter << ",\"" << suite.integrators[i].name << "\"," << suite.integrators[i].precision << ",";
      std::snprintf(number, sizeof number, "%.17Lg", r.reference.value);
      out << number << ",";
      std::snprintf(number, sizeof number, "%.3g", r.reference.cancellation);
      out << number << ",";
      std::snprintf(number, sizeof number, "%.9g", m.value);
      out << number << ",";
      std::snprintf(number, sizeof number, "%.3e", m.error);
      out << number << "," << (m.non_finite ? 1 : 0) << "," << (m.rejected.empty() ? 0 : 1) << ","
          << (c.documented_limit.empty() ? 0 : 1) << "\n";
    }
  }
  return out.str();
}

}  // namespace shclip::testing
