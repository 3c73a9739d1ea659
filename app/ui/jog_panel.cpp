// Jog panel: a slider per joint within its limits, and Cartesian targets through IK: the closed-form
// branches (SCARA, spherical wrist) named and selectable, else the numerical solver, or the reason
// the target is unreachable. The target is drawn in the view as a ghost frame.
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "angles.hpp"
#include "forward_kinematics.hpp"
#include "number_range.hpp"
#include "orientation.hpp"
#include "rigid_transform.hpp"
#include "scara_ik.hpp"
#include "panels.hpp"
#include "widgets.hpp"

namespace kinelab {
namespace {

/// A branch's joint values, "q1 12.0°" or "d3 0.512 m", one text item each, flowing onto the next
/// line where the panel ends (wrapped text would break a number at its decimal point).
void jointValues(const Robot& robot, const Eigen::VectorXd& q) {
  char value[48];
  for (int j = 0; j < robot.dof(); ++j) {
    const Joint& joint = robot.joints()[j];
    const double shown = withoutNegativeZero(joint.isRevolute() ? radToDeg(q[j]) : q[j], joint.isRevolute() ? 1 : 3);
    std::snprintf(value, sizeof value, joint.isRevolute() ? "%s %.1f\u00B0" : "%s %.3f m", joint.name.c_str(), shown);
    if (j > 0) sameLineIfFits(ImGui::CalcTextSize(value).x);
    ImGui::TextUnformatted(value);
  }
}

/// One closed-form branch: a radio button, then the limits' verdict and its name wrapped beside it
/// (the verdict first, so it is never the part cut off), its joint values under it. A branch
/// outside the limits is greyed: only its "show it anyway" button applies it. True when picked.
bool branchRow(const Robot& robot, const IkBranch& branch, int k, AppState& state) {
  ImGui::PushID(k);
  ImGui::BeginDisabled(!branch.within_limits);
  bool picked = ImGui::RadioButton("##branch", &state.panels.ik_branch, k);
  markItem(state, "ik branch " + std::to_string(k));
  ImGui::SameLine();
  ImGui::TextWrapped("%s: %s", branch.within_limits ? "within limits" : "OUTSIDE limits", branch.name.c_str());
  ImGui::Indent();
  jointValues(robot, branch.q);
  ImGui::Unindent();
  ImGui::EndDisabled();
  if (picked) state.panels.ik_anyway = false;
  if (!branch.within_limits) {
    ImGui::Indent();
    if (ImGui::SmallButton("show it anyway (outside limits)")) {
      state.panels.ik_branch = k;
      state.panels.ik_anyway = true;
      picked = true;
    }
    ImGui::Unindent();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the arm goes there, its joints outside their limits drawn in red");
  }
  ImGui::PopID();
  return picked;
}

/// The target's fields; true when one changed.
bool targetEditors(AppState& state, bool scara) {
  JogTarget& target = state.panels.jog_target;
  bool changed = pointEditor("x y z m", target.position, 0.002f);
  markItem(state, "jog target");
  if (scara) {
    double heading = radToDeg(target.heading);
    if (numberFields("tool angle deg", &heading, 1, 0.5f, "%.1f")) {
      target.heading = degToRad(heading);
      changed = true;
    }
  } else {
    Eigen::Vector3d rpy = target.rpy * kDegreesPerRadian;
    if (numberFields("rpy deg", rpy.data(), 3, 0.5f, "%.1f")) {
      target.rpy = rpy / kDegreesPerRadian;
      changed = true;
    }
  }
  return changed;
}

/// Shows the branch list and moves the arm to the branch shown when something changed.
void closedFormJog(AppState& state, const IkBranches& ik, bool changed) {
  const Robot& robot = state.open.results->document->robot;
  if (ik.branches.empty()) {
    state.panels.ik_message = "unreachable: " + ik.reason;
    return;
  }
  state.panels.ik_message.clear();
  for (int k = 0; k < static_cast<int>(ik.branches.size()); ++k) changed |= branchRow(robot, ik.branches[k], k, state);
  const std::optional<int> shown = branchToShow(ik, state.panels.ik_branch, state.panels.ik_anyway);
  if (changed && shown) {
    state.panels.ik_branch = *shown;
    startJogging(state);
    state.view.pose = ik.branches[*shown].q;
  }
  if (ik.status != IkStatus::Solved)
    state.panels.ik_message = "no solution within the limits (the arm stays): " + ik.reason;
}

/// Asks for the target's numerical IK; applyPending moves the arm when the answer is in.
void numericalJog(AppState& state, const Eigen::Isometry3d& target) {
  state.panels.jog_solver.request(state.open.results->document, target, shownConfiguration(state));
}

void cartesianJog(AppState& state) {
  const Robot& robot = state.open.results->document->robot;
  const bool scara = ScaraGeometry::fromRobot(robot).has_value();
  bool changed = targetEditors(state, scara);
  const Eigen::Isometry3d tool_now = forwardKinematics(robot, shownConfiguration(state));
  if (ImGui::Button("from the arm")) {
    state.panels.jog_target = jogTargetAt(tool_now);
    state.view.target.reset();
    // The branch highlighted is the arm's own, not the one picked before.
    if (const std::optional<IkBranches> ik = closedFormBranches(robot, state.panels.jog_target))
      if (const std::optional<int> nearest = nearestBranch(robot, *ik, shownConfiguration(state))) {
        state.panels.ik_branch = *nearest;
        state.panels.ik_anyway = !ik->branches[*nearest].within_limits;
      }
  }
  if (changed) state.view.target = targetPose(robot, state.panels.jog_target, tool_now.linear());
  if (const std::optional<IkBranches> ik = closedFormBranches(robot, state.panels.jog_target)) {
    ImGui::TextDisabled("closed form: %zu branches", ik->branches.size());
    if (!ik->singularity.empty()) {
      ImGui::PushStyleColor(ImGuiCol_Text, severityColour(Severity::Warning, state.settings.light_theme));
      ImGui::TextWrapped("%s", ik->singularity.c_str());
      ImGui::PopStyleColor();
    }
    closedFormJog(state, *ik, changed);
  } else if (changed) {
    numericalJog(state, *state.view.target);
  }
  if (!state.panels.ik_message.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, severityColour(Severity::Warning, state.settings.light_theme));
    ImGui::TextWrapped("%s", state.panels.ik_message.c_str());
    ImGui::PopStyleColor();
  }
}

}  // namespace

void jogPanel(AppState& state) {
  const Robot& robot = state.open.results->document->robot;
  const bool has_run = state.open.results->run != nullptr;
  if (has_run) {
    bool jogging = state.view.jogging;
    if (ImGui::Checkbox("jog (the arm leaves the run)", &jogging)) {
      if (jogging)
        startJogging(state);
      else
        state.view.jogging = false;
    }
  }
  Eigen::VectorXd q = shownConfiguration(state);
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& joint = robot.joints()[i];
    const double scale = joint.isRevolute() ? kDegreesPerRadian : 1.0;
    // The slider shows 2 decimals (deg) or 4 (m); it writes back only what the user drags to. A
    // continuous joint's value is shown, and typed values kept, within its one turn.
    const double shown_q = joint.continuous ? wrapToPi(q[i]) : q[i];
    double value = withoutNegativeZero(shown_q * scale, joint.isRevolute() ? 2 : 4), lower = joint.lower * scale,
           upper = joint.upper * scale;
    ImGui::PushID(i);
    // Room for the joint's name and the "0" button beside the slider, at any font size.
    const ImGuiStyle& style = ImGui::GetStyle();
    const float beside = ImGui::CalcTextSize(joint.name.c_str()).x + ImGui::CalcTextSize("0").x +
                         2.0f * style.FramePadding.x + 2.0f * style.ItemInnerSpacing.x + style.ItemSpacing.x;
    ImGui::SetNextItemWidth(std::max(ImGui::GetContentRegionAvail().x - beside, 4.0f * ImGui::GetFontSize()));
    // A value outside the limits (the run, or a branch shown anyway) is said in the slider itself.
    const bool outside = !joint.withinLimits(q[i], 1e-9);
    if (outside) ImGui::PushStyleColor(ImGuiCol_Text, severityColour(Severity::Warning, state.settings.light_theme));
    const char* format = joint.isRevolute() ? (outside ? "%.2f deg OUTSIDE limits" : "%.2f deg")
                                            : (outside ? "%.4f m OUTSIDE limits" : "%.4f m");
    if (ImGui::SliderScalar(joint.name.c_str(), ImGuiDataType_Double, &value, &lower, &upper, format)) {
      startJogging(state);
      state.view.pose[i] = joint.continuous ? wrapToPi(value / scale) : value / scale;
      state.view.target.reset();  // the arm no longer answers the Cartesian target
    }
    if (outside) ImGui::PopStyleColor();
    markItem(state, "jog " + joint.name);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("drag, or Ctrl+click to type a value");
    ImGui::SameLine();
    if (ImGui::SmallButton("0")) {
      startJogging(state);
      state.view.pose[i] = std::clamp(0.0, joint.lower, joint.upper);
    }
    ImGui::PopID();
  }
  if (has_run && state.view.jogging && ImGui::Button("back to the run")) state.view.jogging = false;
  ImGui::Separator();
  ImGui::TextDisabled("Cartesian target (IK)");
  cartesianJog(state);
}

}  // namespace kinelab
