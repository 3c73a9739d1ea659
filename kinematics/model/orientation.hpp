// Orientation representations of a rotation matrix, each with its representation singularity
// detected and reported: ZYZ Euler angles, roll-pitch-yaw (ZYX), axis-angle and the unit quaternion.
#pragma once

#include <Eigen/Geometry>
#include <string>

namespace kinelab {

/// Three angles in radians. At a representation singularity only one combination of the first and
/// third angle is defined: `singular` is set, the third angle is fixed at 0, the first carries the
/// defined combination, and `note` says which combination it is.
struct EulerAngles {
  double first = 0.0;
  double second = 0.0;
  double third = 0.0;
  bool singular = false;
  std::string note;
};

/// ZYZ: R = Rz(phi) Ry(theta) Rz(psi), theta in [0, pi]; (first, second, third) = (phi, theta, psi).
/// Singular where sin(theta) = 0. Example: a SCARA tool pointing down (R33 = -1) has theta = pi and
/// only phi - psi defined.
EulerAngles zyzFromRotation(const Eigen::Matrix3d& R);
Eigen::Matrix3d rotationFromZyz(double phi, double theta, double psi);

/// Roll-pitch-yaw about fixed x, y, z: R = Rz(yaw) Ry(pitch) Rx(roll), pitch in [-pi/2, pi/2];
/// (first, second, third) = (roll, pitch, yaw), stored so that `third` is yaw. Singular at
/// pitch = +-pi/2, where only yaw - roll (pitch = +pi/2) or yaw + roll (pitch = -pi/2) is defined;
/// there roll is fixed at 0 and yaw carries the combination.
EulerAngles rpyFromRotation(const Eigen::Matrix3d& R);

/// Rotation by `angle` in [0, pi] about the unit `axis`. At angle 0 the axis is undefined (reported,
/// axis set to z); at angle pi the axis and its opposite give the same rotation (reported).
struct AxisAngle {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double angle = 0.0;
  bool singular = false;
  std::string note;
};
AxisAngle axisAngleFromRotation(const Eigen::Matrix3d& R);

/// Unit quaternion with w >= 0 (q and -q are the same rotation): no singularity, a double cover.
Eigen::Quaterniond quaternionFromRotation(const Eigen::Matrix3d& R);

/// Threshold on sin(theta) (ZYZ) or cos(pitch) (RPY) below which the angles are reported singular.
inline constexpr double kEulerSingularityTolerance = 1e-9;

}  // namespace kinelab
