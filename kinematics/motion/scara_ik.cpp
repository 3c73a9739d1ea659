// Closed-form inverse kinematics for SCARA-shaped arms.
#include "scara_ik.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "angles.hpp"
#include "fast_trig.hpp"
#include "forward_kinematics.hpp"

namespace kinelab {
namespace {

constexpr double kGeometryTolerance = 1e-9;  // m and rad: model read-off at q = 0
constexpr double kReachTolerance = 1e-12;    // m: rounding at the boundary of the annulus

bool fail(std::string* why, const std::string& text) {
  if (why) *why = text;
  return false;
}

/// Joint values v + 2 pi k inside the limits (at most 3, so limits spanning up to 6 pi), or the
/// wrapped value when none is.
int revoluteCandidates(double v, const Joint& joint, std::array<double, 3>& out, bool& inside) {
  const double base = wrapToPi(v);
  if (joint.lower > -kPi && joint.upper < kPi) {  // the usual case: only the wrapped value can fit
    out[0] = base;
    inside = joint.withinLimits(base, 1e-12);
    return 1;
  }
  int n = 0;
  for (int k = -2; k <= 2 && n < 3; ++k) {
    const double candidate = base + 2.0 * kPi * k;
    if (joint.withinLimits(candidate, 1e-12)) out[n++] = candidate;
  }
  inside = n > 0;
  if (n == 0) out[n++] = base;
  return n;
}

}  // namespace

double toolHeading(const Eigen::Matrix3d& R) {
  if (std::hypot(R(0, 0), R(1, 0)) > 1e-9) return std::atan2(R(1, 0), R(0, 0));
  return std::atan2(-R(0, 1), R(1, 1));
}

std::optional<ScaraGeometry> ScaraGeometry::fromRobot(const Robot& robot, std::string* why) {
  const auto& j = robot.joints();
  if (robot.dof() != 4 || !j[0].isRevolute() || !j[1].isRevolute() || j[2].isRevolute() || !j[3].isRevolute()) {
    fail(why, "not SCARA-shaped: needs exactly 4 joints of types revolute, revolute, prismatic, revolute");
    return std::nullopt;
  }
  const FrameSet frames = linkFrames(robot, Eigen::VectorXd::Zero(4));
  ScaraGeometry g;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d axis = frames.joint[i].linear().col(static_cast<int>(robot.links()[i].axis));
    if (axis.head<2>().norm() > kGeometryTolerance) {
      fail(why, "not SCARA-shaped: joint " + std::to_string(i + 1) + "'s axis is not parallel to the base z axis");
      return std::nullopt;
    }
    g.sign[i] = axis.z() > 0.0 ? 1.0 : -1.0;
  }
  const Eigen::Vector2d p1 = frames.joint[0].translation().head<2>();
  const Eigen::Vector2d p2 = frames.joint[1].translation().head<2>();
  const Eigen::Vector2d p4 = frames.joint[3].translation().head<2>();
  const Eigen::Vector2d tool = frames.tool.translation().head<2>();
  if ((tool - p4).norm() > kGeometryTolerance) {
    std::ostringstream out;
    out << "not SCARA-shaped for the closed form: the tool point is " << (tool - p4).norm()
        << " m off joint 4's axis, so q4 moves it";
    fail(why, out.str());
    return std::nullopt;
  }
  g.axis1 = p1;
  g.a1 = (p2 - p1).norm();
  g.a2 = (tool - p2).norm();
  if (g.a1 < kGeometryTolerance || g.a2 < kGeometryTolerance) {
    fail(why, "not SCARA-shaped: a link of the planar arm has zero length");
    return std::nullopt;
  }
  g.home1 = std::atan2(p2.y() - p1.y(), p2.x() - p1.x());
  g.home2 = wrapToPi(std::atan2(tool.y() - p2.y(), tool.x() - p2.x()) - g.home1);
  g.z_home = frames.tool.translation().z();
  g.heading_home = toolHeading(frames.tool.linear());
  return g;
}

namespace {

/// True when the target's distance r from joint 1's axis (squared) is within the arm's reach.
bool withinReach(const ScaraGeometry& g, double r_squared) {
  const double reach = g.a1 + g.a2, gap = std::abs(g.a1 - g.a2);
  return r_squared <= (reach + kReachTolerance) * (reach + kReachTolerance) &&
         !(gap > kReachTolerance && r_squared < (gap - kReachTolerance) * (gap - kReachTolerance));
}

/// Why it is not: too far or too close.
std::string reachProblem(const ScaraGeometry& g, double r_squared) {
  const double reach = g.a1 + g.a2, gap = std::abs(g.a1 - g.a2);
  const double rr = std::sqrt(r_squared);
  std::ostringstream out;
  out.precision(6);
  if (rr > reach)
    out << "too far: r = " << rr << " m > a1 + a2 = " << reach << " m";
  else
    out << "too close: r = " << rr << " m < |a1 - a2| = " << gap << " m";
  out << " (r: distance from joint 1's axis in the base x-y plane)";
  return out.str();
}

/// The planar two-link triangle for a target at r from joint 1's axis: the elbow's opening |u2|
/// and the two angles u1 is made of, u1 = target_angle -+ elbow_angle.
struct ElbowTriangle {
  double u2_magnitude, target_angle, elbow_angle;
};
ElbowTriangle elbowTriangle(const ScaraGeometry& g, const Eigen::Vector2d& r, double r_squared) {
  const double c2 = std::clamp((r_squared - g.a1 * g.a1 - g.a2 * g.a2) / (2.0 * g.a1 * g.a2), -1.0, 1.0);
  const double s2_magnitude = std::sqrt(1.0 - c2 * c2);
  // acos(c2) from the sine already at hand; three independent atan2 calls serve both branches.
  return {atan2Fast(s2_magnitude, c2), atan2Fast(r.y(), r.x()), atan2Fast(g.a2 * s2_magnitude, g.a1 + g.a2 * c2)};
}

/// One elbow branch: every candidate value of each revolute joint (wrappings within the limits, or
/// the wrapped value when none is inside) and whether the branch's values are inside. Strings are
/// built only to explain a failure, so the solved path allocates nothing.
struct Branch {
  Elbow elbow;
  std::array<std::array<double, 3>, 4> candidates;
  std::array<int, 4> count;
  std::array<bool, 4> inside;
  bool allInside() const { return inside[0] && inside[1] && inside[2] && inside[3]; }
};

/// The branch of elbow sign `sign` (-1: q2 < 0 at home signs) with the prismatic value q3, into `info`.
void elbowBranch(const ScaraGeometry& g, const std::vector<Joint>& joints, const ScaraTarget& target,
                 const ElbowTriangle& t, double sign, double q3, bool q3_inside, Branch& info) {
  info.count = {1, 1, 1, 1};
  const double u2 = sign * t.u2_magnitude;
  const double u1 = wrapToPi(t.target_angle - sign * t.elbow_angle);
  const double q1 = g.sign[0] * (u1 - g.home1);
  const double q2 = g.sign[1] * (u2 - g.home2);
  info.count[0] = revoluteCandidates(q1, joints[0], info.candidates[0], info.inside[0]);
  info.count[1] = revoluteCandidates(q2, joints[1], info.candidates[1], info.inside[1]);
  info.candidates[2][0] = q3;
  info.inside[2] = q3_inside;
  if (target.heading) {
    const double q4 = g.sign[3] * (*target.heading - g.heading_home - g.sign[0] * q1 - g.sign[1] * q2);
    info.count[3] = revoluteCandidates(q4, joints[3], info.candidates[3], info.inside[3]);
  } else {  // q4 is free: the value nearest 0 within its limits
    info.candidates[3][0] = std::clamp(0.0, joints[3].lower, joints[3].upper);
    info.inside[3] = true;
  }
  info.elbow = wrapToPi(q2) < 0.0 ? Elbow::Negative : Elbow::Positive;
}

/// Every combination of the branch's candidates into `result` (up to its capacity).
void addSolutions(const Branch& info, ScaraIkResult& result) {
  const bool inside = info.allInside();
  for (int i1 = 0; i1 < info.count[0]; ++i1)
    for (int i2 = 0; i2 < info.count[1]; ++i2)
      for (int i4 = 0; i4 < info.count[3]; ++i4) {
        if (result.count == ScaraIkResult::kCapacity) {
          result.truncated = true;
          continue;
        }
        ScaraSolution& s = result.solutions[result.count++];
        s.q = Eigen::Vector4d(info.candidates[0][i1], info.candidates[1][i2], info.candidates[2][0],
                              info.candidates[3][i4]);
        s.elbow = info.elbow;
        s.within_limits = inside;
        s.violated_joints = 0;
        for (int k = 0; k < 4; ++k)
          if (!info.inside[k]) s.violated_joints |= 1u << k;
      }
}

/// "every solution violates a joint limit: elbow q2 < 0: d3 = 1.5 m outside [0.25, 1] m; ..."
std::string limitsReason(const std::array<Branch, 2>& branch, int branches, const std::vector<Joint>& joints) {
  std::string violations;
  for (int b = 0; b < branches; ++b) {
    const Branch& info = branch[b];
    std::string list;
    for (int k = 0; k < 4; ++k)
      if (!info.inside[k]) list += (list.empty() ? "" : ", ") + limitBreachText(joints[k], info.candidates[k][0]);
    violations += (violations.empty() ? "" : "; ") +
                  std::string(info.elbow == Elbow::Negative ? "elbow q2 < 0: " : "elbow q2 >= 0: ") + list;
  }
  return "every solution violates a joint limit: " + violations;
}

}  // namespace

ScaraIkResult solveScaraIk(const Robot& robot, const ScaraGeometry& g, const ScaraTarget& target) {
  ScaraIkResult result;
  const auto& joints = robot.joints();
  if (!target.position.allFinite() || (target.heading && !std::isfinite(*target.heading))) {
    result.reason = "target has a non-finite value (NaN or infinity)";
    return result;  // OutOfReach
  }
  const Eigen::Vector2d r = target.position.head<2>() - g.axis1;
  const double r_squared = r.squaredNorm();  // no square root on the solved path
  if (!withinReach(g, r_squared)) {
    result.reason = reachProblem(g, r_squared);
    return result;  // OutOfReach
  }
  const ElbowTriangle triangle = elbowTriangle(g, r, r_squared);
  const double q3 = g.sign[2] * (target.position.z() - g.z_home);
  const bool q3_inside = joints[2].withinLimits(q3);
  const int branches = triangle.u2_magnitude > 0.0 ? 2 : 1;  // stretched or folded: one elbow only
  std::array<Branch, 2> branch;                              // filled for each branch used; no zeroing on the hot path
  for (int b = 0; b < branches; ++b)
    elbowBranch(g, joints, target, triangle, b == 0 ? -1.0 : 1.0, q3, q3_inside, branch[b]);
  // Solutions within the limits first, then the others.
  for (const bool want_inside : {true, false})
    for (int b = 0; b < branches; ++b)
      if (branch[b].allInside() == want_inside) addSolutions(branch[b], result);
  const bool any_inside = branch[0].allInside() || (branches == 2 && branch[1].allInside());
  if (any_inside) {
    result.status = IkStatus::Solved;
    return result;
  }
  result.status = IkStatus::OutsideJointLimits;
  result.reason = limitsReason(branch, branches, joints);
  return result;
}

}  // namespace kinelab
