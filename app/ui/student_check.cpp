// A student's D-H table checked against the robot shown: typed into a copy of the D-H table, or
// given as a robot file. The verdict goes under it, and their frames from the first that differs
// are drawn pale over the arm. An exercise hides the robot's own table until "show the answer".
#include <imgui.h>
#include <imgui_stdlib.h>

#include <functional>
#include <stdexcept>

#include "angles.hpp"
#include "dh_check.hpp"
#include "panels.hpp"
#include "robot_file.hpp"
#include "widgets.hpp"

namespace kinelab {
namespace {

/// The check of `student()` against the robot: the verdict for the panel, and the student's frames
/// from the first that differs as ghosts. A file that does not read is the verdict too.
void check(AppState& state, const std::function<StudentTable()>& student) {
  PanelState& p = state.panels;
  state.view.ghost.reset();
  p.student_checked_robot = state.open.document->stamps.robot;
  try {
    const DhCheckResult r = checkDhTable(student(), state.open.document->robot);
    p.student_correct = r.correct;
    p.student_verdict =
        p.answerHidden() ? exerciseVerdict(r) : std::string(r.correct ? "correct: " : "wrong: ") + r.message;
    if (!r.correct && r.checked && r.first_wrong_row)
      state.view.ghost = ViewState::Ghost{r.checked, *r.first_wrong_row};
  } catch (const std::exception& e) {
    p.student_correct = false;
    p.student_verdict = e.what();
  }
}

/// A row per joint, all zero, typed as the robot's joints are: what a student starts from.
void clearTypedTable(AppState& state) {
  PanelState::TypedTable& typed = state.panels.typed_table;
  typed.loaded = state.open.document->stamps.loaded;
  typed.rows.assign(static_cast<std::size_t>(state.open.document->robot.dof()), DhRow{});
  typed.types.clear();
  for (const Joint& joint : state.open.document->robot.joints()) typed.types.push_back(joint.type);
}

/// The typed table's rows: the row's number (its joint's name on hover), type (R or P), a, alpha,
/// d, theta, in m and deg. Numbers, not names, so that the cells fit a narrow panel.
void typedRows(AppState& state) {
  PanelState::TypedTable& typed = state.panels.typed_table;
  const ImGuiTableFlags flags =
      ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_ScrollX;
  const ImGuiStyle& style = ImGui::GetStyle();
  const float row_height = ImGui::GetFrameHeight() + 2.0f * style.CellPadding.y;
  const float height = row_height * static_cast<float>(typed.rows.size() + 1) + style.ScrollbarSize + 2.0f;
  if (!ImGui::BeginTable("your dh", 6, flags, ImVec2(0.0f, height))) return;
  const float number = ImGui::CalcTextSize("-0.0203").x + 2.0f * style.FramePadding.x;
  ImGui::TableSetupColumn("row");
  ImGui::TableSetupColumn("type", ImGuiTableColumnFlags_WidthFixed,
                          std::max(ImGui::CalcTextSize("type").x,
                                   ImGui::CalcTextSize("P").x + ImGui::GetFrameHeight() + 2.0f * style.FramePadding.x));
  for (const char* heading : {"a m", "α deg", "d m", "θ deg"})
    ImGui::TableSetupColumn(heading, ImGuiTableColumnFlags_WidthFixed,
                            std::max(number, ImGui::CalcTextSize(heading).x));
  ImGui::TableSetupScrollFreeze(1, 0);
  ImGui::TableHeadersRow();
  const std::vector<Joint>& joints = state.open.document->robot.joints();
  for (std::size_t i = 0; i < typed.rows.size(); ++i) {
    DhRow& row = typed.rows[i];
    ImGui::TableNextRow();
    ImGui::PushID(static_cast<int>(i));
    ImGui::TableNextColumn();
    ImGui::Text("%zu", i + 1);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("joint %s", joints[i].name.c_str());
    ImGui::TableNextColumn();
    int type = typed.types[i] == JointType::Revolute ? 0 : 1;
    ImGui::SetNextItemWidth(-1);
    if (ImGui::Combo("##type", &type, "R\0P\0"))
      typed.types[i] = type == 0 ? JointType::Revolute : JointType::Prismatic;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("R revolute (theta is the joint's), P prismatic (d is the joint's)");
    cell("##a", row.a, 1.0);
    markItem(state, "your " + joints[i].name + " a");
    cell("##alpha", row.alpha, kDegreesPerRadian);
    markItem(state, "your " + joints[i].name + " alpha");
    cell("##d", row.d, 1.0);
    cell("##theta", row.theta, kDegreesPerRadian);
    ImGui::PopID();
  }
  ImGui::EndTable();
}

/// The student's table typed: the convention, the rows, "check" and "clear".
void typedTable(AppState& state) {
  PanelState::TypedTable& typed = state.panels.typed_table;
  if (typed.loaded != state.open.document->stamps.loaded) clearTypedTable(state);
  for (const DhConvention c : {DhConvention::Standard, DhConvention::Modified}) {
    if (c == DhConvention::Modified) ImGui::SameLine();
    const std::string label = std::string(dhConventionName(c)) + "##your convention";
    if (ImGui::RadioButton(label.c_str(), typed.convention == c)) typed.convention = c;
  }
  typedRows(state);
  hint("a revolute row's theta and a prismatic row's d are the offsets, the joint's value at q = 0");
  if (ImGui::Button("check my table")) check(state, [&] { return typedStudentTable(state); });
  markItem(state, "your check");
  ImGui::SameLine();
  if (ImGui::Button("clear")) clearTypedTable(state);
}

/// A student's file by its path, checked on "check"; where the platform has a chooser (the page),
/// picked and checked at once.
void fileCheck(AppState& state) {
  PanelState& p = state.panels;
  if (p.pick_student_file) {
    if (ImGui::Button("check a student's file...")) p.pick_student_file();
    markItem(state, "student pick");
    return;
  }
  ImGui::SetNextItemWidth(-ImGui::CalcTextSize("check").x - 3.0f * ImGui::GetStyle().FramePadding.x);
  bool go = ImGui::InputTextWithHint("##student", "or a student's file (robot file)", &p.student_file,
                                     ImGuiInputTextFlags_EnterReturnsTrue);
  markItem(state, "student file");
  ImGui::SameLine();
  go |= ImGui::SmallButton("check");
  if (go) check(state, [&] { return loadStudentTable(p.student_file); });
  markItem(state, "student check");
}

/// The verdict of the last check, green or red, while it is about the robot shown.
void verdict(AppState& state) {
  PanelState& p = state.panels;
  if (p.student_checked_robot != state.open.document->stamps.robot) {  // another robot, or an edit
    p.student_verdict.clear();
    state.view.ghost.reset();
  }
  if (p.student_verdict.empty()) return;
  ImGui::PushStyleColor(ImGuiCol_Text, p.student_correct ? IM_COL32(0, 130, 0, 255) : IM_COL32(200, 0, 0, 255));
  ImGui::TextWrapped("%s", p.student_verdict.c_str());
  ImGui::PopStyleColor();
  markItem(state, "student verdict");
  if (state.view.ghost) hint("their frames from the first that differs are drawn pale, labelled 1', 2', ...");
}

/// The exercise's switch, what it asks, and "show the answer".
void exerciseLine(AppState& state) {
  PanelState::Exercise& exercise = state.panels.exercise;
  bool on = exercise.on;
  if (ImGui::Checkbox("exercise", &on)) setExercise(state, on);
  markItem(state, "exercise");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("hide the robot's D-H table, construction and derivation");
  if (!exercise.on) return;
  ImGui::SameLine();
  ImGui::BeginDisabled(exercise.answer_shown);
  if (ImGui::Button("show the answer")) {
    exercise.answer_shown = true;
    state.view.answer_hidden = false;
    showConstruction(state, true);
  }
  ImGui::EndDisabled();
  markItem(state, "show the answer");
  if (!exercise.answer_shown)
    ImGui::TextWrapped(
        "Write this robot's D-H table: jog its joints to see their axes, type the table below and check it.");
}

}  // namespace

std::string exerciseVerdict(const DhCheckResult& r) {
  if (r.correct)
    return r.equivalent_but_different ? "correct: an equivalent table (other free choices than the robot's)"
                                      : "correct";
  if (!r.first_wrong_row) return "wrong: (show the answer to see why)";
  const int row = *r.first_wrong_row;
  std::string where = row == 0 ? "the base" : "row " + std::to_string(row);
  if (r.parameter && *r.parameter != DhCheckParameter::Base && *r.parameter != DhCheckParameter::Tool)
    where += ", " + std::string(kDhCheckParameterNames.name(*r.parameter));
  return "wrong: " + where + " (its frame is drawn pale from there; the numbers stay hidden in the exercise)";
}

StudentTable typedStudentTable(const AppState& state) {
  const Robot& robot = state.open.document->robot;
  const PanelState::TypedTable& typed = state.panels.typed_table;
  std::vector<Joint> joints = robot.joints();
  if (typed.rows.size() != joints.size() || typed.types.size() != joints.size())
    throw std::invalid_argument("the typed table has " + std::to_string(typed.rows.size()) + " rows and " +
                                std::to_string(typed.types.size()) + " types for a robot of " +
                                std::to_string(joints.size()) + " joints");
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (typed.types[i] == joints[i].type) continue;
    joints[i].type = typed.types[i];
    joints[i].continuous = false;
  }
  return {Robot::fromDh({"your table", "", Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity(), {}},
                        std::move(joints), DhTable{typed.convention, typed.rows}),
          false, false};
}

void setExercise(AppState& state, bool on) {
  state.panels.exercise = {on, false};
  state.view.answer_hidden = on;
  if (!on) return;
  state.view.construction.reset();
  state.panels.student_verdict.clear();  // a verdict from before the exercise would tell its numbers
  state.view.ghost.reset();
}

void studentSection(AppState& state) {
  PanelState& p = state.panels;
  if (p.student_check_asked) {  // a file the page's picker brought
    p.student_check_asked = false;
    check(state, [&] { return loadStudentTable(p.student_file); });
  }
  exerciseLine(state);
  if (state.panels.answerHidden()) ImGui::SetNextItemOpen(true);  // the exercise is this table
  const bool open = ImGui::TreeNode("your table", "a student's table, checked");
  markItem(state, "your table");
  if (open) {
    typedTable(state);
    fileCheck(state);
    ImGui::TreePop();
  }
  verdict(state);
}

}  // namespace kinelab
