// One check for "the same robot": equal FK, and every visual drawn at the same pose, at random
// configurations within the limits (seeded, so a failure reproduces).
#pragma once

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "forward_kinematics.hpp"
#include "test_support.hpp"

namespace kinelab::test {

/// 1e-10 m and per matrix entry: conversions multiply a dozen transforms of order 1 m, so rounding
/// stays near 1e-15; a wrong sign, axis or origin is off by far more.
inline constexpr double kSameFk = 1e-10;

/// FK agrees at `samples` configurations; the visuals' drawn poses at every 50th.
inline void expectSameRobot(const Robot& a, const Robot& b, const std::string& what, int samples = 1000) {
  ASSERT_EQ(a.dof(), b.dof()) << what;
  ASSERT_EQ(a.visuals().size(), b.visuals().size()) << what;
  std::mt19937_64 rng(17);
  for (int k = 0; k < samples; ++k) {
    const Eigen::VectorXd q = randomConfiguration(a, rng);
    ASSERT_TRUE(matricesNear(forwardKinematics(a, q).matrix(), forwardKinematics(b, q).matrix(), kSameFk))
        << what << " q = " << q.transpose();
    if (k % 50 != 0) continue;
    const FrameSet fa = linkFrames(a, q), fb = linkFrames(b, q);
    for (std::size_t v = 0; v < a.visuals().size(); ++v) {
      const LinkVisual &va = a.visuals()[v], &vb = b.visuals()[v];
      ASSERT_TRUE(
          matricesNear((fa.link[va.link] * va.origin).matrix(), (fb.link[vb.link] * vb.origin).matrix(), kSameFk))
          << what << " visual " << v;
      ASSERT_EQ(va.shape, vb.shape) << what << " visual " << v;
      ASSERT_TRUE(matricesNear(va.scale, vb.scale, 1e-15)) << what << " visual " << v;
    }
  }
}

}  // namespace kinelab::test
