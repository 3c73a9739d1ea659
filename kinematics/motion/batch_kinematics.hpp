// Forward kinematics and Jacobians of many configurations in one call, spread over the cores:
// what the Python module's batch calls run, with its interpreter lock released.
#pragma once

#include <cstddef>

#include "robot.hpp"

namespace kinelab {

/// base_T_tool for each of `count` configurations: `q` holds count x dof values (rad, m), one
/// configuration after another; `poses` receives count row-major 4 x 4 matrices (16 values each).
/// Spread over `threads` threads (0: one per core; never more than the cores); the result is the
/// same for any count, and each
/// pose is exactly forwardKinematics' for its configuration. Throws std::invalid_argument naming the
/// first configuration and joint whose value is not finite, before any work.
void forwardKinematicsBatch(const Robot& robot, const double* q, std::size_t count, double* poses,
                            unsigned threads = 0);

/// The geometric Jacobian (as geometricJacobian) of each configuration, written as count row-major
/// 6 x dof matrices (6 dof values each). Threads and checks as forwardKinematicsBatch.
void geometricJacobianBatch(const Robot& robot, const double* q, std::size_t count, double* jacobians,
                            unsigned threads = 0);

}  // namespace kinelab
