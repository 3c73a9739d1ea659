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

/// A constant rigid transform of the folded chain, with how its rotation is applied: most D-H
/// chains need only a rotation about one local axis (Rx(alpha)), which changes two columns instead
/// of a full 3x3 product, or none.
struct FixedTransform {
  enum class RotationKind : unsigned char { AboutX, AboutY, AboutZ, Identity, General };

  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  double cos = 1.0, sin = 0.0;  ///< of the angle, for the single-axis kinds
  RotationKind kind = RotationKind::Identity;
};

/// The chain with adjacent constants multiplied out, for the hot loops: joint frame i =
/// joint frame i-1 * lead_i * motion_i(q_i + offset_i) (joint frame -1 = the base frame), and
/// base_T_tool = joint frame n-1 * trail. One compact record per joint keeps the loop in cache.
struct FoldedJoint {
  FixedTransform lead;
  double offset = 0.0;
  Axis axis = Axis::Z;
  JointType type = JointType::Revolute;
};

struct FoldedChain {
  std::vector<FoldedJoint> joints;
  FixedTransform trail;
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

/// p := p + R t for the constant's translation t. D-H constants translate along one or two axes
/// at most: the zero components are skipped.
[[gnu::always_inline]] inline void translateBy(const FixedTransform& fixed, const Eigen::Matrix3d& R,
                                               Eigen::Vector3d& p) {
  for (int j = 0; j < 3; ++j)
    if (fixed.translation[j] != 0.0) p += fixed.translation[j] * R.col(j);
}

/// R := R R_c for the constant's rotation R_c, by its kind.
[[gnu::always_inline]] inline void rotateBy(const FixedTransform& fixed, Eigen::Matrix3d& R) {
  switch (fixed.kind) {
    case FixedTransform::RotationKind::Identity: break;
    case FixedTransform::RotationKind::General: R = R * fixed.rotation; break;
    default: rotateColumns(R, static_cast<int>(fixed.kind), fixed.cos, fixed.sin);
  }
}

/// (R, p) := (R, p) * the constant.
[[gnu::always_inline]] inline void applyFixed(const FixedTransform& fixed, Eigen::Matrix3d& R, Eigen::Vector3d& p) {
  translateBy(fixed, R, p);
  rotateBy(fixed, R);
}

/// (R, p) := (R, p) * the joint's motion by `amount` (rad or m), given its sine and cosine.
[[gnu::always_inline]] inline void applyMotion(const FoldedJoint& joint, double amount, double sine, double cosine,
                                               Eigen::Matrix3d& R, Eigen::Vector3d& p) {
  const int k = static_cast<int>(joint.axis);
  if (joint.type == JointType::Revolute)
    rotateColumns(R, k, cosine, sine);
  else
    p += amount * R.col(k);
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
    applyFixed(joint.lead, R, p);
    applyMotion(joint, trig.amounts[i], trig.sines[i], trig.cosines[i], R, p);
    at_joint(i, R, p);
  }
  translateBy(chain.trail, R, p);
  if constexpr (kToolRotation) rotateBy(chain.trail, R);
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
