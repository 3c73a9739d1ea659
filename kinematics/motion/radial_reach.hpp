// The reach of an arm whose revolute joints all turn about axes parallel to joint 1's (a planar
// arm, a SCARA): the tool point stays in an annulus about joint 1's axis, inner <= r <= outer,
// at heights along that axis that only prismatic joints along it change. Out of it a point is
// out of reach whatever the joint limits; inside it, the limits may still forbid it.
#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "robot.hpp"

namespace kinelab {

struct RadialReach {
  Eigen::Vector3d axis_point = Eigen::Vector3d::Zero();  ///< on joint 1's axis, m
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();       ///< unit
  double inner = 0.0, outer = 0.0;     ///< m: |l_max - (sum - l_max)| clipped at 0, and the sum of the planar links
  double lowest = 0.0, highest = 0.0;  ///< m: the tool point's height along the axis, over the prismatic joints' limits

  /// Distance of p from joint 1's axis, m.
  double radius(const Eigen::Vector3d& p) const;
  /// Height of p along joint 1's axis (from axis_point), m.
  double height(const Eigen::Vector3d& p) const;
};

/// The reach, when joint 1 is revolute, every revolute axis is parallel to it and every prismatic
/// joint moves along it (at q = 0, within 1e-9); none otherwise (a Puma, a Panda, a Stanford arm).
std::optional<RadialReach> radialReach(const Robot& robot);

}  // namespace kinelab
