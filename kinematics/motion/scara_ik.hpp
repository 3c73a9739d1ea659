// Closed-form inverse kinematics for SCARA-shaped arms: every solution (both elbows, every
// wrapping of the revolute joints within their limits), each marked within/outside the limits.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>

#include "closed_form_ik.hpp"
#include "robot.hpp"

namespace kinelab {

/// The planar geometry of a robot with joints R, R, P, R whose four axes are parallel to the base
/// z axis and whose tool point lies on joint 4's axis, read off its model at q = 0 (so it works for
/// any description, standard or modified D-H, ETS or screws).
struct ScaraGeometry {
  Eigen::Vector2d axis1 = Eigen::Vector2d::Zero();  ///< where joint 1's axis meets the base x-y plane
  double a1 = 0.0;                                  ///< planar distance from joint 1's axis to joint 2's axis, m
  double a2 = 0.0;                                  ///< planar distance from joint 2's axis to the tool point, m
  double home1 = 0.0;                               ///< direction of link 1 in the base plane at q = 0, rad
  double home2 = 0.0;                               ///< elbow angle between link 1 and link 2 at q = 0, rad
  double z_home = 0.0;                              ///< tool height at q = 0, m
  double heading_home = 0.0;                        ///< tool angle at q = 0, rad
  std::array<double, 4> sign{1.0, 1.0, 1.0, 1.0};   ///< +1 where joint i's axis points along +z_base

  /// The geometry, or nothing with `why` set when the robot is not SCARA-shaped.
  static std::optional<ScaraGeometry> fromRobot(const Robot& robot, std::string* why = nullptr);
};

/// Tool angle about the base z axis: the heading of the tool x axis in the base x-y plane
/// (of the y axis minus 90 deg when x is vertical). For the seed SCARA it is q1 + q2 + q4.
double toolHeading(const Eigen::Matrix3d& base_R_tool);

enum class Elbow { Negative, Positive };  ///< sign of the elbow angle q2 (seed path: q2 < 0)

struct ScaraSolution {
  Eigen::Vector4d q;  // left uninitialised: the solver fills every entry it reports
  Elbow elbow = Elbow::Negative;
  bool within_limits = false;
  unsigned violated_joints = 0;  ///< bit i set when joint i is outside its limits
};

/// Target: tool position in the base frame, and the tool angle (toolHeading) if it matters; when
/// absent, q4 is free and set to 0.
struct ScaraTarget {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::optional<double> heading;
};

using ScaraIkResult = ClosedFormIkResult<ScaraSolution>;

/// All closed-form solutions. Status Solved when one is within limits; OutsideJointLimits (the
/// reason names each violated joint, e.g. z out of the prismatic range) or OutOfReach
/// (r > a1 + a2, r < |a1 - a2|) otherwise. A target on joint 1's axis with a1 = a2 leaves q1 free;
/// it is set to 0.
ScaraIkResult solveScaraIk(const Robot& robot, const ScaraGeometry& geometry, const ScaraTarget& target);

}  // namespace kinelab
