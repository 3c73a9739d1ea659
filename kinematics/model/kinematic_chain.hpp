// The compiled form every fast computation runs on: per joint a constant transform, a motion about
// or along one local axis, and another constant transform (KDL's segment, split for D-H frames).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "elementary_transform.hpp"
#include "fast_trig.hpp"
#include "joint.hpp"

namespace kinelab {

/// The longest chain the algorithms accept (their scratch arrays live on the stack).
inline constexpr int kMaxJoints = 64;

struct ChainLink {
  /// From the previous link frame (or frame 0) to the joint frame, whose `axis` is the joint axis.
  Eigen::Isometry3d before = Eigen::Isometry3d::Identity();
  Axis axis = Axis::Z;
  JointType type = JointType::Revolute;
  double offset = 0.0;  ///< added to the joint variable, rad or m
  /// From the joint frame (after the motion) to this link's frame (the frame drawn as a triad).
  Eigen::Isometry3d after = Eigen::Isometry3d::Identity();
};

/// Motion of a joint about/along its local axis by `amount` (rad or m).
Eigen::Isometry3d jointMotion(const ChainLink& link, double amount);

/// The chain with adjacent constants multiplied out, for the hot loops: joint frame i =
/// joint frame i-1 * lead_i * motion_i(q_i + offset_i) (joint frame -1 = the base frame), and
/// base_T_tool = joint frame n-1 * trail. One compact record per joint keeps the loop in cache.
struct FoldedJoint {
  /// How the lead rotation is applied: most D-H chains need only a rotation about one local axis
  /// (Rx(alpha)), which changes two columns instead of a full 3x3 product.
  enum class RotationKind : unsigned char { AboutX, AboutY, AboutZ, Identity, General };

  Eigen::Matrix3d lead_rotation;
  Eigen::Vector3d lead_translation;
  double lead_cos = 1.0, lead_sin = 0.0;  ///< for the single-axis kinds
  double offset = 0.0;
  RotationKind lead_kind = RotationKind::General;
  Axis axis = Axis::Z;
  JointType type = JointType::Revolute;
};

struct FoldedChain {
  std::vector<FoldedJoint> joints;
  Eigen::Matrix3d trail_rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d trail_translation = Eigen::Vector3d::Zero();
};

FoldedChain foldChain(const std::vector<ChainLink>& links, const Eigen::Isometry3d& base,
                      const Eigen::Isometry3d& tool);

/// foldChain with the joints whose `held` entry has a value held there (rad or m, before the
/// offset): their motions become constants multiplied into their neighbours, and the chain takes
/// the other joints' values only, in order. `held` has one entry per link. What a batch walk over
/// joints that do not vary (a workspace's orientation-only joints) runs on.
FoldedChain foldChainHolding(const std::vector<ChainLink>& links, const Eigen::Isometry3d& base,
                             const Eigen::Isometry3d& tool, const std::vector<std::optional<double>>& held);

/// R := R * Rot_k(angle) given its cosine and sine: only the two columns orthogonal to axis k change.
inline void rotateColumns(Eigen::Matrix3d& R, int k, double c, double s) {
  const int a = (k + 1) % 3, b = (k + 2) % 3;
  const Eigen::Vector3d ca = R.col(a), cb = R.col(b);
  R.col(a) = c * ca + s * cb;
  R.col(b) = c * cb - s * ca;
}

/// What a walk needs from q: each joint's amount q_i + offset_i with its sine and cosine.
struct JointTrig {
  std::array<double, kMaxJoints> amounts, sines, cosines;
};

/// The chain's joint count; kDof, when a caller knows it at compile time (CLIK on a 4-joint
/// SCARA), must equal it: the loops then unroll and the sines and cosines vectorise without a
/// remainder loop. -1 (Eigen::Dynamic) takes it from the chain.
template <int kDof>
inline int chainDof(const FoldedChain& chain) {
  return kDof > 0 ? kDof : static_cast<int>(chain.joints.size());
}

template <int kDof = -1>
inline void jointTrig(const FoldedChain& chain, const double* q, JointTrig& trig) {
  const int dof = chainDof<kDof>(chain);
  for (int i = 0; i < dof; ++i) trig.amounts[i] = q[i] + chain.joints[i].offset;
  sinCosArray(trig.amounts.data(), trig.sines.data(), trig.cosines.data(), dof);
}

/// Moves trig from the q it holds to q_next, a small step away (an integration step): the sines
/// and cosines turn through each joint's step (advanceSinCos), much shorter in latency than
/// computing them afresh; when any joint moved further, all are computed afresh. Rounding drifts
/// by about an ulp per step, so loops call jointTrig again every few hundred steps.
template <int kDof = -1>
inline void advanceJointTrig(const FoldedChain& chain, const double* q_next, JointTrig& trig) {
  constexpr double kSmallStep = 0.05;  // rad: advanceSinCos is exact to rounding below it
  const int dof = chainDof<kDof>(chain);
  std::array<double, kMaxJoints> steps;
  bool small = true;
  for (int i = 0; i < dof; ++i) {
    steps[i] = (q_next[i] + chain.joints[i].offset) - trig.amounts[i];
    small &= std::abs(steps[i]) < kSmallStep;
  }
  if (!small) {  // one test for all joints keeps the usual loop free of branches
    jointTrig<kDof>(chain, q_next, trig);
    return;
  }
  for (int i = 0; i < dof; ++i) {
    trig.amounts[i] = q_next[i] + chain.joints[i].offset;
    advanceSinCos(steps[i], trig.sines[i], trig.cosines[i]);
  }
}

/// Walks the chain at the joint values trig holds: after each joint's motion, calls
/// at_joint(i, R, p) with the joint frame's rotation and origin in the base frame; leaves (R, p) at
/// the tool frame (only p when kToolRotation is false: position-only callers skip the last product).
/// The loop every fast algorithm shares. The sines and cosines come computed apart: they do not
/// depend on the chain product, so that keeps their latency off its critical path.
template <bool kToolRotation = true, int kDof = -1, typename AtJoint>
[[gnu::always_inline]] inline void walkChain(const FoldedChain& chain, const JointTrig& trig, Eigen::Matrix3d& R,
                                             Eigen::Vector3d& p, AtJoint&& at_joint) {
  const int dof = chainDof<kDof>(chain);
  R.setIdentity();
  p.setZero();
  for (int i = 0; i < dof; ++i) {
    const FoldedJoint& joint = chain.joints[i];
    // D-H leads translate along one or two axes at most: skip the zero components.
    for (int j = 0; j < 3; ++j)
      if (joint.lead_translation[j] != 0.0) p += joint.lead_translation[j] * R.col(j);
    switch (joint.lead_kind) {
      case FoldedJoint::RotationKind::Identity: break;
      case FoldedJoint::RotationKind::General: R = R * joint.lead_rotation; break;
      default: rotateColumns(R, static_cast<int>(joint.lead_kind), joint.lead_cos, joint.lead_sin);
    }
    const int k = static_cast<int>(joint.axis);
    if (joint.type == JointType::Revolute) {
      rotateColumns(R, k, trig.cosines[i], trig.sines[i]);
    } else {
      p += trig.amounts[i] * R.col(k);
    }
    at_joint(i, R, p);
  }
  p.noalias() += R * chain.trail_translation;
  if constexpr (kToolRotation) R = R * chain.trail_rotation;
}

/// walkChain at joint values q (q[i] for joint i).
template <bool kToolRotation = true, int kDof = -1, typename AtJoint>
inline void walkChain(const FoldedChain& chain, const double* q, Eigen::Matrix3d& R, Eigen::Vector3d& p,
                      AtJoint&& at_joint) {
  JointTrig trig;
  jointTrig<kDof>(chain, q, trig);
  walkChain<kToolRotation, kDof>(chain, trig, R, p, std::forward<AtJoint>(at_joint));
}

}  // namespace kinelab
