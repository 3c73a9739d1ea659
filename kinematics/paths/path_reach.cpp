// A path's first infeasible point, explained by the waypoint or the segment at fault.
#include "path_reach.hpp"

#include <cmath>
#include <cstdio>

#include "radial_reach.hpp"
#include "scara_ik.hpp"

namespace kinelab {
namespace {

std::string metres(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g m", std::abs(value) < 5e-13 ? 0.0 : value);
  return text;
}

/// Why `p` lies outside the annulus and heights of a radial reach; empty when inside.
std::string radialProblem(const RadialReach& reach, const Eigen::Vector3d& p) {
  const double r = reach.radius(p), h = reach.height(p);
  if (r > reach.outer + 1e-9) return "is " + metres(r) + " from joint 1's axis; the arm reaches " + metres(reach.outer);
  if (r < reach.inner - 1e-9)
    return "is " + metres(r) + " from joint 1's axis; the arm comes no closer than " + metres(reach.inner);
  if (reach.highest - reach.lowest < 1e-12 && std::abs(h - reach.lowest) > 1e-9)
    return "lies " + metres(std::abs(h - reach.lowest)) + " off the plane the arm moves in";
  if (h < reach.lowest - 1e-9 || h > reach.highest + 1e-9)
    return "is at " + metres(h) + " along joint 1's axis; the tool reaches heights " + metres(reach.lowest) + " to " +
           metres(reach.highest);
  return "";
}

/// Why waypoint P<w> at time `t` is out of reach, or empty when it is reachable: the radius or
/// height for a radial arm, else the IK's reason (the feasibility sample's when one falls on it).
std::string waypointProblem(const Robot& robot, const Path& path, const PathFeasibility& feasibility,
                            const std::optional<RadialReach>& reach, double t) {
  const PathSample sample = path.sample(t);
  if (reach) {
    const std::string radial = radialProblem(*reach, sample.position);
    if (!radial.empty()) return radial;
  }
  for (const FeasibilitySample& s : feasibility.samples)
    if (std::abs(s.t - t) < 1e-9) return s.feasible ? "" : "is out of reach: " + s.reason;
  const PathPointIk ik = solvePathPoint(robot, ScaraGeometry::fromRobot(robot), sample, robot.midConfiguration());
  return ik.solved ? "" : "is out of reach: " + ik.reason;
}

std::string segmentName(const Path& path, int k) {
  return "the " + std::string(segmentKindName(path.segments()[static_cast<std::size_t>(k)].kind)) + " P" +
         std::to_string(k) + " -> P" + std::to_string(k + 1);
}

std::string timeText(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "t = %.3g s", t);
  return text;
}

}  // namespace

std::optional<ReachProblem> explainReach(const Robot& robot, const Path& path, const PathFeasibility& feasibility) {
  const FeasibilitySample* first = nullptr;
  for (const FeasibilitySample& s : feasibility.samples)
    if (!s.feasible) {
      first = &s;
      break;
    }
  if (!first) return std::nullopt;
  ReachProblem problem;
  problem.time = first->t;
  problem.segment = path.sample(first->t).segment;
  const std::optional<RadialReach> reach = radialReach(robot);
  const double start = path.segmentStart(problem.segment);
  const double end = start + path.segments()[static_cast<std::size_t>(problem.segment)].duration;
  const std::string where =
      " (the path is out of reach from " + timeText(first->t) + ", on " + segmentName(path, problem.segment) + ")";
  for (const auto& [w, t] : {std::pair{problem.segment, start}, {problem.segment + 1, end}}) {
    const std::string why = waypointProblem(robot, path, feasibility, reach, t);
    if (why.empty()) continue;
    problem.waypoint = w;
    problem.message = "P" + std::to_string(w) + " " + why + where;
    return problem;
  }
  // Both ends reachable: the segment leaves the reach between them.
  const Eigen::Vector3d p = path.sample(first->t).position;
  const std::string radial = reach ? radialProblem(*reach, p) : "";
  char point[96];
  std::snprintf(point, sizeof point, "(%.4g, %.4g, %.4g)", p.x(), p.y(), p.z());
  problem.message = segmentName(path, problem.segment) + " leaves the reach between reachable waypoints at " +
                    timeText(first->t) + ": its point " + point + " " +
                    (radial.empty() ? "is out of reach: " + first->reason : radial);
  return problem;
}

}  // namespace kinelab
