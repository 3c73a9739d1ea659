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

/// T as a chain constant, with whether its rotation is the identity or one about one axis: every
/// entry within 1e-15 of that rotation's, so the error made by applying it so stays at that level.
/// (A robot file's tool or base need only be orthonormal to 1e-6: such a matrix is applied in full.)
FixedTransform classified(const Eigen::Isometry3d& T) {
  constexpr double kExact = 1e-15;
  FixedTransform fixed;
  fixed.rotation = T.linear();
  fixed.translation = T.translation();
  const Eigen::Matrix3d& R = fixed.rotation;
  if ((R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= kExact) return fixed;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d unit = Eigen::Vector3d::Unit(k);
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    // Rot_k(angle) has column a = (cos, sin) and column b = (-sin, cos) in rows a and b.
    if ((R.col(k) - unit).cwiseAbs().maxCoeff() <= kExact &&
        (R.row(k).transpose() - unit).cwiseAbs().maxCoeff() <= kExact && std::abs(R(a, b) + R(b, a)) <= kExact &&
        std::abs(R(b, b) - R(a, a)) <= kExact) {
      fixed.kind = static_cast<FixedTransform::RotationKind>(k);
      fixed.cos = R(a, a);
      fixed.sin = R(b, a);
      return fixed;
    }
  }
  fixed.kind = FixedTransform::RotationKind::General;
  return fixed;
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
    FoldedJoint joint;
    joint.lead = classified(pending * link.before);
    joint.axis = link.axis;
    joint.type = link.type;
    joint.offset = link.offset;
    folded.joints.push_back(joint);
    pending = link.after;
  }
  folded.trail = classified(pending * tool);
  return folded;
}

}  // namespace kinelab
