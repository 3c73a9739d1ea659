// The Robot panel's D-H construction: shown in the 3-D view or not, the convention, the row shown
// (previous, next, or playing through one row every few seconds), and the row's sentence.
#include <imgui.h>

#include "description_conversion.hpp"
#include "dh_construction.hpp"
#include "panels.hpp"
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
  if (!shown) return;
  if (shown->step > robot.dof()) shown->step = 1;  // another robot was loaded
  int convention = shown->convention == DhConvention::Standard ? 0 : 1;
  bool picked = ImGui::RadioButton("standard##construction", &convention, 0);
  ImGui::SameLine();
  picked |= ImGui::RadioButton("modified##construction", &convention, 1);
  markItem(state, "construction modified");
  if (picked) shown->convention = convention == 0 ? DhConvention::Standard : DhConvention::Modified;
  stepButtons(state, *shown, robot.dof());
  const Robot table = withPrimaryDescription(robot, DescriptionKind::DenavitHartenberg, shown->convention).robot;
  const std::vector<DhConstructionStep> steps = dhConstruction(table, shownConfiguration(state));
  ImGui::TextWrapped("%s", steps[static_cast<std::size_t>(shown->step - 1)].sentence.c_str());
  markItem(state, "construction sentence");
  if (!robot.dh() || robot.dh()->convention != shown->convention)
    hint(robot.dh() ? "(the robot's table moved into this convention)"
                    : "(the table derived by common normals, as kinelab convert derives it)");
}

}  // namespace kinelab
