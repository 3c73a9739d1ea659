// Elementary transform sequences (Corke's ETS): products of tx, ty, tz, Rx, Ry, Rz factors, each a
// constant or a joint variable.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace kinelab {

enum class Axis { X = 0, Y = 1, Z = 2 };

struct ElementaryTransform {
  bool rotation = false;  ///< Rx/Ry/Rz when true, tx/ty/tz when false
  Axis axis = Axis::Z;
  /// The constant value (rad or m); for a joint factor, the offset added to the joint variable.
  double value = 0.0;
  /// Index of the joint whose variable this factor carries, or -1 for a constant factor.
  int joint = -1;

  bool isJoint() const { return joint >= 0; }
  /// The factor's transform for joint value q (ignored for constants).
  Eigen::Isometry3d transform(double q = 0.0) const;
  /// Text form, e.g. "Rz(q1)", "tx(0.5)", "Rx(3.14159)"; joint names come from the caller.
  std::string text(const std::vector<std::string>& joint_names) const;
};

using ElementaryTransformSequence = std::vector<ElementaryTransform>;

/// Appends the elementary factors (tx ty tz Rz Ry Rx) of a constant transform, skipping exact zeros.
void appendConstant(ElementaryTransformSequence& ets, const Eigen::Isometry3d& T);

}  // namespace kinelab
