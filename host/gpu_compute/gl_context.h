// A headless OpenGL 4.5 core context through EGL (EGL_MESA_platform_surfaceless, else the first
// EGL_EXT_platform_device device), with the GL entry points shclip needs loaded through
// eglGetProcAddress: no libGL, no loader library. Used by the GL compute backend and by tests that
// run the GLSL library in other stages (the fragment-shader parity test).
#pragma once

#include <GL/glcorearb.h>

#include <memory>
#include <string>
#include <vector>

namespace shclip::gpu {

#define SHCLIP_GL_FUNCTIONS(X)                                          \
  X(PFNGLGETSTRINGPROC, GetString)                                      \
  X(PFNGLGETERRORPROC, GetError)                                        \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                                  \
  X(PFNGLFINISHPROC, Finish)                                            \
  X(PFNGLCREATESHADERPROC, CreateShader)                                \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                              \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                  \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                        \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                              \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                  \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                      \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                              \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                    \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                    \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                              \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                    \
  X(PFNGLBUFFERDATAPROC, BufferData)                                    \
  X(PFNGLBUFFERSUBDATAPROC, BufferSubData)                              \
  X(PFNGLGETBUFFERSUBDATAPROC, GetBufferSubData)                        \
  X(PFNGLBINDBUFFERBASEPROC, BindBufferBase)                            \
  X(PFNGLDISPATCHCOMPUTEPROC, DispatchCompute)                          \
  X(PFNGLMEMORYBARRIERPROC, MemoryBarrier)                              \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                          \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                    \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                          \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                        \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                  \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                        \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)                  \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)          \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)            \
  X(PFNGLVIEWPORTPROC, Viewport)                                        \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                          \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                    \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                          \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                                    \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                    \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                      \
  /* added for the deferred renderer (host/render) */                   \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                      \
  X(PFNGLUNIFORM1FVPROC, Uniform1fv)                                    \
  X(PFNGLUNIFORM1IVPROC, Uniform1iv)                                    \
  X(PFNGLUNIFORM3FPROC, Uniform3f)                                      \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                        \
  X(PFNGLGENTEXTURESPROC, GenTextures)                                  \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                            \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                                  \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                              \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                    \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                              \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)                \
  X(PFNGLDRAWBUFFERSPROC, DrawBuffers)                                  \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                                    \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                    \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                  \
  X(PFNGLCLEARBUFFERFVPROC, ClearBufferfv)                              \
  X(PFNGLENABLEPROC, Enable)                                            \
  X(PFNGLDISABLEPROC, Disable)                                          \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                      \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                      \
  X(PFNGLCULLFACEPROC, CullFace)                                        \
  X(PFNGLFRONTFACEPROC, FrontFace)                                      \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                  \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)          \
  X(PFNGLDRAWELEMENTSPROC, DrawElements)                                \
  X(PFNGLGENQUERIESPROC, GenQueries)                                    \
  X(PFNGLDELETEQUERIESPROC, DeleteQueries)                              \
  X(PFNGLBEGINQUERYPROC, BeginQuery)                                    \
  X(PFNGLENDQUERYPROC, EndQuery)                                        \
  X(PFNGLQUERYCOUNTERPROC, QueryCounter)                                \
  X(PFNGLGETQUERYOBJECTUI64VPROC, GetQueryObjectui64v)

struct GlFunctions {
#define SHCLIP_GL_DECLARE(type, name) type name = nullptr;
  SHCLIP_GL_FUNCTIONS(SHCLIP_GL_DECLARE)
#undef SHCLIP_GL_DECLARE
};

struct GlShaderStage {
  GLenum type;         // GL_COMPUTE_SHADER, GL_VERTEX_SHADER, GL_FRAGMENT_SHADER
  std::string source;  // self-contained GLSL (includes resolved)
};

class GlContext {
 public:
  // nullptr with `error` set when EGL, a display or a 4.5 core context is unavailable.
  static std::unique_ptr<GlContext> create(std::string& error);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  const GlFunctions& gl() const { return gl_; }
  // "OpenGL <GL_VERSION> on <GL_RENDERER>".
  const std::string& description() const { return description_; }
  // Makes the context current on the calling thread.
  void make_current() const;
  // Compiles and links; 0 with `error` holding the info log on failure.
  GLuint build_program(const std::vector<GlShaderStage>& stages, std::string& error) const;
  // Throws std::runtime_error naming `what` if glGetError reports an error.
  void check_error(const char* what) const;

 private:
  GlContext() = default;
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  GlFunctions gl_;
  std::string description_;
};

}  // namespace shclip::gpu
