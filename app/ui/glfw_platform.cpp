// The app's window: a GLFW window with an OpenGL 3.3 core context (in the browser: emscripten's
// GLFW on the page's canvas, with a WebGL2 context).
#include "glfw_platform.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <stdexcept>
#include <utility>

#include "gl_api.hpp"
#include "gl_flavour.hpp"

namespace kinelab {
namespace {

std::string lastGlfwError() {
#if GLFW_VERSION_MAJOR == 3 && GLFW_VERSION_MINOR >= 3
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "no reason given";
#else  // emscripten's GLFW is 3.2, without glfwGetError
  return "no reason given";
#endif
}

}  // namespace

GlfwPlatform::GlfwPlatform(int width, int height, const std::string& title) {
  if (!glfwInit()) throw std::runtime_error("GLFW: cannot start (" + lastGlfwError() + "); is there a display?");
#ifdef __EMSCRIPTEN__
  glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
  // A single-sampled canvas: the 3-D view is antialiased in its own target, and WebGL2 refuses a
  // blit into a multisampled framebuffer.
  glfwWindowHint(GLFW_SAMPLES, 0);
#else
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 4);
#endif
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string reason = lastGlfwError();
    glfwTerminate();
    throw std::runtime_error(std::string("GLFW: cannot open a window with ") + glFlavourName(kPlatformGlFlavour) +
                             " (" + reason + ")");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  // ImGui's GLFW backend leaves the user pointer and the drop callback alone.
  glfwSetWindowUserPointer(window_, this);
  glfwSetDropCallback(window_, [](GLFWwindow* window, int count, const char** paths) {
    auto* platform = static_cast<GlfwPlatform*>(glfwGetWindowUserPointer(window));
    for (int i = 0; i < count; ++i) platform->dropped_.emplace_back(paths[i]);
  });
}

std::vector<std::string> GlfwPlatform::takeDroppedPaths() { return std::exchange(dropped_, {}); }

GlfwPlatform::~GlfwPlatform() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

FramebufferSize GlfwPlatform::framebufferSize() const {
  FramebufferSize size;
  glfwGetFramebufferSize(window_, &size.width, &size.height);
  return size;
}

FramebufferSize GlfwPlatform::windowSize() const {
  FramebufferSize size;
  glfwGetWindowSize(window_, &size.width, &size.height);
  return size;
}

void GlfwPlatform::beginFrame() { glBindFramebuffer(GL_FRAMEBUFFER, 0); }

void GlfwPlatform::endFrame() { glfwSwapBuffers(window_); }

bool GlfwPlatform::shouldClose() const { return glfwWindowShouldClose(window_) != 0; }

void GlfwPlatform::setFullscreen(bool fullscreen) {
  if (fullscreen == fullscreen_) return;
  GLFWmonitor* monitor = glfwGetPrimaryMonitor();
  const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
  if (fullscreen && !mode) return;  // no monitor to fill (a virtual display without RandR): stay windowed
  if (fullscreen) {
    glfwGetWindowPos(window_, &windowed_[0], &windowed_[1]);
    glfwGetWindowSize(window_, &windowed_[2], &windowed_[3]);
    glfwSetWindowMonitor(window_, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
  } else {
    glfwSetWindowMonitor(window_, nullptr, windowed_[0], windowed_[1], windowed_[2], windowed_[3], 0);
  }
  fullscreen_ = fullscreen;
}

}  // namespace kinelab
