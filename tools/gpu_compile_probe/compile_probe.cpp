// shclip-gpu-compile-probe: how long the OpenGL driver takes to compile a compute shader and run its
// first dispatch (where llvmpipe JIT-compiles it), in wall and process CPU seconds. Used to find
// which GLSL patterns CPU drivers compile slowly (glsl/README.md).
//
//   shclip-gpu-compile-probe SHADER.comp [DEFINE ...]
//
// SHADER.comp is self-contained OpenGL GLSL (includes resolved); each DEFINE ("NAME VALUE") is
// inserted after #version. Bindings 0..2 get 4 KiB storage buffers whose first int is 0 (no work).
// Set MESA_SHADER_CACHE_DISABLE=true to measure a cold compile.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>

#include "gl_context.h"
#include "gpu_compute.h"

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::fprintf(argc < 2 ? stderr : stdout, "usage: shclip-gpu-compile-probe SHADER.comp [\"NAME VALUE\" ...]\n");
    return argc < 2 ? 2 : 0;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::fprintf(stderr, "shclip-gpu-compile-probe: cannot read %s\n", argv[1]);
    return 2;
  }
  std::stringstream source;
  source << in.rdbuf();
  std::string defines;
  for (int i = 2; i < argc; ++i) defines += std::string("#define ") + argv[i] + "\n";
  std::string error;
  const auto context = shclip::gpu::GlContext::create(error);
  if (!context) {
    std::fprintf(stderr, "shclip-gpu-compile-probe: no OpenGL context: %s\n", error.c_str());
    return 2;
  }
  const auto wall_start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  const GLuint program = context->build_program(
      {{GL_COMPUTE_SHADER, shclip::gpu::insert_after_version(source.str(), defines)}}, error);
  if (!program) {
    std::fprintf(stderr, "shclip-gpu-compile-probe: %s\n", error.c_str());
    return 1;
  }
  const double link_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const auto& gl = context->gl();
  GLuint buffers[3];
  gl.GenBuffers(3, buffers);
  const int header[4] = {0, 0, 0, 0};
  for (GLuint b = 0; b < 3; ++b) {
    gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, buffers[b]);
    gl.BufferData(GL_SHADER_STORAGE_BUFFER, 4096, nullptr, GL_STATIC_DRAW);
    gl.BufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof header, header);
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, b, buffers[b]);
  }
  gl.UseProgram(program);
  gl.DispatchCompute(1, 1, 1);
  gl.MemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  gl.Finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const double cpu = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  std::printf("%s", defines.c_str());
  std::printf("link %.2f s; link + first dispatch %.2f s wall, %.2f s CPU (%s)\n", link_seconds, wall, cpu,
              context->description().c_str());
  return 0;
}
