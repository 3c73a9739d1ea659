// A regular start and a trackable first step for a new path.
#include "path_start.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "angles.hpp"
#include "jacobian.hpp"
#include "path_authoring.hpp"

namespace kinelab {
namespace {

/// sigma_min / sigma_max of the tracked rows of J at q (0 when J vanishes).
double conditioning(const Robot& robot, const Eigen::VectorXd& q, const TaskSelection& task) {
  const JacobianAnalysis a = analyzeJacobian(taskRows(geometricJacobian(robot, q), task));
  const double largest = a.singular_values.size() ? a.singular_values[0] : 0.0;
  return largest > 0.0 ? a.singular_values[a.singular_values.size() - 1] / largest : 0.0;
}

/// q moved by `size` (rad; a slide by `size` / 2 tenths of its range), joint i in sign (-1)^(i + flip),
/// each kept inside its limits.
Eigen::VectorXd moved(const Robot& robot, const Eigen::VectorXd& q, double size, int flip) {
  Eigen::VectorXd out = q;
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& j = robot.joints()[i];
    const double sign = (i + flip) % 2 == 0 ? 1.0 : -1.0;
    const double by = j.isRevolute() ? size : 0.2 * size * (j.upper - j.lower);
    out[i] = j.continuous ? q[i] + sign * by : std::clamp(q[i] + sign * by, j.lower, j.upper);
  }
  return out;
}

/// The smallest distance of the run's joints from their limits, as a fraction of each range
/// (continuous joints left out; 1 when every joint is).
double limitMargin(const Robot& robot, const ClikLog& log) {
  double margin = 1.0;
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& j = robot.joints()[i];
    if (j.continuous) continue;
    for (int row = 0; row < log.rows; ++row) {
      const double q = log.joint(row, i);
      margin = std::min(margin, std::min(q - j.lower, j.upper - q) / (j.upper - j.lower));
    }
  }
  return margin;
}

std::string degrees(const Eigen::VectorXd& q, const Robot& robot) {
  std::string text;
  char value[48];
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& j = robot.joints()[i];
    std::snprintf(value, sizeof value, "%s%s = %.3g %s", i ? ", " : "", j.name.c_str(),
                  j.isRevolute() ? radToDeg(q[i]) : q[i], j.isRevolute() ? "deg" : "m");
    text += value;
  }
  return text;
}

}  // namespace

Eigen::MatrixXd taskRows(const Matrix6Xd& J, const TaskSelection& task) {
  Eigen::MatrixXd rows(0, J.cols());
  for (int r = 0; r < 6; ++r)
    if (task[r]) {
      rows.conservativeResize(rows.rows() + 1, Eigen::NoChange);
      rows.row(rows.rows() - 1) = J.row(r);
    }
  return rows;
}

PathStart regularStart(const Robot& robot, const Eigen::VectorXd& q, const TaskSelection& task) {
  const double here = conditioning(robot, q, task);
  if (here >= kSingularStart) return {q, false, ""};
  for (const double size : {0.2, 0.4, 0.6})
    for (const int flip : {0, 1}) {
      const Eigen::VectorXd candidate = moved(robot, q, size, flip);
      if (conditioning(robot, candidate, task) < kSingularStart) continue;
      char why[160];
      std::snprintf(
          why, sizeof why,
          "moved off a singular start (the tracked Jacobian's sigma_min / sigma_max was %.2g, below %.2g) to ", here,
          kSingularStart);
      return {candidate, true, why + degrees(candidate, robot)};
    }
  return {q, false,
          "the start is singular and no move of up to 0.6 rad per joint leaves the singularity: jog the arm to a "
          "bent pose, then start the path again"};
}

FirstStep firstStep(const Robot& robot, const Eigen::VectorXd& q, const PathPlan& plan, const ClikOptions& options) {
  const Eigen::Vector3d p0 = plan.waypoints.front();
  const Eigen::Vector3d radial(p0.x() - robot.base().translation().x(), p0.y() - robot.base().translation().y(), 0.0);
  const Eigen::Vector3d out = radial.norm() > 1e-6 ? radial.normalized().eval() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(out);
  const double step = std::clamp(0.2 * radial.norm(), 0.02, 0.2);
  std::vector<Eigen::Vector3d> directions{side, -side, out, -out};
  if (options.task[kTaskZ]) directions.insert(directions.end(), {Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()});
  FirstStep best;
  double best_margin = -std::numeric_limits<double>::infinity();
  for (const double length : {step, step / 2.0})
    for (const Eigen::Vector3d& direction : directions) {
      PathPlan trial = plan;
      appendWaypoint(trial, p0 + length * direction, std::nullopt);
      const ClikResult run = runClik(robot, buildPath(trial), q, options);
      const bool tracks = run.stop_reason.empty() && run.runaway_time < 0.0 && run.max_error_after_settling < 1e-3;
      if (!tracks) continue;
      const double margin = limitMargin(robot, run.log);
      if (margin >= 0.1) return {trial.waypoints.back(), ""};
      if (margin > best_margin) best = {trial.waypoints.back(), ""}, best_margin = margin;
    }
  if (best_margin > -std::numeric_limits<double>::infinity()) {
    char why[128];
    std::snprintf(why, sizeof why, "the first step passes within %.0f %% of a joint's range of its limit",
                  100.0 * std::max(best_margin, 0.0));
    best.note = why;
    return best;
  }
  return {p0 + step * side, "no short step from here is tracked to 1 mm: jog the arm elsewhere, or edit P1"};
}

}  // namespace kinelab
