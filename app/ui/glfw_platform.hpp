// The windowed Platform: a GLFW window with an OpenGL 3.3 core context (GLX or Wayland, whatever
// GLFW finds), presenting each frame by swapping buffers.
#pragma once

#include <string>
#include <vector>

#include "platform.hpp"
#include "window_placement.hpp"

struct GLFWwindow;

namespace kinelab {

class GlfwPlatform : public Platform {
 public:
  /// Throws std::runtime_error with GLFW's reason when there is no display or no GL 3.3 context.
  GlfwPlatform(int width, int height, const std::string& title);
  /// The window where `remembered` was, fitted to the monitors there now (placeWindow).
  GlfwPlatform(const RememberedWindow& remembered, const std::string& title);
  ~GlfwPlatform() override;
  GlfwPlatform(const GlfwPlatform&) = delete;
  GlfwPlatform& operator=(const GlfwPlatform&) = delete;

  FramebufferSize framebufferSize() const override;
  void beginFrame() override;
  void endFrame() override;
  /// On the monitor the window is on, at its video mode; back to the window's last size and place.
  void setFullscreen(bool fullscreen) override;

  GLFWwindow* window() const { return window_; }
  bool shouldClose() const;
  /// The window's content size, place and monitor (out of presentation mode's: its windowed
  /// ones), for the settings to remember.
  RememberedWindow remembered() const;
  /// The paths of files dropped onto the window since the last call (GLFW's drop callback).
  std::vector<std::string> takeDroppedPaths();

 private:
  GlfwPlatform(int width, int height, const std::string& title, bool visible);
  GLFWwindow* window_ = nullptr;
  int windowed_[4] = {0, 0, 0, 0};  ///< x, y, width, height before going fullscreen
  bool fullscreen_ = false;
  std::vector<std::string> dropped_;
};

}  // namespace kinelab
