// Closed-form IK for arms with a spherical wrist: the wrist centre's distance from the shoulder
// fixes joint 3 (subproblem 3, or a quadratic for a sliding joint), two rotations about the
// shoulder's axes carry the wrist centre there (subproblem 2), and the wrist's three rotations
// make up the rest of the orientation (subproblems 2 and 1).
#include "spherical_wrist_ik.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "angles.hpp"
#include "fast_trig.hpp"
#include "forward_kinematics.hpp"

namespace kinelab {
namespace {

constexpr double kGeometryTolerance = 1e-9;  // m and rad: the model read off at q = 0

bool fail(std::string* why, const std::string& text) {
  if (why) *why = text;
  return false;
}

/// Where two axes meet, or nothing when they are parallel or pass each other by more than the tolerance.
std::optional<Eigen::Vector3d> meeting(const RotationAxis& a, const RotationAxis& b) {
  const Eigen::Vector3d n = a.direction.cross(b.direction);
  if (n.norm() < kGeometryTolerance) return std::nullopt;
  const Eigen::Vector3d d = b.point - a.point;
  if (std::abs(d.dot(n.normalized())) > kGeometryTolerance) return std::nullopt;
  // a.point + s a.direction = b.point + t b.direction: s from the cross products with b.direction.
  const double s = d.cross(b.direction).dot(n) / n.squaredNorm();
  return Eigen::Vector3d(a.point + s * a.direction);
}

bool onAxis(const RotationAxis& axis, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = p - axis.point;
  return (d - axis.direction * axis.direction.dot(d)).norm() < kGeometryTolerance;
}

/// The joint value moved by whole turns (at most two) into the limits, nearest the range's middle,
/// else wrapped. The turn nearest the middle is the only one to try: the others lie further from
/// it, so when it is outside the range they are too.
double intoLimits(const Joint& joint, double value) {
  if (!joint.isRevolute()) return value;
  const double wrapped = wrapToPi(value), middle = 0.5 * (joint.lower + joint.upper);
  const double apart = std::clamp((middle - wrapped) / (2.0 * kPi), -2.0, 2.0);  // in turns
  const int turns = 2 - static_cast<int>(2.5 - apart);  // ceil(apart - 1/2): a tie takes the lower turn, as before
  const double candidate = wrapped + 2.0 * kPi * turns;
  return joint.withinLimits(candidate) ? candidate : wrapped;
}

/// Joint 3's values that put the wrist centre at `distance` from the shoulder, and the branch of each.
struct ElbowChoice {
  double q3;
  ElbowBranch branch;  ///< Extended / Reversed for a sliding joint; Up / Down decided later
};
struct ElbowChoices {
  std::array<ElbowChoice, 2> choices;
  int count = 0;
};
ElbowChoices elbowChoices(const SphericalWristGeometry& g, double distance) {
  ElbowChoices out;
  if (!g.prismatic_elbow) {
    const AngleSet angles = anglesToDistance(g.axes[2], g.wrist_home, g.shoulder, distance);
    for (int i = 0; i < angles.count; ++i) out.choices[out.count++] = {angles.angles[i], ElbowBranch::Up};
    return out;
  }
  // |wrist_home + d v - shoulder| = distance: d^2 + 2 b d + c = 0.
  const Eigen::Vector3d from = g.wrist_home - g.shoulder;
  const double b = g.axes[2].direction.dot(from), c = from.squaredNorm() - distance * distance;
  const double discriminant = b * b - c;
  if (discriminant < -1e-12) return out;
  const double root = std::sqrt(std::max(discriminant, 0.0));
  out.choices[out.count++] = {-b + root, ElbowBranch::Extended};
  if (root > 0.0) out.choices[out.count++] = {-b - root, ElbowBranch::Reversed};
  return out;
}

/// The reach of the wrist centre from the shoulder, for the out-of-reach reason.
std::string reachText(const SphericalWristGeometry& g, double distance) {
  std::ostringstream out;
  out.precision(4);
  out << "the wrist centre is " << distance << " m from the shoulder; the arm reaches ";
  const RotationAxis& axis = g.axes[2];
  const Eigen::Vector3d w = g.shoulder - axis.point, c = g.wrist_home - axis.point;
  if (g.prismatic_elbow) {
    out << "at least " << (w - axis.direction * axis.direction.dot(w)).cross(axis.direction).norm() << " m";
    return out.str();
  }
  const double along = axis.direction.dot(w - c);
  const double across_shoulder = (w - axis.direction * axis.direction.dot(w)).norm();
  const double radius = (c - axis.direction * axis.direction.dot(c)).norm();
  out << std::hypot(along, across_shoulder - radius) << " to " << std::hypot(along, across_shoulder + radius) << " m";
  return out.str();
}

/// Rot(w, turn) v for a direction w through the origin, by Rodrigues' formula for one vector,
/// c v + s (w x v) + (1 - c)(w . v) w; `back` turns by -turn (the transpose). The solver turns
/// vectors, never builds a matrix: its sines and cosines come with its angles (Turn).
inline Eigen::Vector3d turnedBy(const Eigen::Vector3d& w, const Turn& turn, const Eigen::Vector3d& v,
                                bool back = false) {
  const double s = back ? -turn.sin : turn.sin;
  return turn.cos * v + s * w.cross(v) + ((1.0 - turn.cos) * w.dot(v)) * w;
}

/// p turned about `axis` (through its point) by `turn`.
Eigen::Vector3d turned(const RotationAxis& axis, const Turn& turn, const Eigen::Vector3d& p) {
  return axis.point + turnedBy(axis.direction, turn, p - axis.point);
}

/// Which side the shoulder and the elbow are on, as the branch names say.
struct ArmSides {
  ShoulderBranch shoulder;
  ElbowBranch elbow;
};

/// The sides of the arm turned by q1 and q2 about joints 1 and 2 (elbow: Up or Down for a
/// revolute joint 3, else `elbow_branch`).
ArmSides nameArm(const SphericalWristGeometry& g, const Eigen::Vector3d& wrist, const Turn& q1, const Turn& q2,
                 ElbowBranch elbow_branch) {
  const Eigen::Vector3d reach = wrist - g.shoulder;
  const Eigen::Vector3d left = g.axes[0].direction.cross(reach);  // looking down joint 1's axis
  const Eigen::Vector3d joint2 = turnedBy(g.axes[0].direction, q1, g.axes[1].direction);
  const double offset = reach.dot(joint2);  // the arm's plane lies at offset * joint2 from the shoulder
  const double side = (std::abs(offset) > kGeometryTolerance ? offset : 1.0) * joint2.dot(left);
  const ShoulderBranch shoulder = side > 0.0 ? ShoulderBranch::Left : ShoulderBranch::Right;
  if (g.prismatic_elbow) return {shoulder, elbow_branch};
  // The two elbows mirror each other across the line from the shoulder to the wrist centre, in
  // the arm's plane. Seen with that plane's normal pointing left, "up" turns from the elbow to the
  // wrist clockwise: for a reach along +x with joint 1 along +z, the elbow above the line.
  const Eigen::Vector3d normal = joint2.dot(left) >= 0.0 ? joint2 : Eigen::Vector3d(-joint2);
  const Eigen::Vector3d elbow = turned(g.axes[0], q1, turned(g.axes[1], q2, g.axes[2].point)) - g.shoulder;
  return {shoulder, elbow.cross(reach).dot(normal) >= 0.0 ? ElbowBranch::Up : ElbowBranch::Down};
}

/// Each joint value moved into its limits where a whole turn does it, and the joints still outside marked.
void placeInLimits(const Robot& robot, WristIkSolution& s) {
  s.violated_joints = 0;
  for (int j = 0; j < 6; ++j) {
    s.q[j] = intoLimits(robot.joints()[j], s.q[j]);
    if (!robot.joints()[j].withinLimits(s.q[j])) s.violated_joints |= 1u << j;
  }
  s.within_limits = s.violated_joints == 0;
}

/// The solutions within the limits first, each group in the order found (a stable partition
/// without std::stable_partition's heap buffer).
void withinLimitsFirst(WristIkResult& result) {
  std::array<WristIkSolution, WristIkResult::kCapacity> ordered;
  int n = 0;
  for (const bool within : {true, false})
    for (int k = 0; k < result.count; ++k)
      if (result.solutions[k].within_limits == within) ordered[n++] = result.solutions[k];
  std::copy(ordered.begin(), ordered.begin() + n, result.solutions.begin());
}

}  // namespace

std::string WristIkSolution::name() const {
  return std::string(kShoulderBranchNames.name(shoulder)) + ", " + kElbowBranchNames.name(elbow) + ", " +
         kWristBranchNames.name(wrist);
}

std::optional<SphericalWristGeometry> SphericalWristGeometry::fromRobot(const Robot& robot, std::string* why) {
  const auto& joints = robot.joints();
  if (robot.dof() != 6) return fail(why, "needs 6 joints, has " + std::to_string(robot.dof())), std::nullopt;
  for (const int i : {0, 1, 3, 4, 5})
    if (!joints[i].isRevolute()) return fail(why, "joint " + std::to_string(i + 1) + " must be revolute"), std::nullopt;
  const FrameSet frames = linkFrames(robot, Eigen::VectorXd::Zero(6));
  SphericalWristGeometry g;
  for (int i = 0; i < 6; ++i)
    g.axes[i] = {frames.joint[i].linear().col(static_cast<int>(robot.links()[i].axis)), frames.joint[i].translation()};
  g.prismatic_elbow = !joints[2].isRevolute();
  const std::optional<Eigen::Vector3d> shoulder = meeting(g.axes[0], g.axes[1]);
  if (!shoulder) return fail(why, "the axes of joints 1 and 2 do not meet (no shoulder point)"), std::nullopt;
  const std::optional<Eigen::Vector3d> wrist = meeting(g.axes[3], g.axes[4]);
  if (!wrist || !onAxis(g.axes[5], *wrist))
    return fail(why, "the axes of joints 4, 5 and 6 do not meet in one point (no spherical wrist)"), std::nullopt;
  if (g.axes[4].direction.cross(g.axes[5].direction).norm() < kGeometryTolerance)
    return fail(why, "the axes of joints 5 and 6 are parallel"), std::nullopt;
  if (!g.prismatic_elbow && onAxis(g.axes[2], *wrist))
    return fail(why, "the wrist centre lies on joint 3's axis"), std::nullopt;
  g.shoulder = *shoulder;
  g.wrist_home = *wrist;
  g.home = frames.tool;
  g.wrist_in_tool = frames.tool.inverse() * *wrist;
  return g;
}

WristIkResult solveSphericalWristIk(const Robot& robot, const SphericalWristGeometry& g,
                                    const Eigen::Isometry3d& target) {
  if (!target.matrix().allFinite()) throw std::invalid_argument("IK target pose has a non-finite entry");
  WristIkResult result;
  const Eigen::Vector3d wrist = target * g.wrist_in_tool;
  const double distance = (wrist - g.shoulder).norm();
  const RotationAxis shoulder1{g.axes[0].direction, g.shoulder}, shoulder2{g.axes[1].direction, g.shoulder};
  const Eigen::Vector3d& w6 = g.axes[5].direction;
  const Eigen::Vector3d across6 = w6.unitOrthogonal();
  const Eigen::Matrix3d target_from_home = target.linear() * g.home.linear().transpose();
  const Eigen::Vector3d w6_target = target_from_home * w6, across6_home_target = target_from_home * across6;
  // Each rotation turns vectors by the cosine and sine found with its angle (Turn): only joint 3's,
  // from an arccosine, calls sinCos. Sines, cosines and 3x3 products were most of the solver's time.
  const ElbowChoices elbows = elbowChoices(g, distance);
  for (int e = 0; e < elbows.count; ++e) {
    const ElbowChoice& elbow = elbows.choices[e];
    Turn turn3{elbow.q3};  // a sliding joint 3 turns nothing
    if (!g.prismatic_elbow) sinCos(elbow.q3, turn3.sin, turn3.cos);
    const Eigen::Vector3d moved = g.prismatic_elbow ? Eigen::Vector3d(g.wrist_home + elbow.q3 * g.axes[2].direction)
                                                    : turned(g.axes[2], turn3, g.wrist_home);
    const AnglePairs arm = anglesOnto(shoulder1, shoulder2, moved, wrist);
    for (int a = 0; a < arm.count; ++a) {
      const Turn &q1 = arm.turns[a][0], &q2 = arm.turns[a][1];  // named, not bound: the lambda captures them
      // (R1 R2 R3)^T applied to the target's joint-6 axis and its across6: the wrist's part.
      auto unturned = [&](const Eigen::Vector3d& v) {
        const Eigen::Vector3d v12 = turnedBy(g.axes[1].direction, q2, turnedBy(g.axes[0].direction, q1, v, true), true);
        return g.prismatic_elbow ? v12 : turnedBy(g.axes[2].direction, turn3, v12, true);
      };
      const Eigen::Vector3d across6_target = unturned(across6_home_target);  // where joint 6 must turn across6
      const ArmSides sides = nameArm(g, wrist, q1, q2, elbow.branch);
      const AnglePairs turns = anglesOnto({g.axes[3].direction, Eigen::Vector3d::Zero()},
                                          {g.axes[4].direction, Eigen::Vector3d::Zero()}, w6, unturned(w6_target));
      for (int t = 0; t < turns.count && result.count < WristIkResult::kCapacity; ++t) {
        const auto& [q4, q5] = turns.turns[t];
        // (R4 R5)^T applied to a vector, one rotation at a time.
        const Eigen::Vector3d unturned6 =
            turnedBy(g.axes[4].direction, q5, turnedBy(g.axes[3].direction, q4, across6_target, true), true);
        const double q6 = angleOnto({w6, Eigen::Vector3d::Zero()}, across6, unturned6);
        WristIkSolution& s = result.solutions[result.count++];
        s.q << q1.angle, q2.angle, elbow.q3, q4.angle, q5.angle, q6;
        s.shoulder = sides.shoulder;
        s.elbow = sides.elbow;
        s.wrist = wrapToPi(q5.angle) >= 0.0 ? WristBranch::NoFlip : WristBranch::Flip;
        placeInLimits(robot, s);
      }
    }
  }
  withinLimitsFirst(result);
  if (result.count == 0) {
    result.reason = "out of reach: " + reachText(g, distance);
  } else if (result.solutions[0].within_limits) {
    result.status = IkStatus::Solved;
  } else {
    result.status = IkStatus::OutsideJointLimits;
    const WristIkSolution& first = result.solutions[0];
    std::string list;
    for (int j = 0; j < 6; ++j)
      if (first.violated_joints & (1u << j))
        list += (list.empty() ? "" : ", ") + limitBreachText(robot.joints()[j], first.q[j]);
    result.reason = "every branch breaks a joint limit (" + first.name() + ": " + list + ")";
  }
  return result;
}

}  // namespace kinelab
