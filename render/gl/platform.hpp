// What the frame code needs from where it draws: the framebuffer's size, and a start and an end
// to each frame. A GLFW window (app/) and the EGL headless target (here) implement it, so the
// frame code is the same in both modes.
#pragma once

namespace kinelab {

struct FramebufferSize {
  int width = 0, height = 0;
};

class Platform {
 public:
  virtual ~Platform() = default;
  virtual FramebufferSize framebufferSize() const = 0;
  /// The GL framebuffer object frames go to: 0 for a window, the offscreen target's headless.
  virtual unsigned framebufferObject() const { return 0; }
  /// Binds the frame's framebuffer (the window's, or the offscreen target).
  virtual void beginFrame() = 0;
  /// Presents the frame (swaps buffers) or, headless, waits until it is drawn.
  virtual void endFrame() = 0;
  /// Fills the monitor, or returns to a window (a no-op headless).
  virtual void setFullscreen(bool) {}
};

}  // namespace kinelab
