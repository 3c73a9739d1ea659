// The chain walk of kinematic_chain.hpp over several configurations at once, one lane per
// configuration (structure of arrays), so that each step is a loop over lanes the compiler turns
// into vector instructions. The batch paths run on it: the workspace, batch FK.
#pragma once

#include <array>

#include "kinematic_chain.hpp"

namespace kinelab {

/// Configurations walked together: enough to fill any vector unit's registers a few times over,
/// few enough that a walk's arrays stay in the first-level cache.
inline constexpr int kLanes = 8;

using Lanes = std::array<double, kLanes>;

/// Joint values of kLanes configurations: `q[i][l]` is joint i of configuration l (rad or m).
struct LaneJoints {
  std::array<Lanes, kMaxJoints> q;
};

/// The frame each lane's walk ends at: `R[3 * c + r][l]` is R(r, c), `p[r][l]` the origin.
struct LaneFrame {
  std::array<Lanes, 9> R;
  std::array<Lanes, 3> p;
};

namespace lanes_detail {

/// Column c of every lane's R, as three rows of lanes.
inline Lanes* column(LaneFrame& f, int c) { return &f.R[static_cast<std::size_t>(3 * c)]; }

/// R := R * Rot_k by per-lane (c, s): rotateColumns, lane by lane, with its operations in its order.
inline void rotateColumnsLanes(LaneFrame& f, int k, const Lanes& c, const Lanes& s) {
  Lanes* ca = column(f, (k + 1) % 3);
  Lanes* cb = column(f, (k + 2) % 3);
  for (int r = 0; r < 3; ++r)
    for (int l = 0; l < kLanes; ++l) {
      const double a = ca[r][l], b = cb[r][l];
      ca[r][l] = c[l] * a + s[l] * b;
      cb[r][l] = c[l] * b - s[l] * a;
    }
}

/// The same with one (c, s) for every lane: a constant rotation about one axis (a lead, the trail).
inline void rotateColumnsLanes(LaneFrame& f, int k, double c, double s) {
  Lanes cl, sl;
  cl.fill(c);
  sl.fill(s);
  rotateColumnsLanes(f, k, cl, sl);
}

/// R := R * M for a constant M. Each entry sums its three products as Eigen's 3x3 product does,
/// a0 + (a1 + a2), so that a lane's result is walkChain's to the bit.
inline void multiplyLanes(LaneFrame& f, const Eigen::Matrix3d& M) {
  const std::array<Lanes, 9> R = f.R;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      for (int l = 0; l < kLanes; ++l)
        f.R[3 * c + r][l] = R[r][l] * M(0, c) + (R[3 + r][l] * M(1, c) + R[6 + r][l] * M(2, c));
}

/// p := p + R t for a constant's translation t, skipping its zero components: translateBy, lane by lane.
inline void translateLanes(LaneFrame& f, const FixedTransform& fixed) {
  for (int j = 0; j < 3; ++j) {
    const double t = fixed.translation[j];
    if (t == 0.0) continue;
    const Lanes* col = column(f, j);
    for (int r = 0; r < 3; ++r)
      for (int l = 0; l < kLanes; ++l) f.p[r][l] += t * col[r][l];
  }
}

/// R := R R_c for a constant's rotation: rotateBy, lane by lane.
inline void rotateLanes(LaneFrame& f, const FixedTransform& fixed) {
  switch (fixed.kind) {
    case FixedTransform::RotationKind::Identity: break;
    case FixedTransform::RotationKind::General: multiplyLanes(f, fixed.rotation); break;
    default: rotateColumnsLanes(f, static_cast<int>(fixed.kind), fixed.cos, fixed.sin);
  }
}

}  // namespace lanes_detail

/// walkChain for kLanes configurations: each lane's (R, p) is walkChain's for its joint values, to
/// the bit (tests compare them). Only p when kToolRotation is false. Rows 0 to the chain's joint
/// count - 1 of `q` are read, every lane of them.
template <bool kToolRotation = true>
void walkChainLanes(const FoldedChain& chain, const LaneJoints& q, LaneFrame& frame) {
  using namespace lanes_detail;
  for (int e = 0; e < 9; ++e) frame.R[e].fill(e % 4 == 0 ? 1.0 : 0.0);
  for (Lanes& coordinate : frame.p) coordinate.fill(0.0);
  Lanes amount, s, c;
  for (std::size_t i = 0; i < chain.joints.size(); ++i) {
    const FoldedJoint& joint = chain.joints[i];
    translateLanes(frame, joint.lead);
    rotateLanes(frame, joint.lead);
    for (int l = 0; l < kLanes; ++l) amount[l] = q.q[i][l] + joint.offset;
    const int k = static_cast<int>(joint.axis);
    if (joint.type == JointType::Revolute) {
      sinCosArray(amount.data(), s.data(), c.data(), kLanes);
      rotateColumnsLanes(frame, k, c, s);
    } else {
      const Lanes* col = column(frame, k);
      for (int r = 0; r < 3; ++r)
        for (int l = 0; l < kLanes; ++l) frame.p[r][l] += amount[l] * col[r][l];
    }
  }
  translateLanes(frame, chain.trail);
  if constexpr (kToolRotation) rotateLanes(frame, chain.trail);
}

}  // namespace kinelab
