// The windowed Platform: a GLFW window with an OpenGL 3.3 core context (GLX or Wayland, whatever
// GLFW finds), presenting each frame by swapping buffers.
#pragma once

#include <string>
#include <vector>

#include "platform.hpp"

struct GLFWwindow;

namespace kinelab {

class GlfwPlatform : public Platform {
 public:
  /// Throws std::runtime_error with GLFW's reason when there is no display or no GL 3.3 context.
  GlfwPlatform(int width, int height, const std::string& title);
  ~GlfwPlatform() override;
  GlfwPlatform(const GlfwPlatform&) = delete;
  GlfwPlatform& operator=(const GlfwPlatform&) = delete;

  FramebufferSize framebufferSize() const override;
  void beginFrame() override;
  void endFrame() override;
  /// On the primary monitor, at its video mode; back to the window's last size and place.
  void setFullscreen(bool fullscreen) override;

  GLFWwindow* window() const { return window_; }
  bool shouldClose() const;
  /// Window size in screen coordinates (what the settings remember).
  FramebufferSize windowSize() const;
  /// The paths of files dropped onto the window since the last call (GLFW's drop callback).
  std::vector<std::string> takeDroppedPaths();

 private:
  GLFWwindow* window_ = nullptr;
  int windowed_[4] = {0, 0, 0, 0};  ///< x, y, width, height before going fullscreen
  bool fullscreen_ = false;
  std::vector<std::string> dropped_;
};

}  // namespace kinelab
