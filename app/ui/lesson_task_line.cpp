// A step's task in the lesson bar: the prompt, what the students answer with (the jog itself, a
// number, a D-H row, a choice of branch), and the check's verdict, which never gives away a
// number or a row (a branch, once predicted, is named).
#include <imgui.h>

#include <string>

#include "angles.hpp"
#include "imgui_layer.hpp"
#include "lesson_tasks.hpp"
#include "panels.hpp"
#include "widgets.hpp"

namespace kinelab {
namespace {

/// A number field `width` wide; `in_degrees` shows an angle (SI inside) in degrees. An answer
/// changed is an answer not yet checked: the verdict goes.
void numberField(AppState& state, const char* label, double& value, float width, bool in_degrees = false) {
  double shown = in_degrees ? radToDeg(value) : value;
  ImGui::SetNextItemWidth(width);
  if (ImGui::InputDouble(label, &shown, 0.0, 0.0, "%.4g")) {
    value = in_degrees ? degToRad(shown) : shown;
    state.lesson->task.verdict.reset();
  }
  markItem(state, std::string("task ") + (label[0] == '#' ? label + 2 : label));
  ImGui::SameLine();
}

bool checkButton(AppState& state) {
  const bool pressed = ImGui::SmallButton("check");
  markItem(state, "task check");
  return pressed;
}

/// The question asked from the step's own configuration (as `kinelab lesson` checks it), whatever
/// the students have jogged to since.
void branchChoice(AppState& state, const LessonStep& step, LessonRun::TaskAnswer& answer) {
  const BranchQuestion question = branchQuestion(state.open.document->robot, step);
  // A list to choose from, one line high whatever the count (a spherical wrist has eight).
  const bool chosen = answer.branch >= 0 && answer.branch < static_cast<int>(question.names.size());
  ImGui::SetNextItemWidth(18.0f * ImGui::GetFontSize());
  if (ImGui::BeginCombo("##branch",
                        chosen ? question.names[static_cast<std::size_t>(answer.branch)].c_str() : "your prediction")) {
    for (std::size_t i = 0; i < question.names.size(); ++i)
      if (ImGui::Selectable(question.names[i].c_str(), answer.branch == static_cast<int>(i))) {
        answer.branch = static_cast<int>(i);
        answer.verdict.reset();
      }
    ImGui::EndCombo();
  }
  markItem(state, "task branch");
  ImGui::SameLine();
  if (checkButton(state) && answer.branch >= 0) answer.verdict = branchVerdict(question, answer.branch);
}

}  // namespace

void lessonTaskLine(AppState& state) {
  LessonRun& run = *state.lesson;
  const std::optional<LessonTask>& task = run.lesson->steps[run.step].task;
  if (!task || !state.ready()) return;
  ImFont* font = state.presentation ? largeFont() : ImGui::GetFont();  // read from the back row, as the caption
  ImGui::PushFont(font);
  ImGui::TextWrapped("task: %s", task->prompt.c_str());
  ImGui::PopFont();
  markItem(state, "task prompt");
  LessonRun::TaskAnswer& answer = run.task;
  const Robot& robot = state.open.document->robot;
  const float field = 6.0f * ImGui::GetFontSize();
  switch (task->kind) {
    case TaskKind::Reach:  // checked as the students jog
      answer.verdict = reachVerdict(robot, *task, shownConfiguration(state));
      break;
    case TaskKind::Number:
      numberField(state, "##number", answer.number, field);
      if (checkButton(state)) answer.verdict = numberVerdict(*task, answer.number);
      break;
    case TaskKind::DhRow:
      if (robot.dh())
        ImGui::TextDisabled("row %d, %s convention; the joint's own variable is given as its offset", task->row,
                            dhConventionName(robot.dh()->convention));
      numberField(state, "a m", answer.row.a, field);
      numberField(state, "alpha deg", answer.row.alpha, field, true);
      ImGui::NewLine();  // two to a line: the bar may be half the window beside a derivation
      numberField(state, "d m", answer.row.d, field);
      numberField(state, "theta deg", answer.row.theta, field, true);
      if (checkButton(state)) answer.verdict = dhRowVerdict(robot, *task, answer.row);
      break;
    case TaskKind::Branch: branchChoice(state, run.lesson->steps[run.step], answer); break;
  }
  if (!answer.verdict) return;
  const ImVec4 colour =
      answer.verdict->right ? ImVec4(0.1f, 0.55f, 0.2f, 1.0f) : ImGui::GetStyleColorVec4(ImGuiCol_Text);
  ImGui::PushFont(font);
  ImGui::TextColored(colour, "%s", answer.verdict->text.c_str());
  ImGui::PopFont();
  markItem(state, "task verdict");
}

}  // namespace kinelab
