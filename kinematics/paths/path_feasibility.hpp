// Is every point of a path reachable within the joint limits, and on which IK branch?
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cancellation.hpp"
#include "path.hpp"
#include "robot.hpp"
#include "scara_ik.hpp"

namespace kinelab {

struct FeasibilitySample {
  double t = 0.0;
  bool feasible = false;
  /// SCARA-shaped robots: which elbows have a solution within the limits (bit 0: q2 < 0, bit 1: q2 >= 0).
  unsigned elbows = 0;
  std::string reason;  ///< why not, when infeasible
};

/// Why a path leaves the reachable space (path_reach.hpp explains it). The status line and the
/// panels say it first, before what CLIK made of the path.
struct ReachProblem {
  double time = 0.0;  ///< s: the path's first infeasible sample
  int segment = 0;    ///< the segment it lies on, from waypoint P<segment> to P<segment + 1>
  int waypoint = -1;  ///< the waypoint out of reach that explains it; -1: the segment leaves the reach between them
  /// e.g. "P1 is 0.86 m from joint 1's axis; the arm reaches 0.8 m (the path is out of reach from
  /// t = 2.5 s, on the line P0 -> P1)".
  std::string message;
};

struct PathFeasibility {
  std::vector<FeasibilitySample> samples;
  double first_infeasible_time = -1.0;  ///< s, or -1 when the whole path is feasible
  /// Infeasible stretches [start, end] in s, for drawing them in a warning colour.
  std::vector<std::pair<double, double>> infeasible_stretches;
  std::optional<ReachProblem> problem;  ///< set when infeasible
  bool feasible() const { return first_infeasible_time < 0.0; }
};

/// IK at one path sample (its position, and its orientation when it has one): the closed form for
/// SCARA-shaped robots (`scara` set), numerical IK from `initial` otherwise.
struct PathPointIk {
  bool solved = false;
  Eigen::VectorXd q;    ///< a solution within the limits (on `preferred` when given) when solved
  unsigned elbows = 0;  ///< closed form: which elbows have a solution within the limits
  std::string reason;   ///< why not, when not solved
};
PathPointIk solvePathPoint(const Robot& robot, const std::optional<ScaraGeometry>& scara, const PathSample& sample,
                           const Eigen::VectorXd& initial, std::optional<Elbow> preferred = std::nullopt);

/// Samples the path every `step` seconds (and at its end). SCARA-shaped robots use the closed
/// form (every branch); others numerical IK, continued from the previous sample's solution.
/// An infeasible path gets its `problem` explained (explainReach). Throws std::invalid_argument
/// for a step that is not positive, and Cancelled soon after `cancel` (when given) is set: a
/// numerical arm's check is hundreds of IK solves.
PathFeasibility checkPathFeasibility(const Robot& robot, const Path& path, double step,
                                     const CancelFlag* cancel = nullptr);

}  // namespace kinelab
