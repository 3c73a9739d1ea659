// CLIK panel: method, gains, dt, task components and relaxation, secondary objective and k0,
// obstacles; every change re-runs the whole path at once.
#include <imgui.h>

#include "number_range.hpp"
#include "panels.hpp"
#include "widgets.hpp"

namespace kinelab {
namespace {

// Typed values (Ctrl+click) are held to the slider's range like dragged ones.
constexpr ImGuiSliderFlags kClampedLog = ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp;

}  // namespace

void clikPanel(AppState& state) {
  if (!state.draft.motion) {
    ImGui::TextWrapped("A bare robot has no path: pick a scene (Robot panel) to run CLIK.");
    return;
  }
  ClikOptions& o = state.draft.motion->clik;
  bool changed = false;
  changed |= enumCombo("method", o.method, kClikMethodNames);
  float gain = static_cast<float>(o.gain[0]);
  if (ImGui::SliderFloat("K 1/s (all)", &gain, 1.0f, 2000.0f, "%.0f", kClampedLog)) {
    o.gain.fill(gain);
    changed = true;
  }
  if (ImGui::TreeNode("K per component")) {
    for (int k = 0; k < 6; ++k) {
      float g = static_cast<float>(o.gain[k]);
      if (ImGui::SliderFloat(taskComponentName(k), &g, 1.0f, 2000.0f, "%.0f", kClampedLog)) {
        o.gain[k] = g;
        changed = true;
      }
    }
    ImGui::TreePop();
  }
  float dt_ms = static_cast<float>(o.dt * 1e3);
  if (ImGui::SliderFloat("dt ms", &dt_ms, 0.1f, 10.0f, "%.2f", kClampedLog)) {
    o.dt = dt_ms * 1e-3;
    changed = true;
  }
  if (o.method == ClikMethod::DampedLeastSquares) {
    float damping = static_cast<float>(o.damping);
    if (ImGui::SliderFloat("damping", &damping, 0.001f, 0.5f, "%.3f", kClampedLog)) {
      o.damping = damping;
      changed = true;
    }
  }
  ImGui::Text("task");
  for (int k = 0; k < 6; ++k) {
    ImGui::SameLine();
    ImGui::PushID(k);
    changed |= ImGui::Checkbox(taskComponentName(k), &o.task[k]);
    ImGui::PopID();
  }
  ImGui::Text("relax");
  for (int k = 0; k < 6; ++k) {
    ImGui::SameLine();
    ImGui::PushID(10 + k);
    changed |= ImGui::Checkbox(taskComponentName(k), &o.relaxed[k]);
    ImGui::PopID();
  }
  changed |= enumCombo("null space", o.secondary, kSecondaryObjectiveNames);
  if (o.secondary != SecondaryObjective::None) {
    float k0 = static_cast<float>(o.k0);
    if (ImGui::SliderFloat("k0", &k0, 0.0f, 200.0f, "%.1f", ImGuiSliderFlags_AlwaysClamp)) {
      o.k0 = k0;
      changed = true;
    }
  }
  for (std::size_t i = 0; i < o.obstacles.size(); ++i) {
    ImGui::PushID(static_cast<int>(100 + i));
    changed |= pointEditor("obstacle centre m", o.obstacles[i].centre, 0.005f);
    float radius = static_cast<float>(o.obstacles[i].radius);
    if (ImGui::SliderFloat("radius m", &radius, 0.001f, 1.0f, "%.3f", ImGuiSliderFlags_AlwaysClamp)) {
      o.obstacles[i].radius = radius;
      changed = true;
    }
    ImGui::PopID();
  }
  if (o.obstacles.size() < static_cast<std::size_t>(ranges::kObstacles.highest) && ImGui::Button("add obstacle")) {
    const Path& path = state.draft.motion->path;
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
  if (changed) state.queueChange(kClikPart, "CLIK options", dragContinues());
  if (ImGui::Button("keep this run for comparison")) state.queue(ActionKind::KeepComparison);
  if (state.comparison) {
    ImGui::SameLine();
    if (ImGui::Button("drop comparison")) state.comparison.reset();
  }
  if (const std::shared_ptr<const ClikResult>& run = state.results->run) {
    ImGui::Text("RMS error %.3g m, max %.3g m after %.3g s; final %.3g m", run->rms_error_after_settling,
                run->max_error_after_settling, run->settle_time, run->final_error);
    for (const std::string& warning : run->warnings) ImGui::TextWrapped("warning: %s", warning.c_str());
    const Robot& robot = state.results->document->robot;
    for (const JointLimitViolation& v : run->violations)
      ImGui::TextWrapped("%s left its limits at t = %.3f s", robot.joints()[v.joint].name.c_str(), v.first_time);
    if (!run->stop_reason.empty()) ImGui::TextWrapped("stopped: %s", run->stop_reason.c_str());
  }
}

}  // namespace kinelab
