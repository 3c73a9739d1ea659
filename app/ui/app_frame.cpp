// One frame of the app: actions, playback, panels, viewport input, the 3-D view and the panels over it.
#include "app_frame.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "elapsed.hpp"
#include "forward_kinematics.hpp"
#include "frame_scene.hpp"
#include "glyph_atlas.hpp"
#include "gl_api.hpp"
#include "image.hpp"
#include "lesson_player.hpp"
#include "panels.hpp"
#include "path_authoring.hpp"
#include "widgets.hpp"

namespace kinelab {
namespace {

/// A pane's window. Widgets leave room for labels as long as "scene or robot" on their right
/// (ImGui's default of 35 % of a narrow panel cut them short). Its background is clear: the
/// framebuffer is cleared to the panel colour (composeFramebuffer), and a background drawn again
/// would cost a blended pass over every panel pixel (a quarter of a 1080p frame on a software
/// rasteriser). ImGui leaves out a transparent fill but, unlike with
/// ImGuiWindowFlags_NoBackground, still draws the border.
void fixedWindow(const char* name, const PaneBox& box, ImGuiWindowFlags flags = 0) {
  ImGui::SetNextWindowPos(ImVec2(box.x, box.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(box.width, box.height), ImGuiCond_Always);
  ImGui::PushStyleColor(ImGuiCol_WindowBg, IM_COL32(0, 0, 0, 0));
  ImGui::Begin(name, nullptr,
               flags | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  ImGui::PopStyleColor();
  ImGui::PushItemWidth(-ImGui::CalcTextSize("scene or robot").x - ImGui::GetStyle().ItemInnerSpacing.x);
}

void endFixedWindow() {
  ImGui::PopItemWidth();
  ImGui::End();
}

/// A splitter strip between panes; returns the mouse position along its axis while dragged.
std::optional<float> splitter(const char* id, const PaneBox& box, bool vertical) {
  if (box.width <= 0.0f || box.height <= 0.0f) return std::nullopt;
  ImGui::SetNextWindowPos(ImVec2(box.x, box.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(box.width, box.height), ImGuiCond_Always);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1, 1));
  ImGui::Begin(id, nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoScrollbar);
  ImGui::InvisibleButton(id, ImVec2(box.width, box.height));
  const bool hovered = ImGui::IsItemHovered() || ImGui::IsItemActive();
  if (hovered) ImGui::SetMouseCursor(vertical ? ImGuiMouseCursor_ResizeEW : ImGuiMouseCursor_ResizeNS);
  const ImU32 colour = ImGui::GetColorU32(ImGui::IsItemActive() ? ImGuiCol_SeparatorActive
                                          : hovered             ? ImGuiCol_SeparatorHovered
                                                                : ImGuiCol_Separator);
  ImGui::GetWindowDrawList()->AddRectFilled(ImGui::GetItemRectMin(), ImGui::GetItemRectMax(), colour);
  const bool dragged = ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f);
  ImGui::End();
  ImGui::PopStyleVar(2);
  if (!dragged) return std::nullopt;
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  return vertical ? mouse.x - box.width / 2.0f : mouse.y - box.height / 2.0f;
}

void section(const char* title, bool open, void (*panel)(AppState&), AppState& state) {
  const bool shown = ImGui::CollapsingHeader(title, open ? ImGuiTreeNodeFlags_DefaultOpen : 0);
  markItem(state, std::string("header ") + title);
  if (shown) {
    ImGui::PushID(title);
    panel(state);
    ImGui::PopID();
  }
}

}  // namespace

AppFrame::AppFrame(Platform& platform, GLFWwindow* window, const UiSettings& settings)
    : platform_(platform),
      renderer_(shaderDirectory()),
      imgui_(window, settings.ui_scale, settings.light_theme),
      applied_scale_(settings.ui_scale),
      applied_light_(settings.light_theme) {}

PaneRequest AppFrame::paneRequest(const AppState& state, float width, float height) const {
  // One line: the font's height with the frame padding above and below (ImGui's frame height).
  const float font = ImGui::GetIO().Fonts->Fonts.empty() ? 16.0f : ImGui::GetIO().Fonts->Fonts[0]->FontSize;
  const bool has_run = state.open.results ? state.open.results->run != nullptr
                                          : !state.open.document || state.open.document->motion.has_value();
  PanesShown shown = state.settings.shown;
  shown.derivation = state.derivationShown() && !state.panels.answerHidden();  // the setting is kept
  return {width, height, font + 2.0f * ImGui::GetStyle().FramePadding.y, has_run, state.presentation, shown};
}

FramebufferSize AppFrame::viewportPixels(const AppState& state) const {
  const FramebufferSize size = platform_.framebufferSize();
  const PaneBox view = layoutPanes(state.settings.panes,
                                   paneRequest(state, static_cast<float>(size.width), static_cast<float>(size.height)))
                           .view;
  return {static_cast<int>(std::max(view.width, 1.0f)), static_cast<int>(std::max(view.height, 1.0f))};
}

namespace {

/// Where the world point `p` shows in the view at (x, y), width x height window pixels.
Eigen::Vector2f viewportPixel(const Camera& camera, const Eigen::Vector3d& p, float x, float y, float width,
                              float height) {
  const double aspect = width / std::max(height, 1.0f);
  const Eigen::Vector4f clip =
      projectionMatrix(camera, aspect, 10.0) * viewMatrix(camera) * p.cast<float>().homogeneous();
  return Eigen::Vector2f(x + (clip.x() / clip.w() + 1.0f) / 2.0f * width,
                         y + (1.0f - clip.y() / clip.w()) / 2.0f * height);
}

/// The draggable points of the path: its waypoints, then the via points of its three-point arcs.
std::vector<std::pair<PanelState::DragHandle, Eigen::Vector3d>> dragHandles(const PathPlan& plan) {
  std::vector<std::pair<PanelState::DragHandle, Eigen::Vector3d>> handles;
  for (std::size_t i = 0; i < plan.waypoints.size(); ++i) handles.push_back({{false, i}, plan.waypoints[i]});
  for (std::size_t i = 0; i < plan.segments.size(); ++i)
    if (plan.segments[i].kind == SegmentKind::ThreePointArc) handles.push_back({{true, i}, plan.segments[i].via});
  return handles;
}

/// Waypoints and via points are picked and dragged in the fixed views, in their plane (top: x-y,
/// side: x-z, front: y-z); Shift+click elsewhere adds a waypoint on the plane through the last
/// one. True while a point is being dragged.
bool dragWaypoints(AppState& state, float x, float y, float width, float height) {
  ImGuiIO& io = ImGui::GetIO();
  const Camera& camera = state.view.camera;
  auto toScreen = [&](const Eigen::Vector3d& p) { return viewportPixel(camera, p, x, y, width, height); };
  const PathPlan& plan = state.open.draft.motion->plan;
  const Eigen::Vector2f mouse(io.MousePos.x, io.MousePos.y);
  if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    for (const auto& [handle, point] : dragHandles(plan))
      if ((toScreen(point) - mouse).norm() < 10.0f * state.settings.ui_scale * state.view.pixel_scale)
        state.panels.dragged = handle;
    if (!state.panels.dragged && io.KeyShift) {
      const Eigen::Vector2f ndc(2.0f * (mouse.x() - x) / width - 1.0f, 1.0f - 2.0f * (mouse.y() - y) / height);
      const Eigen::Matrix4f view_projection =
          projectionMatrix(camera, width / std::max(height, 1.0f), 10.0) * viewMatrix(camera);
      if (const auto point = pointInViewPlane(view_projection, ndc, cameraPose(camera).forward, plan.waypoints.back()))
        addWaypoint(state, *point, std::nullopt);
      return true;  // the click was the waypoint's, not the camera's
    }
  }
  if (state.panels.dragged && ImGui::IsMouseDown(ImGuiMouseButton_Left) &&
      (io.MouseDelta.x != 0 || io.MouseDelta.y != 0)) {
    const CameraPose pose = cameraPose(camera);
    const double metres_per_pixel = 2.0 * camera.distance * std::tan(camera.fov_y / 2) / height;
    const Eigen::Vector3d move =
        metres_per_pixel * (io.MouseDelta.x * pose.forward.cross(pose.up) - io.MouseDelta.y * pose.up);
    const bool continuing = !ImGui::IsMouseClicked(ImGuiMouseButton_Left);
    const std::size_t i = state.panels.dragged->index;
    if (!state.panels.dragged->via) {
      moveWaypoint(state, i, plan.waypoints[i] + move, continuing);
    } else {
      const Eigen::Vector3d via = plan.segments[i].via + move;
      editPath(
          state, "segment P" + std::to_string(i) + "-P" + std::to_string(i + 1),
          [&](PathPlan& p) { p.segments.at(i).via = via; }, continuing);
    }
  }
  return state.panels.dragged.has_value();
}

/// Where each joint's origin shows in the view at (x, y), width x height window pixels, at the
/// configuration the arm shows.
std::vector<Eigen::Vector2f> jointPixels(const AppState& state, float x, float y, float width, float height) {
  const FrameSet frames =
      linkFrames(state.open.results->document->robot, shownConfiguration(*state.open.results, state.view));
  std::vector<Eigen::Vector2f> pixels;
  for (std::size_t j = 0; j + 1 < frames.link.size(); ++j)
    pixels.push_back(viewportPixel(state.view.camera, frames.joint[j].translation(), x, y, width, height));
  return pixels;
}

/// With the Derivation pane shown, a click (no drag) on a joint of the arm shows that joint's
/// transform A_i there: the joint whose origin shows nearest the click, within 12 px a UI scale.
void pickJoint(AppState& state, float x, float y, float width, float height) {
  // A release that moved less than 3 points since the press: a click, not the end of an orbit.
  const float still = 3.0f * state.view.pixel_scale;
  if (!ImGui::IsMouseReleased(ImGuiMouseButton_Left) || ImGui::GetIO().MouseDragMaxDistanceSqr[0] > still * still)
    return;
  const Eigen::Vector2f mouse(ImGui::GetIO().MousePos.x, ImGui::GetIO().MousePos.y);
  float nearest = 12.0f * state.settings.ui_scale * state.view.pixel_scale;  // device pixels
  const std::vector<Eigen::Vector2f> joints = jointPixels(state, x, y, width, height);
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if ((joints[j] - mouse).norm() < nearest) {
      nearest = (joints[j] - mouse).norm();
      state.panels.derivation.show_joint = static_cast<int>(j);
    }
  }
}

/// Orbit with the left button (leaving a fixed view for the orbit camera), pan with the right or
/// middle one, zoom with the wheel about the point under the cursor (it stays under the cursor).
/// `pixel_scale`: device pixels per point, so that an orbit turns as far per inch on any screen.
void moveCamera(Camera& camera, float x, float y, float width, float height, float pixel_scale) {
  ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
    if (camera.view != ViewKind::Orbit) {
      camera.view = ViewKind::Orbit;
      camera.projection = Projection::Perspective;
    }
    const double radians_per_pixel = 0.01 / pixel_scale;
    camera.azimuth -= io.MouseDelta.x * radians_per_pixel;
    camera.elevation = std::clamp(camera.elevation + io.MouseDelta.y * radians_per_pixel, -1.5, 1.5);
  }
  const CameraPose pose = cameraPose(camera);
  const Eigen::Vector3d right = pose.forward.cross(pose.up);
  const double metres_per_pixel = 2.0 * camera.distance * std::tan(camera.fov_y / 2) / height;
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Right) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle))
    camera.target += metres_per_pixel * (-io.MouseDelta.x * right + io.MouseDelta.y * pose.up);
  if (io.MouseWheel != 0.0f) {
    const double distance = std::clamp(camera.distance * std::pow(0.9, io.MouseWheel), 0.05, 100.0);
    const Eigen::Vector2d offset(io.MousePos.x - x - width / 2.0, io.MousePos.y - y - height / 2.0);
    camera = zoomedAbout(camera, offset, height, distance / camera.distance);
  }
}

/// D shows or hides the D-H construction; while it is shown PageDown and PageUp (a presenter's
/// clicker) and the right and left arrows step its rows, and M switches its convention: what the
/// Robot panel does, in presentation mode too.
void constructionKeys(AppState& state) {
  if (state.panels.answerHidden()) return;  // the construction is the exercise's answer
  if (!ImGui::GetIO().KeyCtrl && ImGui::IsKeyPressed('D', false)) showConstruction(state, !state.view.construction);
  if (!state.view.construction || state.lesson) return;  // a lesson's steps take the arrows
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_PageDown), false) ||
      ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_RightArrow), false))
    stepConstruction(state, 1);
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_PageUp), false) ||
      ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_LeftArrow), false))
    stepConstruction(state, -1);
  if (!ImGui::GetIO().KeyCtrl && ImGui::IsKeyPressed('M', false)) switchConstructionConvention(state);
}

/// A lesson's keys: PageDown and PageUp (a presenter's clicker) step it from anywhere, the arrows
/// where no field has the keyboard (`free`), and B blanks the screen or brings it back.
void lessonKeys(AppState& state, bool free) {
  if (!state.lesson) return;
  // One step a press, never the key's repeat: a clicker held a moment long must not skip steps.
  const bool next = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_PageDown), false) ||
                    (free && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_RightArrow), false));
  const bool back = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_PageUp), false) ||
                    (free && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_LeftArrow), false));
  if (next || back) stepLesson(state, next ? 1 : -1);
  if (free && !ImGui::GetIO().KeyCtrl && ImGui::IsKeyPressed('B', false)) state.lesson->blank = !state.lesson->blank;
}

/// Keys 1-4 pick the view, space plays, P takes a screenshot, C shows one line of the caption or
/// all of it, Esc brings back a blanked screen or leaves the keys overlay or presentation mode, ?
/// shows the overlay, and the construction's and the lesson's keys (none of these while a panel
/// has the keyboard); from anywhere, PageDown and PageUp step a lesson, F1 shows the keys, F2, F3
/// and F4 hide and show the left panel, the right panel and the plots, F5 the derivation (not in an
/// exercise), F11 toggles presentation mode, Ctrl+Z / Ctrl+Shift+Z undo and redo document edits,
/// Ctrl+Q quits. The keys overlay (keysOverlay) lists the same.
void handleKeys(AppState& state) {
  ImGuiIO& io = ImGui::GetIO();
  Camera& camera = state.view.camera;
  if (!io.WantCaptureKeyboard) {
    for (std::size_t k = 0; k < kViewKindNames.size(); ++k) {  // keys 1, 2, 3, 4 in the table's order
      if (ImGui::IsKeyPressed('1' + static_cast<int>(k), false)) {
        camera.view = kViewKindNames.entries[k].first;
        camera.projection = defaultProjection(camera.view);
      }
    }
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space), false) && state.open.results->run) {
      state.view.playing = !state.view.playing;
      state.view.jogging = false;
    }
    if (!io.KeyCtrl && ImGui::IsKeyPressed('P', false)) queueScreenshot(state, ActionKind::Screenshot);
    if (!io.KeyCtrl && ImGui::IsKeyPressed('C', false)) {
      CaptionStyle& caption = state.settings.caption;
      caption = caption == CaptionStyle::Compact ? CaptionStyle::Full : CaptionStyle::Compact;
    }
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) {
      if (state.lesson && state.lesson->blank)
        state.lesson->blank = false;
      else if (state.panels.keys_shown)
        state.panels.keys_shown = false;
      else
        state.presentation = false;
    }
    for (const ImWchar c : io.InputQueueCharacters)
      if (c == '?') state.panels.keys_shown = !state.panels.keys_shown;
    constructionKeys(state);
  }
  lessonKeys(state, !io.WantCaptureKeyboard);
  // Function keys from anywhere, even a text field: the GLFW backend indexes keys by GLFW's codes.
  if (ImGui::IsKeyPressed(GLFW_KEY_F1, false)) state.panels.keys_shown = !state.panels.keys_shown;
  PanesShown& shown = state.settings.shown;
  if (ImGui::IsKeyPressed(GLFW_KEY_F2, false)) shown.left = !shown.left;
  if (ImGui::IsKeyPressed(GLFW_KEY_F3, false)) shown.right = !shown.right;
  if (ImGui::IsKeyPressed(GLFW_KEY_F4, false)) shown.plots = !shown.plots;
  if (ImGui::IsKeyPressed(GLFW_KEY_F5, false) && !state.panels.answerHidden())
    state.derivationShown() = !state.derivationShown();
  if (ImGui::IsKeyPressed(GLFW_KEY_F11, false)) state.presentation = !state.presentation;
  // Ctrl+Z is taken from a text field too: ImGui's own undo there covers only the text being typed.
  if (io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Z), false))
    state.queue(io.KeyShift ? ActionKind::Redo : ActionKind::Undo);
  if (io.KeyCtrl && ImGui::IsKeyPressed('Q', false)) state.quit = true;
}

}  // namespace

void AppFrame::handleViewportInput(AppState& state, float x, float y, float width, float height) {
  ImGuiIO& io = ImGui::GetIO();
  if (state.hooks.record_places) {
    state.hooks.places["view"] = {x, y, x + width, y + height};
    if (state.open.draft.motion) {
      const auto& waypoints = state.open.draft.motion->plan.waypoints;
      for (std::size_t i = 0; i < waypoints.size(); ++i) {
        const Eigen::Vector2f at = viewportPixel(state.view.camera, waypoints[i], x, y, width, height);
        state.hooks.places["waypoint P" + std::to_string(i)] = {at.x(), at.y(), at.x(), at.y()};
      }
      // A pixel where the origin shows: the window test Shift+clicks around it to add waypoints.
      const Eigen::Vector2f origin = viewportPixel(state.view.camera, Eigen::Vector3d::Zero(), x, y, width, height);
      state.hooks.places["view origin"] = {origin.x(), origin.y(), origin.x(), origin.y()};
    }
    // Where each joint shows: a click there picks it for the Derivation pane.
    const std::vector<Eigen::Vector2f> joints = jointPixels(state, x, y, width, height);
    for (std::size_t j = 0; j < joints.size(); ++j)
      state.hooks.places["joint " + std::to_string(j + 1)] = {joints[j].x(), joints[j].y(), joints[j].x(),
                                                              joints[j].y()};
  }
  const bool inside =
      io.MousePos.x >= x && io.MousePos.x < x + width && io.MousePos.y >= y && io.MousePos.y < y + height;
  const bool mouse_here = !io.WantCaptureMouse && inside;
  bool dragging = false;
  if (mouse_here && state.view.camera.view != ViewKind::Orbit && state.open.draft.motion)
    dragging = dragWaypoints(state, x, y, width, height);
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) state.panels.dragged.reset();
  // A click in the view takes the keyboard back from the panels (view keys, space to play).
  if (mouse_here && (ImGui::IsMouseClicked(ImGuiMouseButton_Left) || ImGui::IsMouseClicked(ImGuiMouseButton_Right)))
    ImGui::SetWindowFocus(nullptr);
  if (mouse_here && !dragging) moveCamera(state.view.camera, x, y, width, height, state.view.pixel_scale);
  if (mouse_here && state.derivationShown() && !state.panels.answerHidden()) pickJoint(state, x, y, width, height);
  handleKeys(state);
}

void AppFrame::drawViewport(AppState& state, int x, int y, int width, int height) {
  if (width < 16 || height < 16) {  // a window shrunk to nothing: no picture, so none waits to be drawn
    draft_shown_ = false;
    return;
  }
  if (!state.ready()) {  // a newly loaded document's results are not in: the last picture stays
    if (viewport_target_ && viewport_target_->width() == width && viewport_target_->height() == height)
      (draft_shown_ ? *draft_target_ : *viewport_target_).copyResolvedInto(platform_.framebufferObject(), x, y);
    return;
  }
  if (!viewport_target_ || viewport_target_->width() != width || viewport_target_->height() != height) {
    viewport_target_ = std::make_unique<OffscreenTarget>(width, height, 4);
    draft_target_ = std::make_unique<OffscreenTarget>(width, height, 1);
    drawn_ = ViewKey{};
    draft_warm_ = false;
  }
  const ViewState& view = state.view;
  const ViewKey key{state.open.results->stamp,
                    state.open.results->document->stamps.loaded,
                    view.camera,
                    view.time,
                    view.jogging,
                    view.jogging ? view.pose : Eigen::VectorXd(),
                    view.target ? view.target->matrix() : Eigen::Matrix4d::Zero(),
                    view.text_scale,
                    view.pixel_scale,
                    view.dark,
                    view.picture,
                    view.highlight,
                    view.construction,
                    view.ghost,
                    view.answer_hidden,
                    width,
                    height};
  // A draft when something other than the time changed in the scene already shown (an edit's
  // results, the camera, the jog pose); a newly loaded scene is drawn in full at once.
  ViewKey same_time = drawn_;
  same_time.time = key.time;
  const bool changed = !(key == drawn_);
  const bool draft = changed && drawn_.loaded == key.loaded && !(key == same_time);
  // The antialiased picture replaces a draft once the view holds still and no recompute is under
  // way (between a drag's results the view holds still for a frame or two: that is no pause).
  const bool settled = !changed && draft_shown_ && !state.open.worker.busy() && state.pending.empty();
  if (changed || settled) {
    const Scene scene = frameScene(*state.open.results, view, draft ? SceneDetail::Preview : SceneDetail::Full);
    if (!draft_warm_) {  // the rasteriser compiles its single-sample variants now, not in the first drag
      draft_target_->bind();
      renderer_.draw(scene, width, height);
      draft_warm_ = true;
    }
    OffscreenTarget& target = draft ? *draft_target_ : *viewport_target_;
    target.bind();
    renderer_.draw(scene, width, height);
    target.resolve();
    drawn_ = key;
    draft_shown_ = draft;
  }
  (draft_shown_ ? *draft_target_ : *viewport_target_).copyResolvedInto(platform_.framebufferObject(), x, y);
}

void AppFrame::drawPanels(AppState& state, const PaneLayout& panes, const PaneRequest& request) {
  if (panes.left.width > 0.0f) {
    fixedWindow("Robot, jog, pose", panes.left);
    if (state.lesson) section("Lesson", true, lessonSection, state);
    section("Robot", true, robotPanel, state);
    section("Jog", true, jogPanel, state);
    section("Pose & Jacobian", false, posePanel, state);
    section("Make a lesson", false, makeLessonSection, state);
    endFixedWindow();
  }
  if (panes.right.width > 0.0f) {
    fixedWindow("CLIK, path, view", panes.right);
    section("CLIK", true, clikPanel, state);
    section("Path", false, pathPanel, state);
    section("Workspace & view", true, workspacePanel, state);
    endFixedWindow();
  }
  if (panes.plots.height > 0.0f) {
    fixedWindow("Plots", panes.plots, ImGuiWindowFlags_NoTitleBar);  // its tabs say what it is
    transportAndPlots(state);
    endFixedWindow();
  }
  state.view.highlight.reset();  // the Derivation pane lights a joint while the mouse is on it
  if (panes.derivation.width > 0.0f) {
    fixedWindow("Derivation", panes.derivation, ImGuiWindowFlags_HorizontalScrollbar);
    derivationPanel(state);
    endFixedWindow();
  }
  lessonBar(state, panes.view);
  if (state.panels.keys_shown) keysOverlay(state, panes.view);
  const PaneBox* splitters[3] = {&panes.left_splitter, &panes.right_splitter, &panes.plots_splitter};
  for (int k = 0; k < 3; ++k) {
    const std::string id = "##splitter" + std::to_string(k);
    if (const std::optional<float> at = splitter(id.c_str(), *splitters[k], k < 2))
      state.settings.panes = movedSplitter(state.settings.panes, k, *at, request);
  }
  blankScreen(state);  // over everything, the status line too
}

void AppFrame::drawStatusLine(AppState& state, const PaneBox& box) {
  ImGui::SetNextWindowPos(ImVec2(box.x, box.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(box.width, box.height), ImGuiCond_Always);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(ImGui::GetStyle().WindowPadding.x, 0.0f));
  ImGui::Begin("status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoScrollbar);
  if (state.hooks.show_timings) {
    ImGui::TextDisabled("frame %5.1f ms | results %5.1f ms |", frame_ms_, state.open.worker.lastComputeMs());
    ImGui::SameLine();
  }
  // What the views show lags the document while the worker computes: said, never hidden.
  if (state.open.worker.busy()) {
    ImGui::TextDisabled("recomputing...");
    ImGui::SameLine();
  }
  if (state.status_severity == Severity::Info)
    ImGui::TextUnformatted(state.status.c_str());
  else
    ImGui::TextColored(severityColour(state.status_severity, state.settings.light_theme), "%s", state.status.c_str());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", state.status.c_str());
  ImGui::End();
  ImGui::PopStyleVar();
}

Image AppFrame::screenshot(ActionKind kind) const {
  if (kind == ActionKind::ViewScreenshot)
    return cropped(capture(), view_pixels_[0], view_pixels_[1], view_pixels_[2], view_pixels_[3]);
  return capture();
}

void AppFrame::writeFrameExports(AppState& state) {
  for (auto it = state.pending.begin(); it != state.pending.end();) {
    const ActionKind kind = it->kind;
    if (kind == ActionKind::PlotPng || kind == ActionKind::PlotSvg || kind == ActionKind::PlotCsv) {
      writePlotExport(state, kind, it->text);
      it = state.pending.erase(it);
      continue;
    }
    if (kind == ActionKind::FormulaPng || kind == ActionKind::FormulaSvg) {
      writeFormulaExport(state, kind, it->text);
      it = state.pending.erase(it);
      continue;
    }
    if (!isFrameExport(kind)) {
      ++it;
      continue;
    }
    try {
      writePng(screenshot(kind), it->text);
      state.say(std::string("wrote ") + (kind == ActionKind::Screenshot ? "a screenshot" : "the 3-D view") + " to " +
                it->text);
    } catch (const std::exception& e) {
      state.say(e.what(), Severity::Error);
    }
    it = state.pending.erase(it);
  }
}

void AppFrame::followSettings(AppState& state) {
  if (state.settings.ui_scale != applied_scale_ ||
      state.settings.light_theme != applied_light_) {  // chosen in the View panel
    imgui_.setStyle(state.settings.ui_scale, state.settings.light_theme);
    applied_scale_ = state.settings.ui_scale;
    applied_light_ = state.settings.light_theme;
  }
  // Text sizes are in pixels: the UI scale times the monitor's content scale.
  state.view.text_scale =
      state.settings.ui_scale * imgui_.contentScale() * (state.presentation ? kPresentationTextScale : 1.0f);
  state.view.pixel_scale = imgui_.contentScale();
  state.view.dark = !state.settings.light_theme;
  // A lesson's bar says the step's title, caption and construction row: the view's own caption is off.
  state.view.caption = state.lesson ? CaptionStyle::Off : state.settings.caption;
  state.view.caption_corner = state.settings.caption_corner;
  if (state.presentation != applied_presentation_) {  // F11 or --fullscreen
    platform_.setFullscreen(state.presentation);
    applied_presentation_ = state.presentation;
  }
}

void AppFrame::composeFramebuffer(AppState& state, const PaneLayout& panes, FramebufferSize size) {
  platform_.beginFrame();
  glViewport(0, 0, size.width, size.height);
  const ImVec4 panel = ImGui::GetStyleColorVec4(ImGuiCol_WindowBg);  // the theme's, under the splitters
  glClearColor(panel.x, panel.y, panel.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  const ImGuiIO& io = ImGui::GetIO();
  const float sx = io.DisplayFramebufferScale.x, sy = io.DisplayFramebufferScale.y;
  const int view_x = static_cast<int>(std::lround(panes.view.x * sx));
  const int view_w = static_cast<int>(std::lround(panes.view.width * sx));
  const int view_h = static_cast<int>(std::lround(panes.view.height * sy));
  drawViewport(state, view_x, size.height - static_cast<int>(std::lround(panes.view.y * sy)) - view_h, view_w, view_h);
  view_pixels_ = {view_x, static_cast<int>(std::lround(panes.view.y * sy)), view_w, view_h};
  glViewport(0, 0, size.width, size.height);
}

void AppFrame::frame(AppState& state, double dt) {
  const auto start = std::chrono::steady_clock::now();
  seen_results_ = state.open.worker.published();  // what this frame can show
  seen_sheet_ = state.open.derivations.published();
  const FramebufferSize size = platform_.framebufferSize();
  bool frame_open = false;
  try {
    followSettings(state);
    imgui_.newFrame(size.width, size.height, dt);
    frame_open = true;
    if (const auto missing = imgui_.typedMissingGlyph())
      state.say("typed " + missingGlyphNotice(*missing), Severity::Warning);
    ImGuiIO& io = ImGui::GetIO();
    const PaneBox before =
        layoutPanes(state.settings.panes, paneRequest(state, io.DisplaySize.x, io.DisplaySize.y)).view;
    state.view_height = before.height * io.DisplayFramebufferScale.y;
    applyPending(state, before.width / before.height);
    // Laid out after the actions: a load may add or drop the run, and with it the plot pane.
    const PaneRequest request = paneRequest(state, io.DisplaySize.x, io.DisplaySize.y);
    const PaneLayout panes = layoutPanes(state.settings.panes, request);
    if (!state.open.results) {  // the first results of the first document are not in yet
      drawStatusLine(state, panes.status);
      frame_open = false;
      imgui_.render();
      return;
    }
    if (state.view.playing) {
      const double duration = documentDuration(*state.open.results->document);
      state.view.time = std::min(state.view.time + dt * state.view.speed, duration);
      if (state.view.time >= duration) state.view.playing = false;
    }
    // Until a newly loaded document's results are in, the previous picture stays and the panels wait.
    if (state.ready()) drawPanels(state, panes, request);
    drawStatusLine(state, panes.status);
    if (state.ready()) handleViewportInput(state, panes.view.x, panes.view.y, panes.view.width, panes.view.height);

    composeFramebuffer(state, panes, size);
    frame_open = false;
    imgui_.render();
    writeFrameExports(state);  // of this very frame
  } catch (const std::exception& e) {
    state.say(std::string("frame: ") + e.what(), Severity::Error);
    if (frame_open) ImGui::EndFrame();  // the panels were all closed: only the drawing failed
  }
  const double ms = millisecondsSince(start);
  frame_ms_ = frame_ms_ == 0.0 ? ms : 0.9 * frame_ms_ + 0.1 * ms;
}

double AppFrame::secondsUntilChange(const AppState& state) const {
  // Busy first, then what was published: a worker publishes its result and stops being busy under
  // one lock, so a result finished between the two reads is seen by the second. A worker that
  // wakes the window when done needs no frames meanwhile (the picture waits for its result).
  const ResultsWorker& results = state.open.worker;
  const DerivationWorker& derivations = state.open.derivations;
  const bool results_busy = results.busy();
  const bool results_due = results_busy && results.wakesWhenDone();
  const bool polled = (results_busy && !results_due) || (derivations.busy() && !derivations.wakesWhenDone()) ||
                      state.panels.jog_solver.busy();
  // A result finished after the frame began is not shown yet, though no worker is busy.
  const bool unseen = results.published() != seen_results_ || derivations.published() != seen_sheet_;
  // A draft gives way to the antialiased picture once no recompute is under way.
  const bool draft_waits = draft_shown_ && !results_due;
  const bool changing = polled || unseen || draft_waits || state.view.playing || !state.pending.empty() ||
                        !state.ready() || imgui_.sawInput();
  if (changing) return 0.0;
  // Its step is taken by the frame that draws the Robot panel's construction (none while collapsed).
  const PanelState::ConstructionPlay& play = state.panels.construction_play;
  if (play.playing && play.next_at > ImGui::GetTime()) return play.next_at - ImGui::GetTime();
  return std::numeric_limits<double>::infinity();
}

Image AppFrame::capture() const {
  const FramebufferSize size = platform_.framebufferSize();
  return readFramebuffer(platform_.framebufferObject(), size.width, size.height);
}

}  // namespace kinelab
