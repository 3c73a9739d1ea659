// How far apart two descriptions of one arm are: the largest tool-pose difference over seeded
// random configurations within the first robot's limits. A converted robot reports it, so that
// "the same FK" is a measured number, not a promise.
#pragma once

#include <cstdint>

#include "robot.hpp"

namespace kinelab {

struct FkDifference {
  double position = 0.0;  ///< m: the largest distance between the two tool positions
  double rotation = 0.0;  ///< rad: the largest angle of R_a^T R_b
  int samples = 0;
};

/// Over `samples` configurations (uniform within a's limits, seeded). Throws std::invalid_argument
/// when the two robots' joint counts differ.
FkDifference largestFkDifference(const Robot& a, const Robot& b, int samples = 1000, std::uint64_t seed = 1);

}  // namespace kinelab
