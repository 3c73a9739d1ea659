// Comparing two robots' FK at random configurations.
#include "fk_comparison.hpp"

#include <algorithm>
#include <stdexcept>

#include "forward_kinematics.hpp"
#include "random_configuration.hpp"

namespace kinelab {

FkDifference largestFkDifference(const Robot& a, const Robot& b, int samples, std::uint64_t seed) {
  if (a.dof() != b.dof())
    throw std::invalid_argument(a.name() + " has " + std::to_string(a.dof()) + " joints, " + b.name() + " " +
                                std::to_string(b.dof()));
  std::mt19937_64 rng(seed);
  FkDifference difference;
  difference.samples = samples;
  for (int k = 0; k < samples; ++k) {
    const Eigen::VectorXd q = randomConfiguration(a, rng);
    const Eigen::Isometry3d Ta = forwardKinematics(a, q), Tb = forwardKinematics(b, q);
    difference.position = std::max(difference.position, (Ta.translation() - Tb.translation()).norm());
    difference.rotation =
        std::max(difference.rotation, Eigen::AngleAxisd(Ta.linear().transpose() * Tb.linear()).angle());
  }
  return difference;
}

}  // namespace kinelab
