// Dear ImGui on the current GL context, with the stock OpenGL3 backend: for a GLFW window (its
// input backend too) or headless (no input; the display size is set per frame).
#pragma once

#include <imgui.h>

#include <optional>
#include <string>
#include <vector>

#include "ui_font.hpp"

struct GLFWwindow;

namespace kinelab {

/// The panels' font kPresentationTextScale times larger, rasterised at that size: the formulas'
/// in presentation mode, where the back row needs sharp glyphs, not the panels' magnified (the
/// panels' own font where there is no font file).
ImFont* largeFont();

class ImGuiLayer {
 public:
  /// `window` null: headless. `scale` sizes fonts and widgets (projectors want 1.5 or more); the
  /// monitor's content scale multiplies it. The font is the TrueType file findFontFile() finds,
  /// else ImGui's built-in bitmap font.
  ImGuiLayer(GLFWwindow* window, float scale, bool light_theme);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  /// Starts a frame; headless frames are `width` x `height` pixels and `dt` seconds long. A window
  /// moved to a monitor of another content scale (a laptop's screen to a projector) is restyled
  /// for it first.
  void newFrame(int width, int height, double dt);
  /// Whether the frame begun last saw input (a moved mouse, a key or button held, a character):
  /// what ImGui shows of it may change in the frames after.
  bool sawInput() const { return saw_input_; }
  /// A character typed in the frame begun last that the font does not hold (it shows as '?').
  std::optional<char32_t> typedMissingGlyph() const { return typed_missing_; }
  /// Draws the frame's panels over what is in the framebuffer.
  void render();
  /// Restyles and rasterises the font anew for this UI scale.
  void setStyle(float scale, bool light_theme);
  /// The monitor's content scale (1 headless): layout sizes are UI scale x this pixels.
  float contentScale() const { return content_scale_; }

 private:
  void loadFont(float pixels_per_unit);
  GLFWwindow* window_;
  bool headless_;
  float scale_ = 1.0f;
  bool light_theme_ = true;
  float content_scale_;
  std::optional<std::string> font_file_;
  std::vector<ImWchar> glyph_ranges_;  ///< first, last pairs; ImGui reads them when it builds the atlas
  bool font_uploaded_ = false;         ///< the backend has made the font texture (at the first frame)
  bool saw_input_ = false;
  std::optional<char32_t> typed_missing_;
};

}  // namespace kinelab
