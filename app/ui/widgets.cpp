// The widgets the panels share.
#include "widgets.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "angles.hpp"
#include "number_range.hpp"
#include "orientation.hpp"
#include "rigid_transform.hpp"

namespace kinelab {

bool cell(const char* id, double& value, double scale) {
  // The value when the typing began: Esc puts it back, and a cell left as it was commits nothing
  // (no recompute, no "edited:" caption, no undo step).
  static double at_start = 0.0;
  ImGui::TableNextColumn();
  double shown = value * scale;
  ImGui::SetNextItemWidth(-1);
  // Six significant digits: a UR5's 0.39225 m is shown as it is, not as 0.3922.
  if (ImGui::InputDouble(id, &shown, 0.0, 0.0, "%.6g")) value = shown / scale;
  if (ImGui::IsItemActivated()) at_start = value;
  return ImGui::IsItemDeactivatedAfterEdit() && value != at_start;
}

ImVec4 severityColour(Severity severity, bool light_theme) {
  switch (severity) {
    case Severity::Warning: return light_theme ? ImVec4(0.70f, 0.42f, 0.0f, 1.0f) : ImVec4(1.0f, 0.72f, 0.25f, 1.0f);
    case Severity::Error: return light_theme ? ImVec4(0.80f, 0.0f, 0.0f, 1.0f) : ImVec4(1.0f, 0.42f, 0.42f, 1.0f);
    case Severity::Info: break;
  }
  return ImGui::GetStyleColorVec4(ImGuiCol_Text);
}

void queueScreenshot(AppState& state, ActionKind kind) {
  try {
    state.queue(kind, numberedExportPath(state.panels.exports,
                                         kind == ActionKind::ViewScreenshot ? "view" : "screenshot", ".png"));
  } catch (const std::exception& e) {
    state.say(e.what(), Severity::Error);
  }
}

void hint(const char* text) {
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("%s", text);
  ImGui::PopStyleColor();
}

float checkboxWidth(const char* label) {
  return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(label, nullptr, true).x;
}

float buttonWidth(const char* label) {
  return ImGui::CalcTextSize(label, nullptr, true).x + 2.0f * ImGui::GetStyle().FramePadding.x;
}

void sameLineIfFits(float next_width) {
  const float end = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + next_width;
  if (end <= ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x) ImGui::SameLine();
}

void markItem(AppState& state, const std::string& name) {
  if (!state.hooks.record_places) return;
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  state.hooks.places[name] = {lo.x, lo.y, hi.x, hi.y};
}

bool poseEditor(const char* label, Eigen::Isometry3d& pose) {
  ImGui::PushID(label);
  double t[3] = {pose.translation().x(), pose.translation().y(), pose.translation().z()};
  const EulerAngles rpy = rpyFromRotation(pose.linear());
  double a[3] = {rpy.first * kDegreesPerRadian, rpy.second * kDegreesPerRadian, rpy.third * kDegreesPerRadian};
  ImGui::Text("%s", label);
  bool edited = ImGui::InputScalarN("xyz m", ImGuiDataType_Double, t, 3, nullptr, nullptr, "%.6g");
  bool ended = ImGui::IsItemDeactivatedAfterEdit();
  edited |= ImGui::InputScalarN("rpy deg", ImGuiDataType_Double, a, 3, nullptr, nullptr, "%.6g");
  ended |= ImGui::IsItemDeactivatedAfterEdit();
  if (edited) {
    pose.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
    pose.linear() = rotationFromRpy(a[0] / kDegreesPerRadian, a[1] / kDegreesPerRadian, a[2] / kDegreesPerRadian);
  }
  ImGui::PopID();
  return ended;
}

namespace {

/// ImGui's drag fields type only after Ctrl+click or a double-click, which nobody guesses: a
/// plain click (released without moving) puts the field into typing at the next frame instead.
struct ClickToType {
  ImGuiID type_next = 0;  ///< the field to put into typing
  bool clicked = false;   ///< the active field was activated by a plain click
  void before(ImGuiID id) {
    if (type_next != id) return;
    ImGui::SetKeyboardFocusHere();  // a drag field given the keyboard focus takes typing, its text selected
    type_next = 0;
  }
  void after(ImGuiID id) {
    const ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsItemHovered() || ImGui::IsItemActive()) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
    if (ImGui::IsItemActivated()) clicked = ImGui::IsMouseClicked(ImGuiMouseButton_Left) && !io.KeyCtrl;
    const float still = io.MouseDragThreshold * io.MouseDragThreshold;
    if (ImGui::IsItemDeactivated() && clicked && io.MouseDragMaxDistanceSqr[ImGuiMouseButton_Left] < still)
      type_next = id;
    if (ImGui::IsItemDeactivated()) clicked = false;
  }
};
ClickToType click_to_type;  // the UI thread's alone

}  // namespace

bool numberFields(const char* label, double* values, int count, float speed, const char* format, const double* lowest,
                  const double* highest) {
  const float spacing = ImGui::GetStyle().ItemInnerSpacing.x;
  const float each =
      std::max(1.0f, (ImGui::CalcItemWidth() - spacing * static_cast<float>(count - 1)) / static_cast<float>(count));
  const ImGuiSliderFlags flags = lowest || highest ? ImGuiSliderFlags_AlwaysClamp : ImGuiSliderFlags_None;
  const char* dot = std::strchr(format, '.');  // "%.3f": 3 decimals shown
  const int decimals = dot ? std::atoi(dot + 1) : 6;
  bool changed = false;
  ImGui::BeginGroup();
  ImGui::PushID(label);
  for (int k = 0; k < count; ++k) {
    ImGui::PushID(k);
    if (k > 0) ImGui::SameLine(0.0f, spacing);
    const ImGuiID id = ImGui::GetID("##number");
    click_to_type.before(id);
    ImGui::SetNextItemWidth(each);
    double shown = withoutNegativeZero(values[k], decimals);  // no "-0.000": the kept value changes only when edited
    if (ImGui::DragScalar("##number", ImGuiDataType_Double, &shown, speed, lowest, highest, format, flags)) {
      values[k] = shown;
      changed = true;
    }
    click_to_type.after(id);
    ImGui::PopID();
  }
  ImGui::PopID();
  const char* end = std::strstr(label, "##");  // ImGui's convention: what follows ## is the id alone
  if (!end) end = label + std::strlen(label);
  if (end != label) {
    ImGui::SameLine(0.0f, spacing);
    ImGui::TextUnformatted(label, end);
  }
  ImGui::EndGroup();
  return changed;
}

bool pointEditor(const char* id, Eigen::Vector3d& point, float speed) {
  static constexpr double kLowest = ranges::kLength.lowest, kHighest = ranges::kLength.highest;
  return numberFields(id, point.data(), 3, speed, "%.3f", &kLowest, &kHighest);
}

bool dragContinues() {
  return ImGui::IsAnyItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Left) &&
         !ImGui::IsMouseClicked(ImGuiMouseButton_Left);
}

void matrixTable(const char* id, const Eigen::MatrixXd& M, int decimals) {
  if (M.size() == 0 ||
      !ImGui::BeginTable(id, static_cast<int>(M.cols()), ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchSame))
    return;
  char text[32];
  for (int r = 0; r < M.rows(); ++r) {
    ImGui::TableNextRow();
    for (int c = 0; c < M.cols(); ++c) {
      ImGui::TableNextColumn();
      std::snprintf(text, sizeof text, "%.*f", decimals, withoutNegativeZero(M(r, c), decimals));
      ImGui::TextUnformatted(text);
    }
  }
  ImGui::EndTable();
}

namespace {

/// "q2 + 180": row i's joint variable (named by its number: URDF names are long) with its offset,
/// in the table's units.
std::string variableText(int i, const Joint& joint, double offset) {
  const double shown = joint.isRevolute() ? radToDeg(offset) : offset;
  const std::string name = "q" + std::to_string(i + 1);
  if (std::abs(shown) < 1e-12) return name;
  char text[64];
  std::snprintf(text, sizeof text, " %s %.6g", shown < 0 ? "-" : "+", std::abs(shown));
  return name + text;
}

}  // namespace

void dhRowsTable(const char* id, const Robot& robot, int lit) {
  // Columns as wide as their numbers: the table is read, not edited.
  const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable(id, 4, flags)) return;
  for (const char* heading : {"a", "alpha", "d", "theta"}) ImGui::TableSetupColumn(heading);
  ImGui::TableHeadersRow();
  for (int i = 0; i < robot.dof(); ++i) {
    const DhRow& row = robot.dh()->rows[i];
    const Joint& joint = robot.joints()[i];
    ImGui::TableNextRow();
    if (lit == i + 1) ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg0, kConstructionRowColour);
    ImGui::TableNextColumn();
    ImGui::Text("%.6g", withoutNegativeZero(row.a, 9));
    ImGui::TableNextColumn();
    ImGui::Text("%.6g", withoutNegativeZero(radToDeg(row.alpha), 9));
    ImGui::TableNextColumn();
    if (joint.isRevolute())
      ImGui::Text("%.6g", withoutNegativeZero(row.d, 9));
    else
      ImGui::TextUnformatted(variableText(i, joint, row.d).c_str());
    ImGui::TableNextColumn();
    if (joint.isRevolute())
      ImGui::TextUnformatted(variableText(i, joint, row.theta).c_str());
    else
      ImGui::Text("%.6g", withoutNegativeZero(radToDeg(row.theta), 9));
  }
  ImGui::EndTable();
  hint("m and deg; qi is joint i's variable (in the order of the jog sliders)");
}

}  // namespace kinelab
