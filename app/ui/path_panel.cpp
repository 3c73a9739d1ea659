// Path panel: a new path at the tool; per segment its kind, duration and timing law, and each arc's
// shape; the waypoint table (edit, orientation, move up or down, insert after, delete); waypoints
// added at the tool or typed. Every change goes through the scene's path plan, so the
// segments stay joined; one that would not build is refused with the reason in the status line.
#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include "angles.hpp"
#include "forward_kinematics.hpp"
#include "number_range.hpp"
#include "orientation.hpp"
#include "panels.hpp"
#include "path_authoring.hpp"
#include "widgets.hpp"

namespace kinelab {
namespace {

// The kind combo's order and labels (SegmentKind's own order differs).
constexpr SegmentKind kKinds[] = {SegmentKind::Line, SegmentKind::ThreePointArc, SegmentKind::CentreArc,
                                  SegmentKind::Semicircle, SegmentKind::Circle};
// Short enough for the kind column of a narrow panel at a large UI scale.
constexpr const char* kKindLabels =
    "line\0"
    "3-point arc\0"
    "centre arc\0"
    "semicircle\0"
    "full circle\0";

int kindIndex(SegmentKind kind) {
  for (int k = 0; k < 5; ++k)
    if (kKinds[k] == kind) return k;
  return 0;
}

/// "P2-P3": segment i by the waypoints it joins.
std::string segmentName(std::size_t i) { return "P" + std::to_string(i) + "-P" + std::to_string(i + 1); }

/// The one edit a frame of the panel makes, applied after drawing (the plan must not change under
/// the loops that draw it).
struct PlanEdit {
  std::string what;
  std::function<void(PathPlan&)> edit;
  void set(std::string label, std::function<void(PathPlan&)> change) {
    what = std::move(label);
    edit = std::move(change);
  }
};

void segmentRows(const PathPlan& plan, PlanEdit& pending) {
  const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp;
  if (!ImGui::BeginTable("segments", 4, flags)) return;
  ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthFixed);
  ImGui::TableSetupColumn("kind", ImGuiTableColumnFlags_WidthStretch, 1.3f);
  ImGui::TableSetupColumn("time s", ImGuiTableColumnFlags_WidthFixed, ImGui::GetFontSize() * 4.5f);
  ImGui::TableSetupColumn("timing", ImGuiTableColumnFlags_WidthStretch, 1.0f);
  ImGui::TableHeadersRow();
  for (std::size_t i = 0; i < plan.segments.size(); ++i) {
    const SegmentPlan& segment = plan.segments[i];
    const std::string name = segmentName(i), label = "segment " + name;
    ImGui::PushID(static_cast<int>(i));
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(name.c_str());
    ImGui::TableNextColumn();
    int kind = kindIndex(segment.kind);
    ImGui::SetNextItemWidth(-1);
    if (ImGui::Combo("##kind", &kind, kKindLabels))
      pending.set(label, [i, kind](PathPlan& p) { setSegmentKind(p, i, kKinds[kind]); });
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("a full circle starts and ends at P%zu; the segment that was here follows it", i);
    ImGui::TableNextColumn();
    ImGui::SetNextItemWidth(-1);
    double duration = segment.duration;
    if (ImGui::InputDouble("##duration", &duration, 0.0, 0.0, "%.3g"))
      pending.set(label, [i, duration](PathPlan& p) { p.segments[i].duration = duration; });
    ImGui::TableNextColumn();
    TimingLaw law = segment.law;
    ImGui::SetNextItemWidth(-1);
    if (enumCombo("##law", law, kTimingLawNames))
      pending.set(label, [i, law](PathPlan& p) { p.segments[i].law = law; });
    ImGui::PopID();
  }
  ImGui::EndTable();
}

/// A full circle's turns and centre (the radius follows from the start; the end from the turns).
void circleShapeRow(const SegmentPlan& segment, std::size_t i, const std::string& label, PlanEdit& pending) {
  double turns = segment.turns;
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 4.0f);
  if (ImGui::InputDouble("turns", &turns, 0.0, 0.0, "%.3g"))
    pending.set(label, [i, turns, centre = segment.centre](PathPlan& p) { setCircleShape(p, i, centre, turns); });
  ImGui::SameLine();
  Eigen::Vector3d centre = segment.centre;
  ImGui::SetNextItemWidth(-ImGui::CalcTextSize("centre m").x - ImGui::GetStyle().ItemInnerSpacing.x);
  if (pointEditor("centre m", centre, 0.002f))
    pending.set(label, [i, centre, turns = segment.turns](PathPlan& p) { setCircleShape(p, i, centre, turns); });
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("about z through the centre, in the plane of P%zu", i);
}

/// Each arc's shape, a line of its own under the table: the via point needs the panel's width.
void arcShapeRows(const PathPlan& plan, PlanEdit& pending) {
  for (std::size_t i = 0; i < plan.segments.size(); ++i) {
    const SegmentPlan& segment = plan.segments[i];
    if (segment.kind == SegmentKind::Line) continue;
    const std::string name = segmentName(i), label = "segment " + name;
    ImGui::PushID(static_cast<int>(500 + i));
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted(name.c_str());
    ImGui::SameLine(ImGui::GetFontSize() * 4.0f);
    if (segment.kind == SegmentKind::Semicircle) {
      bool clockwise = !segment.counterclockwise;
      if (ImGui::Checkbox("clockwise about z", &clockwise))
        pending.set(label, [i, clockwise](PathPlan& p) { p.segments[i].counterclockwise = !clockwise; });
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("seen from above; the centre is the middle of %s", name.c_str());
    } else if (segment.kind == SegmentKind::CentreArc) {
      double degrees = radToDeg(segment.angle);
      ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7.0f);
      if (ImGui::InputDouble("deg about z (the centre follows)", &degrees, 0.0, 0.0, "%.1f"))
        pending.set(label, [i, degrees](PathPlan& p) { p.segments[i].angle = degToRad(degrees); });
    } else if (segment.kind == SegmentKind::Circle) {
      circleShapeRow(segment, i, label, pending);
    } else {
      Eigen::Vector3d via = segment.via;
      ImGui::SetNextItemWidth(-ImGui::CalcTextSize("via m").x - ImGui::GetStyle().ItemInnerSpacing.x);
      if (pointEditor("via m", via, 0.002f)) pending.set(label, [i, via](PathPlan& p) { p.segments[i].via = via; });
    }
    ImGui::PopID();
  }
}

/// Waypoint i's orientation under its point: a SCARA's tool angle (as given, so a segment may turn
/// by more than half a turn), or roll, pitch, yaw; "hold" copies the previous waypoint's.
void orientationRow(const PathPlan& plan, std::size_t i, const std::string& label, PlanEdit& pending) {
  ImGui::Indent(ImGui::GetFontSize() * 2.2f);
  const float hold = i > 0 ? buttonWidth("hold") + ImGui::GetStyle().ItemSpacing.x : 0.0f;
  if (!plan.tool_angles.empty()) {
    double degrees = radToDeg(plan.tool_angles[i]);
    ImGui::SetNextItemWidth(-ImGui::CalcTextSize("tool angle deg").x - ImGui::GetStyle().ItemInnerSpacing.x - hold);
    if (numberFields("tool angle deg", &degrees, 1, 0.5f, "%.1f"))
      pending.set(label, [i, degrees](PathPlan& p) { setToolAngle(p, i, degToRad(degrees)); });
  } else {
    const EulerAngles rpy = rpyFromRotation(plan.rotations[i]);
    Eigen::Vector3d degrees(radToDeg(rpy.first), radToDeg(rpy.second), radToDeg(rpy.third));
    degrees = degrees.unaryExpr([](double v) { return withoutNegativeZero(v, 9); });  // rounding's -1e-15 is not "-0.0"
    ImGui::SetNextItemWidth(-ImGui::CalcTextSize("rpy deg").x - ImGui::GetStyle().ItemInnerSpacing.x - hold);
    if (numberFields("rpy deg", degrees.data(), 3, 0.5f, "%.1f"))
      pending.set(label, [i, degrees](PathPlan& p) {
        setWaypointOrientation(p, i,
                               rotationFromRpy(degToRad(degrees.x()), degToRad(degrees.y()), degToRad(degrees.z())));
      });
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("the tool's roll, pitch, yaw at P%zu; between waypoints it turns by SLERP, the short way", i);
  }
  if (i > 0) {
    ImGui::SameLine();
    if (ImGui::SmallButton("hold"))
      pending.set(label, [i](PathPlan& p) {
        if (!p.tool_angles.empty())
          setToolAngle(p, i, p.tool_angles[i - 1]);
        else
          setWaypointOrientation(p, i, p.rotations[i - 1]);
      });
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the orientation of P%zu: held along the segment", i - 1);
  }
  ImGui::Unindent(ImGui::GetFontSize() * 2.2f);
}

/// New waypoints: at the tool where the arm is shown (after jogging or Cartesian IK), or typed.
void addWaypointRows(AppState& state, PlanEdit& pending) {
  const std::string label = "P" + std::to_string(state.open.draft.motion->plan.waypoints.size());
  const Eigen::Isometry3d tool = forwardKinematics(state.open.results->document->robot, shownConfiguration(state));
  if (ImGui::Button("add waypoint at the tool"))
    pending.set(label, [tool](PathPlan& p) { appendWaypoint(p, tool.translation(), tool.linear()); });
  markItem(state, "add waypoint at the tool");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("jog the arm (or use the Cartesian target) first; a 5 s line to the tool's pose");
  ImGui::SetNextItemWidth(-buttonWidth("add point") - ImGui::GetStyle().ItemSpacing.x);
  pointEditor("##typed", state.panels.typed_waypoint, 0.002f);
  markItem(state, "typed waypoint");
  ImGui::SameLine();
  if (ImGui::Button("add point"))
    pending.set(label, [point = state.panels.typed_waypoint](PathPlan& p) { appendWaypoint(p, point, std::nullopt); });
  markItem(state, "add typed waypoint");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("x, y, z in m; the last waypoint's orientation is held");
}

void waypointRows(AppState& state, const PathPlan& plan, PlanEdit& pending) {
  const std::size_t count = plan.waypoints.size();
  for (std::size_t i = 0; i < count; ++i) {
    ImGui::PushID(static_cast<int>(1000 + i));
    const std::string label = "P" + std::to_string(i);
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted(label.c_str());
    ImGui::SameLine(ImGui::GetFontSize() * 2.2f);
    Eigen::Vector3d point = plan.waypoints[i];
    // Room on the right for the four buttons: two arrows (frame-height squares) and two small ones.
    const ImGuiStyle& style = ImGui::GetStyle();
    const float buttons = 2.0f * ImGui::GetFrameHeight() + ImGui::CalcTextSize("+x").x + 4.0f * style.FramePadding.x +
                          4.0f * style.ItemSpacing.x;
    ImGui::SetNextItemWidth(-buttons);
    if (pointEditor("##xyz", point, 0.002f)) pending.set(label, [i, point](PathPlan& p) { moveWaypoint(p, i, point); });
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("x, y, z in m: drag or double-click to type");
    ImGui::SameLine();
    ImGui::BeginDisabled(i == 0);
    if (ImGui::ArrowButton("##up", ImGuiDir_Up)) pending.set(label, [i](PathPlan& p) { swapWaypoints(p, i - 1); });
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
      ImGui::SetTooltip("move up: swap with P%zu", i == 0 ? 0 : i - 1);
    ImGui::SameLine();
    ImGui::BeginDisabled(i + 1 == count);
    if (ImGui::ArrowButton("##down", ImGuiDir_Down)) pending.set(label, [i](PathPlan& p) { swapWaypoints(p, i); });
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::SmallButton("+")) pending.set(label, [i](PathPlan& p) { insertWaypointAfter(p, i); });
    markItem(state, "path + P" + std::to_string(i));
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(i + 1 == count ? "add a waypoint past the end (a 5 s line)"
                                       : "insert a waypoint halfway to the next");
    ImGui::SameLine();
    ImGui::BeginDisabled(count < 3);
    if (ImGui::SmallButton("x")) pending.set(label, [i](PathPlan& p) { removeWaypoint(p, i); });
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
      ImGui::SetTooltip("delete (a path keeps 2 waypoints)");
    if (!plan.rotations.empty()) orientationRow(plan, i, label, pending);
    ImGui::PopID();
  }
}

}  // namespace

void pathPanel(AppState& state) {
  if (!state.open.draft.motion) {
    ImGui::TextWrapped("No path yet: start one at the tool (jog the arm there first), then add waypoints.");
    if (ImGui::Button("new path at the tool")) state.queue(ActionKind::NewPath);
    markItem(state, "new path");
    return;
  }
  const PathPlan& plan = state.open.draft.motion->plan;
  PlanEdit pending;
  segmentRows(plan, pending);
  arcShapeRows(plan, pending);
  waypointRows(state, plan, pending);
  addWaypointRows(state, pending);
  if (ImGui::Button("new path at the tool")) state.queue(ActionKind::NewPath);
  markItem(state, "new path");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("replaces this path (Ctrl+Z brings it back)");
  hint(
      "in the top, side and front views, drag a waypoint or via marker to move it; Shift+click to add a waypoint on "
      "the plane "
      "through the last one");
  if (pending.edit) editPath(state, pending.what, pending.edit, dragContinues());
  const PathFeasibility* feasibility = state.open.results->feasibility.get();
  if (feasibility && feasibility->problem)
    ImGui::TextWrapped("out of reach (orange in the view): %s", feasibility->problem->message.c_str());
}

}  // namespace kinelab
