// Sampling of the reachable workspace.
#include "workspace.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <functional>
#include <thread>

#include "chain_lanes.hpp"
#include "checked_size.hpp"
#include "jacobian.hpp"
#include "random_configuration.hpp"
#include "number_range.hpp"
#include "scara_ik.hpp"

namespace kinelab {
namespace {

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
void samplePoint(const Robot& robot, const Eigen::VectorXd& q, const WorkspaceOptions& options,
                 const std::vector<int>& moving, std::size_t index, WorkspaceCloud& cloud, Matrix6Xd& J) {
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
      if (j.continuous) continue;  // no limit to be near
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

/// How many threads to share `work_items` between: one per core, or at most `most` when given.
unsigned threadCount(unsigned most, long work_items) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  return static_cast<unsigned>(std::min<long>(most == 0 ? cores : std::min(most, cores), std::max(1L, work_items)));
}

/// The chain of the joints that move the tool point (`moving`, in order), the others held at
/// their range centres.
FoldedChain positionChain(const Robot& robot, const std::vector<int>& moving) {
  std::vector<std::optional<double>> held(static_cast<std::size_t>(robot.dof()));
  for (int i = 0; i < robot.dof(); ++i)
    if (std::find(moving.begin(), moving.end(), i) == moving.end())
      held[i] = 0.5 * (robot.joints()[i].lower + robot.joints()[i].upper);
  return foldChainHolding(robot.links(), robot.base(), robot.tool(), held);
}

/// One joint's grid values (offset added) with their sines and cosines: the same for every
/// configuration of the grid, so computed once.
struct GridAxis {
  std::vector<double> amount, sine, cosine;
};

GridAxis gridAxis(const Joint& joint, double offset, int count) {
  GridAxis axis;
  for (int step = 0; step < count; ++step) {
    axis.amount.push_back(gridValue(joint, step, count) + offset);
    double s, c;
    sinCos(axis.amount.back(), s, c);
    axis.sine.push_back(s);
    axis.cosine.push_back(c);
  }
  return axis;
}

/// (R, p) := (R, p) * lead * motion at grid step `step`.
void advanceFrame(const FoldedJoint& joint, const GridAxis& axis, int step, Eigen::Matrix3d& R, Eigen::Vector3d& p) {
  applyFixed(joint.lead, R, p);
  applyMotion(joint, axis.amount[step], axis.sine[step], axis.cosine[step], R, p);
}

/// The tool points of the last joint's whole row of grid values, from the frame (R, p) before it.
/// Multiplied out, a point is A + cos B + sin C (revolute) or A + amount B (prismatic): one
/// multiply-add per coordinate and value, in a loop that vectorises.
void lastJointRow(const FoldedJoint& joint, const GridAxis& axis, const Eigen::Vector3d& trail, Eigen::Matrix3d R,
                  Eigen::Vector3d p, Eigen::Vector3f* out) {
  applyFixed(joint.lead, R, p);
  const int k = static_cast<int>(joint.axis), a = (k + 1) % 3, b = (k + 2) % 3;
  const auto count = static_cast<int>(axis.amount.size());
  if (joint.type == JointType::Revolute) {
    // R' = R Rot_k: column a -> c a + s b, column b -> c b - s a, so R' trail is as below.
    const Eigen::Vector3d A = p + trail[k] * R.col(k);
    const Eigen::Vector3d B = trail[a] * R.col(a) + trail[b] * R.col(b);
    const Eigen::Vector3d C = trail[a] * R.col(b) - trail[b] * R.col(a);
    for (int step = 0; step < count; ++step)
      out[step] = (A + axis.cosine[step] * B + axis.sine[step] * C).cast<float>();
  } else {
    const Eigen::Vector3d A = p + R * trail, B = R.col(k);
    for (int step = 0; step < count; ++step) out[step] = (A + axis.amount[step] * B).cast<float>();
  }
}

/// A regular grid as nested loops over the position chain (last joint innermost): each level's
/// frame is computed once and shared by every configuration below it, and the last joint's row is
/// multiplied out (lastJointRow), so a point costs a few multiply-adds. The first joint's values
/// are split between threads (contiguous blocks of the output). A cancelled run returns early
/// (the caller checks the flag).
void sampleGrid(const Robot& robot, const std::vector<int>& moving, const std::vector<int>& counts,
                WorkspaceCloud& cloud, const CancelFlag* cancel, unsigned most_threads) {
  const FoldedChain chain = positionChain(robot, moving);
  const int m = static_cast<int>(moving.size());
  if (m == 0) {  // nothing moves the tool point: one point
    cloud.points[0] = chain.trail.translation.cast<float>();
    return;
  }
  std::vector<GridAxis> axes;
  for (int r = 0; r < m; ++r)
    axes.push_back(gridAxis(robot.joints()[moving[r]], chain.joints[r].offset, counts[moving[r]]));
  auto stepsOf = [&](int r) { return static_cast<int>(axes[r].amount.size()); };
  const int last = m - 1;
  std::size_t inner = 1;  // points per value of joint 0 when others vary
  for (int r = 1; r < m; ++r) inner *= static_cast<std::size_t>(stepsOf(r));
  const int outer_steps = m >= 2 ? stepsOf(0) : 1;  // with one joint, its row is all there is
  auto work = [&](int first, int stride) {
    std::vector<Eigen::Matrix3d> R(m);  // R[r], p[r]: the frame before joint r's lead
    std::vector<Eigen::Vector3d> p(m);
    R[0].setIdentity();
    p[0].setZero();
    std::vector<int> step(m, 0);
    for (int v0 = first; v0 < outer_steps; v0 += stride) {
      if (cancel && cancel->load(std::memory_order_relaxed)) return;
      std::size_t index = static_cast<std::size_t>(v0) * inner;
      // Odometer over joints 1..last-1; `level` is the first joint whose frame must be recomputed.
      std::fill(step.begin(), step.end(), 0);
      step[0] = v0;
      int level = 0;
      while (true) {
        for (int r = level; r < last; ++r) {
          R[r + 1] = R[r];
          p[r + 1] = p[r];
          advanceFrame(chain.joints[r], axes[r], step[r], R[r + 1], p[r + 1]);
        }
        lastJointRow(chain.joints[last], axes[last], chain.trail.translation, R[last], p[last], &cloud.points[index]);
        index += static_cast<std::size_t>(stepsOf(last));
        int r = last - 1;
        while (r >= 1 && ++step[r] == stepsOf(r)) step[r--] = 0;
        if (r < 1) break;
        level = r;
      }
    }
  };
  const int threads = static_cast<int>(threadCount(most_threads, outer_steps));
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
  return robot.name() + ": " + countText(static_cast<double>(samples)) + " samples x " + std::to_string(robot.dof()) +
         " joints" + (manipulability ? " x 8 (manipulability)" : "") + " is " + countText(work) +
         " joint evaluations; at most " + countText(ranges::kWorkspaceWork.highest) + " (" +
         countText(std::floor(ranges::kWorkspaceWork.highest / per_sample)) + " samples for this robot)";
}

std::vector<int> orientationOnlyJoints(const Robot& robot) {
  std::mt19937_64 rng(99);
  std::vector<double> largest(robot.dof(), 0.0);
  for (int sample = 0; sample < 16; ++sample) {
    const Eigen::VectorXd q = randomConfiguration(robot, rng);
    const Matrix6Xd J = geometricJacobian(robot, q);
    for (int i = 0; i < robot.dof(); ++i) largest[i] = std::max(largest[i], J.col(i).head<3>().norm());
  }
  std::vector<int> joints;
  for (int i = 0; i < robot.dof(); ++i)
    if (largest[i] < 1e-12) joints.push_back(i);
  return joints;
}

namespace {

/// Samples per joint: the grid's counts (1 for joints that only turn the tool), or all 1 for
/// random sampling. Returns the total number of samples, checked against the limits.
long sampleCounts(const Robot& robot, const WorkspaceOptions& options, const std::vector<int>& moving,
                  std::vector<int>& counts) {
  const int n = robot.dof();
  counts.assign(n, 1);
  long total = options.samples;
  if (!options.grid.empty()) {
    if (options.grid.size() != static_cast<std::size_t>(n) && options.grid.size() != moving.size())
      throw std::invalid_argument("workspace grid needs " + std::to_string(n) + " counts (one per joint) or " +
                                  std::to_string(moving.size()) + " (one per joint that moves the tool point)");
    for (std::size_t k = 0; k < options.grid.size(); ++k) {
      if (options.grid[k] < 1) throw std::invalid_argument("workspace grid counts must be at least 1");
      const int joint = options.grid.size() == static_cast<std::size_t>(n) ? static_cast<int>(k) : moving[k];
      const bool orientation_only = std::find(moving.begin(), moving.end(), joint) == moving.end();
      counts[joint] = orientation_only ? 1 : options.grid[k];
    }
    const std::optional<std::size_t> product =
        productWithin(counts, static_cast<std::size_t>(ranges::kWorkspaceSamples.highest));
    if (!product)
      throw std::invalid_argument("a grid of more than " + countText(ranges::kWorkspaceSamples.highest) +
                                  " points (the product of the counts per joint)");
    total = static_cast<long>(*product);
  }
  checkInRange(ranges::kWorkspaceSamples, static_cast<double>(total), "workspace sample count");
  if (const std::string problem = workspaceWorkProblem(robot, total, options.manipulability); !problem.empty())
    throw std::invalid_argument(problem);
  return total;
}

/// Sample `index`'s configuration for the general path: a grid point (the last joint varies
/// fastest, as in nested loops) or a random draw; joints that only turn the tool at their centre.
inline void sampleConfiguration(const Robot& robot, long index, const std::vector<int>& counts, bool grid,
                                const std::vector<char>& orientation_only, SplitMix64& rng, Eigen::VectorXd& q) {
  long rest = index;
  for (int i = robot.dof() - 1; i >= 0; --i) {
    const Joint& j = robot.joints()[i];
    if (orientation_only[i]) {
      q[i] = 0.5 * (j.lower + j.upper);
    } else if (grid) {
      q[i] = gridValue(j, static_cast<int>(rest % counts[i]), counts[i]);
      rest /= counts[i];
    } else {
      q[i] = j.lower + (j.upper - j.lower) * rng.uniform01();
    }
  }
}

/// Random samples [first, last) without extras: each sample's joint values drawn in turn (the
/// moving joints in order), walked kLanes at a time, position only, on positionChain (joint r of
/// which is moving[r]).
void samplePlainLanes(const FoldedChain& chain, long first, long last, const std::vector<double>& low,
                      const std::vector<double>& span, const std::vector<int>& moving, SplitMix64& rng,
                      WorkspaceCloud& cloud) {
  LaneJoints lanes{};  // a last group's spare lanes are walked too: zeros, not garbage
  LaneFrame frame;
  for (long index = first; index < last; index += kLanes) {
    const int used = static_cast<int>(std::min<long>(kLanes, last - index));
    for (int l = 0; l < used; ++l)
      for (std::size_t r = 0; r < moving.size(); ++r) {
        const int i = moving[r];
        lanes.q[r][l] = low[i] + span[i] * rng.uniform01();
      }
    walkChainLanes<false>(chain, lanes, frame);
    for (int l = 0; l < used; ++l)
      cloud.points[static_cast<std::size_t>(index + l)] = Eigen::Vector3f(
          static_cast<float>(frame.p[0][l]), static_cast<float>(frame.p[1][l]), static_cast<float>(frame.p[2][l]));
  }
}

/// Runs `work(first_chunk, stride, bounds)` on `threads` threads (this one among them), chunks
/// dealt round-robin, and merges each thread's bounds.
template <class Work>
Bounds runOnThreads(long threads, Work& work) {
  std::vector<Bounds> thread_bounds(static_cast<std::size_t>(threads));
  std::vector<std::thread> pool;
  for (long t = 1; t < threads; ++t)
    pool.emplace_back(work, t, threads, std::ref(thread_bounds[static_cast<std::size_t>(t)]));
  work(0, threads, thread_bounds[0]);
  for (std::thread& t : pool) t.join();
  Bounds all;
  for (const Bounds& b : thread_bounds) all.merge(b);
  return all;
}

/// The samples in chunks of fixed size shared out between threads: random samples (each chunk with
/// its own generator seeded from (seed, chunk), so the cloud does not depend on how many threads
/// share the work), kLanes at a time without extras (samplePlainLanes), one at a time with them;
/// or grid samples with the manipulability or nearest limit. Returns the bounds; a cancelled run
/// returns early (the caller checks the flag).
Bounds sampleInChunks(const Robot& robot, const WorkspaceOptions& options, const std::vector<int>& counts, long total,
                      const std::vector<char>& orientation_only, const std::optional<Eigen::Vector2f>& radial_axis,
                      WorkspaceCloud& cloud) {
  const int n = robot.dof();
  const bool grid = !options.grid.empty();
  const bool plain = !grid && !options.manipulability && !options.nearest_limit;
  constexpr long kChunk = 1 << 16;
  const long chunks = (total + kChunk - 1) / kChunk;
  // Random sampling draws joint i as low[i] + span[i] u; joints that only turn the tool sit at
  // their range centre (span 0).
  std::vector<double> low(n), span(n);
  for (int i = 0; i < n; ++i) {
    const Joint& j = robot.joints()[i];
    low[i] = orientation_only[i] ? 0.5 * (j.lower + j.upper) : j.lower;
    span[i] = orientation_only[i] ? 0.0 : j.upper - j.lower;
  }
  const std::vector<int>& moving = cloud.position_joints;
  const FoldedChain position_chain = plain ? positionChain(robot, moving) : FoldedChain{};
  auto work = [&](long first_chunk, long stride, Bounds& result_bounds) {
    Bounds bounds;  // local, merged at the end: threads writing neighbouring Bounds would share a cache line
    Eigen::VectorXd q(n);
    Matrix6Xd J(6, n);
    for (long chunk = first_chunk; chunk < chunks; chunk += stride) {
      if (options.cancel && options.cancel->load(std::memory_order_relaxed)) break;
      SplitMix64 rng{options.seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(chunk) * 0xD1B54A32D192ED03ull};
      const long end = std::min(total, (chunk + 1) * kChunk);
      if (plain) {
        samplePlainLanes(position_chain, chunk * kChunk, end, low, span, moving, rng, cloud);
      } else {
        for (long index = chunk * kChunk; index < end; ++index) {
          sampleConfiguration(robot, index, counts, grid, orientation_only, rng, q);
          samplePoint(robot, q, options, moving, static_cast<std::size_t>(index), cloud, J);
        }
      }
      for (long index = chunk * kChunk; index < end; ++index)
        bounds.add(cloud.points[static_cast<std::size_t>(index)], radial_axis);
    }
    result_bounds = bounds;
  };
  return runOnThreads(threadCount(options.threads, chunks), work);
}

}  // namespace

WorkspaceCloud sampleWorkspace(const Robot& robot, const WorkspaceOptions& options) {
  const int n = robot.dof();
  WorkspaceCloud cloud;
  cloud.orientation_only_joints = orientationOnlyJoints(robot);
  for (int i = 0; i < n; ++i)
    if (std::find(cloud.orientation_only_joints.begin(), cloud.orientation_only_joints.end(), i) ==
        cloud.orientation_only_joints.end())
      cloud.position_joints.push_back(i);
  std::vector<int> counts;
  const long total = sampleCounts(robot, options, cloud.position_joints, counts);

  const auto size = static_cast<std::size_t>(total);
  cloud.points.resize(size);
  if (options.manipulability) cloud.manipulability.resize(size);
  if (options.nearest_limit) cloud.nearest_limit.resize(size);

  std::vector<char> orientation_only(n, 1);
  for (const int i : cloud.position_joints) orientation_only[i] = 0;
  std::optional<Eigen::Vector2f> radial_axis;
  if (const auto scara = ScaraGeometry::fromRobot(robot)) radial_axis = scara->axis1.cast<float>();
  Bounds all;
  if (!options.grid.empty() && !options.manipulability && !options.nearest_limit) {
    sampleGrid(robot, cloud.position_joints, counts, cloud, options.cancel, options.threads);
    for (const Eigen::Vector3f& p : cloud.points) all.add(p, radial_axis);
  } else {
    all = sampleInChunks(robot, options, counts, total, orientation_only, radial_axis, cloud);
  }
  stopIfCancelled(options.cancel);
  cloud.box_min = all.lo.cast<double>();
  cloud.box_max = all.hi.cast<double>();
  if (radial_axis) cloud.radial_range = std::make_pair(static_cast<double>(all.r_lo), static_cast<double>(all.r_hi));
  return cloud;
}

}  // namespace kinelab
