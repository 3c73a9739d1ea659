// Forward kinematics: the tool pose and every frame, through the compiled chain (fast) and through
// each of the three descriptions directly (independent references for one another).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "robot.hpp"

namespace kinelab {

/// base_T_tool(q): pose of the tool frame in the base frame. q: dof() values, rad or m.
/// Throws std::invalid_argument on a wrong size or a non-finite value.
/// Example (seed-scara): q = (0, 0, 0.5, 0) gives position (1, 0, 0.5) and the tool z axis (0, 0, -1).
Eigen::Isometry3d forwardKinematics(const Robot& robot, const Eigen::VectorXd& q);

/// Every frame for drawing: `link[0]` is frame 0 (the base transform), `link[i]` the frame of link i
/// (the D-H frame i for D-H robots; the joint frame for the other descriptions), `joint[i]` the
/// frame of joint i whose local axis is the joint axis, and `tool` the tool frame. All in the base frame.
struct FrameSet {
  std::vector<Eigen::Isometry3d> link;
  std::vector<Eigen::Isometry3d> joint;
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
};
FrameSet linkFrames(const Robot& robot, const Eigen::VectorXd& q);

/// base * A_1(q_1) ... A_n(q_n) * tool from the D-H table's closed-form rows. Requires robot.dh().
Eigen::Isometry3d forwardKinematicsDh(const Robot& robot, const Eigen::VectorXd& q);
/// base * (product of the elementary factors) * tool, one factor at a time.
Eigen::Isometry3d forwardKinematicsEts(const Robot& robot, const Eigen::VectorXd& q);
/// base * e^[S1]q1 ... e^[Sn]qn M * tool, the product of exponentials.
Eigen::Isometry3d forwardKinematicsScrews(const Robot& robot, const Eigen::VectorXd& q);

}  // namespace kinelab
