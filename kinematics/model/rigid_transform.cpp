// Rigid-body transforms: elementary rotations/translations, validity checks, and the SE(3) exponential.
#include "rigid_transform.hpp"

#include <cmath>
#include <sstream>

namespace kinelab {

Eigen::Isometry3d rotX(double angle) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return T;
}

Eigen::Isometry3d rotY(double angle) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return T;
}

Eigen::Isometry3d rotZ(double angle) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

Eigen::Matrix3d rotationFromRpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

std::string rotationDefect(const Eigen::Matrix3d& R, double tolerance) {
  if (!R.allFinite()) return "rotation has a non-finite entry (NaN or infinity)";
  const double det = R.determinant();
  const double orthogonality = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  std::ostringstream why;
  if (std::abs(det + 1.0) < tolerance && orthogonality < tolerance) {
    why << "rotation is a reflection (determinant " << det
        << "), not a rigid rotation: a frame with its z axis flipped is Rz(a)*Rx(180 deg), "
           "e.g. [[c, s, 0], [s, -c, 0], [0, 0, -1]]";
    return why.str();
  }
  if (orthogonality >= tolerance) {
    why << "rotation is not orthonormal (largest entry of R^T R - I is " << orthogonality << ")";
    return why.str();
  }
  if (std::abs(det - 1.0) >= tolerance) {
    why << "rotation has determinant " << det << ", expected +1";
    return why.str();
  }
  return {};
}

Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d S;
  S << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return S;
}

Eigen::Isometry3d screwExp(const Vector6d& screw, double theta) {
  const Eigen::Vector3d omega = screw.head<3>();
  const Eigen::Vector3d v = screw.tail<3>();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (omega.squaredNorm() == 0.0) {
    T.translation() = v * theta;
    return T;
  }
  // Rodrigues for the rotation; Modern Robotics eq. 3.88 for the translation (unit omega).
  const Eigen::Matrix3d W = skew(omega);
  const double s = std::sin(theta);
  const double c = std::cos(theta);
  const Eigen::Matrix3d R = Eigen::Matrix3d::Identity() + s * W + (1.0 - c) * W * W;
  const Eigen::Matrix3d G = Eigen::Matrix3d::Identity() * theta + (1.0 - c) * W + (theta - s) * W * W;
  T.linear() = R;
  T.translation() = G * v;
  return T;
}

}  // namespace kinelab
