// CLIK panel: method, gains, dt, task components and relaxation, secondary objective and k0,
// obstacles; every change re-runs the whole path, off the frame.
#include <imgui.h>

#include "number_range.hpp"
#include "panels.hpp"
#include "widgets.hpp"

namespace kinelab {
namespace {

// Typed values (Ctrl+click) are held to the slider's range like dragged ones.
constexpr ImGuiSliderFlags kClampedLog = ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp;

/// A float slider over a double option; true when it moved.
bool slider(const char* label, double& value, float lowest, float highest, const char* format,
            ImGuiSliderFlags flags = kClampedLog, double scale = 1.0) {
  float shown = static_cast<float>(value * scale);
  if (!ImGui::SliderFloat(label, &shown, lowest, highest, format, flags)) return false;
  value = shown / scale;
  return true;
}

/// Method, gains (all at once or per component), dt and the damping of damped least squares.
bool solverOptions(ClikOptions& o) {
  bool changed = enumCombo("method", o.method, kClikMethodNames);
  double gain = o.gain[0];
  if (slider("K 1/s (all)", gain, 1.0f, 2000.0f, "%.0f")) {
    o.gain.fill(gain);
    changed = true;
  }
  if (ImGui::TreeNode("K per component")) {
    for (int k = 0; k < 6; ++k) changed |= slider(taskComponentName(k), o.gain[k], 1.0f, 2000.0f, "%.0f");
    ImGui::TreePop();
  }
  changed |= slider("dt ms", o.dt, 0.1f, 10.0f, "%.2f", kClampedLog, 1e3);
  if (o.method == ClikMethod::DampedLeastSquares) changed |= slider("damping", o.damping, 0.001f, 0.5f, "%.3f");
  return changed;
}

/// What rx, ry and rz track: said where they are switched on (assets/scenes/README.md says why).
constexpr const char* kOrientationErrorNote =
    "orientation error e_o = theta k, the rotation vector (axis-angle) of R_d R^T in the base frame:\n"
    "zero exactly when R = R_d, no Euler-angle singularity, and e_o' = w_d - w for small errors,\n"
    "so it goes with the geometric Jacobian's angular rows (w = J_o q') and the path's w_d.\n"
    "rx, ry, rz are its components about the base x, y, z axes; the plots show them in deg.";

/// A row of checkboxes, one per task component.
bool componentRow(const char* label, TaskSelection& selection, int id_base) {
  bool changed = false;
  ImGui::Text("%s", label);
  for (int k = 0; k < 6; ++k) {
    sameLineIfFits(checkboxWidth(taskComponentName(k)));
    ImGui::PushID(id_base + k);
    changed |= ImGui::Checkbox(taskComponentName(k), &selection[k]);
    if (k >= 3 && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", kOrientationErrorNote);
    ImGui::PopID();
  }
  return changed;
}

/// The null-space objective and its gain, and the obstacles (their centres, radii, one more, one fewer).
bool secondaryOptions(ClikOptions& o, const Path& path) {
  bool changed = enumCombo("null space", o.secondary, kSecondaryObjectiveNames);
  if (o.secondary != SecondaryObjective::None)
    changed |= slider("k0", o.k0, 0.0f, 200.0f, "%.1f", ImGuiSliderFlags_AlwaysClamp);
  for (std::size_t i = 0; i < o.obstacles.size(); ++i) {
    ImGui::PushID(static_cast<int>(100 + i));
    changed |= pointEditor("obstacle centre m", o.obstacles[i].centre, 0.005f);
    changed |= slider("radius m", o.obstacles[i].radius, 0.001f, 1.0f, "%.3f", ImGuiSliderFlags_AlwaysClamp);
    ImGui::PopID();
  }
  if (o.obstacles.size() < static_cast<std::size_t>(ranges::kObstacles.highest) && ImGui::Button("add obstacle")) {
    o.obstacles.push_back({path.sample(path.duration() / 2).position, 0.1});
    changed = true;
  }
  if (!o.obstacles.empty()) {
    ImGui::SameLine();
    if (ImGui::Button("remove last")) {
      o.obstacles.pop_back();
      if (o.obstacles.empty() && o.secondary == SecondaryObjective::Obstacle) o.secondary = SecondaryObjective::None;
      changed = true;
    }
  }
  return changed;
}

/// The shown run's summary, the path's reach first when it leaves it, warnings, limit violations
/// and why it stopped.
void runSummary(const SceneResults& results) {
  const std::shared_ptr<const ClikResult>& run = results.run;
  if (!run) return;
  if (results.feasibility && results.feasibility->problem)
    ImGui::TextWrapped("the path is out of reach, so CLIK cannot track it: %s",
                       results.feasibility->problem->message.c_str());
  ImGui::Text("RMS error %.3g m, max %.3g m after %.3g s; final %.3g m", run->rms_error_after_settling,
              run->max_error_after_settling, run->settle_time, run->final_error);
  for (const std::string& warning : run->warnings) ImGui::TextWrapped("warning: %s", warning.c_str());
  const Robot& robot = results.document->robot;
  for (const JointLimitViolation& v : run->violations)
    ImGui::TextWrapped("%s left its limits at t = %.3f s", robot.joints()[v.joint].name.c_str(), v.first_time);
  if (!run->stop_reason.empty()) ImGui::TextWrapped("stopped: %s", run->stop_reason.c_str());
}

}  // namespace

void clikPanel(AppState& state) {
  if (!state.open.draft.motion) {
    ImGui::TextWrapped(
        "No path to run CLIK on: start one at the tool (then add waypoints in the Path panel), or pick a scene.");
    if (ImGui::Button("new path at the tool##clik")) state.queue(ActionKind::NewPath);
    markItem(state, "new path (CLIK)");
    return;
  }
  ClikOptions& o = state.open.draft.motion->clik;
  bool changed = solverOptions(o);
  changed |= componentRow("task", o.task, 0);
  changed |= componentRow("relax", o.relaxed, 10);
  changed |= secondaryOptions(o, state.open.draft.motion->path);
  if (changed) state.queueChange(kClikPart, "CLIK options", dragContinues());
  if (ImGui::Button("keep this run for comparison")) state.queue(ActionKind::KeepComparison);
  markItem(state, "keep comparison");
  if (state.panels.comparison) {
    ImGui::SameLine();
    if (ImGui::Button("drop comparison")) state.queue(ActionKind::DropComparison);
    // The plots name its series "q1 (kept)": short enough for the legend; what it was is said here.
    ImGui::TextWrapped("kept run: %s", state.panels.comparison_label.c_str());
  }
  runSummary(*state.open.results);
}

}  // namespace kinelab
