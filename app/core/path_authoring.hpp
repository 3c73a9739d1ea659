// Making a path for any robot from where its tool is: a new path at the tool pose, and waypoints
// appended at the tool, typed, or clicked in a view. The tracked task follows what the arm can
// do (a planar arm: x and y; a SCARA: x, y, z and its tool angle; six joints or more: the full pose).
#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "clik.hpp"
#include "path_plan.hpp"
#include "robot.hpp"
#include "scene_document.hpp"

namespace kinelab {

/// The task components the arm can track: x, y, z, rx, ry, rz in turn, each kept when it raises
/// the rank of the chosen Jacobian rows at seeded random configurations.
TaskSelection trackableComponents(const Robot& robot);

/// A path for the arm at q (or near it, when q is singular: regularStart): P0 at the tool, P1 a
/// short step that CLIK tracks away from the limits (firstStep), one 5 s quintic line; the tool's
/// orientation held along it when the arm can track one (a SCARA's tool angle). CLIK:
/// pseudo-inverse, K = 500/s, dt = 1 ms, on the trackable components; it starts on the path.
struct NewPath {
  SceneMotion motion;
  std::string moved;    ///< why the start moved off q (empty: it did not)
  std::string problem;  ///< what could not be done (no regular start near q, no step tracked cleanly)
};
NewPath newPathAt(const Robot& robot, const Eigen::VectorXd& q);

/// Appends a waypoint with a `duration` s quintic line from the last one. Its orientation, when
/// the plan has them: `tool` (the tool's rotation; a SCARA's tool angle unwrapped to within half a
/// turn of the last waypoint's), or the last waypoint's held when none is given.
void appendWaypoint(PathPlan& plan, const Eigen::Vector3d& point, const std::optional<Eigen::Matrix3d>& tool,
                    double duration = 5.0);

/// Sets waypoint i's orientation (roll, pitch, yaw, rad); a SCARA's tool angle from its heading.
void setWaypointOrientation(PathPlan& plan, std::size_t i, const Eigen::Matrix3d& rotation);

/// Sets waypoint i's tool angle (a SCARA's heading, rad) as given, so a segment may turn by more
/// than half a turn; its rotation turns about z with it.
void setToolAngle(PathPlan& plan, std::size_t i, double angle);

/// Where the ray through a view pixel meets the plane through `on_plane` facing the camera: a
/// click in the top view lands at the last waypoint's height. `ndc` in [-1, 1]^2, y up.
std::optional<Eigen::Vector3d> pointInViewPlane(const Eigen::Matrix4f& view_projection, const Eigen::Vector2f& ndc,
                                                const Eigen::Vector3d& camera_forward, const Eigen::Vector3d& on_plane);

}  // namespace kinelab
