#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string_view>

#include "gl_context.h"
#include "gpu_compute.h"

namespace shclip::gpu {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool has_extension(const char* list, std::string_view name) {
  if (!list) return false;
  std::string_view rest(list);
  while (!rest.empty()) {
    const std::size_t space = rest.find(' ');
    if (rest.substr(0, space) == name) return true;
    if (space == std::string_view::npos) break;
    rest.remove_prefix(space + 1);
  }
  return false;
}

std::string egl_error_name(EGLint code) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "EGL error 0x%04X", static_cast<unsigned>(code));
  return buffer;
}

// A display with no window system: Mesa's surfaceless platform, else an EGL device (NVIDIA and
// other vendors' EGL implement EGL_EXT_platform_device).
EGLDisplay open_headless_display(std::string& error) {
  const char* client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!client_extensions) {
    error = "EGL has no client extensions (no EGL 1.5 / EGL_EXT_client_extensions)";
    return EGL_NO_DISPLAY;
  }
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!get_platform_display) {
    error = "EGL lacks eglGetPlatformDisplayEXT";
    return EGL_NO_DISPLAY;
  }
  std::string tried;
  if (has_extension(client_extensions, "EGL_MESA_platform_surfaceless")) {
    EGLDisplay display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr)) return display;
    tried += "surfaceless platform: " + egl_error_name(eglGetError()) + "; ";
  }
  if (has_extension(client_extensions, "EGL_EXT_platform_device")) {
    auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    if (query_devices && query_devices(16, devices, &count)) {
      for (EGLint i = 0; i < count; ++i) {
        EGLDisplay display = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        if (display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr)) return display;
      }
    }
    tried += "device platform: no device initialised; ";
  }
  error = "no headless EGL display (" + (tried.empty() ? std::string("neither EGL_MESA_platform_surfaceless "
                                                                    "nor EGL_EXT_platform_device") : tried) + ")";
  return EGL_NO_DISPLAY;
}

}  // namespace

std::unique_ptr<GlContext> GlContext::create(std::string& error) {
  EGLDisplay display = open_headless_display(error);
  if (display == EGL_NO_DISPLAY) return nullptr;
  std::unique_ptr<GlContext> context(new GlContext());
  context->display_ = display;
  if (!eglBindAPI(EGL_OPENGL_API)) {
    error = "EGL cannot bind the OpenGL API (" + egl_error_name(eglGetError()) + ")";
    return nullptr;
  }
  const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint config_count = 0;
  if (!eglChooseConfig(display, config_attributes, &config, 1, &config_count) || config_count < 1) {
    const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
    if (!has_extension(extensions, "EGL_KHR_no_config_context")) {
      error = "EGL offers no OpenGL config";
      return nullptr;
    }
    config = EGL_NO_CONFIG_KHR;
  }
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                       EGL_NONE};
  EGLContext egl_context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attributes);
  if (egl_context == EGL_NO_CONTEXT) {
    error = "EGL cannot create an OpenGL 4.5 core context (" + egl_error_name(eglGetError()) + ")";
    return nullptr;
  }
  context->context_ = egl_context;
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_context)) {
    error = "EGL cannot make the context current without a surface (" + egl_error_name(eglGetError()) + ")";
    return nullptr;
  }
  GlFunctions& gl = context->gl_;
#define SHCLIP_GL_LOAD(type, name)                                                    \
  gl.name = reinterpret_cast<type>(eglGetProcAddress("gl" #name));                    \
  if (!gl.name) {                                                                     \
    error = "the OpenGL driver lacks gl" #name;                                       \
    return nullptr;                                                                   \
  }
  SHCLIP_GL_FUNCTIONS(SHCLIP_GL_LOAD)
#undef SHCLIP_GL_LOAD
  const char* version = reinterpret_cast<const char*>(gl.GetString(GL_VERSION));
  const char* renderer = reinterpret_cast<const char*>(gl.GetString(GL_RENDERER));
  GLint major = 0, minor = 0;
  gl.GetIntegerv(GL_MAJOR_VERSION, &major);
  gl.GetIntegerv(GL_MINOR_VERSION, &minor);
  if (!version || major * 10 + minor < 45) {
    error = std::string("OpenGL 4.5 is needed, the driver gives ") + (version ? version : "no GL_VERSION");
    return nullptr;
  }
  context->description_ = std::string("OpenGL ") + version + " on " + (renderer ? renderer : "?");
  return context;
}

GlContext::~GlContext() {
  if (display_) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_) eglDestroyContext(display_, context_);
    // The display is left initialised: other contexts of the process may share it.
  }
}

void GlContext::make_current() const { eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_); }

GLuint GlContext::build_program(const std::vector<GlShaderStage>& stages, std::string& error) const {
  const GlFunctions& gl = gl_;
  GLuint program = gl.CreateProgram();
  std::vector<GLuint> shaders;
  bool ok = true;
  for (const GlShaderStage& stage : stages) {
    GLuint shader = gl.CreateShader(stage.type);
    const GLchar* text = stage.source.c_str();
    const GLint length = static_cast<GLint>(stage.source.size());
    gl.ShaderSource(shader, 1, &text, &length);
    gl.CompileShader(shader);
    GLint status = 0;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &status);
    if (!status) {
      GLint log_length = 0;
      gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &log_length);
      std::string log(log_length > 0 ? log_length : 1, '\0');
      gl.GetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
      error = "shader compilation failed: " + std::string(log.c_str());
      ok = false;
    }
    gl.AttachShader(program, shader);
    shaders.push_back(shader);
  }
  if (ok) {
    gl.LinkProgram(program);
    GLint status = 0;
    gl.GetProgramiv(program, GL_LINK_STATUS, &status);
    if (!status) {
      GLint log_length = 0;
      gl.GetProgramiv(program, GL_INFO_LOG_LENGTH, &log_length);
      std::string log(log_length > 0 ? log_length : 1, '\0');
      gl.GetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
      error = "program link failed: " + std::string(log.c_str());
      ok = false;
    }
  }
  for (GLuint shader : shaders) gl.DeleteShader(shader);
  if (!ok) {
    gl.DeleteProgram(program);
    return 0;
  }
  return program;
}

void GlContext::check_error(const char* what) const {
  const GLenum code = gl_.GetError();
  if (code != GL_NO_ERROR) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "OpenGL error 0x%04X", static_cast<unsigned>(code));
    throw std::runtime_error(std::string(what) + ": " + buffer);
  }
}

namespace {

// A full-screen triangle from gl_VertexID alone (no vertex buffer).
constexpr const char* kFullScreenVertexShader = R"(#version 450
void main() {
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
)";

using ShaderStage = QueryShaderStage;

class GlComputeBackend final : public ComputeBackend {
 public:
  static std::unique_ptr<GlComputeBackend> create(IntegrationMethod method, ShaderStage stage, std::string& error) {
    const auto start = std::chrono::steady_clock::now();
    std::unique_ptr<GlComputeBackend> backend(new GlComputeBackend());
    backend->context_ = GlContext::create(error);
    if (!backend->context_) return nullptr;
    const GlFunctions& gl = backend->context_->gl();
    backend->method_ = method;
    backend->stage_ = stage;
    gl.GenBuffers(3, backend->buffers_);
    if (stage == ShaderStage::fragment) {
      gl.GenFramebuffers(1, &backend->framebuffer_);
      gl.GenRenderbuffers(1, &backend->renderbuffer_);
      gl.GenVertexArrays(1, &backend->vertex_array_);
    }
    backend->description_ = backend->context_->description();
    backend->setup_seconds_ = seconds_since(start);
    return backend;
  }

  ~GlComputeBackend() override {
    if (context_) {
      const GlFunctions& gl = context_->gl();
      context_->make_current();
      if (buffers_[0]) gl.DeleteBuffers(3, buffers_);
      if (framebuffer_) gl.DeleteFramebuffers(1, &framebuffer_);
      if (renderbuffer_) gl.DeleteRenderbuffers(1, &renderbuffer_);
      if (vertex_array_) gl.DeleteVertexArrays(1, &vertex_array_);
      for (const auto& [tier, program] : programs_) gl.DeleteProgram(program);
    }
  }

  const std::string& device_description() const override { return description_; }
  double setup_seconds() const override { return setup_seconds_; }
  double compile_seconds() const override { return compile_seconds_; }

  void run(QueryBatch& batch) override {
    if (batch.empty()) return;
    context_->make_current();
    const GlFunctions& gl = context_->gl();
    const GLuint program = program_for(shader_tier(batch.max_order(), batch.max_vertex_count()));
    const std::span<const std::byte> queries = batch.query_buffer();
    const std::span<const float> coefficients = batch.coefficient_buffer();
    const std::span<float> results = batch.result_buffer();
    upload(0, queries.data(), queries.size_bytes(), GL_STATIC_DRAW);
    upload(1, coefficients.data(), coefficients.size_bytes(), GL_STATIC_DRAW);
    upload(2, nullptr, results.size_bytes(), GL_STREAM_READ);
    gl.UseProgram(program);
    for (GLuint i = 0; i < 3; ++i) gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, i, buffers_[i]);
    const GLuint groups = static_cast<GLuint>((batch.size() + kWorkgroupSize - 1) / kWorkgroupSize);
    if (stage_ == ShaderStage::compute) {
      gl.DispatchCompute(groups, 1, 1);
    } else {
      draw_full_screen(static_cast<GLsizei>(groups));
    }
    gl.MemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, buffers_[2]);
    gl.GetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, static_cast<GLsizeiptr>(results.size_bytes()), results.data());
    context_->check_error("the OpenGL compute dispatch failed");
  }

 private:
  GlComputeBackend() = default;

  // The program for one shader tier, compiled on first use. Mesa's driver compiles at
  // link (and keeps a disk cache, so a later process finds it again); a tiny dispatch makes sure
  // a driver that defers the backend compile pays it here, where it is timed.
  GLuint program_for(ShaderTier tier) {
    if (const auto found = programs_.find(tier); found != programs_.end()) return found->second;
    const auto start = std::chrono::steady_clock::now();
    std::string error;
    const std::vector<GlShaderStage> stages =
        stage_ == ShaderStage::compute
            ? std::vector<GlShaderStage>{{GL_COMPUTE_SHADER,
                                          gl_integrate_queries_source(method_, tier, driver_defines(description_))}}
            : std::vector<GlShaderStage>{{GL_VERTEX_SHADER, kFullScreenVertexShader},
                                         {GL_FRAGMENT_SHADER, gl_integrate_queries_fragment_source(
                                                                  method_, tier, driver_defines(description_))}};
    const GLuint program = context_->build_program(stages, error);
    if (!program) throw std::runtime_error(error);
    compile_seconds_ += seconds_since(start);
    programs_.emplace(tier, program);
    return program;
  }

  // One fragment per query: a kWorkgroupSize-wide target of `rows` rows, one full-screen triangle.
  void draw_full_screen(GLsizei rows) {
    const GlFunctions& gl = context_->gl();
    gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    if (rows > framebuffer_rows_) {
      gl.BindRenderbuffer(GL_RENDERBUFFER, renderbuffer_);
      gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, kWorkgroupSize, rows);
      gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffer_);
      if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("the OpenGL framebuffer for the fragment-shader queries is incomplete");
      framebuffer_rows_ = rows;
    }
    gl.Viewport(0, 0, kWorkgroupSize, rows);
    gl.BindVertexArray(vertex_array_);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.BindVertexArray(0);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  }

  void upload(int index, const void* data, std::size_t bytes, GLenum usage) {
    const GlFunctions& gl = context_->gl();
    gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, buffers_[index]);
    if (bytes > capacity_[index]) {
      capacity_[index] = bytes + bytes / 4;
      gl.BufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(capacity_[index]), nullptr, usage);
    }
    if (data) gl.BufferSubData(GL_SHADER_STORAGE_BUFFER, 0, static_cast<GLsizeiptr>(bytes), data);
  }

  std::unique_ptr<GlContext> context_;
  IntegrationMethod method_ = IntegrationMethod::legendre;
  ShaderStage stage_ = ShaderStage::compute;
  GLuint framebuffer_ = 0, renderbuffer_ = 0, vertex_array_ = 0;
  GLsizei framebuffer_rows_ = 0;
  std::map<ShaderTier, GLuint> programs_;
  double compile_seconds_ = 0;
  GLuint buffers_[3] = {0, 0, 0};
  std::size_t capacity_[3] = {0, 0, 0};
  std::string description_;
  double setup_seconds_ = 0;
};

}  // namespace

std::unique_ptr<ComputeBackend> make_gl_compute_backend(IntegrationMethod method, std::string& error) {
  return GlComputeBackend::create(method, ShaderStage::compute, error);
}

std::unique_ptr<ComputeBackend> make_gl_fragment_backend(IntegrationMethod method, std::string& error) {
  return GlComputeBackend::create(method, ShaderStage::fragment, error);
}

}  // namespace shclip::gpu
