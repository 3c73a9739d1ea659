// Seeded random configurations, the same on every standard library (std distributions are not):
// the draws behind numerical IK's restarts, the workspace's probes and FK comparisons.
#pragma once

#include <Eigen/Dense>
#include <random>

#include "robot.hpp"

namespace kinelab {

/// A uniform draw in [0, 1) from the top 53 bits.
inline double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// Each joint uniform within its limits (a continuous joint within its one turn).
inline Eigen::VectorXd randomConfiguration(const Robot& robot, std::mt19937_64& rng) {
  Eigen::VectorXd q(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& j = robot.joints()[i];
    q[i] = j.lower + (j.upper - j.lower) * uniform01(rng);
  }
  return q;
}

}  // namespace kinelab
