// "Make a lesson": the lesson being made, step by step from the view, with its steps to move and
// delete, saved as a lesson file and presented from it.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <optional>
#include <tuple>

#include "lesson_authoring.hpp"
#include "panels.hpp"
#include "widgets.hpp"

namespace kinelab {
namespace {

/// The lesson being made's steps, each to move up or down or delete; the edit asked for is made
/// after the list is drawn.
void draftSteps(AppState& state) {
  const std::vector<LessonStep>& steps = state.panels.lesson_draft.lesson.steps;
  std::optional<std::pair<std::size_t, int>> edit;  // the step and by how much; 0: delete it
  for (std::size_t k = 0; k < steps.size(); ++k) {
    ImGui::PushID(static_cast<int>(k));
    for (const auto& [text, by, tip] :
         {std::tuple{"^", -1, "move it up"}, std::tuple{"v", 1, "move it down"}, std::tuple{"x", 0, "delete it"}}) {
      if (ImGui::SmallButton(text)) edit = {k, by};
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip);
      ImGui::SameLine();
    }
    ImGui::Text("%zu. %s  (%s)", k + 1, steps[k].title.c_str(), steps[k].subject.c_str());
    ImGui::PopID();
  }
  markItem(state, "lesson draft steps");
  if (edit && edit->second == 0) deleteDraftStep(state, edit->first);
  if (edit && edit->second != 0) moveDraftStep(state, edit->first, edit->second);
}

}  // namespace

void makeLessonSection(AppState& state) {
  PanelState::LessonDraft& draft = state.panels.lesson_draft;
  ImGui::InputTextWithHint("lesson", "the lesson's title", &draft.lesson.title);
  ImGui::InputTextWithHint("step title", "what the step shows, one line", &draft.step_title);
  markItem(state, "lesson step title");
  ImGui::InputTextMultiline("caption", &draft.caption, ImVec2(0, 3.0f * ImGui::GetTextLineHeightWithSpacing()));
  markItem(state, "lesson caption text");
  if (ImGui::Button("add this view as a step")) addStepHere(state);
  markItem(state, "lesson add step");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "the subject, its q (when jogged) or time, the camera's direction, the view items, the "
        "derivation step, the construction row and the plot tab shown now; $...$ in the caption is "
        "maths. Load another subject for the next step: the lesson stays");
  draftSteps(state);
  if (draft.lesson.steps.empty()) return;
  ImGui::InputTextWithHint("##lesson file", exportPath(state.panels.exports, "lesson", ".yaml").c_str(), &draft.file);
  markItem(state, "lesson file");
  if (ImGui::Button("save lesson")) saveDraftLesson(state);
  markItem(state, "lesson save");
  ImGui::SameLine();
  if (ImGui::Button("save and present it") && saveDraftLesson(state)) state.queue(ActionKind::Load, draft.file);
  markItem(state, "lesson present");
}

}  // namespace kinelab
