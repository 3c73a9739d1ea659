// General numerical inverse kinematics: damped least squares with Levenberg-Marquardt damping.
#include "numerical_ik.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include "angles.hpp"
#include "jacobian.hpp"
#include "random_configuration.hpp"

namespace kinelab {
namespace {

/// Into the limits; a continuous joint's value is wrapped into its one turn instead.
void clampToLimits(const Robot& robot, Eigen::VectorXd& q) {
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& j = robot.joints()[i];
    q[i] = j.continuous ? wrapToPi(q[i]) : std::clamp(q[i], j.lower, j.upper);
  }
}

}  // namespace

Eigen::Matrix<double, 6, 1> poseError(const Eigen::Isometry3d& target, const Eigen::Isometry3d& actual) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = target.translation() - actual.translation();
  const Eigen::AngleAxisd rotation(target.linear() * actual.linear().transpose());
  e.tail<3>() = rotation.angle() * rotation.axis();
  return e;
}

namespace {

/// The solver's state and workspace: the masked task rows, the current q with its error, and the
/// matrices every iteration reuses (nothing is allocated per iteration).
class DampedLeastSquares {
 public:
  DampedLeastSquares(const Robot& robot, const Eigen::Isometry3d& target, const NumericalIkOptions& options)
      : robot_(robot), target_(target), options_(options), n_(robot.dof()) {
    for (int k = 0; k < 6; ++k)
      if (options.mask[k]) rows_[m_++] = k;
    if (m_ == 0) throw std::invalid_argument("IK task mask selects no component");
    J_full_.resize(6, n_);
    J_.resize(m_, n_);
    A_.resize(n_, n_);
    e_.resize(m_);
    e_trial_.resize(m_);
    g_.resize(n_);
    dq_.resize(n_);
    q_trial_.resize(n_);
  }

  /// Starts from `q` (held to the limits when they are respected); returns its residual.
  double start(Eigen::VectorXd q) {
    robot_.checkConfiguration(q);
    if (options_.respect_limits) clampToLimits(robot_, q);
    q_ = std::move(q);
    residual_ = maskedError(q_, e_);
    return residual_;
  }
  /// One damped step with damping `lambda`; true when it lowered the residual (q moves then).
  bool step(double lambda) {
    for (int r = 0; r < m_; ++r) J_.row(r) = J_full_.row(rows_[r]);
    solveWithActiveSet(lambda);
    q_trial_ = q_ + dq_;  // frozen joints get dq = 0: their rows of A are lambda * e_i and of g zero
    if (options_.respect_limits) clampToLimits(robot_, q_trial_);
    const double trial = maskedError(q_trial_, e_trial_);
    if (trial >= residual_) {
      maskedError(q_, e_);  // restore J_full for q
      return false;
    }
    q_ = q_trial_;
    e_ = e_trial_;
    residual_ = trial;
    return true;
  }
  const Eigen::VectorXd& q() const { return q_; }
  double residual() const { return residual_; }

 private:
  /// The masked pose error at `at` (and J_full there), its norm.
  double maskedError(const Eigen::VectorXd& at, Eigen::VectorXd& out) {
    geometricJacobian(robot_, at, J_full_, pose_);
    const Eigen::Matrix<double, 6, 1> full = poseError(target_, pose_);
    for (int r = 0; r < m_; ++r) out[r] = full[rows_[r]];
    return out.norm();
  }
  /// dq = (J^T J + lambda I)^-1 J^T e. Active set: a joint resting on a limit that the step pushes
  /// further out is frozen and the step recomputed without it, so the solver keeps converging
  /// quadratically along the boundary.
  void solveWithActiveSet(double lambda) {
    for (int pass = 0; pass <= n_; ++pass) {
      A_.noalias() = J_.transpose() * J_;
      A_.diagonal().array() += lambda;
      g_.noalias() = J_.transpose() * e_;
      dq_ = A_.ldlt().solve(g_);
      if (!options_.respect_limits) return;
      bool froze = false;
      for (int i = 0; i < n_; ++i) {
        const Joint& j = robot_.joints()[i];
        const bool pushes_out =
            !j.continuous && ((q_[i] <= j.lower && dq_[i] < 0.0) || (q_[i] >= j.upper && dq_[i] > 0.0));
        if (pushes_out && J_.col(i).squaredNorm() > 0.0) {
          J_.col(i).setZero();
          froze = true;
        }
      }
      if (!froze) return;
    }
  }

  const Robot& robot_;
  const Eigen::Isometry3d& target_;
  const NumericalIkOptions& options_;
  const int n_;
  std::array<int, 6> rows_{};
  int m_ = 0;
  Matrix6Xd J_full_;
  Eigen::MatrixXd J_, A_;
  Eigen::VectorXd q_, e_, e_trial_, g_, dq_, q_trial_;
  Eigen::Isometry3d pose_;
  double residual_ = 0.0;
};

std::string notConvergedReason(const NumericalIkOptions& options, const NumericalIkResult& result) {
  std::ostringstream out;
  out << "no solution within tolerance " << options.tolerance << " after " << result.iterations << " iterations ("
      << result.attempts << " starts); best residual " << result.residual
      << (options.respect_limits ? " with the joint limits respected" : "") << "; the target may be out of reach";
  return out.str();
}

}  // namespace

NumericalIkResult solveIkNumerical(const Robot& robot, const Eigen::Isometry3d& target,
                                   const NumericalIkOptions& options) {
  if (!target.matrix().allFinite()) throw std::invalid_argument("IK target pose has a non-finite entry");
  DampedLeastSquares solver(robot, target, options);
  NumericalIkResult result;
  result.residual = solver.start(options.initial ? *options.initial : robot.midConfiguration());
  result.q = solver.q();
  result.attempts = 1;
  std::mt19937_64 rng(options.seed);
  int attempt_iterations = 0;
  double window_start_residual = result.residual;  // progress check every kWindow iterations
  constexpr int kWindow = 10;
  double extra_damping = 1.0;  // raised after a rejected step, lowered after an accepted one
  while (result.iterations < options.max_iterations && result.residual >= options.tolerance) {
    // Restart somewhere else when an attempt stagnates (less than halved its error over the last
    // window) or hits its cap: converging attempts finish quickly, stuck ones cost little.
    if (attempt_iterations > 0 && attempt_iterations % kWindow == 0) {
      if (solver.residual() > 0.5 * window_start_residual) attempt_iterations = options.iterations_per_attempt;
      window_start_residual = solver.residual();
    }
    if (attempt_iterations >= options.iterations_per_attempt) {
      window_start_residual = solver.start(randomConfiguration(robot, rng));
      attempt_iterations = 0;
      extra_damping = 1.0;
      ++result.attempts;
    }
    // Sugihara's damping: lambda = E + w_bar, E = e^T e / 2, so steps are Gauss-Newton near a solution.
    const double lambda = (0.5 * solver.residual() * solver.residual() + 1e-9) * extra_damping;
    const bool accepted = solver.step(lambda);
    ++result.iterations;
    ++attempt_iterations;
    if (accepted) {
      extra_damping = std::max(1.0, extra_damping * 0.1);
      if (solver.residual() < result.residual) {  // the best of all attempts so far
        result.residual = solver.residual();
        result.q = solver.q();
      }
    } else {
      extra_damping *= 10.0;
      if (extra_damping > 1e8) attempt_iterations = options.iterations_per_attempt;  // a local minimum: restart
    }
  }
  if (result.residual < options.tolerance) {
    result.status = IkStatus::Solved;
  } else {
    result.status = IkStatus::NotConverged;
    result.reason = notConvergedReason(options, result);
  }
  return result;
}

}  // namespace kinelab
