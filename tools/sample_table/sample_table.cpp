// shclip-sample-table: the main job until the renderer exists. Integrates an SH expansion (a
// Henyey-Greenstein lobe, g = 0.6, truncated to order N) over a sample set of polygons with both
// integrators in float and double, and prints order, value, error against the ground truth and the
// time per integral.
//
//   shclip-sample-table [--orders 2,5,10,20,40] [--repetitions R]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "shclip/ground_truth.h"
#include "shclip/polygon_integrator.h"
#include "shclip/solid_angle.h"

namespace {

using shclip::Vector3;

struct SamplePolygon {
  std::string name;
  std::vector<Vector3<double>> vertices;  // counter-clockwise seen from the centre
  Vector3<double> fan_apex;               // for the ground truth
};

Vector3<double> from_polar(double polar, double azimuth) {
  return {std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), std::cos(polar)};
}

std::vector<SamplePolygon> sample_polygons() {
  std::vector<SamplePolygon> set;
  set.push_back({"octant", {{1, 0, 0}, {0, 0, 1}, {0, 1, 0}}, {1, 1, 1}});
  set.push_back({"quad light", {{-0.5, -0.5, 2}, {-0.5, 0.5, 2}, {0.5, 0.5, 2}, {0.5, -0.5, 2}}, {0, 0, 1}});
  SamplePolygon star{"concave star", {}, {0, 0, 1}};
  for (int i = 0; i < 8; ++i) star.vertices.push_back(from_polar(i % 2 ? 0.35 : 0.9, -2 * std::numbers::pi * i / 8));
  set.push_back(star);
  set.push_back({"tiny triangle", {{0.5, 0.5, 1}, {0.5, 0.5 + 1.5e-3, 1}, {0.5 + 1.5e-3, 0.5, 1}}, {0.5, 0.5, 1}});
  SamplePolygon crown{"crown (> 2 pi)", {}, {0, 0, 1}};
  for (int i = 0; i < 8; ++i) crown.vertices.push_back(from_polar(i % 2 ? 2.5 : 1.1, -2 * std::numbers::pi * i / 8));
  set.push_back(crown);
  // Float-exact coordinates, so float and double see the same polygon.
  for (SamplePolygon& p : set)
    for (auto& v : p.vertices) v = Vector3<double>(Vector3<float>(v));
  return set;
}

// The SH vector of a Henyey-Greenstein lobe around `axis`: f_lm = c_l sqrt(4 pi/(2l+1)) y_lm(axis).
std::vector<double> lobe_expansion(int order, const Vector3<double>& axis) {
  std::vector<double> c(order), y(order * order), f(order * order);
  shclip::zonal_lobe_coefficients(shclip::LobeShape<double>{shclip::LobeKind::henyey_greenstein, 1, 0.6}, order,
                                  c.data());
  shclip::evaluate_spherical_harmonics(order, axis, y.data());
  for (int l = 0; l < order; ++l)
    for (int m = -l; m <= l; ++m) {
      const int i = shclip::spherical_harmonic_index(l, m);
      f[i] = c[l] * std::sqrt(4 * std::numbers::pi / (2 * l + 1)) * y[i];
    }
  return f;
}

template <typename Real>
void measure(const SamplePolygon& sample, int order, shclip::IntegrationMethod method,
             const std::vector<double>& coefficients, int repetitions, Real& value, double& microseconds) {
  std::vector<Vector3<Real>> vertices;
  for (const auto& v : sample.vertices) vertices.push_back(Vector3<Real>(v));
  const auto polygon = shclip::make_spherical_polygon<Real>(vertices);
  const std::vector<Real> f(coefficients.begin(), coefficients.end());
  const shclip::ZonalHarmonicExpansion<Real> expansion(order, f);  // conversion cached per vector
  std::vector<double> times;
  for (int r = 0; r < repetitions; ++r) {
    const auto start = std::chrono::steady_clock::now();
    value = expansion.integrate_unguarded(polygon, method);  // zhf as asked, even where it breaks
    times.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
  }
  std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
  microseconds = times[times.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> orders = {2, 5, 10, 20, 40};
  int repetitions = 101;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if ((flag == "--orders" || flag == "--repetitions") && i + 1 < argc) {
      const std::string value = argv[++i];
      if (flag == "--repetitions") {
        repetitions = std::max(1, std::atoi(value.c_str()));
      } else {
        orders.clear();
        std::stringstream list(value);
        for (std::string item; std::getline(list, item, ',');) orders.push_back(std::atoi(item.c_str()));
      }
    } else if (flag == "--help" || flag == "-h") {
      std::printf(
          "usage: shclip-sample-table [--orders 2,5,10,20,40] [--repetitions 101]\n"
          "Integrates a Henyey-Greenstein lobe (g = 0.6) truncated to order N over sample polygons with\n"
          "both integrators in float and double. error = |value - ground truth| / solid angle;\n"
          "time = median over the repetitions of one integral with the SH-to-zonal conversion cached.\n"
          "zhf is the ZHF route itself at every order; the library's public functions use Legendre\n"
          "instead above max_stable_order (%d in float, %d in double), where the table shows zhf break.\n",
          shclip::max_stable_order<float>(shclip::IntegrationMethod::zonal_harmonic_factorization),
          shclip::max_stable_order<double>(shclip::IntegrationMethod::zonal_harmonic_factorization));
      return 0;
    } else {
      std::fprintf(stderr, "shclip-sample-table: unknown or incomplete option %s (see --help)\n", flag.c_str());
      return 2;
    }
  }
  for (int order : orders)
    if (order < 1 || order > shclip::kMaxOrder) {
      std::fprintf(stderr, "shclip-sample-table: order %d is outside 1..%d\n", order, shclip::kMaxOrder);
      return 2;
    }
  const Vector3<double> axis = normalize(Vector3<double>(0.3, 0.4, 0.87));
  const int max_order = *std::max_element(orders.begin(), orders.end());
  std::printf("zhf = the ZHF route unguarded (the public API uses legendre above order %d in float, %d in double)\n\n",
              shclip::max_stable_order<float>(shclip::IntegrationMethod::zonal_harmonic_factorization),
              shclip::max_stable_order<double>(shclip::IntegrationMethod::zonal_harmonic_factorization));
  std::printf("| polygon | solid angle (sr) | order | method | precision | value | error | time (us) |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (const SamplePolygon& sample : sample_polygons()) {
    std::fprintf(stderr, "sample table: ground truth for %s\n", sample.name.c_str());
    std::vector<shclip::ground_truth::Direction> vertices;
    for (const auto& v : sample.vertices) vertices.push_back(shclip::ground_truth::Direction(v));
    const int count = max_order * max_order;
    const auto reference = shclip::ground_truth::integrate_over_polygon(
        vertices, shclip::ground_truth::Direction(normalize(sample.fan_apex)), count,
        [max_order, count](const shclip::ground_truth::Direction& u, long double* values) {
          std::vector<double> basis(count);
          shclip::evaluate_spherical_harmonics(max_order, Vector3<double>(u), basis.data());
          for (int i = 0; i < count; ++i) values[i] = basis[i];
        },
        shclip::ground_truth::QuadratureOptions{1e-15L, 12});
    const double omega = static_cast<double>(reference.values[0] * std::sqrt(4 * std::numbers::pi_v<long double>));
    for (int order : orders) {
      const std::vector<double> f = lobe_expansion(order, axis);
      long double exact = 0;
      for (int i = 0; i < order * order; ++i) exact += f[i] * reference.values[i];
      for (auto method : {shclip::IntegrationMethod::legendre, shclip::IntegrationMethod::zonal_harmonic_factorization})
        for (bool single : {false, true}) {
          double value, microseconds;
          if (single) {
            float v;
            measure<float>(sample, order, method, f, repetitions, v, microseconds);
            value = v;
          } else {
            measure<double>(sample, order, method, f, repetitions, value, microseconds);
          }
          const double error = std::fabs(static_cast<double>(value - exact)) / std::fabs(omega);
          std::printf("| %s | %.3g | %d | %s | %s | %.10g | %.1e | %.2f |\n", sample.name.c_str(), omega, order,
                      shclip::integration_method_name(method), single ? "float" : "double", value, error,
                      microseconds);
        }
    }
  }
  return 0;
}
