// The Robot panel's D-H construction: shown in the 3-D view or not, the convention, the row shown
// (previous, next, or playing through one row every few seconds), and the row's sentence.
#include <imgui.h>

#include <algorithm>

#include "convention_comparison.hpp"
#include "frame_scene.hpp"
#include "panels.hpp"
#include "widgets.hpp"

namespace kinelab {
namespace {

constexpr double kSecondsPerStep = 4.0;  // time to read a sentence aloud and look at the picture

/// Previous, next and play; play wraps from the last row to the first.
void stepButtons(AppState& state, ViewState::Construction& shown, int rows) {
  PanelState::ConstructionPlay& play = state.panels.construction_play;
  if (ImGui::ArrowButton("##previous row", ImGuiDir_Left)) stepConstruction(state, -1);
  markItem(state, "construction previous");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the row before (PageUp or left arrow)");
  ImGui::SameLine();
  if (ImGui::ArrowButton("##next row", ImGuiDir_Right)) stepConstruction(state, 1);
  markItem(state, "construction next");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the next row (PageDown, a clicker's button, or right arrow)");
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

/// Both conventions: the two tables one above the other, and what differs between them.
void bothConventions(AppState& state, DhSignRule rule) {
  try {
    const ConventionComparison both = compareConventions(state.open.document->robot, rule);
    ImGui::TextUnformatted("standard (frames S0, S1, ...)");
    dhRowsTable("standard table", both.standard, 0);
    ImGui::TextUnformatted("modified (frames M0, M1, ..., pale)");
    dhRowsTable("modified table", both.modified, 0);
    for (const std::string& difference : both.differences) {  // wrapped at the panel's edge
      ImGui::Bullet();
      ImGui::TextWrapped("%s", difference.c_str());
    }
    markItem(state, "construction differences");
  } catch (const std::exception& e) {  // a table that does not derive: say why, draw nothing
    ImGui::TextWrapped("no tables: %s", e.what());
  }
}

}  // namespace

void showConstruction(AppState& state, bool on) {
  const Robot& robot = state.open.document->robot;
  const DhConvention own = robot.dh() ? robot.dh()->convention : DhConvention::Standard;
  state.view.construction =
      on ? std::optional(ViewState::Construction{1, own, state.panels.dh_sign_rule}) : std::nullopt;
  if (on && state.open.results) frameAll(state);  // the arm below the row's sentence in the caption
}

void stepConstruction(AppState& state, int by) {
  if (!state.view.construction) return;
  int& step = state.view.construction->step;
  step = std::clamp(step + by, 1, std::max(state.open.document->robot.dof(), 1));
}

void switchConstructionConvention(AppState& state) {
  if (!state.view.construction) return;
  ViewState::Construction& shown = *state.view.construction;
  if (shown.both) {
    shown.both = false;
    shown.convention = DhConvention::Standard;
  } else if (shown.convention == DhConvention::Standard) {
    shown.convention = DhConvention::Modified;
  } else {
    shown.both = true;
  }
}

void constructionSection(AppState& state) {
  const Robot& robot = state.open.document->robot;
  std::optional<ViewState::Construction>& shown = state.view.construction;
  bool on = shown.has_value();
  if (ImGui::Checkbox("D-H construction", &on)) showConstruction(state, on);
  markItem(state, "construction shown");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "the table's frames built one row at a time in the 3-D view: its axes, their normal, a, d, theta, "
        "alpha (D)");
  if (!shown) return;
  if (shown->step > robot.dof()) shown->step = 1;  // another robot was loaded
  shown->rule = state.panels.dh_sign_rule;         // the derived table the panel shows, and lights a row of
  int convention = shown->both ? 2 : shown->convention == DhConvention::Standard ? 0 : 1;
  bool picked = ImGui::RadioButton("standard##construction", &convention, 0);
  ImGui::SameLine();
  picked |= ImGui::RadioButton("modified##construction", &convention, 1);
  markItem(state, "construction modified");
  sameLineIfFits(checkboxWidth("both"));
  picked |= ImGui::RadioButton("both", &convention, 2);
  markItem(state, "construction both");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("both conventions' frames on the arm, both tables, and what differs");
  if (picked) {
    shown->both = convention == 2;
    if (!shown->both) shown->convention = convention == 0 ? DhConvention::Standard : DhConvention::Modified;
  }
  if (shown->both) return bothConventions(state, shown->rule);
  stepButtons(state, *shown, robot.dof());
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
