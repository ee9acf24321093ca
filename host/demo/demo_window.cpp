#include "demo_window.h"

#include <GL/gl.h>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <stdexcept>

#include "glfw_window_support.h"

namespace shclip::host {

DemoWindow::DemoWindow(const std::string& title, int width, int height) {
  initialise_glfw();
  glfwWindowHint(GLFW_CONTEXT_CREATION_API, GLFW_EGL_CONTEXT_API);
  glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string error = last_glfw_error();
    glfwTerminate();
    throw std::runtime_error("cannot create a " + std::to_string(width) + " x " + std::to_string(height) +
                             " window with an OpenGL 4.5 core context through EGL (" + error + ")");
  }
  glfwMakeContextCurrent(window_);
  texture_ = std::make_unique<ImageTexture>();
  glfwSwapInterval(0);  // the renderer's frame time, not the display's refresh, paces the loop
  glfwGetFramebufferSize(window_, &framebuffer_width_, &framebuffer_height_);
  description_ = std::string("OpenGL ") + reinterpret_cast<const char*>(glGetString(GL_VERSION)) + " on " +
                 reinterpret_cast<const char*>(glGetString(GL_RENDERER));

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  imgui_context_ = true;
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the working directory
  ImGui::StyleColorsDark();
  imgui_glfw_ = ImGui_ImplGlfw_InitForOpenGL(window_, true);
  imgui_opengl_ = imgui_glfw_ && ImGui_ImplOpenGL3_Init("#version 450 core");
  if (!imgui_opengl_) {
    shut_down();
    throw std::runtime_error("cannot set up Dear ImGui's GLFW and OpenGL 3 backends");
  }
}

DemoWindow::~DemoWindow() { shut_down(); }

void DemoWindow::shut_down() {
  if (window_) glfwMakeContextCurrent(window_);
  texture_.reset();
  if (imgui_opengl_) ImGui_ImplOpenGL3_Shutdown();
  if (imgui_glfw_) ImGui_ImplGlfw_Shutdown();
  if (imgui_context_) ImGui::DestroyContext();
  imgui_context_ = imgui_glfw_ = imgui_opengl_ = false;
  if (window_) {
    glfwDestroyWindow(window_);
    window_ = nullptr;
    glfwTerminate();
  }
}

void DemoWindow::make_current() { glfwMakeContextCurrent(window_); }

void DemoWindow::begin_frame(const ScriptedMouse* mouse) {
  glfwPollEvents();
  make_current();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();  // reads the real mouse into ImGui's IO ...
  override_imgui_mouse(mouse);  // ... which a script overrides before ImGui::NewFrame uses it
  ImGui::NewFrame();
}

void DemoWindow::show_image(const std::vector<std::uint8_t>& rgb, int width, int height) {
  make_current();
  texture_->upload(rgb, width, height);
  ImGui::GetBackgroundDrawList()->AddImage(texture_->imgui_texture_id(), ImVec2(0.0f, 0.0f),
                                           ImVec2(static_cast<float>(width), static_cast<float>(height)));
}

void DemoWindow::render_imgui() {
  ImGui::Render();
  glViewport(0, 0, framebuffer_width_, framebuffer_height_);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void DemoWindow::present() { glfwSwapBuffers(window_); }

bool DemoWindow::should_close() const { return glfwWindowShouldClose(window_); }

void DemoWindow::request_close() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }

std::vector<std::uint8_t> DemoWindow::read_back_buffer() {
  const std::size_t row = static_cast<std::size_t>(framebuffer_width_) * 3;
  std::vector<std::uint8_t> bottom_up(row * static_cast<std::size_t>(framebuffer_height_));
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glFinish();
  glReadPixels(0, 0, framebuffer_width_, framebuffer_height_, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
  if (glGetError() != GL_NO_ERROR) throw std::runtime_error("glReadPixels of the window's back buffer failed");
  std::vector<std::uint8_t> top_down(bottom_up.size());
  for (int y = 0; y < framebuffer_height_; ++y)
    std::copy_n(bottom_up.begin() + static_cast<std::ptrdiff_t>(row * static_cast<std::size_t>(framebuffer_height_ - 1 - y)),
                row, top_down.begin() + static_cast<std::ptrdiff_t>(row * static_cast<std::size_t>(y)));
  return top_down;
}

}  // namespace shclip::host
