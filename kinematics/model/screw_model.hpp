// Product-of-exponentials description: screw axes in the base frame and the home pose
// (Modern Robotics ch. 4, space form): base_T_flange(q) = e^[S1]q1 ... e^[Sn]qn M.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "rigid_transform.hpp"

namespace kinelab {

struct ScrewModel {
  /// One screw axis per joint, (omega, v): unit omega and v = -omega x p for a revolute joint
  /// through point p; omega = 0 and unit v for a prismatic joint.
  std::vector<Vector6d> axes;
  /// Pose of the flange (last link frame, before the tool transform) at q = 0.
  Eigen::Isometry3d home = Eigen::Isometry3d::Identity();
};

}  // namespace kinelab
