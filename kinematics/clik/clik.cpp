// Closed-loop inverse kinematics along a path.
#include "clik.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "angles.hpp"
#include "clik_runaway.hpp"
#include "forward_kinematics.hpp"
#include "jacobian.hpp"
#include "number_range.hpp"
#include "orientation.hpp"

namespace kinelab {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument(what); }

constexpr const char* kComponentNames[6] = {"x", "y", "z", "rx", "ry", "rz"};

/// Gradient of w(q) = -1/(2n) sum ((q_i - centre_i) / range_i)^2: pulls each joint to its centre
/// (a continuous joint has no limits to keep away from).
void jointLimitGradient(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& q,
                        Eigen::Ref<Eigen::VectorXd> gradient) {
  const int n = robot.dof();
  for (int i = 0; i < n; ++i) {
    const Joint& j = robot.joints()[i];
    const double range = j.upper - j.lower;
    gradient[i] = range > 0.0 && !j.continuous ? -(q[i] - 0.5 * (j.lower + j.upper)) / (n * range * range) : 0.0;
  }
}

std::vector<std::string> logColumns(const Robot& robot, bool orientation, bool obstacles) {
  std::vector<std::string> columns{"t"};
  for (const Joint& j : robot.joints()) columns.push_back(j.name);
  for (const Joint& j : robot.joints()) columns.push_back(j.name + "_dot");
  for (const char* c : {"x_d", "y_d", "z_d", "x", "y", "z"}) columns.push_back(c);
  if (orientation)
    for (const char* c : {"roll_d", "pitch_d", "yaw_d", "roll", "pitch", "yaw"}) columns.push_back(c);
  for (int k = 0; k < (orientation ? 6 : 3); ++k) columns.push_back(std::string("err_") + kComponentNames[k]);
  columns.push_back("err_norm");
  columns.push_back("manipulability");
  if (obstacles) columns.push_back("clearance");
  return columns;
}

/// The tracked task components (tracked and not relaxed), in order; returns how many.
int trackedRows(const ClikOptions& options, std::array<int, 6>& rows) {
  int m = 0;
  for (int k = 0; k < 6; ++k)
    if (options.task[k] && !options.relaxed[k]) rows[m++] = k;
  return m;
}

/// What runClik works out once for the integration loop.
struct RunPlan {
  std::array<int, 6> rows{};  ///< trackedRows()
  int m = 0;
  int columns = 0;  ///< of the log
  long steps = 0;
  const CancelFlag* cancel = nullptr;
};
/// The settled errors the loop adds up for the RMS.
struct SettledErrors {
  double sum_squares = 0.0;
  long count = 0;
};

/// The integration loop for a task of M rows (Eigen::Dynamic for any) and N joints: fixed-size
/// types for the usual 2- to 6-row tasks let Eigen unroll the small products and invert 3x3/4x4 in
/// closed form; nothing is allocated per step. Each step is measure, joint rates, secondary
/// objective, log, book-keeping, advance.
template <int M, int N>
class Integrator {
  static constexpr int kRowsMax = M == Eigen::Dynamic ? 6 : M;
  static constexpr bool kClosedForm = M != Eigen::Dynamic && M <= 4;
  static constexpr int kJointsMax = N == Eigen::Dynamic ? kMaxJoints : N;
  using TaskJacobian = Eigen::Matrix<double, M, N, M == 1 ? Eigen::RowMajor : Eigen::ColMajor, kRowsMax, kJointsMax>;
  using FullJacobian = Eigen::Matrix<double, 6, N, 0, 6, kJointsMax>;
  using JointVector = Eigen::Matrix<double, N, 1, 0, kJointsMax, 1>;
  using TaskSquare = Eigen::Matrix<double, M, M, 0, kRowsMax, kRowsMax>;
  using TaskVector = Eigen::Matrix<double, M, 1, 0, kRowsMax, 1>;
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  /// The joints' sines and cosines follow q by small turns, computed afresh every kTrigRefresh
  /// steps to keep the rounding drift near 1e-15 m in the pose (advanceJointTrig).
  static constexpr long kTrigRefresh = 256;
  /// A superseded run stops within this many steps (well under a millisecond).
  static constexpr long kCancelCheck = 1024;

 public:
  Integrator(const Robot& robot, const Path& path, const Eigen::VectorXd& q0, const ClikOptions& options,
             const RunPlan& plan, ClikResult& result, SettledErrors& settled)
      : robot_(robot),
        path_(path),
        o_(options),
        plan_(plan),
        result_(result),
        settled_(settled),
        n_(robot.dof()),
        m_(plan.m),
        orientation_(path.hasOrientation()),
        obstacles_(!options.obstacles.empty()),
        J_full_(6, n_),
        J_(m_, n_),
        A_(m_, m_),
        A_solve_(m_, m_),
        v_(m_),
        y_(m_),
        ldlt_(m_),
        qdot_(n_),
        gradient_(n_),
        q_(q0),
        lower_(n_),
        upper_(n_),
        violation_of_(n_, nullptr) {
    for (int i = 0; i < n_; ++i) {
      const Joint& j = robot.joints()[i];
      lower_[i] = j.continuous ? -std::numeric_limits<double>::infinity() : j.lower;
      upper_[i] = j.continuous ? std::numeric_limits<double>::infinity() : j.upper;
    }
    result_.min_clearance = std::numeric_limits<double>::infinity();
    result_.min_manipulability = std::numeric_limits<double>::infinity();
    result_.violations.reserve(n_);
    jointTrig<N>(robot.folded(), q_.data(), trig_);
  }

  void run() {
    for (long k = 0; k <= plan_.steps; ++k) {
      if (k % kCancelCheck == 0) stopIfCancelled(plan_.cancel);
      const double t = static_cast<double>(k) * o_.dt;
      const PathSample desired = measure(t);
      const double manipulability = taskManipulability();
      if (k == 0) warnAtStart(manipulability);
      jointRates(t);
      const std::optional<double> clearance_here = addSecondaryObjective();
      limitRates();
      if (!std::isfinite(qdot_.sum())) {  // a NaN or infinity anywhere makes the sum non-finite
        result_.stop_reason = "joint rates became non-finite at t = " + std::to_string(t) + " s; run stopped";
        return;
      }
      const double clearance =
          obstacles_ ? (clearance_here ? *clearance_here : armClearance(robot_, q_, o_.obstacles)) : 0.0;
      const double err_norm = logRow(k, t, desired, manipulability, clearance);
      keepBooks(t, err_norm, manipulability, clearance);
      if (diverged(t, err_norm)) return;
      q_ += o_.dt * qdot_;
      if ((k + 1) % kTrigRefresh == 0)
        jointTrig<N>(robot_.folded(), q_.data(), trig_);
      else
        advanceJointTrig<N>(robot_.folded(), q_.data(), trig_);
    }
  }

 private:
  /// J at q (the tool's rotation only for an oriented path), the pose, the desired sample, the
  /// error e and the feed-forward velocity.
  PathSample measure(double t) {
    if (orientation_)
      geometricJacobianKernel<true>(robot_.folded(), trig_, J_full_, tool_R_, tool_p_);
    else
      geometricJacobianKernel<false>(robot_.folded(), trig_, J_full_, tool_R_, tool_p_);
    pose_.linear() = tool_R_;
    pose_.translation() = tool_p_;
    const PathSample desired = path_.sample(t);
    error_.head<3>() = desired.position - pose_.translation();
    feed_forward_.head<3>() = desired.velocity;
    if (orientation_) {
      const Eigen::AngleAxisd rotation(desired.rotation * pose_.linear().transpose());
      error_.tail<3>() = rotation.angle() * rotation.axis();
      feed_forward_.tail<3>() = desired.angular_velocity;
    } else {
      error_.tail<3>().setZero();
      feed_forward_.tail<3>().setZero();
    }
    return desired;
  }

  /// The task rows of J, A = J J^T and sqrt(det A): closed form for the usual 3- and 4-row tasks,
  /// from the LDLT pivots otherwise.
  double taskManipulability() {
    for (int r = 0; r < m_; ++r) J_.row(r) = J_full_.row(plan_.rows[r]);
    A_.noalias() = J_ * J_.transpose();
    if constexpr (kClosedForm) {
      determinant_ = A_.determinant();
    } else {
      ldlt_.compute(A_);
      determinant_ = ldlt_.vectorD().prod();
    }
    return std::sqrt(std::max(0.0, determinant_));
  }

  void warnAtStart(double manipulability) {
    const double scale = std::pow(J_.cwiseAbs().maxCoeff(), m_);
    if (manipulability <= 1e-6 * std::max(scale, 1e-12)) {
      result_.warnings.push_back("singular start: the task Jacobian loses rank at q0 (manipulability " +
                                 std::to_string(manipulability) +
                                 "); expect large joint rates; damped least squares, a joint-rate limit or a start "
                                 "from the IK solution at the path start avoid them");
    }
    if (error_.head<3>().norm() > 0.01) {
      std::ostringstream out;
      out << "far-off start: the tool is " << error_.head<3>().norm() << " m from the path start; the first "
          << result_.settle_time << " s are a transient";
      result_.warnings.push_back(out.str());
    }
  }

  /// qdot from the method: J^T K e, or J^T (J J^T [+ lambda^2 I])^-1 (xdot_d + K e).
  void jointRates(double t) {
    const std::array<int, 6>& rows = plan_.rows;
    if (o_.method == ClikMethod::Transpose) {
      for (int r = 0; r < m_; ++r) v_[r] = o_.gain[rows[r]] * error_[rows[r]];
      qdot_.noalias() = J_.transpose() * v_;
      return;
    }
    if (o_.method == ClikMethod::Seed) {  // e = x_d(t_k+1) - x(q_k), no feed-forward, K = 1/s
      const PathSample next = path_.sample(t + o_.dt);
      Vector6 e_next = error_;
      e_next.head<3>() = next.position - pose_.translation();
      for (int r = 0; r < m_; ++r) v_[r] = e_next[rows[r]];
    } else {
      for (int r = 0; r < m_; ++r) v_[r] = feed_forward_[rows[r]] + o_.gain[rows[r]] * error_[rows[r]];
    }
    A_solve_ = A_;
    if (o_.method == ClikMethod::DampedLeastSquares) A_solve_.diagonal().array() += o_.damping * o_.damping;
    if (solveTask())
      qdot_.noalias() = J_.transpose() * y_;
    else
      qdot_ = Eigen::MatrixXd(J_).completeOrthogonalDecomposition().solve(
          Eigen::VectorXd(v_));  // exactly singular: minimum norm
  }

  /// y = A_solve^-1 v: Eigen's closed-form inverse for 3x3 and 4x4 (the usual SCARA tasks), LDLT
  /// otherwise; false where a pivot below 1e-12 of the largest (or a vanishing determinant) says singular.
  bool solveTask() {
    const double scale = std::max(A_solve_.cwiseAbs().maxCoeff(), 1e-300);
    if constexpr (kClosedForm) {
      double scale_m = 1.0;  // scale^m without calling pow every step
      for (int r = 0; r < m_; ++r) scale_m *= scale;
      const double det = o_.method == ClikMethod::DampedLeastSquares ? A_solve_.determinant() : determinant_;
      if (std::abs(det) <= 1e-12 * scale_m) return false;
      if constexpr (M == 3) {
        // Cramer's rule with the determinant already at hand: y = adj(A) v / det (A symmetric).
        const TaskSquare& a = A_solve_;
        const double c00 = a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1), c01 = a(1, 2) * a(2, 0) - a(1, 0) * a(2, 2),
                     c02 = a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0), c11 = a(0, 0) * a(2, 2) - a(0, 2) * a(2, 0),
                     c12 = a(0, 1) * a(2, 0) - a(0, 0) * a(2, 1), c22 = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0);
        const double inv_det = 1.0 / det;
        y_[0] = (c00 * v_[0] + c01 * v_[1] + c02 * v_[2]) * inv_det;
        y_[1] = (c01 * v_[0] + c11 * v_[1] + c12 * v_[2]) * inv_det;
        y_[2] = (c02 * v_[0] + c12 * v_[1] + c22 * v_[2]) * inv_det;
      } else {
        y_.noalias() = A_solve_.inverse() * v_;
      }
      return true;
    } else {
      ldlt_.compute(A_solve_);
      if (ldlt_.info() != Eigen::Success || ldlt_.vectorD().minCoeff() <= 1e-12 * scale) return false;
      y_ = ldlt_.solve(v_);
      return true;
    }
  }

  /// (I - J+ J) k0 grad w added to qdot; returns the clearance when the objective computed it.
  std::optional<double> addSecondaryObjective() {
    if (o_.secondary == SecondaryObjective::None || o_.k0 == 0.0) return std::nullopt;
    std::optional<double> clearance;
    if (o_.secondary == SecondaryObjective::JointLimits)
      jointLimitGradient(robot_, q_, gradient_);
    else
      clearance = armClearanceGradient(robot_, q_, o_.obstacles, gradient_);
    gradient_ *= o_.k0;
    // An objective must not push a joint through its limit: cap each component at the rate that
    // reaches the limit in this step.
    for (int i = 0; i < n_; ++i)
      gradient_[i] = std::clamp(gradient_[i], std::min(0.0, (lower_[i] - q_[i]) / o_.dt),
                                std::max(0.0, (upper_[i] - q_[i]) / o_.dt));
    // (I - J+ J) qdot0 = qdot0 - J^T (J J^T)^-1 J qdot0: remove the part of qdot0 that moves the
    // task, with the J J^T at hand; the minimum-norm solve only where it is singular.
    const TaskVector moved = J_ * gradient_;
    ldlt_.compute(A_);
    if (ldlt_.info() == Eigen::Success &&
        ldlt_.vectorD().minCoeff() > 1e-12 * std::max(A_.cwiseAbs().maxCoeff(), 1e-300))
      qdot_ += gradient_ - J_.transpose() * ldlt_.solve(moved);
    else
      qdot_ += gradient_ - Eigen::MatrixXd(J_).completeOrthogonalDecomposition().solve(Eigen::VectorXd(moved));
    return clearance;
  }

  /// The seed's fixed q4 rate, then the per-joint rate bound (all rates scaled down together).
  void limitRates() {
    if (o_.joint_rate_override) qdot_[o_.joint_rate_override->first] = o_.joint_rate_override->second;
    if (o_.joint_rate_limit) {
      const double worst = (qdot_.cwiseAbs().array() / o_.joint_rate_limit->array()).maxCoeff();
      if (worst > 1.0) qdot_ /= worst;
    }
  }

  /// Writes step k's row (ClikLog's column order); returns err_norm, the norm of the tracked
  /// position components (a relaxed one is free to drift).
  double logRow(long k, double t, const PathSample& desired, double manipulability, double clearance) {
    double err_squared = 0.0;
    for (int c = 0; c < 3; ++c)
      if (o_.task[c] && !o_.relaxed[c]) err_squared += error_[c] * error_[c];
    const double err_norm = std::sqrt(err_squared);
    double* out = result_.log.values.data() + static_cast<std::size_t>(k) * plan_.columns;
    *out++ = t;
    for (int i = 0; i < n_; ++i) *out++ = q_[i];
    for (int i = 0; i < n_; ++i) *out++ = qdot_[i];
    for (int i = 0; i < 3; ++i) *out++ = desired.position[i];
    for (int i = 0; i < 3; ++i) *out++ = pose_.translation()[i];
    if (orientation_) {
      const EulerAngles d = rpyFromRotation(desired.rotation), a = rpyFromRotation(pose_.linear());
      for (const double value : {d.first, d.second, d.third, a.first, a.second, a.third}) *out++ = value;
    }
    for (int i = 0; i < (orientation_ ? 6 : 3); ++i) *out++ = error_[i];
    *out++ = err_norm;
    *out++ = manipulability;
    if (obstacles_) *out++ = clearance;
    ++result_.log.rows;
    return err_norm;
  }

  /// The summary's running figures and the joints outside their limits.
  void keepBooks(double t, double err_norm, double manipulability, double clearance) {
    result_.final_error = err_norm;
    result_.min_manipulability = std::min(result_.min_manipulability, manipulability);
    if (obstacles_) result_.min_clearance = std::min(result_.min_clearance, clearance);
    if (t >= result_.settle_time - 1e-12) {
      result_.max_error_after_settling = std::max(result_.max_error_after_settling, err_norm);
      settled_.sum_squares += err_norm * err_norm;
      ++settled_.count;
    }
    // One vector test per step; the per-joint book-keeping runs only when a joint is outside.
    if (((q_ - lower_).array() >= -1e-9).all() && ((upper_ - q_).array() >= -1e-9).all()) return;
    for (int i = 0; i < n_; ++i) {
      const Joint& j = robot_.joints()[i];
      if (j.withinLimits(q_[i], 1e-9)) continue;
      if (!violation_of_[i]) {
        result_.violations.push_back({i, t, q_[i], 0});
        violation_of_[i] = &result_.violations.back();
      }
      JointLimitViolation& v_i = *violation_of_[i];
      ++v_i.steps;
      const double excess = q_[i] > j.upper ? q_[i] - j.upper : j.lower - q_[i];
      const double worst_excess = v_i.worst_value > j.upper ? v_i.worst_value - j.upper : j.lower - v_i.worst_value;
      if (excess > worst_excess) v_i.worst_value = q_[i];
    }
  }

  /// True (and the run marked stopped) when the position error left the divergence bound.
  bool diverged(double t, double err_norm) {
    if (err_norm <= o_.divergence_bound) return false;
    std::ostringstream why;
    why << "diverged: position error " << err_norm << " m exceeds the bound " << o_.divergence_bound
        << " m at t = " << t << " s; run stopped";
    result_.diverged = true;
    result_.stop_reason = why.str();
    return true;
  }

  const Robot& robot_;
  const Path& path_;
  const ClikOptions& o_;
  const RunPlan& plan_;
  ClikResult& result_;
  SettledErrors& settled_;
  const int n_, m_;
  const bool orientation_, obstacles_;
  FullJacobian J_full_;
  TaskJacobian J_;
  TaskSquare A_, A_solve_;
  TaskVector v_, y_;
  Eigen::LDLT<TaskSquare> ldlt_;
  JointVector qdot_, gradient_, q_, lower_, upper_;
  Eigen::Matrix3d tool_R_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d tool_p_;
  Eigen::Isometry3d pose_;
  Vector6 error_, feed_forward_;
  double determinant_ = 0.0;
  JointTrig trig_;
  std::vector<JointLimitViolation*> violation_of_;
};

}  // namespace

const char* taskComponentName(int component) { return kComponentNames[component]; }

namespace {

/// clikSizeProblem for a log of `columns` columns (runClik has them at hand).
std::string logSizeProblem(double duration, double dt, double columns) {
  const double steps = std::round(duration / dt);
  const double most_steps = std::min(ranges::kClikSteps.highest, std::floor(ranges::kClikLogValues.highest / columns));
  if (steps <= most_steps) return "";
  // The smallest dt that fits, rounded up to three significant digits so that it still fits.
  // (Divided by an exact power of ten, so that 141 / 1e6 prints as 0.000141.)
  const double smallest = duration / most_steps;
  const int exponent = static_cast<int>(std::floor(std::log10(smallest))) - 2;
  const double scale = std::pow(10.0, std::abs(exponent));
  const double digits = std::ceil((exponent < 0 ? smallest * scale : smallest / scale) * (1 - 1e-12));
  const std::string fitting =
      " (dt >= " + numberText(exponent < 0 ? digits / scale : digits * scale) + " s for this path)";
  const std::string run =
      "dt = " + numberText(dt) + " s over " + numberText(duration) + " s is " + countText(steps) + " steps";
  if (steps > ranges::kClikSteps.highest)
    return run + "; the limit is " + countText(ranges::kClikSteps.highest) + fitting;
  return run + " of " + countText(columns) + " logged values each; the log's limit is " +
         countText(ranges::kClikLogValues.highest) + " values" + fitting;
}

}  // namespace

std::string clikSizeProblem(const Robot& robot, const Path& path, const ClikOptions& options) {
  const auto columns = logColumns(robot, path.hasOrientation(), !options.obstacles.empty()).size();
  return logSizeProblem(path.duration(), options.dt, static_cast<double>(columns));
}

std::string clikStabilityProblem(const ClikOptions& o) {
  if (o.method == ClikMethod::Seed) return "";
  for (int k = 0; k < 6; ++k)
    if (o.task[k] && !o.relaxed[k] && o.gain[k] * o.dt >= 2.0)
      return std::string("gain for ") + kComponentNames[k] + " times dt is " + numberText(o.gain[k] * o.dt) +
             ": Euler integration is unstable for K dt >= 2";
  return "";
}

int ClikLog::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

namespace {

/// The arm as the clearance sees it: frame origins 0..n, then the tool point, and the joint frames
/// (for the gradient), in fixed-capacity storage: CLIK asks for them at every step.
struct ArmSkeleton {
  std::array<Eigen::Vector3d, kMaxJoints + 2> points;
  std::array<Eigen::Isometry3d, kMaxJoints> joints;
  int count = 0;  ///< points used: dof + 2
};

void armSkeleton(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& q, ArmSkeleton& arm) {
  robot.checkConfiguration(q);
  Eigen::Isometry3d T = robot.base();
  arm.points[0] = T.translation();
  for (int i = 0; i < robot.dof(); ++i) {
    const ChainLink& link = robot.links()[i];
    T = T * link.before * jointMotion(link, q[i] + link.offset);
    arm.joints[i] = T;
    T = T * link.after;
    arm.points[i + 1] = T.translation();
  }
  arm.points[robot.dof() + 1] = (T * robot.tool()).translation();
  arm.count = robot.dof() + 2;
}

struct ClosestApproach {
  double clearance = std::numeric_limits<double>::infinity();
  int segment = -1;                                     ///< from point segment to point segment + 1 of armPoints()
  double u = 0.0;                                       ///< where along it
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  ///< unit, from the sphere's centre to the arm
};

ClosestApproach closestApproach(const ArmSkeleton& arm, const std::vector<SphereObstacle>& obstacles) {
  ClosestApproach best;
  const auto& points = arm.points;
  for (const SphereObstacle& obstacle : obstacles) {
    for (int k = 0; k + 1 < arm.count; ++k) {
      const Eigen::Vector3d& a = points[k];
      const Eigen::Vector3d ab = points[k + 1] - a;
      const double length2 = ab.squaredNorm();
      const double u = length2 > 0.0 ? std::clamp((obstacle.centre - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
      const Eigen::Vector3d away = a + u * ab - obstacle.centre;
      const double clearance = away.norm() - obstacle.radius;
      if (clearance < best.clearance) {
        best.clearance = clearance;
        best.segment = k;
        best.u = u;
        best.direction = away.norm() > 1e-12 ? Eigen::Vector3d(away.normalized()) : Eigen::Vector3d::Zero();
      }
    }
  }
  return best;
}

}  // namespace

double armClearance(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const std::vector<SphereObstacle>& obstacles) {
  ArmSkeleton arm;
  armSkeleton(robot, q, arm);
  return closestApproach(arm, obstacles).clearance;
}

double armClearanceGradient(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& q,
                            const std::vector<SphereObstacle>& obstacles, Eigen::Ref<Eigen::VectorXd> gradient) {
  ArmSkeleton arm;
  armSkeleton(robot, q, arm);
  const ClosestApproach closest = closestApproach(arm, obstacles);
  gradient.setZero();
  if (closest.segment < 0) return closest.clearance;
  // The closest point p = (1 - u) a + u b moves with a and b; moving it along the segment does not
  // change the distance to first order (u is optimal, or held at an end), so
  // d clearance / dq_j = n . ((1 - u) da/dq_j + u db/dq_j), n the unit direction from the centre.
  const int n = robot.dof();
  for (const auto& [index, weight] :
       {std::pair{closest.segment, 1.0 - closest.u}, std::pair{closest.segment + 1, closest.u}}) {
    if (weight == 0.0) continue;
    const Eigen::Vector3d& p = arm.points[index];
    // Point `index` is frame origin `index` (moved by joints before it) or the tool (by all).
    for (int j = 0; j < std::min(index, n); ++j) {
      const Eigen::Isometry3d& joint = arm.joints[j];
      const Eigen::Vector3d axis = joint.linear().col(static_cast<int>(robot.links()[j].axis));
      const Eigen::Vector3d dp =
          robot.joints()[j].isRevolute() ? Eigen::Vector3d(axis.cross(p - joint.translation())) : axis;
      gradient[j] += weight * closest.direction.dot(dp);
    }
  }
  return closest.clearance;
}

ClikResult runClik(const Robot& robot, const Path& path, const Eigen::VectorXd& q0, const ClikOptions& options) {
  ClikResult result;
  runClik(robot, path, q0, options, result);
  return result;
}

std::string clikOptionsProblem(const Robot& robot, const Path& path, const ClikOptions& options) {
  const int n = robot.dof();
  if (!std::isfinite(options.dt) || options.dt <= 0.0) return "CLIK dt must be a positive number of seconds";
  const auto columns = logColumns(robot, path.hasOrientation(), !options.obstacles.empty()).size();
  if (const std::string problem = logSizeProblem(path.duration(), options.dt, static_cast<double>(columns));
      !problem.empty())
    return "CLIK: " + problem;
  if (options.settle_time)
    if (const std::string problem = path.momentProblem(*options.settle_time); !problem.empty())
      return "CLIK settle time " + problem;
  bool wants_orientation = false;
  for (int k = 0; k < 6; ++k) {
    if (options.task[k] && k >= 3) wants_orientation = true;
    if (!std::isfinite(options.gain[k]) || options.gain[k] < 0.0)
      return std::string("CLIK gain for ") + kComponentNames[k] + " must be a finite number >= 0";
  }
  std::array<int, 6> rows{};
  if (trackedRows(options, rows) == 0) return "CLIK task has no component left after relaxing";
  if (wants_orientation && !path.hasOrientation())
    return "CLIK task tracks an orientation component but the path has no orientation";
  if (options.secondary == SecondaryObjective::Obstacle && options.obstacles.empty())
    return "the obstacle objective needs at least one obstacle";
  if (options.obstacles.size() > static_cast<std::size_t>(ranges::kObstacles.highest))
    return "CLIK takes at most " + countText(ranges::kObstacles.highest) + " obstacles, got " +
           std::to_string(options.obstacles.size());
  for (const SphereObstacle& o : options.obstacles)
    if (!o.centre.allFinite() || !std::isfinite(o.radius) || o.radius < 0.0 ||
        o.radius > ranges::kObstacleRadius.highest || o.centre.cwiseAbs().maxCoeff() > ranges::kLength.highest)
      return "obstacle centres must lie within " + rangeText(ranges::kLength) + " and radii in [0, " +
             numberText(ranges::kObstacleRadius.highest) + "] m";
  if (options.joint_rate_override &&
      (options.joint_rate_override->first < 0 || options.joint_rate_override->first >= n ||
       !std::isfinite(options.joint_rate_override->second)))
    return "joint rate override needs a joint index in range and a finite rate";
  if (options.joint_rate_limit &&
      (options.joint_rate_limit->size() != n || (options.joint_rate_limit->array() <= 0.0).any()))
    return "joint rate limit needs one positive value per joint";
  return "";
}

namespace {

/// Marks the run's first runaway step, with a warning that says what it means.
void warnOfRunaway(const Robot& robot, const ClikOptions& options, ClikResult& result) {
  const Runaway runaway = findRunaway(result.log, robot, result.settle_time);
  result.runaway_time = runaway.time;
  result.runaway_end = runaway.end;
  result.runaway_joint = runaway.joint;
  if (runaway.time < 0.0) return;
  std::ostringstream out;
  out.precision(3);
  out << "runaway at t = " << runaway.time << " s: " << robot.joints()[runaway.joint].name << " turned "
      << radToDeg(runaway.step) << " deg in one step of " << options.dt * 1e3
      << " ms, and jumps recur; the arm whirls instead of following the path (a singularity it cannot leave, or the "
         "path out of reach) ";
  if (result.tracksAgainAfterRunaway())
    out << "until t = " << runaway.end << " s";
  else
    out << "to the end";
  result.warnings.push_back(out.str());
}

}  // namespace

void runClik(const Robot& robot, const Path& path, const Eigen::VectorXd& q0, const ClikOptions& options,
             ClikResult& result, const CancelFlag* cancel) {
  robot.checkConfiguration(q0);
  const int n = robot.dof();
  if (const std::string problem = clikOptionsProblem(robot, path, options); !problem.empty()) fail(problem);
  std::vector<std::string> column_names = logColumns(robot, path.hasOrientation(), !options.obstacles.empty());
  RunPlan plan;
  plan.m = trackedRows(options, plan.rows);
  plan.cancel = cancel;

  std::vector<double> storage = std::move(result.log.values);
  result = ClikResult{};
  result.log.values = std::move(storage);
  result.log.columns = std::move(column_names);
  plan.columns = static_cast<int>(result.log.columns.size());
  plan.steps = std::lround(path.duration() / options.dt);  // within kClikSteps, checked above
  result.log.values.resize(static_cast<std::size_t>(plan.steps + 1) * plan.columns);

  double min_gain = std::numeric_limits<double>::infinity();
  for (int r = 0; r < plan.m; ++r) min_gain = std::min(min_gain, options.gain[plan.rows[r]]);
  result.settle_time = options.settle_time.value_or(
      std::min(0.1 * path.duration(), options.method == ClikMethod::Seed ? 5.0 : 5.0 / std::max(min_gain, 1e-9)));

  SettledErrors settled;
  // Fixed joint count for the 4-joint arms (the SCARA), any count otherwise.
  auto run = [&](auto rows_tag, auto joints_tag) {
    Integrator<decltype(rows_tag)::value, decltype(joints_tag)::value>(robot, path, q0, options, plan, result, settled)
        .run();
  };
  auto dispatch = [&](auto joints_tag) {
    switch (plan.m) {
      case 1: run(std::integral_constant<int, 1>{}, joints_tag); break;
      case 2: run(std::integral_constant<int, 2>{}, joints_tag); break;
      case 3: run(std::integral_constant<int, 3>{}, joints_tag); break;
      case 4: run(std::integral_constant<int, 4>{}, joints_tag); break;
      case 5: run(std::integral_constant<int, 5>{}, joints_tag); break;
      default: run(std::integral_constant<int, 6>{}, joints_tag); break;
    }
  };
  if (n == 4)
    dispatch(std::integral_constant<int, 4>{});
  else
    dispatch(std::integral_constant<int, Eigen::Dynamic>{});
  result.log.values.resize(static_cast<std::size_t>(result.log.rows) * plan.columns);  // a stopped run is shorter
  if (settled.count > 0)
    result.rms_error_after_settling = std::sqrt(settled.sum_squares / static_cast<double>(settled.count));
  warnOfRunaway(robot, options, result);
  for (const JointLimitViolation& v_i : result.violations) {
    const Joint& j = robot.joints()[v_i.joint];
    std::ostringstream out;
    // In the units the panels and the command line show joints in: degrees for revolute ones.
    const double shown = j.isRevolute() ? radToDeg(1.0) : 1.0;
    const char* unit = j.isRevolute() ? "deg" : "m";
    out << "joint " << j.name << " left its limits [" << j.lower * shown << ", " << j.upper * shown << "] " << unit
        << " at t = " << v_i.first_time << " s (worst " << v_i.worst_value * shown << " " << unit << ", " << v_i.steps
        << " steps outside)";
    result.warnings.push_back(out.str());
  }
}

}  // namespace kinelab
