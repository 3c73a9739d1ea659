// The Cartesian jog's closed-form IK, whichever solver the arm has (SCARA: position and tool angle;
// a spherical wrist: the full pose), as named branches, and which of them the view shows: never
// one outside the joint limits unless the user asked for it by name.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "ik_status.hpp"
#include "robot.hpp"

namespace kinelab {

struct IkBranch {
  Eigen::VectorXd q;  ///< rad, m; revolute joints moved by whole turns into their limits where they fit
  std::string name;   ///< "q2 < 0 elbow", "shoulder right, elbow up, wrist no flip"
  bool within_limits = false;
};

struct IkBranches {
  std::vector<IkBranch> branches;  ///< those within the limits first
  IkStatus status = IkStatus::OutOfReach;
  std::string reason;       ///< empty when solved
  std::string singularity;  ///< what a singular wrist, shoulder or elbow means for the branches; empty when none is
};

/// The jog target: a position, and the tool angle (SCARA) or roll-pitch-yaw (others), base frame.
struct JogTarget {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double heading = 0.0;                           ///< rad, SCARA-shaped arms
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();  ///< rad, fixed x, y, z
};

/// The target at a tool pose (the jog's "from the arm").
JogTarget jogTargetAt(const Eigen::Isometry3d& pose);

/// Every closed-form branch for the target, or none when the arm has no closed-form solver (the
/// numerical one then serves).
std::optional<IkBranches> closedFormBranches(const Robot& robot, const JogTarget& target);

/// The tool pose the target asks for: for a SCARA its position with `tool_now` turned about z to
/// the heading (the ghost frame the view draws); otherwise position and roll-pitch-yaw.
Eigen::Isometry3d targetPose(const Robot& robot, const JogTarget& target, const Eigen::Matrix3d& tool_now);

/// The branch whose joint values are nearest `q` (revolute differences wrapped to one turn), or
/// none without branches: the one "from the arm" highlights, so that the list names the arm shown.
std::optional<int> nearestBranch(const Robot& robot, const IkBranches& ik, const Eigen::VectorXd& q);

/// The branch to show: `chosen` when it is within the limits, or outside them and asked for
/// `anyway`; else the first within the limits; none when every branch breaks a limit and none was
/// asked for (the arm then stays where it is).
std::optional<int> branchToShow(const IkBranches& ik, int chosen, bool anyway);

}  // namespace kinelab
