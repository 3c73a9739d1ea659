// Why a path leaves the reachable space, told where it first does: a waypoint out of reach (for
// an arm whose reach is a radius, by how far), or a segment that leaves the reach between two
// reachable waypoints (with the IK's reason at that point).
#pragma once

#include <optional>
#include <string>

#include "path.hpp"
#include "path_feasibility.hpp"
#include "robot.hpp"

namespace kinelab {

/// The explanation of `feasibility` (a check of `path` for `robot`, its `problem` not yet set);
/// none when it is feasible. checkPathFeasibility calls it.
std::optional<ReachProblem> explainReach(const Robot& robot, const Path& path, const PathFeasibility& feasibility);

}  // namespace kinelab
