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

/// The connected monitors and their work areas, the primary first (none where GLFW cannot say
/// where they are: the page).
struct Monitors {
  std::vector<GLFWmonitor*> handles;
  std::vector<MonitorArea> areas;  ///< handles[i]'s
};
Monitors connectedMonitors() {
  Monitors connected;
#if GLFW_VERSION_MAJOR == 3 && GLFW_VERSION_MINOR >= 3
  int count = 0;
  GLFWmonitor** monitors = glfwGetMonitors(&count);
  for (int i = 0; i < count; ++i) {
    MonitorArea area;
    const char* name = glfwGetMonitorName(monitors[i]);
    area.name = name ? name : "";
    ScreenRect& r = area.work_area;
    glfwGetMonitorWorkarea(monitors[i], &r.x, &r.y, &r.width, &r.height);
    if (r.width <= 0 || r.height <= 0) continue;
    connected.handles.push_back(monitors[i]);
    connected.areas.push_back(std::move(area));
  }
#endif
  return connected;
}

/// The monitor the window mostly lies on, else the primary (null without monitors).
GLFWmonitor* monitorOf(GLFWwindow* window) {
  const Monitors monitors = connectedMonitors();
  ScreenRect place;
  glfwGetWindowPos(window, &place.x, &place.y);
  glfwGetWindowSize(window, &place.width, &place.height);
  const int under = monitorUnder(place, monitors.areas);
  return under >= 0 ? monitors.handles[under] : glfwGetPrimaryMonitor();
}

}  // namespace

GlfwPlatform::GlfwPlatform(int width, int height, const std::string& title)
    : GlfwPlatform(width, height, title, true) {}

GlfwPlatform::GlfwPlatform(const RememberedWindow& remembered, const std::string& title)
    : GlfwPlatform(remembered.width, remembered.height, title, false) {
  // Placed while hidden, so that it never shows, even for a frame, larger than the screen.
  WindowFrame frame;
  glfwGetWindowFrameSize(window_, &frame.left, &frame.top, &frame.right, &frame.bottom);
  const std::vector<MonitorArea> monitors = connectedMonitors().areas;
  const ScreenRect place = placeWindow(remembered, monitors, frame);
  glfwSetWindowSize(window_, place.width, place.height);
  if (!monitors.empty()) glfwSetWindowPos(window_, place.x, place.y);
  glfwShowWindow(window_);
}

GlfwPlatform::GlfwPlatform(int width, int height, const std::string& title, bool visible) {
  if (!glfwInit()) throw std::runtime_error("GLFW: cannot start (" + lastGlfwError() + "); is there a display?");
#ifdef __EMSCRIPTEN__
  glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
#else
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
#endif
  // A single-sampled window: the 3-D view is antialiased in its own target and the panels by
  // ImGui's own edges; a multisampled window would store, blend and resolve every panel pixel four
  // times (a 1080p frame three times as long on a software rasteriser), and WebGL2 refuses a blit
  // into a multisampled canvas.
  glfwWindowHint(GLFW_SAMPLES, 0);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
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

RememberedWindow GlfwPlatform::remembered() const {
  ScreenRect place{windowed_[0], windowed_[1], windowed_[2], windowed_[3]};
  if (!fullscreen_) {
    glfwGetWindowPos(window_, &place.x, &place.y);
    glfwGetWindowSize(window_, &place.width, &place.height);
  }
  RememberedWindow remembered{place.width, place.height, place.x, place.y, ""};
  const std::vector<MonitorArea> monitors = connectedMonitors().areas;
  if (const int under = monitorUnder(place, monitors); under >= 0) remembered.monitor = monitors[under].name;
  return remembered;
}

void GlfwPlatform::beginFrame() { glBindFramebuffer(GL_FRAMEBUFFER, 0); }

void GlfwPlatform::endFrame() { glfwSwapBuffers(window_); }

bool GlfwPlatform::shouldClose() const { return glfwWindowShouldClose(window_) != 0; }

void GlfwPlatform::setFullscreen(bool fullscreen) {
  if (fullscreen == fullscreen_) return;
  GLFWmonitor* monitor = monitorOf(window_);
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
