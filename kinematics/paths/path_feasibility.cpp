// Path feasibility within the joint limits.
#include "path_feasibility.hpp"

#include <cmath>
#include <stdexcept>

#include "numerical_ik.hpp"
#include "path_reach.hpp"
#include "scara_ik.hpp"

namespace kinelab {

PathPointIk solvePathPoint(const Robot& robot, const std::optional<ScaraGeometry>& scara, const PathSample& sample,
                           const Eigen::VectorXd& initial, std::optional<Elbow> preferred) {
  PathPointIk out;
  if (scara) {
    ScaraTarget target{sample.position, {}};
    if (sample.has_orientation) target.heading = toolHeading(sample.rotation);
    const ScaraIkResult ik = solveScaraIk(robot, *scara, target);
    for (int s = 0; s < ik.count; ++s) {
      const ScaraSolution& solution = ik.solutions[s];
      if (!solution.within_limits) continue;
      out.elbows |= solution.elbow == Elbow::Negative ? 1u : 2u;
      if (!out.solved && (!preferred || solution.elbow == *preferred)) {
        out.solved = true;
        out.q = solution.q;
      }
    }
    if (!out.solved)
      out.reason = !ik.reason.empty() ? ik.reason : "solutions within the joint limits exist on the other elbow only";
    return out;
  }
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() = sample.position;
  NumericalIkOptions options;
  options.mask = kPositionOnly;
  if (sample.has_orientation) {
    target.linear() = sample.rotation;
    options.mask = kFullPose;
  }
  options.initial = initial;
  const NumericalIkResult ik = solveIkNumerical(robot, target, options);
  out.solved = ik.status == IkStatus::Solved;
  out.reason = ik.reason;
  if (out.solved) out.q = ik.q;
  return out;
}

PathFeasibility checkPathFeasibility(const Robot& robot, const Path& path, double step, const CancelFlag* cancel) {
  if (!std::isfinite(step) || step <= 0.0)
    throw std::invalid_argument("feasibility step must be a positive number of seconds");
  PathFeasibility result;
  const auto scara = ScaraGeometry::fromRobot(robot);
  Eigen::VectorXd previous = robot.midConfiguration();
  const long count = static_cast<long>(std::ceil(path.duration() / step - 1e-9));
  for (long k = 0; k <= count; ++k) {
    stopIfCancelled(cancel);
    const double t = std::min(path.duration(), static_cast<double>(k) * step);
    const PathPointIk ik = solvePathPoint(robot, scara, path.sample(t), previous);
    FeasibilitySample sample{t, ik.solved, ik.elbows, ik.reason};
    if (ik.solved && !scara) previous = ik.q;  // continue the numerical solver from here
    if (!sample.feasible) {
      if (result.first_infeasible_time < 0.0) result.first_infeasible_time = t;
      if (result.infeasible_stretches.empty() || result.samples.empty() || result.samples.back().feasible)
        result.infeasible_stretches.push_back({t, t});
      result.infeasible_stretches.back().second = t;
    }
    result.samples.push_back(std::move(sample));
  }
  result.problem = explainReach(robot, path, result);
  return result;
}

}  // namespace kinelab
