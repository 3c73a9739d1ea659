// Batch FK and Jacobians: the configurations checked first, then split into one contiguous block
// per thread (each writes its own part of the output, so no two threads share a cache line but at
// the blocks' ends).
#include "batch_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "chain_lanes.hpp"
#include "jacobian.hpp"

namespace kinelab {
namespace {

void checkFinite(const Robot& robot, const double* q, std::size_t count) {
  const auto n = static_cast<std::size_t>(robot.dof());
  for (std::size_t k = 0; k < count; ++k)
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(q[k * n + i]))
        throw std::invalid_argument("configuration " + std::to_string(k) + ", " + robot.joints()[i].name +
                                    ": joint value is not a finite number");
}

/// Runs `work(first, last)` over [0, count) in one block per thread.
template <typename Work>
void inBlocks(std::size_t count, unsigned threads, const Work& work) {
  if (count <= 1 || threads == 1) return work(0, count);  // one call's worth: no thread, no core count
  // Counted once: glibc reads /sys for it, some microseconds, more than a configuration's FK.
  static const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  // More threads than cores would only wait on one another (and a huge count would fail to start).
  const std::size_t blocks = std::min<std::size_t>(threads == 0 ? cores : std::min(threads, cores), count);
  std::vector<std::thread> pool;
  try {
    for (std::size_t b = 1; b < blocks; ++b) pool.emplace_back(work, count * b / blocks, count * (b + 1) / blocks);
  } catch (...) {  // a thread that could not start: those started finish before the error goes on
    for (std::thread& t : pool) t.join();
    throw;
  }
  work(0, count / blocks);
  for (std::thread& t : pool) t.join();
}

}  // namespace

void forwardKinematicsBatch(const Robot& robot, const double* q, std::size_t count, double* poses, unsigned threads) {
  checkFinite(robot, q, count);
  const FoldedChain& chain = robot.folded();
  const auto n = static_cast<std::size_t>(robot.dof());
  inBlocks(count, threads, [&](std::size_t first, std::size_t last) {
    LaneJoints lanes;
    LaneFrame frame;
    for (std::size_t k0 = first; k0 < last; k0 += kLanes) {
      // A last group of fewer than kLanes repeats its final configuration in the spare lanes.
      const std::size_t used = std::min<std::size_t>(kLanes, last - k0);
      for (std::size_t l = 0; l < kLanes; ++l) {
        const double* qk = q + (k0 + std::min(l, used - 1)) * n;
        for (std::size_t i = 0; i < n; ++i) lanes.q[i][l] = qk[i];
      }
      walkChainLanes(chain, lanes, frame);
      for (std::size_t l = 0; l < used; ++l) {
        double* T = poses + 16 * (k0 + l);
        for (int r = 0; r < 3; ++r) {
          for (int c = 0; c < 3; ++c) T[4 * r + c] = frame.R[3 * c + r][l];
          T[4 * r + 3] = frame.p[r][l];
        }
        T[12] = T[13] = T[14] = 0.0;
        T[15] = 1.0;
      }
    }
  });
}

void geometricJacobianBatch(const Robot& robot, const double* q, std::size_t count, double* jacobians,
                            unsigned threads) {
  checkFinite(robot, q, count);
  const FoldedChain& chain = robot.folded();
  const auto n = static_cast<std::size_t>(robot.dof());
  inBlocks(count, threads, [&](std::size_t first, std::size_t last) {
    Matrix6Xd J(6, static_cast<Eigen::Index>(n));
    Eigen::Matrix3d R;
    Eigen::Vector3d p;
    for (std::size_t k = first; k < last; ++k) {
      geometricJacobianKernel(chain, q + k * n, J, R, p);
      Eigen::Map<Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor>>(jacobians + 6 * n * k, 6,
                                                                            static_cast<Eigen::Index>(n)) = J;
    }
  });
}

}  // namespace kinelab
