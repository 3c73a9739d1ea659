// Dear ImGui on the current context: its stock GLFW and OpenGL3 backends, the style, the font and
// the UI scale.
#include "imgui_layer.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>
#ifdef __EMSCRIPTEN__
#include <emscripten/html5.h>
#endif
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

#include "font_file.hpp"
#include "gl_flavour.hpp"
#include "glyph_atlas.hpp"
#include "pane_layout.hpp"

namespace kinelab {
namespace {

/// ImGui's glyph ranges (first, last pairs, 0-terminated) for the code points the 3-D view's atlas
/// holds: the panels and the view print the same characters.
std::vector<ImWchar> glyphRanges() {
  std::vector<ImWchar> ranges;
  for (const char32_t c : atlasCodePoints()) {
    if (!ranges.empty() && ranges.back() + 1 == static_cast<ImWchar>(c))
      ranges.back() = static_cast<ImWchar>(c);
    else
      ranges.insert(ranges.end(), {static_cast<ImWchar>(c), static_cast<ImWchar>(c)});
  }
  ranges.push_back(0);
  return ranges;
}

/// Device pixels per point (1 on most screens, 2 on a HiDPI one): the UI's sizes are multiplied by it.
float contentScaleOf(GLFWwindow* window) {
  if (!window) return 1.0f;
#ifdef __EMSCRIPTEN__
  // emscripten's GLFW 3.2 has no content scale; the page sizes its canvas in device pixels
  // (page_main.cpp), so a CSS pixel is the device pixel ratio's worth of them.
  const auto x = static_cast<float>(emscripten_get_device_pixel_ratio());
#else
  float x = 1.0f, y = 1.0f;
  glfwGetWindowContentScale(window, &x, &y);
#endif
  return std::isfinite(x) && x > 0.0f ? x : 1.0f;
}

/// ImGui 1.86 samples the left button once a frame: a release and a new press within one slow
/// frame (a software rasteriser drawing 1080p) look to it like a button held down, and the second
/// click of a double-click is lost. The presses and releases are taken here as GLFW reports
/// them: such a frame shows the release, the next one the press, and a double-click timed by
/// GLFW is handed to the frame that shows its second press.
struct LeftButtonEvents {
  int releases = 0;           ///< since the last frame
  double last_press = -1.0;   ///< s, glfwGetTime
  bool double_click = false;  ///< the last press was the second of a double-click
  bool press_deferred = false;
  bool was_down = false;  ///< as the last frame showed it
};
LeftButtonEvents left_button;  // GLFW calls back on the UI thread, in glfwPollEvents

void takeButtonEvent(GLFWwindow*, int button, int action, int) {
  if (button != GLFW_MOUSE_BUTTON_LEFT) return;
  if (action == GLFW_RELEASE) {
    ++left_button.releases;
    return;
  }
  const double now = glfwGetTime();
  left_button.double_click =
      left_button.last_press >= 0.0 && now - left_button.last_press <= ImGui::GetIO().MouseDoubleClickTime;
  left_button.last_press = left_button.double_click ? -1.0 : now;  // a third press starts a new pair
}

/// The left button as this frame shows it, after the backend read GLFW's.
void trickleLeftButton(ImGuiIO& io) {
  bool& down = io.MouseDown[ImGuiMouseButton_Left];
  if (left_button.press_deferred) {
    down = true;
    left_button.press_deferred = false;
  } else if (left_button.was_down && left_button.releases > 0 && down) {
    down = false;  // released and pressed again since the last frame: the release now, the press next
    left_button.press_deferred = true;
  }
  left_button.was_down = down;
  left_button.releases = 0;
}

/// Whether the frame ImGui just started saw the user act: the mouse moved or scrolled, a button or
/// a key is held or was released, a character was typed.
bool userActed(const ImGuiIO& io) {
  const auto any = [](const auto& flags) {
    return std::find(std::begin(flags), std::end(flags), true) != std::end(flags);
  };
  return io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f || io.MouseWheel != 0.0f || io.MouseWheelH != 0.0f ||
         !io.InputQueueCharacters.empty() || any(io.MouseDown) || any(io.MouseReleased) || any(io.KeysDown);
}

}  // namespace

ImGuiLayer::ImGuiLayer(GLFWwindow* window, float scale, bool light_theme)
    : window_(window),
      headless_(window == nullptr),
      content_scale_(contentScaleOf(window)),
      font_file_(findFontFile()),
      glyph_ranges_(glyphRanges()) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is ours, laid out every frame; settings live in settings.ini
  // A still cursor: a blinking one would need a frame twice a second, and an idle window draws none.
  io.ConfigInputTextCursorBlink = false;
  // Installed first: ImGui's backend calls it from its own callback.
  if (window) glfwSetMouseButtonCallback(window, takeButtonEvent);
  if (window && !ImGui_ImplGlfw_InitForOpenGL(window, true))
    throw std::runtime_error("ImGui: GLFW backend failed to start");
  if (!ImGui_ImplOpenGL3_Init(kPlatformGlFlavour == GlFlavour::Es30 ? "#version 300 es" : "#version 330 core"))
    throw std::runtime_error("ImGui: OpenGL3 backend failed to start");
  setStyle(scale, light_theme);
}

ImGuiLayer::~ImGuiLayer() {
  ImGui_ImplOpenGL3_Shutdown();
  if (!headless_) ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void ImGuiLayer::setStyle(float scale, bool light_theme) {
  scale_ = scale;
  light_theme_ = light_theme;
  const float pixels_per_unit = scale * content_scale_;
  ImGuiStyle style;
  if (light_theme)
    ImGui::StyleColorsLight(&style);
  else
    ImGui::StyleColorsDark(&style);
  style.WindowRounding = 0.0f;
  style.ScaleAllSizes(pixels_per_unit);
  ImGui::GetStyle() = style;
  // A press that moves less than this is a click, not a drag: ImGui's 6, in points.
  ImGui::GetIO().MouseDragThreshold = 6.0f * content_scale_;
  loadFont(pixels_per_unit);
}

void ImGuiLayer::loadFont(float pixels_per_unit) {
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  io.FontGlobalScale = 1.0f;
  if (font_file_) {
    // Rasterised at the size it is drawn, so text stays crisp at every scale (no FontGlobalScale).
    ImFontConfig config;
    config.OversampleH = 2;  // sub-pixel horizontal placement; vertical stays on the pixel grid
    config.OversampleV = 1;
    io.Fonts->AddFontFromFileTTF(font_file_->c_str(), uiFontPixels(pixels_per_unit), &config, glyph_ranges_.data());
    io.Fonts->AddFontFromFileTTF(font_file_->c_str(),
                                 std::round(kPresentationTextScale * uiFontPixels(pixels_per_unit)), &config,
                                 glyph_ranges_.data());
  } else {
    // The built-in 13 px bitmap, drawn at a whole multiple (the nearest to the scale) so it stays sharp.
    ImFontConfig config;
    config.SizePixels = 13.0f * std::max(1.0f, std::round(pixels_per_unit));
    io.Fonts->AddFontDefault(&config);
  }
  io.Fonts->Build();
  if (font_uploaded_) {  // before the first frame the backend uploads it itself
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
  }
}

ImFont* largeFont() {
  const ImFontAtlas& fonts = *ImGui::GetIO().Fonts;
  return fonts.Fonts.Size > 1 ? fonts.Fonts[1] : fonts.Fonts[0];
}

void ImGuiLayer::newFrame(int width, int height, double dt) {
  if (const float content_scale = contentScaleOf(window_); content_scale != content_scale_) {
    content_scale_ = content_scale;
    setStyle(scale_, light_theme_);
  }
  ImGui_ImplOpenGL3_NewFrame();
  font_uploaded_ = true;
  if (headless_) {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
    io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
    io.DeltaTime = static_cast<float>(dt > 0.0 ? dt : 1.0 / 60.0);
  } else {
    ImGui_ImplGlfw_NewFrame();
    trickleLeftButton(ImGui::GetIO());
  }
  ImGui::NewFrame();
  saw_input_ = userActed(ImGui::GetIO());
  typed_missing_.reset();
  if (ImGui::GetIO().WantTextInput)  // typed into a field (a key pressed for a shortcut is no text)
    for (const ImWchar c : ImGui::GetIO().InputQueueCharacters)
      if (!atlasHolds(c)) typed_missing_ = c;
  if (left_button.double_click && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    ImGui::GetIO().MouseDoubleClicked[ImGuiMouseButton_Left] = true;
    left_button.double_click = false;
  }
}

void ImGuiLayer::render() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace kinelab
