// Sampling of the reachable workspace.
#include "workspace.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <functional>
#include <thread>

#include "checked_size.hpp"
#include "jacobian.hpp"
#include "number_range.hpp"
#include "scara_ik.hpp"

namespace kinelab {
namespace {

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// SplitMix64 (Steele, Lea and Flood 2014): a tiny, fast, well-mixed generator, deterministic on
/// every platform; plenty for spreading sample points.
struct SplitMix64 {
  std::uint64_t state;
  double uniform01() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
  }
};

/// Fills point (and the extras) for one configuration.
void samplePoint(const Robot& robot, const Eigen::VectorXd& q, const WorkspaceOptions& options, const std::vector<int>& moving,
                 std::size_t index, WorkspaceCloud& cloud, Matrix6Xd& J) {
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  if (options.manipulability) {
    Eigen::Isometry3d pose;
    geometricJacobian(robot, q, J, pose);
    p = pose.translation();
    const Eigen::MatrixXd Jv = J.topRows<3>();
    cloud.manipulability[index] = static_cast<float>(analyzeJacobian(Jv).manipulability);
  } else {
    walkChain<false>(robot.folded(), q.data(), R, p, [](int, const Eigen::Matrix3d&, const Eigen::Vector3d&) {});
  }
  cloud.points[index] = p.cast<float>();
  if (options.nearest_limit) {
    double best = 2.0;
    int which = moving.empty() ? 0 : moving[0];
    for (const int i : moving) {
      const Joint& j = robot.joints()[i];
      const double range = j.upper - j.lower;
      const double margin = range > 0.0 ? std::min(q[i] - j.lower, j.upper - q[i]) / range : 0.0;
      if (margin < best) {
        best = margin;
        which = i;
      }
    }
    cloud.nearest_limit[index] = static_cast<std::uint8_t>(which);
  }
}

/// Bounding box and radial range of some points (radial about joint 1's axis for SCARA-shaped arms).
struct Bounds {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(INFINITY), hi = Eigen::Vector3f::Constant(-INFINITY);
  float r_lo = INFINITY, r_hi = 0.0f;
  void add(const Eigen::Vector3f& p, const std::optional<Eigen::Vector2f>& axis) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    if (axis) {
      const float r = (p.head<2>() - *axis).norm();
      r_lo = std::min(r_lo, r);
      r_hi = std::max(r_hi, r);
    }
  }
  void merge(const Bounds& other) {
    lo = lo.cwiseMin(other.lo);
    hi = hi.cwiseMax(other.hi);
    r_lo = std::min(r_lo, other.r_lo);
    r_hi = std::max(r_hi, other.r_hi);
  }
};

/// Joint i's grid value number `step` of `count` (the range centre for a count of 1).
double gridValue(const Joint& joint, int step, int count) {
  return count == 1 ? 0.5 * (joint.lower + joint.upper)
                    : joint.lower + (joint.upper - joint.lower) * static_cast<double>(step) / (count - 1);
}

/// A regular grid as nested loops over the folded chain (last joint innermost): each level's frame
/// is computed once and shared by every configuration below it, so a point costs about one joint
/// motion. The first joint's values are split between threads (contiguous blocks of the output).
void sampleGrid(const Robot& robot, const std::vector<int>& counts, WorkspaceCloud& cloud) {
  const FoldedChain& chain = robot.folded();
  const int n = robot.dof();
  long inner = 1;  // points per value of joint 0
  for (int i = 1; i < n; ++i) inner *= counts[i];
  auto work = [&](int first, int stride) {
    std::vector<Eigen::Matrix3d> R(n + 1);
    std::vector<Eigen::Vector3d> p(n + 1);
    R[0].setIdentity();
    p[0].setZero();
    std::vector<int> step(n, 0);
    for (int v0 = first; v0 < counts[0]; v0 += stride) {
      std::size_t index = static_cast<std::size_t>(v0) * static_cast<std::size_t>(inner);
      // Odometer over joints 1..n-1; `level` is the first joint whose frame must be recomputed.
      std::fill(step.begin(), step.end(), 0);
      step[0] = v0;
      int level = 0;
      while (true) {
        for (int i = level; i < n; ++i) {
          const FoldedJoint& joint = chain.joints[i];
          Eigen::Matrix3d Ri = R[i];
          Eigen::Vector3d pi = p[i] + Ri * joint.lead_translation;
          Ri = Ri * joint.lead_rotation;
          const double amount = gridValue(robot.joints()[i], step[i], counts[i]) + joint.offset;
          const int k = static_cast<int>(joint.axis);
          if (joint.type == JointType::Revolute) {
            double s, c;
            sinCos(amount, s, c);
            rotateColumns(Ri, k, c, s);
          } else {
            pi += amount * Ri.col(k);
          }
          R[i + 1] = Ri;
          p[i + 1] = pi;
        }
        cloud.points[index++] = (p[n] + R[n] * chain.trail_translation).cast<float>();
        int i = n - 1;
        while (i >= 1 && ++step[i] == counts[i]) step[i--] = 0;
        if (i < 1) break;
        level = i;
      }
    }
  };
  const int threads = static_cast<int>(std::min<unsigned>(std::max(1u, std::thread::hardware_concurrency()), counts[0]));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work, t, threads);
  work(0, threads);
  for (std::thread& t : pool) t.join();
}

}  // namespace

std::string workspaceWorkProblem(const Robot& robot, long samples, bool manipulability) {
  const double per_sample = robot.dof() * (manipulability ? 8.0 : 1.0);
  const double work = static_cast<double>(samples) * per_sample;
  if (work <= ranges::kWorkspaceWork.highest) return "";
  return robot.name() + ": " + countText(static_cast<double>(samples)) + " samples x " + std::to_string(robot.dof()) + " joints" +
         (manipulability ? " x 8 (manipulability)" : "") + " is " + countText(work) + " joint evaluations; at most " +
         countText(ranges::kWorkspaceWork.highest) + " (" + countText(std::floor(ranges::kWorkspaceWork.highest / per_sample)) +
         " samples for this robot)";
}

std::vector<int> orientationOnlyJoints(const Robot& robot) {
  std::mt19937_64 rng(99);
  std::vector<double> largest(robot.dof(), 0.0);
  Eigen::VectorXd q(robot.dof());
  for (int sample = 0; sample < 16; ++sample) {
    for (int i = 0; i < robot.dof(); ++i) {
      const Joint& j = robot.joints()[i];
      q[i] = j.lower + (j.upper - j.lower) * uniform01(rng);
    }
    const Matrix6Xd J = geometricJacobian(robot, q);
    for (int i = 0; i < robot.dof(); ++i) largest[i] = std::max(largest[i], J.col(i).head<3>().norm());
  }
  std::vector<int> joints;
  for (int i = 0; i < robot.dof(); ++i)
    if (largest[i] < 1e-12) joints.push_back(i);
  return joints;
}

WorkspaceCloud sampleWorkspace(const Robot& robot, const WorkspaceOptions& options) {
  const int n = robot.dof();
  WorkspaceCloud cloud;
  cloud.orientation_only_joints = orientationOnlyJoints(robot);
  for (int i = 0; i < n; ++i)
    if (std::find(cloud.orientation_only_joints.begin(), cloud.orientation_only_joints.end(), i) == cloud.orientation_only_joints.end())
      cloud.position_joints.push_back(i);
  const std::vector<int>& moving = cloud.position_joints;

  // Per joint: the values to take (a grid) or none (random).
  std::vector<int> counts(n, 1);
  const auto limit = static_cast<std::size_t>(ranges::kWorkspaceSamples.highest);
  long total = 1;
  const bool grid = !options.grid.empty();
  if (grid) {
    if (options.grid.size() != static_cast<std::size_t>(n) && options.grid.size() != moving.size())
      throw std::invalid_argument("workspace grid needs " + std::to_string(n) + " counts (one per joint) or " +
                                  std::to_string(moving.size()) + " (one per joint that moves the tool point)");
    for (std::size_t k = 0; k < options.grid.size(); ++k) {
      if (options.grid[k] < 1) throw std::invalid_argument("workspace grid counts must be at least 1");
      const int joint = options.grid.size() == static_cast<std::size_t>(n) ? static_cast<int>(k) : moving[k];
      const bool orientation_only = std::find(moving.begin(), moving.end(), joint) == moving.end();
      counts[joint] = orientation_only ? 1 : options.grid[k];
    }
    const std::optional<std::size_t> product = productWithin(counts, limit);
    if (!product)
      throw std::invalid_argument("a grid of more than " + countText(ranges::kWorkspaceSamples.highest) +
                                  " points (the product of the counts per joint)");
    total = static_cast<long>(*product);
  } else {
    total = options.samples;
  }
  checkInRange(ranges::kWorkspaceSamples, static_cast<double>(total), "workspace sample count");
  if (const std::string problem = workspaceWorkProblem(robot, total, options.manipulability); !problem.empty())
    throw std::invalid_argument(problem);

  const auto size = static_cast<std::size_t>(total);
  cloud.points.resize(size);
  if (options.manipulability) cloud.manipulability.resize(size);
  if (options.nearest_limit) cloud.nearest_limit.resize(size);

  // Work in chunks of fixed size, each with its own generator seeded from (seed, chunk), so the
  // cloud does not depend on how many threads share the work.
  constexpr long kChunk = 1 << 16;
  const long chunks = (total + kChunk - 1) / kChunk;
  std::vector<char> orientation_only(n, 1);
  for (const int i : moving) orientation_only[i] = 0;
  const auto scara = ScaraGeometry::fromRobot(robot);
  std::optional<Eigen::Vector2f> radial_axis;
  if (scara) radial_axis = scara->axis1.cast<float>();
  Bounds all;
  if (grid && !options.manipulability && !options.nearest_limit) {
    sampleGrid(robot, counts, cloud);
    for (const Eigen::Vector3f& p : cloud.points) all.add(p, radial_axis);
  } else {
  std::vector<Bounds> thread_bounds;
  // Random sampling draws joint i as low[i] + span[i] u; joints that only turn the tool sit at
  // their range centre (span 0).
  std::vector<double> low(n), span(n);
  for (int i = 0; i < n; ++i) {
    const Joint& j = robot.joints()[i];
    low[i] = orientation_only[i] ? 0.5 * (j.lower + j.upper) : j.lower;
    span[i] = orientation_only[i] ? 0.0 : j.upper - j.lower;
  }
  auto work = [&](long first_chunk, long stride, Bounds& result_bounds) {
    Bounds bounds;  // local, merged at the end: threads writing neighbouring Bounds would share a cache line
    Eigen::VectorXd q(n);
    Matrix6Xd J(6, n);
    for (long chunk = first_chunk; chunk < chunks; chunk += stride) {
      SplitMix64 rng{options.seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(chunk) * 0xD1B54A32D192ED03ull};
      const long end = std::min(total, (chunk + 1) * kChunk);
      if (!grid && !options.manipulability && !options.nearest_limit) {
        // The plain random cloud: joint values straight into a stack array, position-only FK.
        std::array<double, kMaxJoints> values;
        for (int i = 0; i < n; ++i) values[i] = low[i];
        Eigen::Matrix3d R;
        Eigen::Vector3d p;
        for (long index = chunk * kChunk; index < end; ++index) {
          for (const int i : moving) values[i] = low[i] + span[i] * rng.uniform01();
          walkChain<false>(robot.folded(), values.data(), R, p, [](int, const Eigen::Matrix3d&, const Eigen::Vector3d&) {});
          const Eigen::Vector3f point = p.cast<float>();
          cloud.points[static_cast<std::size_t>(index)] = point;
          bounds.add(point, radial_axis);
        }
        continue;
      }
      for (long index = chunk * kChunk; index < end; ++index) {
        long rest = index;
        for (int i = n - 1; i >= 0; --i) {  // the last joint varies fastest, as in nested loops
          const Joint& j = robot.joints()[i];
          if (orientation_only[i]) {
            q[i] = 0.5 * (j.lower + j.upper);
          } else if (grid) {
            const int c = counts[i];
            const long step = rest % c;
            rest /= c;
            q[i] = c == 1 ? 0.5 * (j.lower + j.upper) : j.lower + (j.upper - j.lower) * static_cast<double>(step) / (c - 1);
          } else {
            q[i] = j.lower + (j.upper - j.lower) * rng.uniform01();
          }
        }
        samplePoint(robot, q, options, moving, static_cast<std::size_t>(index), cloud, J);
        bounds.add(cloud.points[static_cast<std::size_t>(index)], radial_axis);
      }
    }
    result_bounds = bounds;
  };
  const long threads = std::min<long>(std::max(1u, std::thread::hardware_concurrency()), chunks);
  thread_bounds.resize(static_cast<std::size_t>(threads));
  std::vector<std::thread> pool;
  for (long t = 1; t < threads; ++t) pool.emplace_back(work, t, threads, std::ref(thread_bounds[static_cast<std::size_t>(t)]));
  work(0, threads, thread_bounds[0]);
  for (std::thread& t : pool) t.join();
  for (const Bounds& b : thread_bounds) all.merge(b);
  }

  cloud.box_min = all.lo.cast<double>();
  cloud.box_max = all.hi.cast<double>();
  if (radial_axis) cloud.radial_range = std::make_pair(static_cast<double>(all.r_lo), static_cast<double>(all.r_hi));
  return cloud;
}

}  // namespace kinelab
