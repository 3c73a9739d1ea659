// Closed-form inverse kinematics for six-joint arms in Pieper's case with a spherical wrist: the
// axes of joints 1 and 2 meet (the shoulder), those of joints 4, 5 and 6 meet (the wrist centre),
// joint 3 is revolute (puma560: an elbow) or prismatic (stanford). All eight branches, each named
// and marked within/outside the limits. Read off the model at q = 0, so any description works.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>

#include "closed_form_ik.hpp"
#include "name_table.hpp"
#include "robot.hpp"
#include "rotation_subproblems.hpp"

namespace kinelab {

/// The arm's axes at q = 0 in the base frame (q moves them by the product of exponentials).
struct SphericalWristGeometry {
  std::array<RotationAxis, 6> axes;                    ///< joint 3's direction is its sliding direction when prismatic
  bool prismatic_elbow = false;                        ///< joint 3 slides (stanford) instead of turning (puma560)
  Eigen::Vector3d shoulder = Eigen::Vector3d::Zero();  ///< where the axes of joints 1 and 2 meet
  Eigen::Vector3d wrist_home = Eigen::Vector3d::Zero();     ///< the wrist centre at q = 0
  Eigen::Vector3d wrist_in_tool = Eigen::Vector3d::Zero();  ///< the wrist centre in the tool frame (fixed)
  Eigen::Isometry3d home = Eigen::Isometry3d::Identity();   ///< base_T_tool at q = 0

  /// The geometry, or nothing with `why` set ("joint 5's axis does not meet joint 4's ...").
  static std::optional<SphericalWristGeometry> fromRobot(const Robot& robot, std::string* why = nullptr);
};

/// Shoulder: looking from joint 1's axis toward the wrist centre (along joint 1's axis, "from
/// above" for an upright arm), the arm's plane (normal to joint 2's axis) lies to the left or right.
enum class ShoulderBranch { Left, Right };
/// Elbow, for a revolute joint 3: the elbow (joint 3's axis) on one side or the other of the line
/// from the shoulder to the wrist centre, in the arm's plane; "up" is above it when the arm reaches
/// out level, and the two elbows of a pose always differ. For a prismatic joint 3: the larger
/// extension, or the other root (which reaches through the shoulder).
enum class ElbowBranch { Up, Down, Extended, Reversed };
/// Wrist: q5 in [0, pi) or in [-pi, 0): (q4 + pi, -q5, q6 + pi) turns the wrist over to the same pose.
enum class WristBranch { NoFlip, Flip };
inline constexpr NameTable<ShoulderBranch, 2> kShoulderBranchNames{
    {{{ShoulderBranch::Left, "shoulder left"}, {ShoulderBranch::Right, "shoulder right"}}}};
inline constexpr NameTable<ElbowBranch, 4> kElbowBranchNames{{{{ElbowBranch::Up, "elbow up"},
                                                               {ElbowBranch::Down, "elbow down"},
                                                               {ElbowBranch::Extended, "extended"},
                                                               {ElbowBranch::Reversed, "reversed"}}}};
inline constexpr NameTable<WristBranch, 2> kWristBranchNames{
    {{{WristBranch::NoFlip, "wrist no flip"}, {WristBranch::Flip, "wrist flip"}}}};

struct WristIkSolution {
  Eigen::Matrix<double, 6, 1> q;  // left uninitialised: the solver fills every entry it reports
  ShoulderBranch shoulder = ShoulderBranch::Left;
  ElbowBranch elbow = ElbowBranch::Up;
  WristBranch wrist = WristBranch::NoFlip;
  bool within_limits = false;
  unsigned violated_joints = 0;  ///< bit i set when joint i is outside its limits
  /// "shoulder right, elbow up, wrist no flip".
  std::string name() const;
};

using WristIkResult = ClosedFormIkResult<WristIkSolution>;

/// Every closed-form solution for the tool pose `target` (base frame). A revolute joint's value is
/// moved by whole turns into its limits where it can be (the turn nearest the range's middle),
/// else wrapped into (-pi, pi]. Status Solved when one is within limits; OutsideJointLimits (the
/// reason names the joints) or OutOfReach (the wrist centre's distance from the shoulder and the
/// range the arm spans) otherwise. At a wrist singularity (axes 4 and 6 in line) q4 + q6 is what
/// counts: q4 keeps 0's side and q6 takes the rest. Throws std::invalid_argument for a
/// non-finite target.
WristIkResult solveSphericalWristIk(const Robot& robot, const SphericalWristGeometry& geometry,
                                    const Eigen::Isometry3d& target);

}  // namespace kinelab
