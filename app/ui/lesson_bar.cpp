// The lesson over the 3-D view: a bar along its bottom with the step indicator, previous and next,
// "reset step" and the list of steps to go to, and the step's caption with its maths typeset; the
// blank screen (B); and the Lesson panel's steps and presenter notes.
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "caption_text.hpp"
#include "frame_scene.hpp"
#include "imgui_layer.hpp"
#include "lesson_authoring.hpp"
#include "lesson_player.hpp"
#include "panels.hpp"
#include "widgets.hpp"

namespace kinelab {
namespace {

/// The step `by` steps on, shown from the next frame's start (as a load is): this frame's other
/// panels draw the step they began with.
void queueStep(AppState& state, int by) {
  if (const auto k = stepOn(*state.lesson, by)) state.queue(ActionKind::GoToStep, std::to_string(*k));
}

/// Previous, "step k of n: title", next, then "reset step" and the steps to go to.
void stepLine(AppState& state) {
  LessonRun& run = *state.lesson;
  const std::size_t n = run.lesson->steps.size();
  if (ImGui::ArrowButton("##previous step", ImGuiDir_Left)) queueStep(state, -1);
  markItem(state, "lesson previous");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the step before (PageUp, or the left arrow)");
  ImGui::SameLine();
  if (ImGui::ArrowButton("##next step", ImGuiDir_Right)) queueStep(state, 1);
  markItem(state, "lesson next");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the next step (PageDown, a clicker's button, or the right arrow)");
  ImGui::SameLine();
  ImGui::Text("step %zu of %zu: %s", run.step + 1, n, run.lesson->steps[run.step].title.c_str());
  markItem(state, "lesson step");
  ImGui::SameLine();
  if (ImGui::SmallButton("reset step")) state.queue(ActionKind::GoToStep, std::to_string(state.lesson->step));
  markItem(state, "lesson reset");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the step as the lesson has it: what was tried in it is undone");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(ImGui::GetFrameHeight());
  if (ImGui::BeginCombo("##go to step", "", ImGuiComboFlags_NoPreview)) {
    for (std::size_t k = 0; k < n; ++k) {
      const std::string label = std::to_string(k + 1) + ". " + run.lesson->steps[k].title;
      if (ImGui::Selectable(label.c_str(), k == run.step)) state.queue(ActionKind::GoToStep, std::to_string(k));
    }
    ImGui::EndCombo();
  }
  markItem(state, "lesson go to");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("go to a step");
}

/// The step's caption in `font`, laid out again when its text, size or width changes.
void caption(AppState& state, ImFont* font, float width) {
  LessonRun& run = *state.lesson;
  const std::string& text = run.lesson->steps[run.step].caption;
  if (text.empty()) return;
  if (run.caption.source != text || run.caption.px != font->FontSize || run.caption.wrap != width)
    run.caption = layCaption(text, font, width);
  const ImVec2 at = ImGui::GetCursorScreenPos();
  paintCaption(*ImGui::GetWindowDrawList(), run.caption, at.x, at.y, font, ImGui::GetColorU32(ImGuiCol_Text));
  ImGui::Dummy(ImVec2(run.caption.width, run.caption.height));
  markItem(state, "lesson caption");
}

/// The construction's row the step shows, said as the Robot panel says it (the view's caption,
/// which says it elsewhere, is off in a lesson).
void constructionRow(AppState& state) {
  const std::optional<ViewState::Construction>& shown = state.view.construction;
  if (!shown || shown->both) return;
  try {
    const std::vector<DhConstructionStep> steps =
        constructionSteps(state.open.document->robot, *shown, shownConfiguration(state));
    if (shown->step < 1 || shown->step > static_cast<int>(steps.size())) return;
    ImGui::TextWrapped("row %d (%s): %s", shown->step, dhConventionName(shown->convention),
                       steps[static_cast<std::size_t>(shown->step - 1)].sentence.c_str());
  } catch (const std::exception&) {  // no table derives: the Robot panel says why
  }
}

/// The camera frames the arm above the bar, `share` of the view's height, in the view the step's
/// panes leave: when a step's bar grows or shrinks (its caption is another length) or a pane comes
/// or goes (its derivation), the step is framed again, unless the camera was moved since it was framed.
void keepArmFramed(AppState& state, double share) {
  LessonRun& run = *state.lesson;
  const bool bar_changed = std::abs(share - state.view.reserved_bottom) >= 0.01;
  const bool view_changed = std::abs(state.view_aspect - run.framed_aspect) > 1e-3;
  if (!bar_changed && !view_changed) return;
  state.view.reserved_bottom = share;
  if (!state.ready() || !run.framed || !(state.view.camera == *run.framed)) return;
  frameAll(state);
  run.framed = state.view.camera;
  run.framed_aspect = state.view_aspect;
}

}  // namespace

void lessonBar(AppState& state, const PaneBox& view) {
  if (!state.lesson) {
    state.view.reserved_bottom = 0.0;
    return;
  }
  ImGui::SetNextWindowPos(ImVec2(view.x, view.y + view.height), ImGuiCond_Always, ImVec2(0.0f, 1.0f));
  ImGui::SetNextWindowSize(ImVec2(view.width, 0.0f), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("lesson", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoFocusOnAppearing);
  stepLine(state);
  ImFont* font = state.presentation ? largeFont() : ImGui::GetFont();
  caption(state, font, view.width - 2.0f * ImGui::GetStyle().WindowPadding.x);
  constructionRow(state);
  lessonTaskLine(state);
  keepArmFramed(state, ImGui::GetWindowHeight() / std::max(view.height, 1.0f));
  ImGui::End();
}

void blankScreen(AppState& state) {
  if (!state.lesson || !state.lesson->blank) return;
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  ImGui::GetForegroundDrawList()->AddRectFilled(ImVec2(0, 0), size, IM_COL32(0, 0, 0, 255));
}

void lessonSection(AppState& state) {
  LessonRun& run = *state.lesson;
  ImGui::TextWrapped("%s", run.lesson->title.c_str());
  for (std::size_t k = 0; k < run.lesson->steps.size(); ++k) {
    const std::string label = std::to_string(k + 1) + ". " + run.lesson->steps[k].title;
    if (ImGui::Selectable(label.c_str(), k == run.step)) state.queue(ActionKind::GoToStep, std::to_string(k));
  }
  markItem(state, "lesson steps");
  const std::string& notes = run.lesson->steps[run.step].notes;
  if (!notes.empty()) {
    ImGui::Separator();
    ImGui::TextWrapped("notes: %s", notes.c_str());
    markItem(state, "lesson notes");
  }
  if (ImGui::SmallButton("edit a copy")) editPresentedLesson(state);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("this lesson's steps into \"Make a lesson\", to change and save as a file");
  markItem(state, "lesson edit");
  ImGui::SameLine();
  if (ImGui::SmallButton("leave the lesson")) state.lesson.reset();
  markItem(state, "lesson leave");
  hint("PageDown, PageUp: the next and previous step; B: a blank screen");
}

}  // namespace kinelab
