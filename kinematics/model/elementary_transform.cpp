// Elementary transform sequences (Corke's ETS).
#include "elementary_transform.hpp"

#include <cmath>
#include <sstream>

#include "orientation.hpp"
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
  // R = Rz(yaw) Ry(pitch) Rx(roll); at gimbal lock roll = 0 and yaw carries the rest, which rebuilds R.
  const EulerAngles rpy = rpyFromRotation(T.linear());
  if (rpy.third != 0.0) ets.push_back({true, Axis::Z, rpy.third, -1});
  if (rpy.second != 0.0) ets.push_back({true, Axis::Y, rpy.second, -1});
  if (rpy.first != 0.0) ets.push_back({true, Axis::X, rpy.first, -1});
}

}  // namespace kinelab
