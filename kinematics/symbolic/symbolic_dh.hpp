// Forward kinematics of a D-H robot multiplied out symbolically: each row's A_i in the joint
// variable with each parameter a number or a kept symbol, the cumulative T_0^i and the tool pose.
// Constant angles within 1e-9 rad of a multiple of 90 deg fold to exact 0 and +-1, so the Panda's
// 1.570796326794897 counts as 90 deg and leaves no 6.1e-17 terms behind.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "robot.hpp"
#include "trig_polynomial.hpp"

namespace kinelab::symbolic {

/// A 4x4 homogeneous transform of polynomials (the last row 0 0 0 1).
struct Transform {
  std::array<std::array<Polynomial, 4>, 4> m;
  static Transform identity();
  /// A numeric transform, its entries within 1e-9 of 0 or +-1 folded to them.
  static Transform numeric(const Eigen::Isometry3d& T);
  friend Transform operator*(const Transform& a, const Transform& b);
  Transform withAngleSums() const;
  /// The numeric value at joint values q and parameter values.
  Eigen::Matrix4d evaluate(const std::vector<double>& q, const std::vector<double>& parameters) const;
};

/// The name of row j's parameter `which` (0 a, 1 alpha, 2 d, 3 theta): a1 alpha1 d1 theta1 in the
/// standard convention (row j = 0 is 1), a0 alpha0 d1 theta1 in the modified one.
std::string parameterName(DhConvention convention, int j, int which);

/// Which of a row's four parameters are kept as symbols (in the order a, alpha, d, theta; the
/// joint's own variable is always a symbol).
using KeptParameters = std::array<bool, 4>;

struct SymbolicForwardKinematics {
  DhConvention convention = DhConvention::Standard;
  Transform base;                        ///< frame 0 in the world
  std::vector<Transform> joint;          ///< A_i, one per row
  std::vector<Transform> cumulative;     ///< T_0^i = base A_1 ... A_i
  Transform tool;                        ///< T_0^n times the tool transform
  SymbolNames names;                     ///< the joints' names and the kept parameters' (a1, alpha2, d3, theta4)
  std::vector<double> parameter_values;  ///< the robot's values of the kept parameters, for checks

  /// The frame whose z is joint j's axis and whose origin is on it: T_0^{j-1} in the standard
  /// convention (the base for joint 0), T_0^j in the modified one.
  const Transform& axisFrame(int j) const;
};

/// The robot's D-H product, each row's parameters kept as symbols where `kept` says (missing rows:
/// all numbers). Throws std::invalid_argument for a robot without a D-H table or of more than 64
/// joints (one bit per joint names an angle sum).
SymbolicForwardKinematics deriveForwardKinematics(const Robot& robot, const std::vector<KeptParameters>& kept = {});

}  // namespace kinelab::symbolic
