// Closed-loop inverse kinematics (Siciliano ch. 3.7): integrate joint rates that drive the tool
// along a path, with Euler steps of dt, per-component gains, relaxable task components, null-space
// secondary objectives, and guards that stop or warn instead of producing NaN.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "cancellation.hpp"
#include "name_table.hpp"
#include "path.hpp"
#include "robot.hpp"

namespace kinelab {

enum class ClikMethod {
  PseudoInverse,       ///< qdot = J+ (xdot_d + K e) + (I - J+ J) qdot0
  DampedLeastSquares,  ///< the same with J^T (J J^T + lambda^2 I)^-1 in place of J+ (singular starts)
  Transpose,           ///< qdot = J^T K e (no feed-forward)
  Seed,                ///< the seed report's scheme (ERRATA 9): qdot = J+ (x_d(t_k+1) - x(q_k)), K = 1/s
};
inline constexpr NameTable<ClikMethod, 4> kClikMethodNames{{{{ClikMethod::PseudoInverse, "pseudo-inverse"},
                                                             {ClikMethod::DampedLeastSquares, "damped-least-squares"},
                                                             {ClikMethod::Transpose, "transpose"},
                                                             {ClikMethod::Seed, "seed"}}}};
inline const char* clikMethodName(ClikMethod method) { return kClikMethodNames.name(method); }

/// Task components: tool position x, y, z and rotation about the base x, y, z axes (rz is the tool
/// angle phi of a SCARA). Errors: e_p = p_d - p; e_o = rotation vector of R_d R^T.
enum TaskComponent { kTaskX, kTaskY, kTaskZ, kTaskRx, kTaskRy, kTaskRz };
using TaskSelection = std::array<bool, 6>;
const char* taskComponentName(int component);

enum class SecondaryObjective {
  None,
  JointLimits,  ///< w(q) = -1/(2n) sum ((q_i - centre_i) / range_i)^2 (Siciliano eq. 3.55)
  Obstacle,     ///< w(q) = clearance between the arm's links and the nearest sphere obstacle
};
inline constexpr NameTable<SecondaryObjective, 3> kSecondaryObjectiveNames{
    {{{SecondaryObjective::None, "none"},
      {SecondaryObjective::JointLimits, "joint-limits"},
      {SecondaryObjective::Obstacle, "obstacle"}}}};
inline const char* secondaryObjectiveName(SecondaryObjective objective) {
  return kSecondaryObjectiveNames.name(objective);
}

struct SphereObstacle {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

struct ClikOptions {
  ClikMethod method = ClikMethod::PseudoInverse;
  double dt = 1e-3;  ///< s
  /// Components the task tracks (before relaxing).
  TaskSelection task{true, true, true, false, false, false};
  /// Components dropped from J and e (the textbook's relaxation), e.g. z.
  TaskSelection relaxed{false, false, false, false, false, false};
  /// Diagonal of K per component, 1/s. Euler is stable for K dt < 2.
  std::array<double, 6> gain{500, 500, 500, 500, 500, 500};
  double damping = 0.05;  ///< lambda of damped least squares, m
  SecondaryObjective secondary = SecondaryObjective::None;
  double k0 = 0.0;  ///< gain of the secondary objective's gradient
  std::vector<SphereObstacle> obstacles;
  /// Per-joint bound on |qdot| (rad/s or m/s); joint rates are scaled down together to respect it.
  std::optional<Eigen::VectorXd> joint_rate_limit;
  /// After the solve, force one joint's rate to a constant (joint index, rad/s or m/s): the seed's
  /// scheme sets qdot4 to its "theta4_rate" this way (ERRATA 14 shows the rate it meant).
  std::optional<std::pair<int, double>> joint_rate_override;
  /// Stop when the position error norm exceeds this (m): the run diverged. A revolute arm's error
  /// stays within its reach even when its joints spin, so the default is generous.
  double divergence_bound = 5.0;
  /// Errors before this time count as the initial transient in the summary; default 5 / min K
  /// (five time constants), at most a tenth of the path.
  std::optional<double> settle_time;
};

/// One row per integration step, row-major; `columns` names them (t, q1.., q1_dot.., x_d.., x..,
/// err_x.., err_norm, manipulability, clearance). err_norm is the norm of the tracked position
/// components (a relaxed z is left out); err_x, err_y, err_z are always the plain differences.
struct ClikLog {
  std::vector<std::string> columns;
  std::vector<double> values;
  int rows = 0;
  double at(int row, int column) const { return values[static_cast<std::size_t>(row) * columns.size() + column]; }
  int column(const std::string& name) const;  ///< index, or -1
  /// The row's time, s, and joint j's value (rad or m): the columns every log starts with.
  double time(int row) const { return at(row, 0); }
  double joint(int row, int j) const { return at(row, 1 + j); }
};

struct JointLimitViolation {
  int joint = 0;
  double first_time = 0.0;  ///< s
  double worst_value = 0.0;
  int steps = 0;
};

struct ClikResult {
  ClikLog log;
  std::vector<std::string> warnings;
  bool diverged = false;
  std::string stop_reason;  ///< empty when the whole path ran
  std::vector<JointLimitViolation> violations;
  double settle_time = 0.0;
  double max_error_after_settling = 0.0;  ///< err_norm, m
  double rms_error_after_settling = 0.0;
  double final_error = 0.0;
  double min_clearance = 0.0;  ///< when there are obstacles
  double min_manipulability = 0.0;
  /// The first stretch of recurring jumps (clik_runaway.hpp), s: from runaway_time (-1 when none)
  /// to runaway_end, after which the run tracks the path again (or the run's end).
  double runaway_time = -1.0, runaway_end = -1.0;
  int runaway_joint = -1;
  /// True when the run ran away and then tracked the path again before its end.
  bool tracksAgainAfterRunaway() const {
    return runaway_time >= 0.0 && log.rows > 0 && runaway_end < log.time(log.rows - 1);
  }
};

/// Empty when a run of `robot` along `path` at options.dt keeps its log within the limits: at most
/// ranges::kClikSteps rows (one per step) and ranges::kClikLogValues values (rows x columns); else
/// why not, with the dt that fits, e.g. "dt = 1e-09 s over 40 s is 4e+10 steps; the limit is
/// 1,000,000 (dt >= 4e-05 s for this path)".
std::string clikSizeProblem(const Robot& robot, const Path& path, const ClikOptions& options);
/// Empty when K dt < 2 for every tracked component (Euler integration is stable); else which one
/// is not. The seed's scheme has no K. runClik itself runs an unstable gain (to show it diverge);
/// files and the command line refuse one with this message.
std::string clikStabilityProblem(const ClikOptions& options);

/// Empty when runClik would accept these options for this robot and path; else the first reason it
/// would refuse them (dt <= 0, a log larger than clikSizeProblem allows, a settle time outside the
/// path, a task with no component left after relaxing, orientation components on a path without
/// orientation, bad obstacles, rate limits or overrides). Cheap: nothing is integrated.
std::string clikOptionsProblem(const Robot& robot, const Path& path, const ClikOptions& options);

/// Runs CLIK from q0 over the whole path: rows at t = 0, dt, ..., T (T / dt + 1 rows).
/// Throws std::invalid_argument for what clikOptionsProblem names, or a q0 of the wrong size or
/// not finite, before it touches `result`.
ClikResult runClik(const Robot& robot, const Path& path, const Eigen::VectorXd& q0, const ClikOptions& options);
/// The same into `result`, reusing its log storage: re-running on every slider move then touches
/// no fresh memory (the first run's page faults and zero-filling are most of a run's cost).
/// With `cancel`, throws Cancelled soon after the flag is set (the result is then half-written).
void runClik(const Robot& robot, const Path& path, const Eigen::VectorXd& q0, const ClikOptions& options,
             ClikResult& result, const CancelFlag* cancel = nullptr);

/// Clearance between the arm (segments joining successive frame origins and the tool point) and
/// the obstacles: the smallest distance to a sphere's surface, negative inside one.
double armClearance(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const std::vector<SphereObstacle>& obstacles);
/// The clearance and its gradient d clearance / dq (size dof()), from the Jacobian of the closest
/// point on the nearest link; where two links tie for nearest it is one of their one-sided gradients.
double armClearanceGradient(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& q,
                            const std::vector<SphereObstacle>& obstacles, Eigen::Ref<Eigen::VectorXd> gradient);

}  // namespace kinelab
