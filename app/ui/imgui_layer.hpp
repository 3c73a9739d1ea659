// Dear ImGui on the current GL context, with the stock OpenGL3 backend: for a GLFW window (its
// input backend too) or headless (no input; the display size is set per frame).
#pragma once

struct GLFWwindow;

namespace kinelab {

class ImGuiLayer {
 public:
  /// `window` null: headless. `scale` sizes fonts and widgets (projectors want 1.5 or more).
  ImGuiLayer(GLFWwindow* window, float scale, bool light_theme);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  /// Starts a frame; headless frames are `width` x `height` pixels and `dt` seconds long.
  void newFrame(int width, int height, double dt);
  /// Draws the frame's panels over what is in the framebuffer.
  void render();
  void setStyle(float scale, bool light_theme);

 private:
  bool headless_;
};

}  // namespace kinelab
