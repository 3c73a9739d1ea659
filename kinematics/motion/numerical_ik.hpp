// General numerical inverse kinematics for any chain: damped least squares with Levenberg-Marquardt
// damping (Sugihara 2011), joint limits respected by projection, random restarts, and an honest status.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "ik_status.hpp"
#include "robot.hpp"

namespace kinelab {

/// Which pose components the solver must match: (x, y, z, rotation about x, y, z) in the base frame.
using TaskMask = std::array<bool, 6>;
inline constexpr TaskMask kFullPose{true, true, true, true, true, true};
inline constexpr TaskMask kPositionOnly{true, true, true, false, false, false};

struct NumericalIkOptions {
  TaskMask mask = kFullPose;
  /// Total iterations over all attempts (the first from `initial`, the rest from seeded random starts).
  int max_iterations = 1000;
  /// An attempt is abandoned for a fresh random start after this many iterations, or earlier when
  /// it stagnates (its error less than halved over 10 iterations).
  int iterations_per_attempt = 80;
  /// Success when the masked error norm (m and rad together) falls below this.
  double tolerance = 1e-10;
  bool respect_limits = true;
  std::uint64_t seed = 1;
  /// Starting configuration; the middle of the joint ranges when absent.
  std::optional<Eigen::VectorXd> initial;
};

struct NumericalIkResult {
  IkStatus status = IkStatus::NotConverged;
  std::string reason;  ///< empty when solved
  Eigen::VectorXd q;   ///< the best configuration found (within limits when respect_limits)
  int iterations = 0;
  int attempts = 0;
  double residual = 0.0;  ///< masked error norm at q
};

/// The 6-vector error (target position - position; rotation vector of target_R * R^T), base frame.
Eigen::Matrix<double, 6, 1> poseError(const Eigen::Isometry3d& target, const Eigen::Isometry3d& actual);

/// Solves base_T_tool(q) = target for the masked components. Throws std::invalid_argument for a
/// non-finite target, a wrong-sized initial guess or an empty mask.
NumericalIkResult solveIkNumerical(const Robot& robot, const Eigen::Isometry3d& target,
                                   const NumericalIkOptions& options = {});

}  // namespace kinelab
