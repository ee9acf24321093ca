// CPU micro-benchmarks of the polygon integrators: the time of one integral over one spherical
// polygon, single thread, for both integration methods, float and double, orders 1..40.
//
// Benchmark names (regular, for tools/bench/summarize_cpu_benchmark.py):
//     BM_Integrate/<method>/<precision>/<case>/<shape>/<order>
//   method:    legendre | zhf                      (integration_method_name)
//   precision: float | double
//   case:      cached     ZonalHarmonicExpansion built once outside the loop; integrate_unguarded() timed
//              uncached   integrate_spherical_harmonics_over_polygon (projects, then a dot product)
//              projection project_polygon_onto_spherical_harmonics (all order^2 basis integrals)
//              lobe_hg    integrate_zonal_lobe_over_polygon with a Henyey-Greenstein lobe, g = 0.6
//   shape:     triangle (0.3 sr) | octagon (convex 8-gon, 0.5 sr)
//   order:     number of SH bands (benchmark argument)
//
// Every iteration is one integral over the next of kCopies rotated copies of the polygon (cycled),
// so the branch predictor and the caches do not see the same input every time. Counters:
// items_per_second = integrals per second; time_per_integral = CPU seconds per integral (the same
// as the CPU column, which is in microseconds, since an iteration is one integral).
//
// Extra flag (parsed before Google Benchmark's): --orders=default|quick|all|LIST, LIST being
// comma-separated orders or ranges, e.g. --orders=1,6,10-12. If --benchmark_min_time is not given,
// 0.1 s is used (Google Benchmark's 0.5 s default would make the full run take ~10 minutes).
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "shclip/polygon_integrator.h"
#include "shclip/small_polygon_cubature.h"
#include "shclip/solid_angle.h"
#include "shclip/spherical_harmonics.h"
#include "shclip/spherical_polygon.h"
#include "shclip/vector3.h"

#if __has_include("shclip/zonal_lobes.h")
#include "shclip/zonal_lobes.h"
#define SHCLIP_BENCH_HAVE_ZONAL_LOBES 1
#else
#define SHCLIP_BENCH_HAVE_ZONAL_LOBES 0
#endif

namespace {

using shclip::IntegrationMethod;
using shclip::SphericalPolygon;
using shclip::Vector3;

// Rotated copies of each polygon cycled through by every benchmark (a power of two).
constexpr int kCopies = 16;
static_assert((kCopies & (kCopies - 1)) == 0);
constexpr std::uint32_t kSeed = 20180801u;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDefaultMinTime = 0.1;

// ---------------------------------------------------------------------------------------------
// Deterministic inputs.

// Uniform in [0, 1) from the raw mt19937 output (whose sequence the standard fixes; the standard
// distributions are implementation-defined, so they are not used).
double uniform01(std::mt19937& rng) { return static_cast<double>(rng()) * 0x1p-32; }

// A uniformly distributed rotation (Shoemake's unit quaternion), as a row-major 3x3 matrix.
std::array<double, 9> random_rotation(std::mt19937& rng) {
  const double u1 = uniform01(rng), u2 = uniform01(rng), u3 = uniform01(rng);
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  const double w = a * std::sin(2 * kPi * u2), x = a * std::cos(2 * kPi * u2);
  const double y = b * std::sin(2 * kPi * u3), z = b * std::cos(2 * kPi * u3);
  return {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
          2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
          2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
}

Vector3<double> rotate(const std::array<double, 9>& r, const Vector3<double>& v) {
  return {r[0] * v.x + r[1] * v.y + r[2] * v.z, r[3] * v.x + r[4] * v.y + r[5] * v.z,
          r[6] * v.x + r[7] * v.y + r[8] * v.z};
}

struct ShapeSpec {
  const char* name;
  std::vector<double> azimuths_deg;    // increasing
  std::vector<double> radius_factors;  // vertex i at polar angle scale * radius_factors[i]
  double target_solid_angle;
};

// Irregular convex polygons about +z (no symmetry the integrators could exploit), elongated so that
// their radius about the first vertex (~0.95 and ~1.0 rad) keeps them out of the small-polygon rule
// (small_polygon_cubature.h) at every order in both precisions. Vertices are listed with decreasing
// azimuth, which is counter-clockwise seen from the centre (positive).
const std::vector<ShapeSpec>& shape_specs() {
  static const std::vector<ShapeSpec> specs = {
      {"triangle", {0, 137, 223}, {1.35, 0.9, 0.85}, 0.3},
      // Roughly an ellipse with axes 1.3 : 0.85 (convex: checked in make_inputs).
      {"octagon", {0, 47, 88, 136, 178, 226, 271, 318}, {1.03, 0.86, 0.97, 1.28, 1.04, 0.85, 0.99, 1.30},
       0.5},
  };
  return specs;
}

std::vector<Vector3<double>> shape_vertices(const ShapeSpec& spec, double scale) {
  std::vector<Vector3<double>> vertices;
  for (size_t i = spec.azimuths_deg.size(); i-- > 0;) {
    const double phi = spec.azimuths_deg[i] * kPi / 180, theta = scale * spec.radius_factors[i];
    vertices.push_back({std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)});
  }
  return vertices;
}

// The shape scaled (by bisection on the angular radius) to its target solid angle.
std::vector<Vector3<double>> base_vertices(const ShapeSpec& spec) {
  double lo = 1e-3, hi = 1.2;
  for (int step = 0; step < 100; ++step) {
    const double mid = 0.5 * (lo + hi);
    const std::vector<Vector3<double>> v = shape_vertices(spec, mid);
    const double area = shclip::polygon_solid_angle(shclip::make_spherical_polygon<double>(v));
    (area < spec.target_solid_angle ? lo : hi) = mid;
  }
  return shape_vertices(spec, 0.5 * (lo + hi));
}

// One shape's inputs in one precision: the rotated copies, the lobe axes (rotated with them) and
// an SH vector of kMaxOrder bands (an order-N benchmark uses its first N^2 coefficients).
template <typename Real>
struct Inputs {
  std::vector<SphericalPolygon<Real>> polygons;
  std::vector<Vector3<Real>> lobe_axes;
  std::vector<Real> coefficients;
  double solid_angle = 0;  // of copy 0, in Real
  double radius = 0;       // about the first vertex (small_polygon_cubature.h)
};

template <typename Real>
Inputs<Real> make_inputs(const ShapeSpec& spec) {
  Inputs<Real> inputs;
  const std::vector<Vector3<double>> base = base_vertices(spec);
  for (size_t i = 0; i < base.size(); ++i)  // positive and convex: every turn has det < 0
    if (shclip::determinant(base[i], base[(i + 1) % base.size()], base[(i + 2) % base.size()]) >= 0)
      throw std::logic_error(std::string(spec.name) + " is not convex");
  // The lobe points 0.35 rad off the polygon's pole (not through its centre, not far away).
  const Vector3<double> base_axis{std::sin(0.35), 0.0, std::cos(0.35)};
  std::mt19937 rng(kSeed);
  for (int copy = 0; copy < kCopies; ++copy) {
    const std::array<double, 9> r = random_rotation(rng);
    std::vector<Vector3<Real>> vertices;
    for (const Vector3<double>& v : base) vertices.push_back(Vector3<Real>(rotate(r, v)));
    inputs.polygons.push_back(shclip::make_spherical_polygon<Real>(vertices));
    inputs.lobe_axes.push_back(Vector3<Real>(shclip::normalize(rotate(r, base_axis))));
  }
  // Coefficients in [-1, 1) / (l + 1): a band-limited signal with a typical decay.
  std::mt19937 coefficient_rng(kSeed + 1);
  for (int band = 0; band < shclip::kMaxOrder; ++band)
    for (int m = -band; m <= band; ++m)
      inputs.coefficients.push_back(static_cast<Real>((2 * uniform01(coefficient_rng) - 1) / (band + 1)));
  inputs.solid_angle = static_cast<double>(shclip::polygon_solid_angle(inputs.polygons[0]));
  inputs.radius = static_cast<double>(shclip::polygon_radius_about_first_vertex(inputs.polygons[0]));
  return inputs;
}

template <typename Real>
const Inputs<Real>& inputs_for(int shape) {
  static const std::vector<Inputs<Real>> all = [] {
    std::vector<Inputs<Real>> v;
    for (const ShapeSpec& spec : shape_specs()) v.push_back(make_inputs<Real>(spec));
    return v;
  }();
  return all[static_cast<size_t>(shape)];
}

// ---------------------------------------------------------------------------------------------
// The benchmarks time the boundary formulas. Should a change of the small-polygon threshold put a
// polygon under the rule (Legendre method only) at some order, that run still measures what the
// library does, but is labelled "small-polygon rule" (the summary script marks it with '*').

struct Config {
  IntegrationMethod method;
  int shape;
};

// The public functions replace ZHF by Legendre above max_stable_order (the ZHF guard,
// polygon_integrator.h). The cached case times the ZHF route itself (integrate_unguarded); the
// uncached, projection and lobe cases time the public functions, and a run where the guard
// substituted Legendre is labelled "ZHF guard: Legendre" (the summary script marks it with '+').
template <typename Real>
void label_inputs(benchmark::State& state, const Inputs<Real>& inputs, int order, IntegrationMethod method,
                  bool guarded = true) {
  if (guarded && shclip::stable_integration_method<Real>(method, order) != method) {
    state.SetLabel("ZHF guard: Legendre");
    return;
  }
  if (method != IntegrationMethod::legendre) return;
  for (const SphericalPolygon<Real>& polygon : inputs.polygons)
    if (shclip::small_polygon_rule_applies(polygon, order)) {
      state.SetLabel("small-polygon rule");
      return;
    }
}

void set_counters(benchmark::State& state) {
  const auto integrals = static_cast<double>(state.iterations());
  state.SetItemsProcessed(state.iterations());
  // Integrals per CPU second, inverted: CPU seconds per integral (printed as e.g. "2.1us").
  state.counters["time_per_integral"] =
      benchmark::Counter(integrals, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

template <typename Real>
void bm_cached(benchmark::State& state, Config config) {
  const int order = static_cast<int>(state.range(0));
  const Inputs<Real>& inputs = inputs_for<Real>(config.shape);
  label_inputs(state, inputs, order, config.method, /*guarded=*/false);
  const shclip::ZonalHarmonicExpansion<Real> expansion(
      order, std::span<const Real>(inputs.coefficients.data(), static_cast<size_t>(order * order)));
  unsigned copy = 0;
  for (auto _ : state) {
    Real result = expansion.integrate_unguarded(inputs.polygons[copy], config.method);
    benchmark::DoNotOptimize(result);
    copy = (copy + 1) & (kCopies - 1);
  }
  set_counters(state);
}

template <typename Real>
void bm_uncached(benchmark::State& state, Config config) {
  const int order = static_cast<int>(state.range(0));
  const Inputs<Real>& inputs = inputs_for<Real>(config.shape);
  label_inputs(state, inputs, order, config.method);
  const std::span<const Real> coefficients(inputs.coefficients.data(), static_cast<size_t>(order * order));
  unsigned copy = 0;
  for (auto _ : state) {
    Real result = shclip::integrate_spherical_harmonics_over_polygon(inputs.polygons[copy], order,
                                                                     coefficients, config.method);
    benchmark::DoNotOptimize(result);
    copy = (copy + 1) & (kCopies - 1);
  }
  set_counters(state);
}

template <typename Real>
void bm_projection(benchmark::State& state, Config config) {
  const int order = static_cast<int>(state.range(0));
  const Inputs<Real>& inputs = inputs_for<Real>(config.shape);
  label_inputs(state, inputs, order, config.method);
  std::vector<Real> basis_integrals(static_cast<size_t>(order * order));
  unsigned copy = 0;
  for (auto _ : state) {
    shclip::project_polygon_onto_spherical_harmonics(inputs.polygons[copy], order, basis_integrals.data(),
                                                     config.method);
    benchmark::DoNotOptimize(basis_integrals.data());
    benchmark::ClobberMemory();
    copy = (copy + 1) & (kCopies - 1);
  }
  set_counters(state);
}

#if SHCLIP_BENCH_HAVE_ZONAL_LOBES
// True once polygon_integrator.h declares
//     Real integrate_zonal_lobe_over_polygon(const SphericalPolygon<Real>&, const LobeShape<Real>&,
//                                            const Vector3<Real>& axis, int order, IntegrationMethod);
// The unqualified call is found by argument-dependent lookup (the arguments live in shclip), so
// this is false, not an error, while the function does not exist, and the lobe benchmarks are
// then not registered (the run's context says so).
template <typename Real>
concept HasZonalLobeIntegrator =
    requires(const SphericalPolygon<Real>& polygon, const shclip::LobeShape<Real>& shape,
             const Vector3<Real>& axis, int order, IntegrationMethod method) {
      integrate_zonal_lobe_over_polygon(polygon, shape, axis, order, method);
    };

template <typename Real>
void bm_lobe_hg(benchmark::State& state, Config config) {
  if constexpr (HasZonalLobeIntegrator<Real>) {
    const int order = static_cast<int>(state.range(0));
    const Inputs<Real>& inputs = inputs_for<Real>(config.shape);
    label_inputs(state, inputs, order, config.method);
    const shclip::LobeShape<Real> shape{shclip::LobeKind::henyey_greenstein, Real(1), Real(0.6)};
    unsigned copy = 0;
    for (auto _ : state) {
      auto result = integrate_zonal_lobe_over_polygon(inputs.polygons[copy], shape, inputs.lobe_axes[copy],
                                                      order, config.method);
      benchmark::DoNotOptimize(result);
      copy = (copy + 1) & (kCopies - 1);
    }
    set_counters(state);
  } else {
    state.SkipWithError("integrate_zonal_lobe_over_polygon is not declared");
  }
}
constexpr bool kHaveLobeBenchmarks = HasZonalLobeIntegrator<float> && HasZonalLobeIntegrator<double>;
#else
constexpr bool kHaveLobeBenchmarks = false;
#endif

// ---------------------------------------------------------------------------------------------
// Registration and the --orders flag.

std::vector<int> default_orders() {
  // Even orders 2..40, plus 11 and 21 (with 6 and 16, the paper's comparison points).
  std::vector<int> orders;
  for (int order = 2; order <= shclip::kMaxOrder; order += 2) {
    orders.push_back(order);
    if (order == 10 || order == 20) orders.push_back(order + 1);
  }
  return orders;
}

std::vector<int> parse_orders(std::string_view text) {
  if (text == "default") return default_orders();
  if (text == "quick") return {2, 6, 10, 11, 16, 21, 30, 40};
  if (text == "all") text = "1-40";
  std::set<int> orders;
  auto parse_int = [](std::string_view s) {
    if (s.empty() || s.size() > 3 || s.find_first_not_of("0123456789") != std::string_view::npos)
      throw std::invalid_argument("bad order '" + std::string(s) + "'");
    const int value = std::atoi(std::string(s).c_str());
    if (value < 1 || value > shclip::kMaxOrder)
      throw std::invalid_argument("order " + std::string(s) + " is outside 1..40");
    return value;
  };
  while (!text.empty()) {
    const size_t comma = text.find(',');
    const std::string_view item = text.substr(0, comma);
    const size_t dash = item.find('-');
    const int first = parse_int(item.substr(0, dash));
    const int last = dash == std::string_view::npos ? first : parse_int(item.substr(dash + 1));
    if (last < first) throw std::invalid_argument("empty range '" + std::string(item) + "'");
    for (int order = first; order <= last; ++order) orders.insert(order);
    text = comma == std::string_view::npos ? std::string_view() : text.substr(comma + 1);
  }
  if (orders.empty()) throw std::invalid_argument("no orders");
  return {orders.begin(), orders.end()};
}

template <typename Real>
void register_precision(const char* precision, const std::vector<int>& orders) {
  using Function = void (*)(benchmark::State&, Config);
  struct Case {
    const char* name;
    Function function;
  };
  std::vector<Case> cases = {
      {"cached", &bm_cached<Real>}, {"uncached", &bm_uncached<Real>}, {"projection", &bm_projection<Real>}};
#if SHCLIP_BENCH_HAVE_ZONAL_LOBES
  if constexpr (kHaveLobeBenchmarks) cases.push_back({"lobe_hg", &bm_lobe_hg<Real>});
#endif
  for (const IntegrationMethod method : {IntegrationMethod::legendre, IntegrationMethod::zonal_harmonic_factorization})
    for (const Case& c : cases)
      for (int shape = 0; shape < static_cast<int>(shape_specs().size()); ++shape) {
        const std::string name = std::string("BM_Integrate/") + shclip::integration_method_name(method) + "/" +
                                 precision + "/" + c.name + "/" + shape_specs()[static_cast<size_t>(shape)].name;
        const Config config{method, shape};
        benchmark::internal::Benchmark* b = benchmark::RegisterBenchmark(
            name.c_str(), [function = c.function, config](benchmark::State& state) { function(state, config); });
        b->Unit(benchmark::kMicrosecond);
        for (int order : orders) b->Arg(order);
      }
}

void print_help() {
  benchmark::PrintDefaultHelp();
  std::fprintf(stdout,
               "shclip-bench-cpu flags:\n"
               "  [--orders=default|quick|all|LIST]  orders to run; LIST e.g. 1,6,10-12\n"
               "      default: 2,4,...,40 plus 11 and 21; quick: 2,6,10,11,16,21,30,40; all: 1..40\n"
               "  --benchmark_min_time defaults to %g here (a plain number of seconds)\n",
               kDefaultMinTime);
}

}  // namespace

int main(int argc, char** argv) {
  std::string orders_text = "default";
  bool has_min_time = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (i > 0 && arg.starts_with("--orders=")) {
      orders_text = arg.substr(std::strlen("--orders="));
      continue;
    }
    if (arg.starts_with("--benchmark_min_time")) has_min_time = true;
    args.push_back(argv[i]);
  }
  std::string min_time_arg = "--benchmark_min_time=" + std::to_string(kDefaultMinTime);
  if (!has_min_time) args.insert(args.begin() + 1, min_time_arg.data());
  int args_count = static_cast<int>(args.size());
  args.push_back(nullptr);

  std::vector<int> orders;
  try {
    orders = parse_orders(orders_text);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shclip-bench-cpu: --orders=%s: %s\n", orders_text.c_str(), e.what());
    return 2;
  }

  benchmark::Initialize(&args_count, args.data(), &print_help);
  if (benchmark::ReportUnrecognizedArguments(args_count, args.data())) return 1;

  std::string orders_list;
  for (int order : orders) {
    if (!orders_list.empty()) orders_list += ',';
    orders_list += std::to_string(order);
  }
  benchmark::AddCustomContext("shclip_orders", orders_list);
  benchmark::AddCustomContext("shclip_rotated_copies", std::to_string(kCopies));
  for (size_t shape = 0; shape < shape_specs().size(); ++shape) {
    const Inputs<double>& inputs = inputs_for<double>(static_cast<int>(shape));
    char text[128];
    std::snprintf(text, sizeof text, "%zu vertices, %.4f sr, radius about the first vertex %.3f",
                  shape_specs()[shape].azimuths_deg.size(), inputs.solid_angle, inputs.radius);
    benchmark::AddCustomContext(std::string("shclip_shape_") + shape_specs()[shape].name, text);
  }
  benchmark::AddCustomContext(
      "shclip_lobe_benchmarks",
      kHaveLobeBenchmarks ? "hg g=0.6 via integrate_zonal_lobe_over_polygon"
                          : "not registered: shclip::integrate_zonal_lobe_over_polygon is not declared");

  register_precision<float>("float", orders);
  register_precision<double>("double", orders);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
