// Jog panel: a slider per joint within its limits, and Cartesian targets through IK with the
// branch shown and selectable, or the reason it is unreachable.
#include <imgui.h>

#include <algorithm>

#include "angles.hpp"
#include "forward_kinematics.hpp"
#include "numerical_ik.hpp"
#include "orientation.hpp"
#include "rigid_transform.hpp"
#include "scara_ik.hpp"
#include "panels.hpp"
#include "ik_branch_choice.hpp"
#include "widgets.hpp"

namespace kinelab {
namespace {

/// One closed-form branch: the elbow and the limits' verdict in the radio button's label (short,
/// so the verdict is never cut off), the joint values wrapped beside it. A branch outside the
/// limits is greyed: only its "show it anyway" button applies it. True when picked.
bool branchRow(const ScaraSolution& s, int k, AppState& state) {
  char label[64];
  std::snprintf(label, sizeof label, "%s elbow, %s##branch%d", s.elbow == Elbow::Negative ? "q2 < 0" : "q2 >= 0",
                s.within_limits ? "within limits" : "OUTSIDE limits", k);
  ImGui::BeginDisabled(!s.within_limits);
  bool picked = ImGui::RadioButton(label, &state.ik_branch, k);
  ImGui::SameLine();
  ImGui::TextWrapped("q1 %.1f, q2 %.1f deg, d3 %.3f m, q4 %.1f deg", s.q[0] * kDegreesPerRadian, s.q[1] * kDegreesPerRadian, s.q[2],
                     s.q[3] * kDegreesPerRadian);
  ImGui::EndDisabled();
  if (picked) state.ik_anyway = false;
  if (!s.within_limits) {
    ImGui::PushID(k);
    if (ImGui::SmallButton("show it anyway (outside limits)")) {
      state.ik_branch = k;
      state.ik_anyway = true;
      picked = true;
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the arm goes there, its joints outside their limits drawn in red");
    ImGui::PopID();
  }
  return picked;
}

void cartesianJog(AppState& state) {
  const Robot& robot = state.results->document->robot;
  const std::optional<ScaraGeometry> scara = ScaraGeometry::fromRobot(robot);
  bool changed = pointEditor("x y z m", state.jog_position, 0.002f);
  if (scara) {
    double heading = state.jog_heading * kDegreesPerRadian;
    if (ImGui::DragScalar("tool angle deg", ImGuiDataType_Double, &heading, 0.5f, nullptr, nullptr, "%.1f")) {
      state.jog_heading = heading / kDegreesPerRadian;
      changed = true;
    }
  } else {
    Eigen::Vector3d rpy = state.jog_rpy * kDegreesPerRadian;
    if (ImGui::DragScalarN("rpy deg", ImGuiDataType_Double, rpy.data(), 3, 0.5f, nullptr, nullptr, "%.1f")) {
      state.jog_rpy = rpy / kDegreesPerRadian;
      changed = true;
    }
  }
  if (ImGui::Button("from the arm")) {
    const Eigen::Isometry3d pose = forwardKinematics(robot, shownConfiguration(state));
    state.jog_position = pose.translation();
    if (scara) state.jog_heading = toolHeading(pose.linear());
    const EulerAngles rpy = rpyFromRotation(pose.linear());
    state.jog_rpy = Eigen::Vector3d(rpy.first, rpy.second, rpy.third);
  }
  if (scara) {
    const ScaraIkResult ik = solveScaraIk(robot, *scara, {state.jog_position, state.jog_heading});
    if (ik.count == 0) {
      state.ik_message = "unreachable: " + ik.reason;
    } else {
      state.ik_message.clear();
      for (int k = 0; k < ik.count; ++k) changed |= branchRow(ik.solutions[k], k, state);
      const std::optional<int> shown = branchToShow(ik, state.ik_branch, state.ik_anyway);
      if (changed && shown) {
        state.ik_branch = *shown;
        startJogging(state);
        state.view.pose = ik.solutions[*shown].q;
      }
      if (ik.status != IkStatus::Solved)
        state.ik_message = "no solution within the limits (the arm stays): " + ik.reason;
    }
  } else if (changed) {
    NumericalIkOptions options;
    options.initial = shownConfiguration(state);
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.translation() = state.jog_position;
    target.linear() = rotationFromRpy(state.jog_rpy.x(), state.jog_rpy.y(), state.jog_rpy.z());
    const NumericalIkResult ik = solveIkNumerical(robot, target, options);
    if (ik.status == IkStatus::Solved) {
      startJogging(state);
      state.view.pose = ik.q;
      state.ik_message.clear();
    } else {
      state.ik_message = "unreachable: " + ik.reason;
    }
  }
  if (!state.ik_message.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, severityColour(Severity::Warning, state.settings.light_theme));
    ImGui::TextWrapped("%s", state.ik_message.c_str());
    ImGui::PopStyleColor();
  }
}

}  // namespace

void jogPanel(AppState& state) {
  const Robot& robot = state.results->document->robot;
  const bool has_run = state.results->run != nullptr;
  if (has_run) {
    bool jogging = state.view.jogging;
    if (ImGui::Checkbox("jog (the arm leaves the run)", &jogging)) {
      if (jogging) startJogging(state);
      else state.view.jogging = false;
    }
  }
  Eigen::VectorXd q = shownConfiguration(state);
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& joint = robot.joints()[i];
    const double scale = joint.isRevolute() ? kDegreesPerRadian : 1.0;
    double value = q[i] * scale, lower = joint.lower * scale, upper = joint.upper * scale;
    ImGui::PushID(i);
    // Room for the joint's name and the "0" button beside the slider, at any font size.
    const ImGuiStyle& style = ImGui::GetStyle();
    const float beside = ImGui::CalcTextSize(joint.name.c_str()).x + ImGui::CalcTextSize("0").x + 2.0f * style.FramePadding.x +
                         2.0f * style.ItemInnerSpacing.x + style.ItemSpacing.x;
    ImGui::SetNextItemWidth(std::max(ImGui::GetContentRegionAvail().x - beside, 4.0f * ImGui::GetFontSize()));
    // A value outside the limits (the run, or a branch shown anyway) is said in the slider itself.
    const bool outside = !joint.withinLimits(q[i], 1e-9);
    if (outside) ImGui::PushStyleColor(ImGuiCol_Text, severityColour(Severity::Warning, state.settings.light_theme));
    const char* format = joint.isRevolute() ? (outside ? "%.2f deg OUTSIDE limits" : "%.2f deg") : (outside ? "%.4f m OUTSIDE limits" : "%.4f m");
    if (ImGui::SliderScalar(joint.name.c_str(), ImGuiDataType_Double, &value, &lower, &upper, format)) {
      startJogging(state);
      state.view.pose[i] = value / scale;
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
