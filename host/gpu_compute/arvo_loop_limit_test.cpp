// Arvo's closed form (glsl/shclip/arvo_phong.glsl) on this machine's OpenGL driver, against the
// C++ float and double Arvo (cpu_reference/arvo_phong.h), with Phong exponents up to the
// renderer's cap of 10^4 (roughness 0.1 maps to 2 / alpha^2 - 2 = 19998, capped).
//
// Arvo's edge recurrences take one step per power of w . u: n + 1 steps per edge for the forward
// recurrence, up to ~9 n for the tail series (cpu_reference/include/shclip/arvo_phong.h, "Cost").
// Mesa's CPU drivers end every loop of a SIMD group once all its loops together have run 65535
// iterations (glsl/README.md, "CPU drivers stop loops after 65535 iterations"), so at n = 10^4 one
// step per loop iteration ran out: a lobe just outside a light (the tail series near its switch,
// ~9 n steps on the nearest edge) alone exceeds the limit, and a group with both routes pays their
// sum. Measured on llvmpipe before the shader took several recurrence steps per loop iteration:
// the six queries of the first group (below) whose value is not 0 or below float's range came
// out wrong, by 0.25 to 6.8 relative (n = 10 to 1000 too), while the same lighter queries in the second group matched the C++ float path. The
// shader now runs SHCLIP_ARVO_STEPS_PER_LOOP_ITERATION (16) steps per loop iteration, and the
// same queries match (largest error 1.5e-4, the C++ float path's own).
//
// The compute shader host/gpu_compute/arvo_queries.comp is 8 invocations wide (llvmpipe's SIMD
// width at 256 bits): queries 8k..8k+7 share a SIMD group.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "gl_context.h"
#include "gpu_compute.h"
#include "shclip/arvo_phong.h"
#include "shclip/spherical_polygon.h"

namespace shclip::gpu {
extern const char kArvoQueriesGlslSource[];
}

namespace {

using shclip::Vector3;

// std430 layout of ArvoQuery in arvo_queries.comp.
struct alignas(16) ArvoQuery {
  float vertices[4][4];
  float normal[4];
  float reflected[4];
  std::int32_t exponent;
  std::int32_t pad[3];
};
static_assert(sizeof(ArvoQuery) == 112, "std430 ArvoQuery is 112 bytes");

struct Case {
  double polar;  // the lobe axis at this angle from the normal z, toward +x
  int exponent;
};

// The light: a 0.6 x 0.6 quad at height 1 above the shading point (its edges 0.29 rad from z),
// counter-clockwise seen from the point, rounded to float.
constexpr float kLight[4][3] = {{-0.3f, -0.3f, 1.0f}, {-0.3f, 0.3f, 1.0f}, {0.3f, 0.3f, 1.0f}, {0.3f, -0.3f, 1.0f}};

// Group 0 holds the expensive lanes, n = 10^4 on both routes: the lobe inside the light and just
// outside it (0.31 rad, t_max^n ~ 0.2: the forward recurrence), and farther out (0.35, 0.5, 0.8
// rad: the tail series); group 1 the same lighter queries without them.
const std::vector<Case> kCases = {
    {0.31, 10000}, {0.0, 10000}, {0.5, 10000}, {0.0, 100}, {0.2, 1000}, {0.8, 10000}, {0.1, 10}, {0.35, 10000},
    {0.5, 10000},  {0.0, 100},   {0.2, 1000},  {0.1, 10},  {0.8, 10000}, {0.0, 5},   {0.3, 2},  {0.6, 1000},
};

Vector3<float> axis_at(double polar) {
  return Vector3<float>(static_cast<float>(std::sin(polar)), 0.0f, static_cast<float>(std::cos(polar)));
}

TEST(ArvoLoopLimit, HighExponentsInOneSimdGroupMatchTheCppArvo) {
  std::string error;
  auto context = shclip::gpu::GlContext::create(error);
  if (!context) {
    if (std::getenv("SHCLIP_REQUIRE_GPU_BACKENDS")) FAIL() << "no OpenGL context: " << error;
    GTEST_SKIP() << "no OpenGL context: " << error;
  }
  const shclip::gpu::GlFunctions& gl = context->gl();
  const GLuint program =
      context->build_program({{GL_COMPUTE_SHADER, std::string(shclip::gpu::kArvoQueriesGlslSource)}}, error);
  ASSERT_NE(program, 0u) << error;

  std::vector<ArvoQuery> queries(kCases.size());
  for (std::size_t i = 0; i < kCases.size(); ++i) {
    ArvoQuery& query = queries[i];
    for (int v = 0; v < 4; ++v)
      for (int c = 0; c < 3; ++c) query.vertices[v][c] = kLight[v][c];
    const Vector3<float> axis = axis_at(kCases[i].polar);
    const float normal[4] = {0, 0, 1, 0}, reflected[4] = {axis.x, axis.y, axis.z, 0};
    std::copy(normal, normal + 4, query.normal);
    std::copy(reflected, reflected + 4, query.reflected);
    query.exponent = kCases[i].exponent;
  }
  GLuint buffers[2];
  gl.GenBuffers(2, buffers);
  gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, buffers[0]);
  gl.BufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(queries.size() * sizeof(ArvoQuery)), queries.data(),
                GL_STATIC_DRAW);
  std::vector<float> results(4 * queries.size());
  gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, buffers[1]);
  gl.BufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(results.size() * sizeof(float)), nullptr,
                GL_STREAM_READ);
  gl.UseProgram(program);
  for (GLuint i = 0; i < 2; ++i) gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, i, buffers[i]);
  gl.DispatchCompute(static_cast<GLuint>(queries.size() / 8), 1, 1);
  gl.MemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, buffers[1]);
  gl.GetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, static_cast<GLsizeiptr>(results.size() * sizeof(float)),
                      results.data());
  context->check_error("the Arvo query dispatch");
  gl.DeleteBuffers(2, buffers);
  gl.DeleteProgram(program);

  std::vector<Vector3<float>> vertices;
  std::vector<Vector3<double>> vertices_double;
  for (const auto& v : kLight) {
    vertices.emplace_back(v[0], v[1], v[2]);
    vertices_double.emplace_back(v[0], v[1], v[2]);
  }
  const auto light = shclip::make_spherical_polygon<float>(vertices);
  const auto light_double = shclip::make_spherical_polygon<double>(vertices_double);
  std::printf("%s\n", context->description().c_str());
  double worst = 0;
  for (std::size_t i = 0; i < kCases.size(); ++i) {
    const Vector3<float> axis = axis_at(kCases[i].polar);
    const auto float_result = shclip::integrate_phong_over_polygon_light<float>(
        light, Vector3<float>(0, 0, 1), axis, kCases[i].exponent, shclip::LightSidedness::one_sided);
    const auto exact = shclip::integrate_phong_over_polygon_light<double>(
        light_double, Vector3<double>(0, 0, 1), Vector3<double>(axis), kCases[i].exponent,
        shclip::LightSidedness::one_sided);
    const double gpu = results[4 * i], reference = exact.brdf_times_cosine;
    // Relative, or absolute below 1e-30 (float underflows there).
    const double scale = std::max(std::fabs(reference), 1e-30);
    const double gpu_error = std::fabs(gpu - reference) / scale;
    const double float_error = std::fabs(float_result.brdf_times_cosine - reference) / scale;
    worst = std::max(worst, gpu_error);
    std::printf("query %2zu (group %zu): n %5d, axis %.2f rad, route %d (C++ %d): brdf x cosine %.7g, double %.7g, "
                "relative error %.2e (C++ float %.2e)\n",
                i, i / 8, kCases[i].exponent, kCases[i].polar, int(results[4 * i + 2]),
                static_cast<int>(float_result.method_used), gpu, reference, gpu_error, float_error);
    EXPECT_EQ(int(results[4 * i + 2]), static_cast<int>(float_result.method_used)) << "query " << i;
    // The C++ float path's error grows like n eps (1.0e-3 at n = 10^4, arvo_phong.h); the shader,
    // with its own pow/log, within twice that or 1e-5.
    EXPECT_LE(gpu_error, std::max(2 * float_error, 1e-5)) << "query " << i;
  }
  std::printf("largest relative error %.2e\n", worst);
}

}  // namespace
