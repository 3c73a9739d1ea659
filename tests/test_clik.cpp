// CLIK behaviour on the seed's path: the textbook schemes track, the seed's lags, relaxation and
// null-space objectives do what the textbook says, and the guards warn or stop without NaN.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "angles.hpp"
#include "clik.hpp"
#include "clik_runaway.hpp"
#include "forward_kinematics.hpp"
#include "robot_library.hpp"
#include "scene_file.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

ClikResult run(const std::string& scene_name, const std::function<void(ClikOptions&)>& change = {}) {
  AuthoredScene scene = loadScene(scene_name);
  if (change) change(scene.motion->clik);
  return runClik(scene.robot, scene.motion->path, scene.motion->initial_q, scene.motion->clik);
}

double columnMax(const ClikLog& log, const std::string& name, double from_time = 0.0) {
  const int c = log.column(name), t = log.column("t");
  double worst = 0.0;
  for (int r = 0; r < log.rows; ++r)
    if (log.at(r, t) >= from_time) worst = std::max(worst, std::abs(log.at(r, c)));
  return worst;
}

bool logIsFinite(const ClikLog& log) {
  for (const double v : log.values)
    if (!std::isfinite(v)) return false;
  return true;
}

TEST(Clik, PseudoInverseTracksTheSeedPathBelowAMicrometre) {
  const ClikResult r = run("seed-inverse-ik-start");
  EXPECT_EQ(r.log.rows, 40001);
  EXPECT_TRUE(r.stop_reason.empty()) << r.stop_reason;
  EXPECT_LT(r.rms_error_after_settling, 1e-6);
  EXPECT_LT(r.max_error_after_settling, 1e-6);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  EXPECT_TRUE(r.violations.empty());
  EXPECT_EQ(r.log.columns.front(), "t");
  for (const char* name : {"q1", "d3_dot", "x_d", "z", "err_x", "err_norm", "manipulability"})
    EXPECT_GE(r.log.column(name), 0) << name;
  EXPECT_DOUBLE_EQ(r.log.at(r.log.rows - 1, 0), 40.0);
}

TEST(Clik, LoggedPoseIsTheForwardKinematicsOfTheLoggedJoints) {
  // The loop turns the joints' sines and cosines by each step instead of computing them afresh
  // (afresh every 256 steps): the position it logs must still be the textbook D-H product at the
  // logged q, on every row, here for the seed's start and scheme and a tool-angle task.
  for (const char* scene_name : {"seed-inverse-ik-start", "seed-as-written", "seed-relax-phi"}) {
    AuthoredScene scene = loadScene(scene_name);
    const ClikResult r = runClik(scene.robot, scene.motion->path, scene.motion->initial_q, scene.motion->clik);
    const int n = scene.robot.dof(), q1 = r.log.column("q1"), x = r.log.column("x");
    double worst = 0.0;
    for (int row = 0; row < r.log.rows; row += 7) {
      Eigen::VectorXd q(n);
      for (int i = 0; i < n; ++i) q[i] = r.log.at(row, q1 + i);
      const Eigen::Vector3d logged(r.log.at(row, x), r.log.at(row, x + 1), r.log.at(row, x + 2));
      worst = std::max(worst, (forwardKinematicsDh(scene.robot, q).translation() - logged).norm());
    }
    EXPECT_LT(worst, 1e-13) << scene_name;  // measured 1.7e-15; 1e-14 without the refresh
  }
}

TEST(Clik, TransposeStaysBelowTwoMillimetresAndImprovesWithGain) {
  const ClikResult k500 = run("seed-transpose");
  EXPECT_LT(k500.rms_error_after_settling, 2e-3);
  double previous = k500.rms_error_after_settling;
  // For the transpose scheme the loop gain is K J J^T: Euler is stable while K dt sigma_max(J)^2 < 2,
  // and sigma_max^2 reaches about 1.9 on this path, so K stays below about 1000/s.
  for (const double gain : {700.0, 950.0}) {
    const ClikResult r = run("seed-transpose", [&](ClikOptions& o) { o.gain.fill(gain); });
    EXPECT_LT(r.rms_error_after_settling, previous) << "K = " << gain;
    previous = r.rms_error_after_settling;
  }
}

TEST(Clik, SeedSchemeLagsBySpeedOverGain) {
  // ERRATA 9: K = 1/s, no feed-forward: steady lag = speed / K = |P1 - P0| / 10 s = 14.1 mm.
  const ClikResult r = run("seed-as-written");
  const int t = r.log.column("t"), e = r.log.column("err_norm");
  const double lag_at_8s = r.log.at(8000, e);
  EXPECT_DOUBLE_EQ(r.log.at(8000, t), 8.0);
  EXPECT_NEAR(lag_at_8s, std::sqrt(0.02) / 10.0, 1.5e-3);
}

TEST(Clik, SeedQ4RateEndsAtTwoPiDtNotAFullTurn) {
  // ERRATA 14: theta4_rate = 2 pi / (n - 1) is an increment per step used as a rate, so after
  // 40 s q4 has turned 2 pi dt = 0.00628 rad.
  const ClikResult r = run("seed-as-written");
  const double q4_end = r.log.at(r.log.rows - 1, r.log.column("q4")) - r.log.at(0, r.log.column("q4"));
  EXPECT_NEAR(q4_end, 2 * kPi * 0.001, 1e-9);
}

TEST(Clik, RelaxingZLeavesZFreeWhileXAndYTrack) {
  const ClikResult r = run("seed-relax-z-joint-limits");
  EXPECT_LT(columnMax(r.log, "err_x", 0.02), 1e-6);
  EXPECT_LT(columnMax(r.log, "err_y", 0.02), 1e-6);
  EXPECT_GT(columnMax(r.log, "err_z"), 0.05);   // z wandered off the path: it was not tracked
  EXPECT_LT(r.max_error_after_settling, 1e-6);  // err_norm counts the tracked components only
}

TEST(Clik, JointLimitObjectiveKeepsTheArmFurtherFromItsLimits) {
  auto mean_distance = [](const ClikResult& r, const Robot& robot) {  // mean of Siciliano's w(q), eq. 3.55
    double sum = 0.0;
    for (int row = 0; row < r.log.rows; ++row) {
      double w = 0.0;
      for (int i = 0; i < robot.dof(); ++i) {
        const Joint& j = robot.joints()[i];
        const double x = (r.log.at(row, 1 + i) - 0.5 * (j.lower + j.upper)) / (j.upper - j.lower);
        w -= x * x / (2 * robot.dof());
      }
      sum += w;
    }
    return sum / r.log.rows;
  };
  const Robot robot = loadRobot("seed-scara");
  const ClikResult with = run("seed-relax-z-joint-limits");
  const ClikResult without = run("seed-relax-z-joint-limits", [](ClikOptions& o) { o.k0 = 0.0; });
  EXPECT_GT(mean_distance(with, robot), mean_distance(without, robot) + 1e-3);
  EXPECT_TRUE(with.violations.empty());
}

TEST(Clik, ObstacleObjectiveIncreasesTheMinimumClearance) {
  const ClikResult with = run("seed-obstacle");
  const ClikResult without = run("seed-obstacle", [](ClikOptions& o) { o.k0 = 0.0; });
  EXPECT_GT(with.min_clearance, without.min_clearance + 0.05);
  EXPECT_LT(with.min_clearance, 0.0);  // ERRATA 12: the sphere contains the whole path
  EXPECT_TRUE(with.violations.empty()) << "the objective pushed a joint through its limit";
  EXPECT_GE(with.log.column("clearance"), 0);
}

TEST(Clik, ClearanceGradientMatchesCentralDifferences) {
  // Away from ties between links (where the clearance has a kink), the analytic gradient is the
  // derivative: central differences with h = 1e-6 agree to ~h^2 plus rounding, 1e-6 is loose.
  std::mt19937_64 rng(11);
  const std::vector<SphereObstacle> obstacles{{Eigen::Vector3d(0.4, 0.3, 0.3), 0.15},
                                              {Eigen::Vector3d(-0.2, 0.5, 0.6), 0.1}};
  for (const char* preset : {"seed-scara", "puma560", "panda", "stanford"}) {
    const Robot robot = loadRobot(preset);
    int checked = 0;
    for (int trial = 0; trial < 200 && checked < 50; ++trial) {
      const Eigen::VectorXd q = randomConfiguration(robot, rng);
      Eigen::VectorXd analytic(robot.dof()), numeric(robot.dof());
      const double clearance = armClearanceGradient(robot, q, obstacles, analytic);
      EXPECT_DOUBLE_EQ(clearance, armClearance(robot, q, obstacles));
      constexpr double h = 1e-6;
      bool kink = false;
      for (int i = 0; i < robot.dof(); ++i) {
        Eigen::VectorXd plus = q, minus = q;
        plus[i] += h;
        minus[i] -= h;
        const double cp = armClearance(robot, plus, obstacles), cm = armClearance(robot, minus, obstacles);
        numeric[i] = (cp - cm) / (2 * h);
        kink = kink || std::abs(cp + cm - 2 * clearance) > 1e-9;  // a tie or an end switch inside the probe
      }
      if (kink) continue;
      ++checked;
      EXPECT_TRUE(matricesNear(analytic, numeric, 1e-6)) << preset << " at q = " << q.transpose();
    }
    EXPECT_GE(checked, 40) << preset;
  }
}

TEST(Clik, SeedSingularStartWarnsReportsViolationsAndNeverLogsNan) {
  // ERRATA 10: q = (0, 0, 0.5, 0), stretched and 0.64 m from P0.
  const ClikResult r = run("seed-inverse");
  ASSERT_GE(r.warnings.size(), 2u);
  EXPECT_NE(r.warnings[0].find("singular start"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[1].find("far-off start: the tool is 0.640312 m"), std::string::npos) << r.warnings[1];
  EXPECT_FALSE(r.violations.empty());
  EXPECT_TRUE(logIsFinite(r.log));
  // Damped least squares from the same start: no NaN either, and the path is tracked afterwards.
  const ClikResult dls = run("seed-inverse", [](ClikOptions& o) { o.method = ClikMethod::DampedLeastSquares; });
  EXPECT_TRUE(logIsFinite(dls.log));
  EXPECT_LT(dls.final_error, 1e-3);
}

TEST(Clik, UnstableGainDivergesAndStopsWithAReason) {
  const ClikResult r = run("seed-inverse-ik-start", [](ClikOptions& o) { o.gain.fill(2500.0); });  // K dt = 2.5
  EXPECT_TRUE(r.diverged);
  EXPECT_NE(r.stop_reason.find("diverged"), std::string::npos);
  EXPECT_LT(r.log.rows, 40001);
  EXPECT_TRUE(logIsFinite(r.log));
}

TEST(Clik, JointRateLimitIsRespected) {
  const ClikResult r =
      run("seed-inverse", [](ClikOptions& o) { o.joint_rate_limit = Eigen::Vector4d(2.0, 2.0, 0.5, 2.0); });
  EXPECT_LE(columnMax(r.log, "q1_dot"), 2.0 + 1e-12);
  EXPECT_LE(columnMax(r.log, "d3_dot"), 0.5 + 1e-12);
  EXPECT_TRUE(logIsFinite(r.log));
}

TEST(Clik, InconsistentOptionsAreRejected) {
  AuthoredScene scene = loadScene("seed-inverse-ik-start");
  ClikOptions o = scene.motion->clik;
  o.relaxed = {true, true, true, false, false, false};
  EXPECT_THROW(runClik(scene.robot, scene.motion->path, scene.motion->initial_q, o), std::invalid_argument);
  o = scene.motion->clik;
  o.task[kTaskRz] = true;  // the path has no orientation
  EXPECT_THROW(runClik(scene.robot, scene.motion->path, scene.motion->initial_q, o), std::invalid_argument);
  o = scene.motion->clik;
  o.dt = 0.0;
  EXPECT_THROW(runClik(scene.robot, scene.motion->path, scene.motion->initial_q, o), std::invalid_argument);
}

TEST(Clik, ARunWhoseLogWouldPassItsLimitIsRefusedBeforeItTouchesTheResult) {
  // dt = 1e-9 s over the seed's 40 s would have been 4e10 rows (3 TB of log) or a bad_alloc.
  AuthoredScene scene = loadScene("seed-inverse-ik-start");
  ClikResult result = runClik(scene.robot, scene.motion->path, scene.motion->initial_q, scene.motion->clik);
  ClikOptions o = scene.motion->clik;
  o.dt = 1e-9;
  EXPECT_EQ(
      invalidArgumentMessage([&] { runClik(scene.robot, scene.motion->path, scene.motion->initial_q, o, result); }),
      "CLIK: dt = 1e-09 s over 40 s is 40,000,000,000 steps; the limit is 1,000,000 (dt >= 4e-05 s for this path)");
  EXPECT_EQ(result.log.rows, 40001);  // the last good run, untouched
  o.dt = 4e-5;                        // exactly at the limit
  EXPECT_EQ(clikSizeProblem(scene.robot, scene.motion->path, o), "");
  o.dt = 3.9e-5;
  EXPECT_CONTAINS(clikSizeProblem(scene.robot, scene.motion->path, o), "is 1,025,641 steps; the limit is 1,000,000");
}

TEST(Clik, TheLogLimitCountsItsColumnsForLargeRobots) {
  // 64 revolute joints, a position task without obstacles: t, 2 x 64 joint values and rates, 6
  // positions, 3 errors, err_norm and manipulability are 140 columns, so 40,000,000 values are
  // 285,714 steps.
  std::vector<Joint> joints(64);
  DhTable table;
  for (int i = 0; i < 64; ++i) {
    joints[i] = {"q" + std::to_string(i + 1), JointType::Revolute, -1.0, 1.0};
    table.rows.push_back({0.05, i % 2 ? kPi / 2 : -kPi / 2, 0.01, 0.0});
  }
  const Robot robot = Robot::fromDh({}, joints, table);
  const Path path({makeLine(Eigen::Vector3d(1, 0.2, 0.5), Eigen::Vector3d(1, -0.2, 0.5), 40.0, TimingLaw::Quintic)});
  ClikOptions o;
  o.dt = 1.5e-4;
  EXPECT_EQ(clikSizeProblem(robot, path, o), "");
  o.dt = 1e-4;
  EXPECT_EQ(
      clikSizeProblem(robot, path, o),
      "dt = 0.0001 s over 40 s is 400,000 steps of 140 logged values each; the log's limit is 40,000,000 values (dt >= "
      "0.000141 s for this path)");
}

TEST(Clik, SettleTimeMustLieWithinThePath) {
  AuthoredScene scene = loadScene("seed-inverse-ik-start");
  for (const double settle : {-1.0, 41.0}) {
    ClikOptions o = scene.motion->clik;
    o.settle_time = settle;
    EXPECT_CONTAINS(
        invalidArgumentMessage([&] { runClik(scene.robot, scene.motion->path, scene.motion->initial_q, o); }),
        "must lie within the path's duration [0, 40] s");
  }
}

TEST(Clik, StabilityProblemNamesTheComponentAndIgnoresRelaxedOnesAndTheSeedScheme) {
  ClikOptions o;
  o.dt = 1e-3;
  o.gain.fill(1999.0);
  EXPECT_EQ(clikStabilityProblem(o), "");
  o.gain[kTaskY] = 2500.0;
  EXPECT_EQ(clikStabilityProblem(o), "gain for y times dt is 2.5: Euler integration is unstable for K dt >= 2");
  o.relaxed[kTaskY] = true;
  EXPECT_EQ(clikStabilityProblem(o), "");
  o.relaxed[kTaskY] = false;
  o.method = ClikMethod::Seed;
  EXPECT_EQ(clikStabilityProblem(o), "");
}

TEST(Clik, ToolAngleTaskTurnsTheToolAlongThePath) {
  AuthoredScene scene = loadScene("seed-relax-phi");
  scene.motion->clik.relaxed.fill(false);  // track x, y, z and the tool angle phi 0 -> 360 deg
  scene.motion->clik.secondary = SecondaryObjective::None;
  const ClikResult r = runClik(scene.robot, scene.motion->path, scene.motion->initial_q, scene.motion->clik);
  EXPECT_LT(columnMax(r.log, "err_rz", 0.02), 1e-6);
  const int q4 = r.log.column("q4");
  EXPECT_GT(std::abs(r.log.at(r.log.rows - 1, q4) - r.log.at(0, q4)), 1.0);  // q4 turned with the tool
}

TEST(Clik, AContinuousJointTurnsPastHalfATurnWithoutLeavingLimits) {
  // A planar 2R arm whose shoulder is continuous sweeps its tool twice around the base: q1 runs
  // through 720 deg. With q1 revolute in [-180, 180] deg the same run leaves its limits.
  const std::string text = R"(name: sweep
robot:
  name: planar-2r-continuous
  units: {angle: deg, length: m}
  joints:
    - {name: q1, type: JOINT}
    - {name: q2, type: revolute, limits: [-180, 180]}
  dh: {convention: standard, rows: [{a: 1, alpha: 0, d: 0}, {a: 1, alpha: 0, d: 0}]}
units: {angle: deg, length: m}
initial: {from: path-start}
path:
  waypoints: [[1.5, 0, 0], [1.5, 0, 0]]
  segments:
    - {type: circle, centre: [0, 0, 0], axis: [0, 0, 1], turns: 2, duration: 8, timing: quintic}
clik: {method: pseudo-inverse, dt: 0.001, gain: 500, task: [x, y]}
)";
  const AuthoredScene continuous = parseSceneFile(replacedIn(text, "type: JOINT", "type: continuous"), "sweep.yaml");
  const ClikResult r =
      runClik(continuous.robot, continuous.motion->path, continuous.motion->initial_q, continuous.motion->clik);
  EXPECT_TRUE(r.violations.empty());
  EXPECT_TRUE(r.stop_reason.empty()) << r.stop_reason;
  EXPECT_GT(columnMax(r.log, "q1"), 3.5 * kPi) << "q1 went round twice";
  EXPECT_LT(columnMax(r.log, "err_norm", 0.05), 1e-5);
  const AuthoredScene limited =
      parseSceneFile(replacedIn(text, "type: JOINT", "type: revolute, limits: [-180, 180]"), "sweep.yaml");
  EXPECT_FALSE(
      runClik(limited.robot, limited.motion->path, limited.motion->initial_q, limited.motion->clik).violations.empty());
}

TEST(ClikRunaway, OneJumpIsATransientAndRecurringJumpsAreARunaway) {
  // A hand-made log of a revolute and a prismatic joint, t = 0 .. 1 s in 1 ms steps.
  const Robot robot =
      Robot::fromDh({}, {Joint{"q1", JointType::Revolute, -10.0, 10.0}, Joint{"d2", JointType::Prismatic, -5.0, 5.0}},
                    DhTable{DhConvention::Standard, {DhRow{0.5, 0, 0, 0}, DhRow{0, 0, 0, 0}}});
  ClikLog log;
  log.columns = {"t", "q1", "d2"};
  auto logOf = [&](const std::vector<std::pair<int, double>>& q1_jumps, int d2_jump) {
    log.values.clear();
    log.rows = 1001;
    double q1 = 0.0, d2 = 0.0;
    for (int row = 0; row < log.rows; ++row) {
      for (const auto& [at, by] : q1_jumps)
        if (row == at) q1 += by;
      if (row == d2_jump) d2 += 3.0;
      log.values.insert(log.values.end(), {row * 1e-3, q1 + 1e-3 * row, d2});
    }
    return log;
  };
  EXPECT_LT(findRunaway(logOf({}, -1), robot, 0.0).time, 0.0) << "smooth motion";
  EXPECT_LT(findRunaway(logOf({{300, 1.0}}, -1), robot, 0.0).time, 0.0) << "one jump (q1 crossing the axis)";
  EXPECT_LT(findRunaway(logOf({{5, 3.0}, {50, -3.0}}, -1), robot, 0.1).time, 0.0) << "jumps in the transient";
  EXPECT_LT(findRunaway(logOf({}, 500), robot, 0.0).time, 0.0) << "a slide's step has no angle";
  const Runaway whirl = findRunaway(logOf({{400, 0.6}, {450, -2.0}, {470, 2.0}}, -1), robot, 0.01);
  EXPECT_NEAR(whirl.time, 0.399, 1e-12) << "the first of the recurring jumps: its step starts a row earlier";
  EXPECT_EQ(whirl.joint, 0);
  EXPECT_NEAR(whirl.step, 0.601, 1e-9);
  EXPECT_NEAR(whirl.end, 0.470, 1e-12) << "after the last recurring jump the run tracks again";
  EXPECT_NEAR(findRunaway(logOf({{950, 1.0}, {990, 1.0}}, -1), robot, 0.01).end, 1.0, 1e-12) << "whirling at the end";
  EXPECT_LT(findRunaway(logOf({{400, 0.6}, {550, -2.0}}, -1), robot, 0.01).time, 0.0) << "0.15 s apart: two transients";
}

TEST(ClikRunaway, EveryPresetSceneTracksWithoutRunningAway) {
  for (const char* name : {"seed-inverse", "seed-inverse-ik-start", "seed-transpose", "seed-obstacle",
                           "planar-2r-circle", "puma560-line", "panda-circle", "stanford-reach"}) {
    const AuthoredScene scene = loadScene(name);
    const ClikResult run = runClik(scene.robot, scene.motion->path, scene.motion->initial_q, scene.motion->clik);
    EXPECT_LT(run.runaway_time, 0.0) << name << ": " << (run.warnings.empty() ? "" : run.warnings.back());
  }
}

}  // namespace
}  // namespace kinelab::test
