// Forward kinematics through the compiled chain and through each description.
#include "forward_kinematics.hpp"

#include <stdexcept>

#include "rigid_transform.hpp"

namespace kinelab {

Eigen::Isometry3d forwardKinematics(const Robot& robot, const Eigen::VectorXd& q) {
  robot.checkConfiguration(q);
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  walkChain(robot.folded(), q.data(), R, p, [](int, const Eigen::Matrix3d&, const Eigen::Vector3d&) {});
  Eigen::Isometry3d T;
  T.linear() = R;
  T.translation() = p;
  T.makeAffine();
  return T;
}

FrameSet linkFrames(const Robot& robot, const Eigen::VectorXd& q) {
  robot.checkConfiguration(q);
  FrameSet frames;
  Eigen::Isometry3d T = robot.base();
  frames.link.push_back(T);
  for (int i = 0; i < robot.dof(); ++i) {
    const ChainLink& link = robot.links()[i];
    T = T * link.before * jointMotion(link, q[i] + link.offset);
    frames.joint.push_back(T);
    T = T * link.after;
    frames.link.push_back(T);
  }
  frames.tool = T * robot.tool();
  return frames;
}

Eigen::Isometry3d forwardKinematicsDh(const Robot& robot, const Eigen::VectorXd& q) {
  robot.checkConfiguration(q);
  if (!robot.dh()) throw std::invalid_argument(robot.name() + " has no D-H table");
  Eigen::Isometry3d T = robot.base();
  for (int i = 0; i < robot.dof(); ++i) {
    T = T * dhTransform(robot.dh()->convention, robot.dh()->rows[i], robot.joints()[i].type, q[i]);
  }
  return T * robot.tool();
}

Eigen::Isometry3d forwardKinematicsEts(const Robot& robot, const Eigen::VectorXd& q) {
  robot.checkConfiguration(q);
  Eigen::Isometry3d T = robot.base();
  for (const ElementaryTransform& factor : robot.ets()) {
    T = T * factor.transform(factor.isJoint() ? q[factor.joint] : 0.0);
  }
  return T * robot.tool();
}

Eigen::Isometry3d forwardKinematicsScrews(const Robot& robot, const Eigen::VectorXd& q) {
  robot.checkConfiguration(q);
  Eigen::Isometry3d T = robot.base();
  for (int i = 0; i < robot.dof(); ++i) T = T * screwExp(robot.screws().axes[i], q[i]);
  return T * robot.screws().home * robot.tool();
}

}  // namespace kinelab
