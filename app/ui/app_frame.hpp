// One frame of the interactive app, the same code in a window and headless: apply queued
// actions, advance the run, lay out the panels, handle the viewport's mouse and keys, draw the 3-D
// scene into the middle and the panels over it, take a screenshot when one was asked for.
#pragma once

#include <array>
#include <memory>

#include "offscreen_target.hpp"
#include "platform.hpp"
#include "renderer.hpp"
#include "app_state.hpp"
#include "imgui_layer.hpp"
#include "pane_layout.hpp"

namespace kinelab {

class AppFrame {
 public:
  /// Needs a current GL context (the platform's); `window` null for headless.
  AppFrame(Platform& platform, struct GLFWwindow* window, const UiSettings& settings);

  /// Draws one frame `dt` seconds after the previous one (0 for a still), with the newest complete
  /// results (it never waits for a computation; the status line says "recomputing" meanwhile).
  /// Nothing throws out of it; problems go to the status line.
  void frame(AppState& state, double dt);
  /// Seconds until the picture changes with no input, after the last frame: 0 while a run plays,
  /// results, a derivation or a jog are computed or wait to be shown, actions wait, a draft waits
  /// for its antialiased picture or the panels saw input; until the D-H construction's next step;
  /// infinity when nothing will change. The window draws nothing until then.
  double secondsUntilChange(const AppState& state) const;
  /// The 3-D view's size in the platform's framebuffer for this state's settings and document
  /// (cameras frame for it).
  FramebufferSize viewportPixels(const AppState& state) const;
  /// The last frame's picture (panels included).
  Image capture() const;

 private:
  void drawViewport(AppState& state, int x, int y, int width, int height);
  void handleViewportInput(AppState& state, float x, float y, float width, float height);

  /// What the last 3-D view was drawn from: an unchanged key reuses the picture (idle frames,
  /// hovering and typing in panels then cost only the panels).
  struct ViewKey {
    std::uint64_t results = 0;  ///< their stamp: with the document, its view items
    std::uint64_t loaded = 0;   ///< the load the results descend from
    Camera camera;
    double time = -1.0;
    bool jogging = false;
    Eigen::VectorXd pose;
    Eigen::Matrix4d target = Eigen::Matrix4d::Zero();  ///< the jog's ghost frame (zero: none)
    float text_scale = 0.0f;
    float pixel_scale = 0.0f;
    bool dark = false;
    ViewOptions picture;  ///< the view's own items (drawnOptions)
    std::optional<JointHighlight> highlight;
    std::optional<ViewState::Construction> construction;
    std::optional<ViewState::Ghost> ghost;
    bool answer_hidden = false;
    int width = 0, height = 0;
    bool operator==(const ViewKey&) const = default;
  };
  /// The UI scale, theme and presentation mode the settings now ask for, applied.
  void followSettings(AppState& state);
  /// The framebuffer: panel background, the 3-D view in its pane, ready for the panels over both.
  void composeFramebuffer(AppState& state, const PaneLayout& panes, FramebufferSize size);
  PaneRequest paneRequest(const AppState& state, float width, float height) const;
  void drawPanels(AppState& state, const PaneLayout& panes, const PaneRequest& request);
  void drawStatusLine(AppState& state, const PaneBox& box);
  /// The actions that need this frame's pixels or its font: screenshots and plot exports.
  void writeFrameExports(AppState& state);
  /// This frame's picture: the window, or the 3-D view cropped from it.
  Image screenshot(ActionKind kind) const;
  ViewKey drawn_;
  /// A frame whose view an edit or the camera changed (every frame of a drag) draws it without
  /// multisampling and with a preview of the workspace cloud, which is half a frame's cost on a
  /// software rasteriser; the first frame that holds still with no recompute under way draws it
  /// again in full. Playback (only the time moves) stays antialiased.
  bool draft_shown_ = false;
  bool draft_warm_ = false;  ///< the draft target has been drawn into once
  /// How many results and derivations the workers had published when the last frame began: more
  /// are waiting to be shown.
  long seen_results_ = 0, seen_sheet_ = 0;

  Platform& platform_;
  Renderer renderer_;
  ImGuiLayer imgui_;
  std::unique_ptr<OffscreenTarget> viewport_target_;  ///< 4x multisampled
  std::unique_ptr<OffscreenTarget> draft_target_;     ///< single-sampled, for the frames of a drag
  double frame_ms_ = 0.0;
  std::array<int, 4> view_pixels_{0, 0, 0, 0};  ///< the 3-D view in the framebuffer: x, y from the top, width, height
  float applied_scale_;
  bool applied_light_;
  bool applied_presentation_ = false;
};

}  // namespace kinelab
