#include "accuracy_study.h"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "random_polygons.h"
#include "shclip/ground_truth.h"
#include "shclip/spherical_harmonics.h"

namespace shclip::testing {

std::string AccuracySeries::name() const {
  return std::string(integration_method_name(method)) + (single_precision ? " float" : " double");
}

const AccuracySeries& AccuracyStudy::find(IntegrationMethod method, bool single_precision) const {
  for (const AccuracySeries& s : series)
    if (s.method == method && s.single_precision == single_precision) return s;
  throw std::out_of_range("no such series");
}

namespace {

template <typename Real>
void measure(const TestPolygon& test_polygon, const std::vector<long double>& reference, double omega,
             int polygon_index, AccuracySeries& series) {
  std::vector<Vector3<Real>> vertices;
  for (const auto& v : test_polygon.vertices) vertices.push_back(Vector3<Real>(v));
  const SphericalPolygon<Real> polygon = make_spherical_polygon<Real>(vertices);
  std::vector<Real> basis(spherical_harmonic_count(kMaxOrder));
  for (int order = 1; order <= series.max_order; ++order) {
    // The ZHF series measure the route itself at every order: boundary formulas, unguarded (the
    // public functions fall back to Legendre above max_stable_order; ZHF has no small-polygon rule).
    if (series.method == IntegrationMethod::legendre)
      project_polygon_onto_spherical_harmonics(polygon, order, basis.data(), series.method);
    else
      project_polygon_by_boundary_formulas(polygon, order, basis.data(), series.method);
    double error = 0;
    for (int i = 0; i < order * order; ++i) {
      if (!std::isfinite(basis[i])) series.any_non_finite = true;
      error = std::fmax(error, static_cast<double>(std::fabs(static_cast<long double>(basis[i]) - reference[i])));
    }
    error /= omega;
    if (!(error <= series.max_error[order - 1])) {  // also catches NaN
      series.max_error[order - 1] = std::isnan(error) ? INFINITY : error;
      series.worst_polygon[order - 1] = polygon_index;
    }
  }
}

}  // namespace

AccuracyStudy run_accuracy_study(const AccuracyStudyOptions& options) {
  AccuracyStudy study;
  study.options = options;
  for (bool single : {false, true})
    for (IntegrationMethod method : {IntegrationMethod::legendre, IntegrationMethod::zonal_harmonic_factorization}) {
      AccuracySeries s{method, single, single ? options.float_max_order : options.double_max_order, {}, {}, false};
      s.max_error.assign(s.max_order, 0.0);
      s.worst_polygon.assign(s.max_order, -1);
      study.series.push_back(s);
    }
  const std::vector<TestPolygon> polygons = random_test_polygons(options.polygon_count, options.seed, true);
  const int reference_order = std::max(options.double_max_order, options.float_max_order);
  const int value_count = spherical_harmonic_count(reference_order);

  std::mutex mutex;
  std::atomic<int> next{0}, done{0};
  study.smallest_solid_angle = INFINITY;
  auto worker = [&]() {
    std::vector<AccuracySeries> local = study.series;
    double local_ground_truth_error = 0, local_smallest = INFINITY, local_largest = 0;
    for (int index = next++; index < static_cast<int>(polygons.size()); index = next++) {
      const TestPolygon& test_polygon = polygons[index];
      std::vector<ground_truth::Direction> vertices;
      for (const auto& v : test_polygon.vertices) vertices.push_back(ground_truth::Direction(v));
      const auto result = ground_truth::integrate_over_polygon(
          vertices, ground_truth::Direction(test_polygon.fan_apex), value_count,
          // The basis is evaluated in double (relative error ~1e-15 at order 40, far below the
          // targets) and accumulated by the quadrature in long double: 5-10x faster than
          // evaluating 1600 values in long double at every node.
          [reference_order, value_count](const ground_truth::Direction& u, long double* values) {
            double basis[spherical_harmonic_count(kMaxOrder)];
            evaluate_spherical_harmonics(reference_order, Vector3<double>(u), basis);
            for (int i = 0; i < value_count; ++i) values[i] = basis[i];
          },
          ground_truth::QuadratureOptions{options.ground_truth_tolerance, options.ground_truth_max_depth});
      const double omega =
          std::fabs(static_cast<double>(result.values[0] * std::sqrt(4 * std::numbers::pi_v<long double>)));
      local_ground_truth_error = std::fmax(local_ground_truth_error, static_cast<double>(result.error_estimate) / omega);
      local_smallest = std::fmin(local_smallest, omega);
      local_largest = std::fmax(local_largest, omega);
      for (AccuracySeries& s : local) {
        if (s.single_precision)
          measure<float>(test_polygon, result.values, omega, index, s);
        else
          measure<double>(test_polygon, result.values, omega, index, s);
      }
      const int finished = ++done;
      if (options.show_progress && finished % 50 == 0)
        std::fprintf(stderr, "accuracy study: %d / %zu polygons\n", finished, polygons.size());
    }
    std::lock_guard<std::mutex> lock(mutex);
    study.max_ground_truth_error = std::fmax(study.max_ground_truth_error, local_ground_truth_error);
    study.smallest_solid_angle = std::fmin(study.smallest_solid_angle, local_smallest);
    study.largest_solid_angle = std::fmax(study.largest_solid_angle, local_largest);
    for (size_t s = 0; s < local.size(); ++s) {
      study.series[s].any_non_finite |= local[s].any_non_finite;
      for (int o = 0; o < local[s].max_order; ++o)
        if (local[s].max_error[o] > study.series[s].max_error[o]) {
          study.series[s].max_error[o] = local[s].max_error[o];
          study.series[s].worst_polygon[o] = local[s].worst_polygon[o];
        }
    }
  };
  const int thread_count = options.threads > 0 ? options.threads
                                               : std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> threads;
  for (int t = 0; t < thread_count; ++t) threads.emplace_back(worker);
  for (auto& thread : threads) thread.join();
  for (const TestPolygon& p : polygons) {
    if (p.kind == "convex") ++study.convex;
    else if (p.kind == "concave") ++study.concave;
    else ++study.crowns;
  }
  return study;
}

std::string accuracy_table_markdown(const AccuracyStudy& study) {
  std::ostringstream out;
  char cell[64];
  out << "| order N |";
  for (const AccuracySeries& s : study.series) out << " " << s.name() << " |";
  out << "\n|---|";
  for (size_t i = 0; i < study.series.size(); ++i) out << "---|";
  out << "\n";
  int max_order = 0;
  for (const AccuracySeries& s : study.series) max_order = std::max(max_order, s.max_order);
  for (int order = 1; order <= max_order; ++order) {
    out << "| " << order << " |";
    for (const AccuracySeries& s : study.series) {
      if (order <= s.max_order) {
        std::snprintf(cell, sizeof cell, " %.1e |", s.max_error[order - 1]);
        out << cell;
      } else {
        out << " |";
      }
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace shclip::testing
