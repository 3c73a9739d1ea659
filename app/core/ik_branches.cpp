// Closed-form IK branches from the SCARA and spherical-wrist solvers.
#include "ik_branches.hpp"

#include <cmath>

#include "angles.hpp"
#include "number_range.hpp"
#include "orientation.hpp"
#include "scara_ik.hpp"
#include "spherical_wrist_ik.hpp"

namespace kinelab {
namespace {

/// The target's position with its roll-pitch-yaw.
Eigen::Isometry3d rpyPose(const JogTarget& target) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = target.position;
  pose.linear() = rotationFromRpy(target.rpy.x(), target.rpy.y(), target.rpy.z());
  return pose;
}

template <class Result>
IkBranches fromResult(const Result& result) {
  IkBranches out;
  out.status = result.status;
  out.reason = result.reason;
  for (int k = 0; k < result.count; ++k) {
    const auto& s = result.solutions[k];
    out.branches.push_back({Eigen::VectorXd(s.q), "", s.within_limits});
  }
  return out;
}

/// True when two solutions give the same joints (revolute ones up to whole turns).
bool sameJoints(const WristIkSolution& a, const WristIkSolution& b, bool prismatic_elbow) {
  for (int i = 0; i < 6; ++i) {
    const double d = a.q[i] - b.q[i];
    if (std::abs(i == 2 && prismatic_elbow ? d : std::remainder(d, 2.0 * kPi)) > 1e-6) return false;
  }
  return true;
}

/// What a singular wrist, shoulder or elbow means for the branch count a class sees; empty when
/// none is. The shoulder and the elbow are singular where two of their branches meet.
std::string singularityNote(const WristIkResult& result, bool prismatic_elbow) {
  std::vector<std::string> notes;
  for (int k = 0; k < result.count; ++k)
    if (std::abs(std::sin(result.solutions[k].q[4])) < 1e-9) {  // axes 4 and 6 in line
      notes.push_back(
          "wrist singular (q5 = 0: axes 4 and 6 in line): only q4 + q6 is fixed, so q4 keeps 0 and q6 takes the "
          "rest; a flip and its no-flip give the same pose, and the list may hold fewer than 8 branches");
      break;
    }
  bool shoulder = false, elbow = false;
  for (int k = 0; k < result.count; ++k)
    for (int l = k + 1; l < result.count; ++l) {
      const WristIkSolution &a = result.solutions[k], &b = result.solutions[l];
      if (!sameJoints(a, b, prismatic_elbow)) continue;
      shoulder |= a.shoulder != b.shoulder;
      elbow |= a.shoulder == b.shoulder && a.elbow != b.elbow;
    }
  if (shoulder)
    notes.push_back(
        "shoulder singular (the wrist centre where the left and right shoulder meet: as close to joint 1's axis as "
        "the shoulder offset allows): left and right give the same joints, so each pose counts twice in the list");
  if (elbow)
    notes.push_back(
        "elbow singular (the arm stretched out or folded: elbow up and down meet): they give the same joints, so "
        "each pose counts twice in the list");
  std::string joined;
  for (const std::string& note : notes) joined += (joined.empty() ? "" : "; ") + note;
  return joined;
}

}  // namespace

std::optional<IkBranches> closedFormBranches(const Robot& robot, const JogTarget& target) {
  if (const std::optional<ScaraGeometry> scara = ScaraGeometry::fromRobot(robot)) {
    const ScaraIkResult result = solveScaraIk(robot, *scara, {target.position, target.heading});
    IkBranches out = fromResult(result);
    for (int k = 0; k < result.count; ++k)
      out.branches[k].name = result.solutions[k].elbow == Elbow::Negative ? "q2 < 0 elbow" : "q2 >= 0 elbow";
    return out;
  }
  if (const std::optional<SphericalWristGeometry> wrist = SphericalWristGeometry::fromRobot(robot)) {
    const WristIkResult result = solveSphericalWristIk(robot, *wrist, rpyPose(target));
    IkBranches out = fromResult(result);
    for (int k = 0; k < result.count; ++k) out.branches[k].name = result.solutions[k].name();
    out.singularity = singularityNote(result, wrist->prismatic_elbow);
    return out;
  }
  return std::nullopt;
}

JogTarget jogTargetAt(const Eigen::Isometry3d& pose) {
  const EulerAngles rpy = rpyFromRotation(pose.linear());
  // Rounding leaves -1e-17 where the pose has 0, which the fields would show as "-0.0".
  const auto clean = [](double v) { return withoutNegativeZero(v, 12); };
  return {pose.translation().unaryExpr(clean), clean(toolHeading(pose.linear())),
          Eigen::Vector3d(clean(rpy.first), clean(rpy.second), clean(rpy.third))};
}

Eigen::Isometry3d targetPose(const Robot& robot, const JogTarget& target, const Eigen::Matrix3d& tool_now) {
  Eigen::Isometry3d pose = rpyPose(target);
  if (ScaraGeometry::fromRobot(robot))
    pose.linear() =
        Eigen::AngleAxisd(target.heading - toolHeading(tool_now), Eigen::Vector3d::UnitZ()).toRotationMatrix() *
        tool_now;
  return pose;
}

std::optional<int> branchToShow(const IkBranches& ik, int chosen, bool anyway) {
  const int count = static_cast<int>(ik.branches.size());
  if (chosen >= 0 && chosen < count && (anyway || ik.branches[chosen].within_limits)) return chosen;
  for (int k = 0; k < count; ++k)
    if (ik.branches[k].within_limits) return k;
  return std::nullopt;
}

std::optional<int> nearestBranch(const Robot& robot, const IkBranches& ik, const Eigen::VectorXd& q) {
  std::optional<int> nearest;
  double best = 0.0;
  for (std::size_t k = 0; k < ik.branches.size(); ++k) {
    double distance = 0.0;
    for (int j = 0; j < robot.dof(); ++j) {
      const double d = ik.branches[k].q[j] - q[j];
      distance += std::pow(robot.joints()[j].isRevolute() ? wrapToPi(d) : d, 2);
    }
    if (!nearest || distance < best) {
      nearest = static_cast<int>(k);
      best = distance;
    }
  }
  return nearest;
}

}  // namespace kinelab
