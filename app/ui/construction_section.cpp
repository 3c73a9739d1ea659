// The Robot panel's D-H construction: shown in the 3-D view or not, the convention, the row shown
// (previous, next, or playing through one row every few seconds), and the row's sentence; and a
// student's table checked against the robot, their frames drawn where they differ.
#include <imgui.h>
#include <imgui_stdlib.h>

#include "dh_check.hpp"
#include "frame_scene.hpp"
#include "panels.hpp"
#include "robot_file.hpp"
#include "widgets.hpp"

namespace kinelab {
namespace {

constexpr double kSecondsPerStep = 4.0;  // time to read a sentence aloud and look at the picture

/// Previous, next and play; play wraps from the last row to the first.
void stepButtons(AppState& state, ViewState::Construction& shown, int rows) {
  PanelState::ConstructionPlay& play = state.panels.construction_play;
  if (ImGui::ArrowButton("##previous row", ImGuiDir_Left) && shown.step > 1) --shown.step;
  markItem(state, "construction previous");
  ImGui::SameLine();
  if (ImGui::ArrowButton("##next row", ImGuiDir_Right) && shown.step < rows) ++shown.step;
  markItem(state, "construction next");
  ImGui::SameLine();
  ImGui::Text("row %d of %d", shown.step, rows);
  ImGui::SameLine();
  if (ImGui::Checkbox("play", &play.playing)) play.next_at = ImGui::GetTime() + kSecondsPerStep;
  markItem(state, "construction play");
  if (play.playing && ImGui::GetTime() >= play.next_at) {
    shown.step = shown.step % rows + 1;
    play.next_at = ImGui::GetTime() + kSecondsPerStep;
  }
}

/// The student's file checked against the robot: the verdict for the panel, their frames from the
/// first that differs drawn as ghosts.
void checkStudent(AppState& state) {
  PanelState& p = state.panels;
  state.view.ghost.reset();
  try {
    const DhCheckResult r = checkDhTable(loadStudentTable(p.student_file), state.open.document->robot);
    p.student_correct = r.correct;
    p.student_checked_robot = state.open.document->stamps.robot;
    p.student_verdict = std::string(r.correct ? "correct: " : "wrong: ") + r.message;
    if (!r.correct && r.checked && r.first_wrong_row)
      state.view.ghost = ViewState::Ghost{r.checked, *r.first_wrong_row};
  } catch (const std::exception& e) {
    p.student_correct = false;
    p.student_verdict = e.what();
    p.student_checked_robot = state.open.document->stamps.robot;
  }
}

/// A student's table typed as a path, checked on Enter or "check"; the verdict under it.
void studentCheck(AppState& state) {
  PanelState& p = state.panels;
  if (p.student_checked_robot != state.open.document->stamps.robot) {  // another robot, or an edit
    p.student_verdict.clear();
    state.view.ghost.reset();
  }
  ImGui::SetNextItemWidth(-ImGui::CalcTextSize("check").x - 3.0f * ImGui::GetStyle().FramePadding.x);
  bool check = ImGui::InputTextWithHint("##student", "student's table (robot file)", &p.student_file,
                                        ImGuiInputTextFlags_EnterReturnsTrue);
  markItem(state, "student file");
  ImGui::SameLine();
  check |= ImGui::SmallButton("check");
  markItem(state, "student check");
  if (check) checkStudent(state);
  if (p.student_verdict.empty()) return;
  ImGui::PushStyleColor(ImGuiCol_Text, p.student_correct ? IM_COL32(0, 130, 0, 255) : IM_COL32(200, 0, 0, 255));
  ImGui::TextWrapped("%s", p.student_verdict.c_str());
  ImGui::PopStyleColor();
  markItem(state, "student verdict");
  if (state.view.ghost) hint("their frames from the first that differs are drawn pale, labelled 1', 2', ...");
}

}  // namespace

void constructionSection(AppState& state) {
  const Robot& robot = state.open.document->robot;
  std::optional<ViewState::Construction>& shown = state.view.construction;
  bool on = shown.has_value();
  if (ImGui::Checkbox("D-H construction", &on)) {
    const DhConvention own = robot.dh() ? robot.dh()->convention : DhConvention::Standard;
    shown = on ? std::optional(ViewState::Construction{1, own}) : std::nullopt;
  }
  markItem(state, "construction shown");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "the table's frames built one row at a time in the 3-D view: its axes, their normal, a, d, theta, alpha");
  studentCheck(state);
  if (!shown) return;
  if (shown->step > robot.dof()) shown->step = 1;  // another robot was loaded
  int convention = shown->convention == DhConvention::Standard ? 0 : 1;
  bool picked = ImGui::RadioButton("standard##construction", &convention, 0);
  ImGui::SameLine();
  picked |= ImGui::RadioButton("modified##construction", &convention, 1);
  markItem(state, "construction modified");
  if (picked) shown->convention = convention == 0 ? DhConvention::Standard : DhConvention::Modified;
  stepButtons(state, *shown, robot.dof());
  shown->rule = state.panels.dh_sign_rule;  // the derived table the panel shows, and lights a row of
  try {
    const std::vector<DhConstructionStep> steps = constructionSteps(robot, *shown, shownConfiguration(state));
    ImGui::TextWrapped("%s", steps[static_cast<std::size_t>(shown->step - 1)].sentence.c_str());
  } catch (const std::exception& e) {  // a table that does not derive: say why, draw nothing
    ImGui::TextWrapped("no construction: %s", e.what());
  }
  markItem(state, "construction sentence");
  if (!robot.dh() || robot.dh()->convention != shown->convention)
    hint(robot.dh() ? "(the robot's table moved into this convention)"
                    : "(the table derived by common normals, as kinelab convert derives it)");
}

}  // namespace kinelab
