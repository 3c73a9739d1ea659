// General numerical inverse kinematics: damped least squares with Levenberg-Marquardt damping.
#include "numerical_ik.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include "jacobian.hpp"

namespace kinelab {
namespace {

/// Deterministic uniform draws in [0, 1) (std distributions differ between standard libraries).
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

void clampToLimits(const Robot& robot, Eigen::VectorXd& q) {
  for (int i = 0; i < robot.dof(); ++i) q[i] = std::clamp(q[i], robot.joints()[i].lower, robot.joints()[i].upper);
}

}  // namespace

Eigen::Matrix<double, 6, 1> poseError(const Eigen::Isometry3d& target, const Eigen::Isometry3d& actual) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = target.translation() - actual.translation();
  const Eigen::AngleAxisd rotation(target.linear() * actual.linear().transpose());
  e.tail<3>() = rotation.angle() * rotation.axis();
  return e;
}

NumericalIkResult solveIkNumerical(const Robot& robot, const Eigen::Isometry3d& target, const NumericalIkOptions& options) {
  if (!target.matrix().allFinite()) throw std::invalid_argument("IK target pose has a non-finite entry");
  const int n = robot.dof();
  std::array<int, 6> rows{};
  int m = 0;
  for (int k = 0; k < 6; ++k)
    if (options.mask[k]) rows[m++] = k;
  if (m == 0) throw std::invalid_argument("IK task mask selects no component");

  Eigen::VectorXd q = options.initial ? *options.initial : robot.midConfiguration();
  robot.checkConfiguration(q);
  if (options.respect_limits) clampToLimits(robot, q);

  std::mt19937_64 rng(options.seed);
  Matrix6Xd J_full(6, n);
  Eigen::MatrixXd J(m, n), A(n, n);
  Eigen::VectorXd e(m), e_trial(m), g(n), dq(n), q_trial(n);
  Eigen::Isometry3d pose;

  auto maskedError = [&](const Eigen::VectorXd& at, Eigen::VectorXd& out) {
    geometricJacobian(robot, at, J_full, pose);
    const Eigen::Matrix<double, 6, 1> full = poseError(target, pose);
    for (int r = 0; r < m; ++r) out[r] = full[rows[r]];
    return out.norm();
  };

  NumericalIkResult result;
  result.q = q;
  result.residual = maskedError(q, e);
  Eigen::VectorXd best_q = q;
  double best = result.residual;
  double residual = result.residual;
  int attempt_iterations = 0;
  double window_start_residual = residual;  // progress check every kWindow iterations
  constexpr int kWindow = 10;
  double extra_damping = 1.0;  // raised after a rejected step, lowered after an accepted one
  result.attempts = 1;
  while (result.iterations < options.max_iterations && best >= options.tolerance) {
    // Restart somewhere else when an attempt stagnates (less than halved its error over the last
    // window) or hits its cap: converging attempts finish quickly, stuck ones cost little.
    if (attempt_iterations > 0 && attempt_iterations % kWindow == 0) {
      if (residual > 0.5 * window_start_residual) attempt_iterations = options.iterations_per_attempt;
      window_start_residual = residual;
    }
    if (attempt_iterations >= options.iterations_per_attempt) {
      for (int i = 0; i < n; ++i) {
        const Joint& j = robot.joints()[i];
        q[i] = j.lower + (j.upper - j.lower) * uniform01(rng);
      }
      residual = maskedError(q, e);
      attempt_iterations = 0;
      window_start_residual = residual;
      extra_damping = 1.0;
      ++result.attempts;
    }
    for (int r = 0; r < m; ++r) J.row(r) = J_full.row(rows[r]);
    // Sugihara's damping: lambda = E + w_bar, E = e^T e / 2, so steps are Gauss-Newton near a solution.
    const double lambda = (0.5 * residual * residual + 1e-9) * extra_damping;
    // Active set: a joint resting on a limit that the step pushes further out is frozen and the step
    // recomputed without it, so the solver keeps converging quadratically along the boundary.
    for (int pass = 0; pass <= n; ++pass) {
      A.noalias() = J.transpose() * J;
      A.diagonal().array() += lambda;
      g.noalias() = J.transpose() * e;
      dq = A.ldlt().solve(g);
      if (!options.respect_limits) break;
      bool froze = false;
      for (int i = 0; i < n; ++i) {
        const Joint& j = robot.joints()[i];
        const bool pushes_out = (q[i] <= j.lower && dq[i] < 0.0) || (q[i] >= j.upper && dq[i] > 0.0);
        if (pushes_out && J.col(i).squaredNorm() > 0.0) {
          J.col(i).setZero();
          froze = true;
        }
      }
      if (!froze) break;
    }
    q_trial = q + dq;  // frozen joints get dq = 0: their rows of A are lambda * e_i and of g zero
    if (options.respect_limits) clampToLimits(robot, q_trial);
    const double trial = maskedError(q_trial, e_trial);
    ++result.iterations;
    ++attempt_iterations;
    if (trial < residual) {
      q = q_trial;
      e = e_trial;
      residual = trial;
      extra_damping = std::max(1.0, extra_damping * 0.1);
      if (residual < best) {
        best = residual;
        best_q = q;
      }
    } else {
      extra_damping *= 10.0;
      if (extra_damping > 1e8) attempt_iterations = options.iterations_per_attempt;  // a local minimum: restart
      maskedError(q, e);  // restore J_full for q
    }
  }
  result.q = best_q;
  result.residual = best;
  if (best < options.tolerance) {
    result.status = IkStatus::Solved;
  } else {
    std::ostringstream out;
    out << "no solution within tolerance " << options.tolerance << " after " << result.iterations
        << " iterations (" << result.attempts << " starts); best residual " << best
        << (options.respect_limits ? " with the joint limits respected" : "")
        << "; the target may be out of reach";
    result.status = IkStatus::NotConverged;
    result.reason = out.str();
  }
  return result;
}

}  // namespace kinelab
