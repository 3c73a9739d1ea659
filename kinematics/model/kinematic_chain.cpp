// The compiled form every fast computation runs on.
#include "kinematic_chain.hpp"

#include <stdexcept>
#include <string>

#include "rigid_transform.hpp"

namespace kinelab {

Eigen::Isometry3d jointMotion(const ChainLink& link, double amount) {
  ElementaryTransform factor{link.type == JointType::Revolute, link.axis, amount, -1};
  return factor.transform();
}

namespace {

/// Records whether R is the identity or a rotation about one axis. Entries within 1e-15 of 0 or 1
/// count as exact: that is the rounding of an axis rotation built by Eigen, and the error made by
/// treating them so stays at that level.
void classifyRotation(const Eigen::Matrix3d& R, FoldedJoint& joint) {
  constexpr double kExact = 1e-15;
  if ((R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= kExact) {
    joint.lead_kind = FoldedJoint::RotationKind::Identity;
    return;
  }
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d unit = Eigen::Vector3d::Unit(k);
    if ((R.col(k) - unit).cwiseAbs().maxCoeff() <= kExact &&
        (R.row(k).transpose() - unit).cwiseAbs().maxCoeff() <= kExact) {
      const int a = (k + 1) % 3, b = (k + 2) % 3;
      joint.lead_kind = static_cast<FoldedJoint::RotationKind>(k);
      joint.lead_cos = R(a, a);
      joint.lead_sin = R(b, a);
      return;
    }
  }
  joint.lead_kind = FoldedJoint::RotationKind::General;
}

}  // namespace

FoldedChain foldChain(const std::vector<ChainLink>& links, const Eigen::Isometry3d& base,
                      const Eigen::Isometry3d& tool) {
  return foldChainHolding(links, base, tool, std::vector<std::optional<double>>(links.size()));
}

FoldedChain foldChainHolding(const std::vector<ChainLink>& links, const Eigen::Isometry3d& base,
                             const Eigen::Isometry3d& tool, const std::vector<std::optional<double>>& held) {
  if (held.size() != links.size())
    throw std::invalid_argument("foldChainHolding: " + std::to_string(held.size()) + " held values for " +
                                std::to_string(links.size()) + " joints");
  FoldedChain folded;
  Eigen::Isometry3d pending = base;
  for (std::size_t i = 0; i < links.size(); ++i) {
    const ChainLink& link = links[i];
    if (held[i]) {  // a constant: it joins what the next joint's lead (or the trail) multiplies out
      pending = pending * link.before * jointMotion(link, *held[i] + link.offset) * link.after;
      continue;
    }
    const Eigen::Isometry3d lead = pending * link.before;
    FoldedJoint joint;
    joint.lead_rotation = lead.linear();
    joint.lead_translation = lead.translation();
    classifyRotation(joint.lead_rotation, joint);
    joint.axis = link.axis;
    joint.type = link.type;
    joint.offset = link.offset;
    folded.joints.push_back(joint);
    pending = link.after;
  }
  const Eigen::Isometry3d trail = pending * tool;
  folded.trail_rotation = trail.linear();
  folded.trail_translation = trail.translation();
  return folded;
}

}  // namespace kinelab
