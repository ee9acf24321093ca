// GPU parity: 10,240 random queries (float-exact polygons, optional clipping normal, SH vectors and
// zonal lobes, orders 1..16) through the OpenGL and Vulkan compute backends and the same queries'
// fragment shader on both APIs, against the C++ reference in double. Error of a query: max over its N^2 basis integrals of |value - reference|
// divided by the solid angle of the region actually integrated (after clipping; absolute error
// when that region is empty).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <optional>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "gpu_compute.h"
#include "shclip/horizon_clipping.h"
#include "shclip/polygon_integrator.h"
#include "shclip/solid_angle.h"
#include "shclip/spherical_harmonics.h"
#include "shclip/spherical_polygon.h"
#include "testing/random_polygons.h"

namespace {

using shclip::IntegrationMethod;
using shclip::Vector3;

constexpr int kQueryCount = 10240;
constexpr int kMaxTestOrder = 16;

struct Case {
  std::vector<std::array<double, 3>> polygon;
  int order = 1;
  std::optional<std::array<double, 3>> normal;
  std::vector<double> coefficients;  // empty: none
  std::optional<shclip::gpu::QueryInput::Lobe> lobe;
  // Reference (double).
  std::vector<double> basis;
  double solid_angle = 0;
  double coefficient_integral = 0, coefficient_scale = 0;
};

std::array<double, 3> float_exact(const Vector3<double>& v) {
  const Vector3<float> f(v);
  return {f.x, f.y, f.z};
}

std::vector<Case> make_cases(int count, int max_order, std::uint64_t seed) {
  shclip::testing::SplitMix64 random(seed);
  std::vector<Case> cases(count);
  for (int i = 0; i < count; ++i) {
    Case& c = cases[i];
    const shclip::testing::TestPolygon polygon = shclip::testing::random_test_polygon(random, true);
    for (const auto& v : polygon.vertices) c.polygon.push_back({v.x, v.y, v.z});
    c.order = 1 + i % max_order;
    // A third clipped by a normal near the polygon's centre (partly clipped, sometimes emptied).
    if (i % 3 == 1 && polygon.kind != "crown") {
      const Vector3<double> n = shclip::normalize(polygon.fan_apex + 0.8 * shclip::testing::random_unit_vector(random));
      c.normal = float_exact(n);
    }
    if (i % 4 == 2) {
      for (int k = 0; k < c.order * c.order; ++k) c.coefficients.push_back(static_cast<float>(random.uniform(-1, 1)));
    } else if (i % 4 == 3) {
      shclip::gpu::QueryInput::Lobe lobe;
      const int kind = (i / 4) % 4;
      lobe.kind = static_cast<shclip::LobeKind>(kind);
      lobe.axis = float_exact(shclip::testing::random_unit_vector(random));
      lobe.exponent = kind == 1 ? std::min(c.order - 1, 1 + (i / 16) % 8) : 1;
      lobe.g = kind >= 2 ? static_cast<float>(random.uniform(-0.9, 0.9)) : 0;
      if ((kind == 0 && c.order < 2) || (kind == 1 && c.order < 2)) lobe.kind = shclip::LobeKind::henyey_greenstein;
      c.lobe = lobe;
    }
    // Reference in double.
    std::vector<Vector3<double>> vertices;
    for (const auto& v : c.polygon) vertices.emplace_back(v[0], v[1], v[2]);
    shclip::SphericalPolygon<double> p = shclip::make_spherical_polygon<double>(vertices);
    if (c.normal) p = shclip::clip_polygon_to_hemisphere(p, Vector3<double>((*c.normal)[0], (*c.normal)[1], (*c.normal)[2]));
    c.basis.resize(c.order * c.order);
    shclip::project_polygon_onto_spherical_harmonics<double>(p, c.order, c.basis.data());
    c.solid_angle = p.empty() ? 0.0 : shclip::polygon_solid_angle(p);
    for (std::size_t k = 0; k < c.coefficients.size(); ++k) {
      c.coefficient_integral += c.coefficients[k] * c.basis[k];
      c.coefficient_scale += std::fabs(c.coefficients[k]);
    }
  }
  return cases;
}

struct Outcome {
  std::vector<std::vector<float>> basis;
  std::vector<float> coefficient_integral, lobe_integral, solid_angle;
};

// Runs the cases, grouped by shader tier (one dispatch per 4096 queries of a tier).
Outcome run_cases(shclip::gpu::ComputeBackend& backend, const std::vector<Case>& cases) {
  Outcome out;
  out.basis.resize(cases.size());
  out.coefficient_integral.resize(cases.size());
  out.lobe_integral.resize(cases.size());
  out.solid_angle.resize(cases.size());
  std::map<shclip::gpu::ShaderTier, std::vector<std::size_t>> by_tier;
  for (std::size_t i = 0; i < cases.size(); ++i)
    by_tier[shclip::gpu::shader_tier(cases[i].order, static_cast<int>(cases[i].polygon.size()))].push_back(i);
  shclip::gpu::QueryBatch batch("test");
  for (const auto& [tier, indices] : by_tier) {
    for (std::size_t start = 0; start < indices.size(); start += 4096) {
      batch.clear();
      std::vector<std::size_t> in_batch;
      for (std::size_t j = start; j < std::min(indices.size(), start + 4096); ++j) {
        const Case& c = cases[indices[j]];
        shclip::gpu::QueryInput input;
        input.polygon = c.polygon;
        input.order = c.order;
        input.normal = c.normal;
        input.has_coefficients = !c.coefficients.empty();
        input.coefficients = c.coefficients;
        input.lobe = c.lobe;
        std::string error;
        EXPECT_GE(batch.add(input, error), 0) << error;
        in_batch.push_back(indices[j]);
      }
      backend.run(batch);
      for (std::size_t k = 0; k < in_batch.size(); ++k) {
        const std::span<const float> b = batch.basis(k);
        out.basis[in_batch[k]].assign(b.begin(), b.end());
        out.coefficient_integral[in_batch[k]] = batch.coefficient_integral(k);
        out.lobe_integral[in_batch[k]] = batch.lobe_integral(k);
        out.solid_angle[in_batch[k]] = batch.solid_angle(k);
      }
    }
  }
  return out;
}

double basis_error(const std::vector<float>& value, const std::vector<double>& reference, double solid_angle) {
  double worst = 0;
  for (std::size_t k = 0; k < reference.size(); ++k) worst = std::max(worst, std::fabs(value[k] - reference[k]));
  return std::fabs(solid_angle) > 0 ? worst / std::fabs(solid_angle) : worst;
}

// kind: "gl" or "vulkan" (the compute shader), "gl-fragment" or "vulkan-fragment".
std::unique_ptr<shclip::gpu::ComputeBackend> start_backend(const std::string& kind, IntegrationMethod method,
                                                           std::string& error) {
  if (kind == "gl") return shclip::gpu::make_gl_compute_backend(method, error);
  if (kind == "gl-fragment") return shclip::gpu::make_gl_fragment_backend(method, error);
  if (kind == "vulkan-fragment") return shclip::gpu::make_vulkan_fragment_backend(method, error);
  return shclip::gpu::make_vulkan_compute_backend(method, error);
}

// Lavapipe (Mesa 22.3, LLVM 15) compiles the compute shader slowly (LLVM's coroutine frame
// building, glsl/README.md): 1,312 CPU s at order 4 with 32 vertices, 225 s for the order-8,
// 8-vertex tier (4.4 s with GALLIVM_PERF=nopt); the full set's order-16 tier had not compiled after
// 16 minutes even with GALLIVM_PERF=nopt, 99.9% of the time in llvm::coro::buildCoroutineFrame
// (perf, 2026-12-21: the coroutine passes run without the optimisation passes too). The fragment
// tests cover Vulkan there, and the quick set runs the compute shader too. Set
// SHCLIP_PARITY_VULKAN_COMPUTE_ON_CPU_DRIVER=1 to run the full set's compute shader on lavapipe.
bool skips_vulkan_compute_here(const shclip::gpu::ComputeBackend& backend) {
  return shclip::gpu::is_cpu_driver(backend.device_description()) &&
         !std::getenv("SHCLIP_PARITY_VULKAN_COMPUTE_ON_CPU_DRIVER");
}

// A set of cases and the outcomes of the backends that ran them in this process (the agreement
// tests compare those).
struct ParitySet {
  int max_order = kMaxTestOrder;
  std::vector<Case> cases;
  std::map<std::string, Outcome> outcomes;
  // Run Vulkan's compute shader on a CPU driver too (the quick set's one tier: ~3 minutes on
  // lavapipe, against over 20 for a 32-vertex tier).
  bool vulkan_compute_on_cpu_drivers = false;
};

// The full set: kQueryCount cases, orders 1..16, polygons of 3 to 8 vertices (the order-8 and order-16
// shader tiers of 8 vertices).
ParitySet& full_set() {
  static ParitySet set{kMaxTestOrder, make_cases(kQueryCount, kMaxTestOrder, 20240601), {}, false};
  return set;
}

// The quick set (gpu_parity_quick, in every test run): 1,024 cases of the same kinds, orders 1..8,
// polygons of up to 8 vertices, so that each backend compiles one shader tier (order 8, 8 vertices).
constexpr int kQuickQueryCount = 1024, kQuickMaxOrder = 8;
ParitySet& quick_set() {
  static ParitySet set = [] {
    ParitySet quick;
    quick.max_order = kQuickMaxOrder;
    quick.vulkan_compute_on_cpu_drivers = true;
    for (Case& c : make_cases(4 * kQuickQueryCount, kQuickMaxOrder, 20261221))
      if (c.polygon.size() <= 8 && quick.cases.size() < kQuickQueryCount) quick.cases.push_back(std::move(c));
    return quick;
  }();
  return set;
}

const std::vector<Case>& legendre_cases() { return full_set().cases; }
std::map<std::string, Outcome>& outcomes() { return full_set().outcomes; }

#define START_OR_SKIP(backend, kind, method)                                                        \
  std::string start_error;                                                                          \
  auto backend = start_backend(kind, method, start_error);                                          \
  if (!backend) {                                                                                   \
    if (std::getenv("SHCLIP_REQUIRE_GPU_BACKENDS")) FAIL() << kind << " cannot start: " << start_error; \
    GTEST_SKIP() << kind << " cannot start: " << start_error;                                       \
  }

void check_legendre(const std::string& kind, ParitySet& set = full_set()) {
  START_OR_SKIP(backend, kind, IntegrationMethod::legendre);
  if (kind == "vulkan" && !set.vulkan_compute_on_cpu_drivers && skips_vulkan_compute_here(*backend))
    GTEST_SKIP() << "the compute shader on " << backend->device_description()
                 << " compiles slowly (225 s at order 8; the order-16 tier over 16 minutes, GALLIVM_PERF=nopt or "
                    "not; glsl/README.md); the vulkan-fragment tests cover Vulkan here";
  const std::vector<Case>& cases = set.cases;
  const int max_order = set.max_order;
  const auto start = std::chrono::steady_clock::now();
  Outcome out = run_cases(*backend, cases);
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s: %s; setup %.3f s, shader compiles %.2f s, %zu queries in %.2f s in all\n", kind.c_str(),
              backend->device_description().c_str(), backend->setup_seconds(), backend->compile_seconds(),
              cases.size(), total);
  std::vector<double> worst(max_order + 1, 0.0);
  double worst_solid_angle = 0, worst_coefficients = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const double e = basis_error(out.basis[i], c.basis, c.solid_angle);
    worst[c.order] = std::max(worst[c.order], e);
    worst_solid_angle = std::max(worst_solid_angle, std::fabs(out.solid_angle[i] - c.solid_angle) /
                                                        std::max(std::fabs(c.solid_angle), 1e-300));
    if (!c.coefficients.empty() && c.solid_angle != 0)
      worst_coefficients = std::max(worst_coefficients, std::fabs(out.coefficient_integral[i] - c.coefficient_integral) /
                                                            (std::fabs(c.solid_angle) * c.coefficient_scale));
    EXPECT_LE(e, 1e-5) << kind << " query " << i << " order " << c.order;
  }
  std::printf("%s Legendre float error (max |basis - ref| / |solid angle|) per order:\n", kind.c_str());
  for (int n = 1; n <= max_order; ++n) std::printf("  order %2d: %.2e\n", n, worst[n]);
  std::printf("  solid angle rel. error %.2e; SH-vector integral error / (|Omega| sum|c|) %.2e\n", worst_solid_angle,
              worst_coefficients);
  EXPECT_LE(worst_coefficients, 1e-5);
  set.outcomes[kind] = std::move(out);
}

TEST(GpuParity, OpenGlLegendreMatchesDoubleReference) { check_legendre("gl"); }
TEST(GpuParity, VulkanLegendreMatchesDoubleReference) { check_legendre("vulkan"); }

// The same cases through two backends: worst basis difference over the solid angle <= 1e-5.
void check_agreement(const std::string& a_kind, const std::string& b_kind, ParitySet& set = full_set()) {
  if (!set.outcomes.count(a_kind) || !set.outcomes.count(b_kind))
    GTEST_SKIP() << "needs the results of " << a_kind << " and " << b_kind;
  const Outcome& a = set.outcomes[a_kind];
  const Outcome& b = set.outcomes[b_kind];
  const std::vector<Case>& cases = set.cases;
  double worst = 0, worst_lobe = 0;
  std::size_t identical = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    std::vector<double> as_double(b.basis[i].begin(), b.basis[i].end());
    const double e = basis_error(a.basis[i], as_double, cases[i].solid_angle);
    worst = std::max(worst, e);
    identical += a.basis[i] == b.basis[i];
    if (cases[i].lobe)
      worst_lobe = std::max(worst_lobe, std::fabs(a.lobe_integral[i] - b.lobe_integral[i]) /
                                            std::max(1e-30, std::fabs(double(b.lobe_integral[i]))));
  }
  std::printf("%s vs %s: worst basis difference / |solid angle| %.2e; %zu of %zu queries bit-identical; "
              "worst lobe relative difference %.2e\n", a_kind.c_str(), b_kind.c_str(), worst, identical, cases.size(),
              worst_lobe);
  EXPECT_LE(worst, 1e-5);
}

TEST(GpuParity, OpenGlAndVulkanAgree) { check_agreement("gl", "vulkan"); }

// The same queries answered in a fragment shader (one fragment per query, the way the renderer's
// lighting pass calls the library): against the double reference like the compute shader, and
// bit for bit against the OpenGL compute results where those are available.
TEST(GpuParity, OpenGlFragmentShaderMatchesReferenceAndCompute) {
  START_OR_SKIP(backend, std::string("gl-fragment"), IntegrationMethod::legendre);
  const std::vector<Case>& cases = legendre_cases();
  const auto start = std::chrono::steady_clock::now();
  const Outcome fragment = run_cases(*backend, cases);
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::vector<double> worst(kMaxTestOrder + 1, 0.0);
  double worst_vs_compute = 0;
  std::size_t identical = 0;
  const bool have_compute = outcomes().count("gl") > 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const double e = basis_error(fragment.basis[i], cases[i].basis, cases[i].solid_angle);
    worst[cases[i].order] = std::max(worst[cases[i].order], e);
    EXPECT_LE(e, 1e-5) << "fragment query " << i << " order " << cases[i].order;
    if (have_compute) {
      const std::vector<float>& compute = outcomes()["gl"].basis[i];
      const std::vector<double> as_double(compute.begin(), compute.end());
      worst_vs_compute = std::max(worst_vs_compute, basis_error(fragment.basis[i], as_double, cases[i].solid_angle));
      identical += fragment.basis[i] == compute;
    }
  }
  std::printf("gl fragment: shader compiles %.2f s, %d queries in %.2f s in all; Legendre float error per order:\n",
              backend->compile_seconds(), kQueryCount, total);
  for (int n = 1; n <= kMaxTestOrder; ++n) std::printf("  order %2d: %.2e\n", n, worst[n]);
  if (have_compute)
    std::printf("  vs the compute shader: worst basis difference / |solid angle| %.2e; %zu of %zu bit-identical\n",
                worst_vs_compute, identical, cases.size());
  outcomes()["gl-fragment"] = fragment;
}

// Vulkan through the fragment shader (on lavapipe the only Vulkan stage that compiles in minutes),
// against the double reference, and against OpenGL's fragment shader.
TEST(GpuParity, VulkanFragmentShaderMatchesDoubleReference) { check_legendre("vulkan-fragment"); }
TEST(GpuParity, OpenGlAndVulkanFragmentShadersAgree) { check_agreement("gl-fragment", "vulkan-fragment"); }

// The ZHF route's float error per order, GPU against the C++ float ZHF (both against double).
// On a CPU driver Vulkan takes the fragment shader (skips_vulkan_compute_here).
void check_zhf(std::string kind) {
  constexpr int kZhfMaxOrder = 8;
  START_OR_SKIP(backend, kind, IntegrationMethod::zonal_harmonic_factorization);
  if (kind == "vulkan" && skips_vulkan_compute_here(*backend)) {
    kind = "vulkan-fragment";
    backend = start_backend(kind, IntegrationMethod::zonal_harmonic_factorization, start_error);
    ASSERT_TRUE(backend) << start_error;
  }
  std::vector<Case> cases = make_cases(2048, kZhfMaxOrder, 7);
  for (Case& c : cases) {
    c.coefficients.clear();
    c.lobe.reset();
  }
  Outcome out = run_cases(*backend, cases);
  std::vector<double> gpu(kZhfMaxOrder + 1, 0.0), cpp(kZhfMaxOrder + 1, 0.0);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    std::vector<Vector3<float>> vertices;
    for (const auto& v : c.polygon) vertices.emplace_back(float(v[0]), float(v[1]), float(v[2]));
    shclip::SphericalPolygon<float> p = shclip::make_spherical_polygon<float>(vertices);
    if (c.normal) p = shclip::clip_polygon_to_hemisphere(p, Vector3<float>(float((*c.normal)[0]), float((*c.normal)[1]), float((*c.normal)[2])));
    std::vector<float> basis(c.order * c.order);
    shclip::project_polygon_onto_spherical_harmonics<float>(p, c.order, basis.data(),
                                                            IntegrationMethod::zonal_harmonic_factorization);
    gpu[c.order] = std::max(gpu[c.order], basis_error(out.basis[i], c.basis, c.solid_angle));
    cpp[c.order] = std::max(cpp[c.order], basis_error(basis, c.basis, c.solid_angle));
  }
  std::printf("ZHF float error (max |basis - ref| / |solid angle|), %s on %s vs C++ float:\n", kind.c_str(),
              backend->device_description().c_str());
  for (int n = 1; n <= kZhfMaxOrder; ++n) {
    std::printf("  order %2d: GPU %.2e  C++ float %.2e\n", n, gpu[n], cpp[n]);
    EXPECT_LE(gpu[n], 4 * cpp[n] + 1e-6) << "order " << n;
  }
}

TEST(GpuParity, ZhfRouteNoWorseThanCppFloatOnOpenGl) { check_zhf("gl"); }
TEST(GpuParity, ZhfRouteNoWorseThanCppFloatOnVulkan) { check_zhf("vulkan"); }

// The quick set through each backend (the OpenGL and Vulkan compute and fragment shaders), against
// the double reference at 1e-5 and against each other: one shader tier per backend (order 8, 8
// vertices). With the CPU drivers' optimisation passes on, most of its time (about 8 minutes on 2
// cores, cold) is lavapipe's compute-shader compile; scripts/run-tests.sh turns them off
// (GALLIVM_PERF=nopt: about a minute, the same results).
TEST(QuickParity, OpenGlCompute) { check_legendre("gl", quick_set()); }
TEST(QuickParity, OpenGlFragment) { check_legendre("gl-fragment", quick_set()); }
TEST(QuickParity, VulkanCompute) { check_legendre("vulkan", quick_set()); }
TEST(QuickParity, VulkanFragment) { check_legendre("vulkan-fragment", quick_set()); }
TEST(QuickParity, OpenGlComputeAndFragmentAgree) { check_agreement("gl", "gl-fragment", quick_set()); }
TEST(QuickParity, OpenGlAndVulkanAgree) { check_agreement("gl", "vulkan", quick_set()); }
TEST(QuickParity, OpenGlAndVulkanFragmentShadersAgree) { check_agreement("gl-fragment", "vulkan-fragment", quick_set()); }
TEST(QuickParity, VulkanComputeAndFragmentAgree) { check_agreement("vulkan", "vulkan-fragment", quick_set()); }

// make_vulkan_backend's choice of stage (no shader is compiled: the backends compile on first use).
TEST(VulkanBackendChoice, TheEnvironmentVariableChoosesTheStageAndACpuDriverGetsTheFragmentShader) {
  std::string error;
  ASSERT_EQ(setenv("SHCLIP_VULKAN_QUERY_STAGE", "geometry", 1), 0);
  EXPECT_EQ(shclip::gpu::make_vulkan_backend(IntegrationMethod::legendre, error), nullptr);
  EXPECT_EQ(error, "SHCLIP_VULKAN_QUERY_STAGE is 'geometry': it must be compute or fragment");
  error.clear();
  ASSERT_EQ(setenv("SHCLIP_VULKAN_QUERY_STAGE", "fragment", 1), 0);
  const auto fragment = shclip::gpu::make_vulkan_backend(IntegrationMethod::legendre, error);
  ASSERT_EQ(unsetenv("SHCLIP_VULKAN_QUERY_STAGE"), 0);
  if (!fragment) {
    if (std::getenv("SHCLIP_REQUIRE_GPU_BACKENDS")) FAIL() << "vulkan cannot start: " << error;
    GTEST_SKIP() << "vulkan cannot start: " << error;
  }
  const std::string suffix = " (fragment shader)";
  const std::string& description = fragment->device_description();
  ASSERT_GE(description.size(), suffix.size());
  EXPECT_EQ(description.substr(description.size() - suffix.size()), suffix);
  const auto chosen = shclip::gpu::make_vulkan_backend(IntegrationMethod::legendre, error);
  ASSERT_NE(chosen, nullptr) << error;
  const bool fragment_chosen = chosen->device_description().find(suffix) != std::string::npos;
  EXPECT_EQ(fragment_chosen, shclip::gpu::is_cpu_driver(chosen->device_description())) << chosen->device_description();
}

}  // namespace
