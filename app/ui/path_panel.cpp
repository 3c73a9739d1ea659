// Path panel: the waypoints and, per segment, its kind, duration and timing law. Line segments
// follow their waypoints when those are edited; the arcs keep their geometry (edit the scene file).
#include <imgui.h>

#include "ui/panels.hpp"

namespace kinelab {

void pathPanel(AppState& state) {
  PreparedScene& p = *state.prepared;
  if (!p.scene) {
    ImGui::TextWrapped("A bare robot has no path: pick a scene.");
    return;
  }
  std::vector<PathSegment> segments = p.scene->path.segments();
  std::vector<Eigen::Vector3d>& waypoints = p.scene->waypoints;
  bool changed = false;
  const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp;
  if (ImGui::BeginTable("segments", 4, flags)) {
    for (const char* heading : {"", "kind", "duration s", "timing"}) ImGui::TableSetupColumn(heading);
    ImGui::TableHeadersRow();
    for (std::size_t i = 0; i < segments.size(); ++i) {
      PathSegment& segment = segments[i];
      ImGui::PushID(static_cast<int>(i));
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("P%zu-P%zu", i, i + 1);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(segmentKindName(segment.kind));
      ImGui::TableNextColumn();
      ImGui::SetNextItemWidth(-1);
      double duration = segment.duration;
      if (ImGui::InputDouble("##duration", &duration, 0.0, 0.0, "%.3g") && duration > 0.0) {
        segment.duration = duration;
        changed = true;
      }
      ImGui::TableNextColumn();
      int law = static_cast<int>(segment.law);
      ImGui::SetNextItemWidth(-1);
      if (ImGui::Combo("##law", &law, "linear\0trapezoidal\0cubic\0quintic\0")) {
        segment.law = static_cast<TimingLaw>(law);
        changed = true;
      }
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
  // Waypoints: moving one moves the ends of the line segments that meet there.
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    ImGui::PushID(static_cast<int>(1000 + i));
    char label[32];
    std::snprintf(label, sizeof label, "P%zu m", i);
    Eigen::Vector3d point = waypoints[i];
    ImGui::BeginDisabled(!waypointMovable(state, i));
    if (ImGui::DragScalarN(label, ImGuiDataType_Double, point.data(), 3, 0.002f, nullptr, nullptr, "%.3f"))
      moveWaypoint(state, i, point);
    ImGui::EndDisabled();
    ImGui::PopID();
  }
  if (ImGui::Button("add a line segment")) appendLineSegment(state);
  ImGui::SameLine();
  ImGui::BeginDisabled(segments.size() < 2);
  if (ImGui::Button("remove the last segment")) removeLastSegment(state);
  ImGui::EndDisabled();
  ImGui::TextDisabled("waypoints next to an arc are fixed here (their arc would need new geometry);\n"
                      "in the top, side and front views, drag a waypoint marker to move it");
  if (changed) {
    try {
      p.scene->path = Path(segments);
      state.time = std::min(state.time, p.scene->path.duration());
      state.queue(ActionKind::Rerun, "path");
    } catch (const std::exception& e) {
      state.say(std::string("path: ") + e.what(), true);
    }
  }
  if (p.feasibility && !p.feasibility->feasible()) {
    std::string reason;
    for (const FeasibilitySample& sample : p.feasibility->samples)
      if (!sample.feasible && reason.empty()) reason = sample.reason;
    ImGui::TextWrapped("infeasible from t = %.2f s (orange in the view): %s", p.feasibility->first_infeasible_time, reason.c_str());
  }
}

}  // namespace kinelab
