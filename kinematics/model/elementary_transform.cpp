// Elementary transform sequences (Corke's ETS).
#include "elementary_transform.hpp"

#include <cmath>
#include <sstream>

#include "rigid_transform.hpp"

namespace kinelab {

Eigen::Isometry3d ElementaryTransform::transform(double q) const {
  const double amount = value + (isJoint() ? q : 0.0);
  if (rotation) {
    switch (axis) {
      case Axis::X: return rotX(amount);
      case Axis::Y: return rotY(amount);
      case Axis::Z: return rotZ(amount);
    }
  }
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  t[static_cast<int>(axis)] = amount;
  return translation(t.x(), t.y(), t.z());
}

std::string ElementaryTransform::text(const std::vector<std::string>& joint_names) const {
  static constexpr const char* kAxisNames = "xyz";
  std::ostringstream out;
  out << (rotation ? 'R' : 't') << kAxisNames[static_cast<int>(axis)] << '(';
  if (isJoint()) {
    out << (joint < static_cast<int>(joint_names.size()) ? joint_names[joint] : "q" + std::to_string(joint + 1));
    if (value != 0.0) out << (value > 0 ? " + " : " - ") << std::abs(value);
  } else {
    out << value;
  }
  out << ')';
  return out.str();
}

void appendConstant(ElementaryTransformSequence& ets, const Eigen::Isometry3d& T) {
  const Eigen::Vector3d p = T.translation();
  for (int i = 0; i < 3; ++i) {
    if (p[i] != 0.0) ets.push_back({false, static_cast<Axis>(i), p[i], -1});
  }
  // R = Rz(yaw) Ry(pitch) Rx(roll); at pitch = +-90 deg any split of roll/yaw that rebuilds R is exact.
  const Eigen::Matrix3d R = T.linear();
  const double pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  double yaw, roll;
  if (std::hypot(R(0, 0), R(1, 0)) > 1e-12) {
    yaw = std::atan2(R(1, 0), R(0, 0));
    roll = std::atan2(R(2, 1), R(2, 2));
  } else {
    yaw = 0.0;
    roll = std::atan2(-R(1, 2), R(1, 1));
  }
  if (yaw != 0.0) ets.push_back({true, Axis::Z, yaw, -1});
  if (pitch != 0.0) ets.push_back({true, Axis::Y, pitch, -1});
  if (roll != 0.0) ets.push_back({true, Axis::X, roll, -1});
}

}  // namespace kinelab
