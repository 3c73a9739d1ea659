// The annulus and height range of an arm with parallel revolute axes.
#include "radial_reach.hpp"

#include <algorithm>

#include "forward_kinematics.hpp"

namespace kinelab {

double RadialReach::radius(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d d = p - axis_point;
  return (d - d.dot(axis) * axis).norm();
}

double RadialReach::height(const Eigen::Vector3d& p) const { return (p - axis_point).dot(axis); }

std::optional<RadialReach> radialReach(const Robot& robot) {
  if (robot.dof() == 0 || !robot.joints()[0].isRevolute()) return std::nullopt;
  const FrameSet frames = linkFrames(robot, Eigen::VectorXd::Zero(robot.dof()));
  auto axisOf = [&](int i) {
    return frames.joint[i].linear().col(static_cast<int>(robot.links()[i].axis)).normalized().eval();
  };
  RadialReach reach;
  reach.axis_point = frames.joint[0].translation();
  reach.axis = axisOf(0);
  // The planar links: from each revolute axis to the next, and from the last to the tool point.
  std::vector<double> links;
  Eigen::Vector3d previous = reach.axis_point;
  const Eigen::Vector3d tool = frames.tool.translation();
  double low = reach.height(tool), high = low;
  for (int i = 0; i < robot.dof(); ++i) {
    const Eigen::Vector3d axis = axisOf(i);
    if (axis.cross(reach.axis).norm() > 1e-9) return std::nullopt;  // not parallel: not planar
    const Joint& joint = robot.joints()[i];
    if (!joint.isRevolute()) {
      // Along the axis: the tool's height moves by q, over the limits (sign: the axis's sense).
      const double sense = axis.dot(reach.axis);
      low += std::min(sense * joint.lower, sense * joint.upper);
      high += std::max(sense * joint.lower, sense * joint.upper);
      continue;
    }
    const Eigen::Vector3d here = frames.joint[i].translation();
    if (i > 0) links.push_back(RadialReach{previous, reach.axis}.radius(here));
    previous = here;
  }
  links.push_back(RadialReach{previous, reach.axis}.radius(tool));
  double sum = 0.0, longest = 0.0;
  for (const double l : links) sum += l, longest = std::max(longest, l);
  reach.outer = sum;
  reach.inner = std::max(0.0, longest - (sum - longest));
  reach.lowest = low;
  reach.highest = high;
  return reach;
}

}  // namespace kinelab
