// Sampling of the reachable workspace within the joint limits: a regular grid or seeded random
// joint values, the tool point of each, and optionally its manipulability and nearest-limit joint.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cancellation.hpp"
#include "robot.hpp"

namespace kinelab {

struct WorkspaceOptions {
  /// One count per joint (or per position joint): a regular grid over the limits, ends included.
  std::vector<int> grid;
  /// Used when `grid` is empty: this many seeded uniform random configurations.
  long samples = 100000;
  std::uint64_t seed = 1;
  bool manipulability = false;         ///< of the position Jacobian J_v (product of its singular values)
  bool nearest_limit = false;          ///< which position joint is closest to a limit, relative to its range
  const CancelFlag* cancel = nullptr;  ///< set: sampling stops and throws Cancelled
  unsigned threads = 0;                ///< at most this many (0: one per core); the cloud is the same for any count
};

struct WorkspaceCloud {
  std::vector<Eigen::Vector3f> points;
  std::vector<float> manipulability;        ///< when asked for
  std::vector<std::uint8_t> nearest_limit;  ///< joint index, when asked for
  /// Joints that move the tool point, and those that only turn the tool (held at their range centre,
  /// since orientation does not change reach).
  std::vector<int> position_joints;
  std::vector<int> orientation_only_joints;
  Eigen::Vector3d box_min = Eigen::Vector3d::Zero();
  Eigen::Vector3d box_max = Eigen::Vector3d::Zero();
  /// Distance from joint 1's axis in the base x-y plane, for SCARA-shaped robots.
  std::optional<std::pair<double, double>> radial_range;
};

/// Empty when sampling `samples` configurations of `robot` fits ranges::kWorkspaceWork (each costs
/// about one FK step per joint, eight with the manipulability's Jacobian and SVD); else why not.
std::string workspaceWorkProblem(const Robot& robot, long samples, bool manipulability);

/// Samples the workspace. Throws std::invalid_argument for a grid of the wrong length, a count < 1,
/// a sample count outside ranges::kWorkspaceSamples (a grid's product is checked without
/// overflow), or more work than workspaceWorkProblem allows, before it allocates anything.
WorkspaceCloud sampleWorkspace(const Robot& robot, const WorkspaceOptions& options);

/// Joints whose motion never moves the tool point (their axis passes through it), found from the
/// position Jacobian at seeded random configurations.
std::vector<int> orientationOnlyJoints(const Robot& robot);

}  // namespace kinelab
