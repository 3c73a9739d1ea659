// Rigid-body transforms: elementary rotations/translations, validity checks, and the SE(3) exponential.
#pragma once

#include <Eigen/Geometry>
#include <string>

namespace kinelab {

using Vector6d = Eigen::Matrix<double, 6, 1>;

/// Rotation about the x, y or z axis by `angle` radians, as an isometry with zero translation.
Eigen::Isometry3d rotX(double angle);
Eigen::Isometry3d rotY(double angle);
Eigen::Isometry3d rotZ(double angle);
/// Pure translation.
Eigen::Isometry3d translation(double x, double y, double z);

/// Rotation from roll-pitch-yaw about fixed x, y, z (R = Rz(yaw) Ry(pitch) Rx(roll)), radians.
Eigen::Matrix3d rotationFromRpy(double roll, double pitch, double yaw);

/// Why `R` is not a proper rotation (orthonormal with determinant +1), or an empty string if it is.
/// `tolerance` bounds |R^T R - I| entrywise and |det R - 1|; a determinant near -1 is named a reflection.
std::string rotationDefect(const Eigen::Matrix3d& R, double tolerance = 1e-6);

/// Skew-symmetric matrix [w]x with [w]x v = w x v.
Eigen::Matrix3d skew(const Eigen::Vector3d& w);

/// Exponential of the twist `screw` = (omega, v) (space-frame screw axis, Modern Robotics ch. 3)
/// scaled by `theta`: a rotation of theta about a unit omega, or a translation of theta along v
/// when omega = 0. Units: theta in rad (revolute) or m (prismatic).
Eigen::Isometry3d screwExp(const Vector6d& screw, double theta);

}  // namespace kinelab
