// Kinematics benchmarks, each against a peer in the same run: Kinelab vs Orocos KDL for forward
// kinematics and Jacobians (FK also against its floor, a sinCos per joint); closed-form SCARA and
// Puma IK; CLIK runs; batch FK and the workspace; numerical IK success rate and median solve time.
// Run on a Release build: build/kinelab-bench [--benchmark_repetitions=5 ...]. At the end it prints
// the KDL/Kinelab time ratios from this run's medians (or means without repetitions).
#include <benchmark/benchmark.h>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "batch_kinematics.hpp"
#include "fast_trig.hpp"
#include "forward_kinematics.hpp"
#include "jacobian.hpp"
#include "kdl_reference.hpp"
#include "numerical_ik.hpp"
#include "robot_library.hpp"
#include "scene_file.hpp"
#include "workspace.hpp"
#include "scara_ik.hpp"
#include "spherical_wrist_ik.hpp"

namespace kinelab {
namespace {

constexpr int kConfigurations = 1024;

std::vector<Eigen::VectorXd> randomConfigurations(const Robot& robot, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k < count; ++k) {
    Eigen::VectorXd q(robot.dof());
    for (int i = 0; i < robot.dof(); ++i)
      q[i] = std::uniform_real_distribution<double>(robot.joints()[i].lower, robot.joints()[i].upper)(rng);
    qs.push_back(q);
  }
  return qs;
}

void fkKinelab(benchmark::State& state, const char* name) {
  const Robot robot = loadRobot(name);
  const auto qs = randomConfigurations(robot, kConfigurations, 1);
  std::size_t k = 0;
  for (auto _ : state) {
    Eigen::Isometry3d T = forwardKinematics(robot, qs[k++ & (kConfigurations - 1)]);
    benchmark::DoNotOptimize(T);
  }
}

/// FK's floor: the sines and cosines of the same random configurations, computed as the chain walk
/// computes them (sinCosArray, one per joint), and nothing else.
void sinCosFloor(benchmark::State& state, const char* name) {
  const Robot robot = loadRobot(name);
  const auto qs = randomConfigurations(robot, kConfigurations, 1);
  std::array<double, kMaxJoints> sines, cosines;
  std::size_t k = 0;
  for (auto _ : state) {
    const Eigen::VectorXd& q = qs[k++ & (kConfigurations - 1)];
    sinCosArray(q.data(), sines.data(), cosines.data(), static_cast<int>(q.size()));
    benchmark::DoNotOptimize(sines.data());
    benchmark::DoNotOptimize(cosines.data());
  }
}

/// forwardKinematicsBatch over 1,000,000 configurations on every core: the C++ peer of the Python
/// module's fk(Q) (tests/bench/python_bench.py compares the two in one run).
void fkBatch(benchmark::State& state, const char* name) {
  const Robot robot = loadRobot(name);
  const auto n = static_cast<std::size_t>(robot.dof());
  constexpr std::size_t kCount = 1'000'000;
  const auto qs = randomConfigurations(robot, kConfigurations, 1);
  std::vector<double> q(kCount * n);
  for (std::size_t k = 0; k < kCount; ++k)
    std::copy(qs[k % kConfigurations].begin(), qs[k % kConfigurations].end(),
              q.begin() + static_cast<std::ptrdiff_t>(k * n));
  std::vector<double> poses(kCount * 16);
  for (auto _ : state) {
    forwardKinematicsBatch(robot, q.data(), kCount, poses.data());
    benchmark::DoNotOptimize(poses.data());
  }
}

void fkKdl(benchmark::State& state, const char* name) {
  const Robot robot = loadRobot(name);
  const KDL::Chain chain = test::kdlChainFromDh(robot);
  KDL::ChainFkSolverPos_recursive solver(chain);
  std::vector<KDL::JntArray> qs;
  for (const auto& q : randomConfigurations(robot, kConfigurations, 1)) {
    KDL::JntArray a(robot.dof());
    a.data = q;
    qs.push_back(a);
  }
  KDL::Frame T;
  std::size_t k = 0;
  for (auto _ : state) {
    solver.JntToCart(qs[k++ & (kConfigurations - 1)], T);
    benchmark::DoNotOptimize(T);
  }
}

void jacobianKinelab(benchmark::State& state, const char* name) {
  const Robot robot = loadRobot(name);
  const auto qs = randomConfigurations(robot, kConfigurations, 2);
  Matrix6Xd J(6, robot.dof());
  Eigen::Isometry3d T;
  std::size_t k = 0;
  for (auto _ : state) {
    geometricJacobian(robot, qs[k++ & (kConfigurations - 1)], J, T);
    benchmark::DoNotOptimize(J.data());
  }
}

void jacobianKdl(benchmark::State& state, const char* name) {
  const Robot robot = loadRobot(name);
  const KDL::Chain chain = test::kdlChainFromDh(robot);
  KDL::ChainJntToJacSolver solver(chain);
  std::vector<KDL::JntArray> qs;
  for (const auto& q : randomConfigurations(robot, kConfigurations, 2)) {
    KDL::JntArray a(robot.dof());
    a.data = q;
    qs.push_back(a);
  }
  KDL::Jacobian J(robot.dof());
  std::size_t k = 0;
  for (auto _ : state) {
    solver.JntToJac(qs[k++ & (kConfigurations - 1)], J);
    benchmark::DoNotOptimize(J.data.data());
  }
}

void scaraIk(benchmark::State& state) {
  const Robot robot = loadRobot("seed-scara");
  const ScaraGeometry g = *ScaraGeometry::fromRobot(robot);
  std::vector<ScaraTarget> targets;
  for (const auto& q : randomConfigurations(robot, kConfigurations, 3)) {
    const Eigen::Isometry3d T = forwardKinematics(robot, q);
    targets.push_back({T.translation(), toolHeading(T.linear())});
  }
  std::size_t k = 0;
  for (auto _ : state) {
    ScaraIkResult r = solveScaraIk(robot, g, targets[k++ & (kConfigurations - 1)]);
    benchmark::DoNotOptimize(r.count);
  }
}

/// 10,000 random reachable poses (FK of random q within limits), solved from the mid-range start:
/// success rate (residual < 1e-9 within the iteration cap), median and worst time per solve.
void numericalIkSuccess(benchmark::State& state, const char* name) {
  const Robot robot = loadRobot(name);
  const int poses = 10000;
  const auto qs = randomConfigurations(robot, poses, 4);
  NumericalIkOptions options;
  options.tolerance = 1e-9;
  if (robot.dof() < 6)
    options.mask = robot.name() == "seed-scara" ? TaskMask{true, true, true, false, false, true} : kPositionOnly;
  for (auto _ : state) {
    int solved = 0;
    long iterations = 0;
    std::vector<double> times;
    times.reserve(poses);
    for (int k = 0; k < poses; ++k) {
      const Eigen::Isometry3d target = forwardKinematics(robot, qs[k]);
      options.seed = static_cast<std::uint64_t>(k) + 1;
      const auto start = std::chrono::steady_clock::now();
      const NumericalIkResult r = solveIkNumerical(robot, target, options);
      times.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
      solved += r.status == IkStatus::Solved;
      iterations += r.iterations;
    }
    std::sort(times.begin(), times.end());
    state.counters["success_pct"] = 100.0 * solved / poses;
    state.counters["median_us"] = times[poses / 2];
    state.counters["p99_us"] = times[poses * 99 / 100];
    state.counters["mean_iter"] = static_cast<double>(iterations) / poses;
  }
}

/// The whole seed CLIK run (40 s at 1 ms, 40,001 steps, pseudo-inverse, K = 500/s), re-run into
/// the same result as an interactive re-run on a slider move would; and the scenes with a
/// null-space objective (joint limits, the sphere obstacle) the same way.
void clikKinelab(benchmark::State& state, const char* scene_name) {
  const AuthoredScene scene = loadScene(scene_name);
  ClikResult result;
  for (auto _ : state) {
    runClik(scene.robot, scene.motion->path, scene.motion->initial_q, scene.motion->clik, result);
    benchmark::DoNotOptimize(result.log.values.data());
  }
  state.counters["rows"] = result.log.rows;
  state.counters["rms_error_m"] = result.rms_error_after_settling;
}

/// A log row's first columns as Kinelab writes them: t, q, q_dot, the desired and the actual tool
/// position; returns where the rest of the row goes.
double* writeLeadingColumns(double* row, double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                            const Eigen::Vector3d& desired, const Eigen::Vector3d& actual) {
  *row++ = t;
  for (int i = 0; i < q.size(); ++i) *row++ = q[i];
  for (int i = 0; i < qdot.size(); ++i) *row++ = qdot[i];
  for (int i = 0; i < 3; ++i) *row++ = desired[i];
  for (int i = 0; i < 3; ++i) *row++ = actual[i];
  return row;
}

/// What both KDL loops share: KDL's FK and Jacobian at every Euler step of the scene's path and a
/// log row of `columns` values per step. `step(t, q, J, pose, d, p, row, qdot)` sets qdot (pose: the
/// tool's as KDL has it, p: its position, d: the path sample), writes the row and returns the
/// step's squared position error; the run's RMS position error is reported.
template <class Step>
void kdlClikLoop(benchmark::State& state, const AuthoredScene& scene, int columns, Step&& step) {
  const KDL::Chain chain = test::kdlChainFromDh(scene.robot);
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainJntToJacSolver jac(chain);
  const SceneMotion& motion = *scene.motion;
  const long steps = std::lround(motion.path.duration() / motion.clik.dt);
  std::vector<double> log(static_cast<std::size_t>(steps + 1) * columns);
  KDL::JntArray q(scene.robot.dof());
  KDL::Jacobian J(scene.robot.dof());
  KDL::Frame pose;
  Eigen::VectorXd qdot(scene.robot.dof());
  double rms = 0.0;
  for (auto _ : state) {
    q.data = motion.initial_q;
    double sum = 0.0;
    for (long k = 0; k <= steps; ++k) {
      const double t = static_cast<double>(k) * motion.clik.dt;
      fk.JntToCart(q, pose);
      jac.JntToJac(q, J);
      const Eigen::Vector3d p(pose.p.x(), pose.p.y(), pose.p.z());
      double* row = log.data() + static_cast<std::size_t>(k) * columns;
      sum += step(t, q.data, J.data, pose, motion.path.sample(t), p, row, qdot);
      q.data += motion.clik.dt * qdot;
    }
    rms = std::sqrt(sum / static_cast<double>(steps + 1));
    benchmark::DoNotOptimize(log.data());
  }
  state.counters["rms_error_m"] = rms;
}

/// The same steps with KDL's solvers: FK and Jacobian from KDL, J+ (xdot_d + K e) with Eigen,
/// the same log row written.
void clikKdl(benchmark::State& state) {
  const AuthoredScene scene = loadScene("seed-inverse-ik-start");
  const int n = scene.robot.dof();
  kdlClikLoop(state, scene, 1 + 2 * n + 8,
              [](double t, const Eigen::VectorXd& q, const Eigen::MatrixXd& J, const KDL::Frame&, const PathSample& d,
                 const Eigen::Vector3d& p, double* row, Eigen::VectorXd& qdot) {
                const Eigen::Vector3d e = d.position - p;
                const Eigen::MatrixXd Jp = J.topRows(3);
                const Eigen::Matrix3d A = Jp * Jp.transpose();
                qdot = Jp.transpose() * A.ldlt().solve(d.velocity + 500.0 * e);
                row = writeLeadingColumns(row, t, q, qdot, d.position, p);
                *row++ = e.norm();
                *row++ = std::sqrt(A.determinant());
                return e.squaredNorm();
              });
}

/// The Panda circle's steps with KDL's solvers (10 s at 1 ms, 7 joints, full pose, the joint-limit
/// objective in the null space): FK and Jacobian from KDL; the rotation-vector error, J+ through
/// J J^T and the null-space projection with Eigen; a log row per step as Kinelab writes it.
void clikKdlPanda(benchmark::State& state) {
  const AuthoredScene scene = loadScene("panda-circle");
  const int n = scene.robot.dof();
  Eigen::VectorXd centre(n), range(n);
  for (int i = 0; i < n; ++i) {
    centre[i] = 0.5 * (scene.robot.joints()[i].lower + scene.robot.joints()[i].upper);
    range[i] = scene.robot.joints()[i].upper - scene.robot.joints()[i].lower;
  }
  const double k0 = scene.motion->clik.k0;
  kdlClikLoop(state, scene, 1 + 2 * n + 12 + 6 + 2,
              [&](double t, const Eigen::VectorXd& q, const Eigen::MatrixXd& J, const KDL::Frame& pose,
                  const PathSample& d, const Eigen::Vector3d& p, double* row, Eigen::VectorXd& qdot) {
                Eigen::Matrix3d R;
                for (int r = 0; r < 3; ++r)
                  for (int c = 0; c < 3; ++c) R(r, c) = pose.M(r, c);
                const Eigen::AngleAxisd turn(d.rotation * R.transpose());
                Vector6d e, v;
                e << d.position - p, turn.angle() * turn.axis();
                v << d.velocity, d.angular_velocity;
                v += 500.0 * e;
                const Eigen::Matrix<double, 6, 6> A = J * J.transpose();
                const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(A);
                const Eigen::VectorXd gradient = k0 * (-(q - centre).cwiseQuotient(range.cwiseAbs2()) / n);
                qdot = J.transpose() * ldlt.solve(v) + gradient - J.transpose() * ldlt.solve(J * gradient);
                row = writeLeadingColumns(row, t, q, qdot, d.position, p);
                for (int i = 0; i < 6; ++i)
                  *row++ = 0.0;  // roll, pitch, yaw desired and actual: Kinelab writes them too
                for (int i = 0; i < 6; ++i) *row++ = e[i];
                *row++ = e.head<3>().norm();
                *row++ = std::sqrt(std::max(A.determinant(), 0.0));
                return e.head<3>().squaredNorm();
              });
}

/// Closed-form IK of the Puma (all eight branches) for poses of random configurations.
void sphericalWristIk(benchmark::State& state) {
  const Robot robot = loadRobot("puma560");
  const SphericalWristGeometry geometry = *SphericalWristGeometry::fromRobot(robot);
  std::vector<Eigen::Isometry3d> poses;
  for (const auto& q : randomConfigurations(robot, 256, 3)) poses.push_back(forwardKinematics(robot, q));
  std::size_t k = 0;
  for (auto _ : state) {
    const WristIkResult result = solveSphericalWristIk(robot, geometry, poses[k++ % poses.size()]);
    benchmark::DoNotOptimize(result.count);
  }
}

void workspaceSamples(benchmark::State& state, bool grid) {
  const Robot robot = loadRobot("seed-scara");
  WorkspaceOptions options;
  if (grid)
    options.grid = {100, 100, 100};  // 1,000,000 points
  else
    options.samples = 1000000;
  for (auto _ : state) {
    const WorkspaceCloud cloud = sampleWorkspace(robot, options);
    benchmark::DoNotOptimize(cloud.points.data());
  }
}

/// Console output as usual, plus a table of KDL/Kinelab ratios computed from this run.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      const std::string name = run.benchmark_name();
      const bool aggregate = run.run_type == Run::RT_Aggregate;
      if (aggregate && run.aggregate_name != "median") continue;
      const std::string base = aggregate ? name.substr(0, name.rfind('_')) : name;
      if (aggregate || !seen_aggregate_[base]) {
        times_[base] = run.GetAdjustedRealTime();
        units_[base] = benchmark::GetTimeUnitString(run.time_unit);
      }
      if (aggregate) seen_aggregate_[base] = true;
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\nKDL time / Kinelab time (same run; targets: FK and Jacobian >= 3, CLIK run >= 5):\n");
    for (const auto& [name, kinelab_time] : times_) {
      const auto at = name.find("Kinelab");
      if (at == std::string::npos) continue;
      const std::string peer = name.substr(0, at) + "Kdl" + name.substr(at + 7);
      if (const auto it = times_.find(peer); it != times_.end())
        std::printf("  %-40s %6.2f x  (%.3g %s vs %.3g %s)\n", name.c_str(), it->second / kinelab_time, kinelab_time,
                    units_[name].c_str(), it->second, units_[name].c_str());
    }
    std::printf("\nFK time / its floor (one sinCos per joint, same run):\n");
    for (const auto& [name, floor_time] : times_) {
      if (!name.starts_with("SinCosFloor/")) continue;
      const std::string fk = "Fk_Kinelab/" + name.substr(name.find('/') + 1);
      if (const auto it = times_.find(fk); it != times_.end())
        std::printf("  %-40s %6.2f x  (%.3g %s vs %.3g %s)\n", fk.c_str(), it->second / floor_time, it->second,
                    units_[fk].c_str(), floor_time, units_[name].c_str());
    }
  }

 private:
  std::map<std::string, double> times_;
  std::map<std::string, bool> seen_aggregate_;
  std::map<std::string, std::string> units_;
};

}  // namespace
}  // namespace kinelab

int main(int argc, char** argv) {
  using namespace kinelab;
  for (const char* robot : {"seed-scara", "puma560", "panda"}) {
    benchmark::RegisterBenchmark((std::string("Fk_Kinelab/") + robot).c_str(), fkKinelab, robot);
    benchmark::RegisterBenchmark((std::string("Fk_Kdl/") + robot).c_str(), fkKdl, robot);
    benchmark::RegisterBenchmark((std::string("SinCosFloor/") + robot).c_str(), sinCosFloor, robot);
    benchmark::RegisterBenchmark((std::string("Jacobian_Kinelab/") + robot).c_str(), jacobianKinelab, robot);
    benchmark::RegisterBenchmark((std::string("Jacobian_Kdl/") + robot).c_str(), jacobianKdl, robot);
  }
  // The same arms read from URDF (elementary transforms from the joint origins): the same fast chain.
  static const std::string urdf_paths[] = {std::string(KINELAB_TEST_DATA) + "/seed-scara.urdf",
                                           std::string(KINELAB_TEST_DATA) + "/panda.urdf"};
  benchmark::RegisterBenchmark("Fk_Urdf/seed-scara", fkKinelab, urdf_paths[0].c_str());
  benchmark::RegisterBenchmark("Fk_Urdf/panda", fkKinelab, urdf_paths[1].c_str());
  benchmark::RegisterBenchmark("ScaraIk_ClosedForm/seed-scara", scaraIk);
  benchmark::RegisterBenchmark("ClikRun_Kinelab/seed-40s", clikKinelab, "seed-inverse-ik-start")
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("ClikRun_Kinelab/seed-joint-limits-40s", clikKinelab, "seed-relax-z-joint-limits")
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("ClikRun_Kinelab/seed-obstacle-40s", clikKinelab, "seed-obstacle")
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("ClikRun_Kdl/seed-40s", clikKdl)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("ClikRun_Kinelab/panda-circle-10s", clikKinelab, "panda-circle")
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("ClikRun_Kdl/panda-circle-10s", clikKdlPanda)->Unit(benchmark::kMillisecond);
  for (const char* robot : {"seed-scara", "puma560", "panda"})
    benchmark::RegisterBenchmark((std::string("FkBatch_1M/") + robot).c_str(), fkBatch, robot)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  benchmark::RegisterBenchmark("SphericalWristIk_ClosedForm/puma560", sphericalWristIk);
  benchmark::RegisterBenchmark("Workspace_1M/random", workspaceSamples, false)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("Workspace_1M/grid", workspaceSamples, true)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  for (const char* robot : {"seed-scara", "planar-2r", "puma560", "stanford", "panda"})
    benchmark::RegisterBenchmark((std::string("NumericalIk_10000poses/") + robot).c_str(), numericalIkSuccess, robot)
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
