// Orientation representations with their singularities.
#include "orientation.hpp"

#include <cmath>
#include <sstream>

#include "angles.hpp"

namespace kinelab {
namespace {

std::string degrees(double rad) {
  std::ostringstream out;
  out.precision(6);
  out << radToDeg(rad) << " deg";
  return out.str();
}

}  // namespace

EulerAngles zyzFromRotation(const Eigen::Matrix3d& R) {
  EulerAngles e;
  const double sin_theta = std::hypot(R(0, 2), R(1, 2));
  e.second = std::atan2(sin_theta, R(2, 2));
  if (sin_theta > kEulerSingularityTolerance) {
    e.first = std::atan2(R(1, 2), R(0, 2));
    e.third = std::atan2(R(2, 1), -R(2, 0));
    return e;
  }
  e.singular = true;
  e.third = 0.0;
  if (R(2, 2) > 0.0) {  // theta = 0: R = Rz(phi + psi)
    e.second = 0.0;
    e.first = std::atan2(R(1, 0), R(0, 0));
    e.note = "ZYZ singular at theta = 0: only phi + psi is defined (= " + degrees(e.first) +
             "); shown as phi = phi + psi, psi = 0";
  } else {  // theta = pi: R = Rz(phi) Ry(pi) Rz(psi) depends on phi - psi only
    e.second = kPi;
    e.first = std::atan2(-R(1, 0), R(1, 1));
    e.note =
        "ZYZ singular at theta = 180 deg (tool z axis pointing straight down): only phi - psi is "
        "defined (= " +
        degrees(e.first) + "); shown as phi = phi - psi, psi = 0";
  }
  return e;
}

Eigen::Matrix3d rotationFromZyz(double phi, double theta, double psi) {
  return (Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

EulerAngles rpyFromRotation(const Eigen::Matrix3d& R) {
  EulerAngles e;
  const double cos_pitch = std::hypot(R(0, 0), R(1, 0));
  e.second = std::atan2(-R(2, 0), cos_pitch);
  if (cos_pitch > kEulerSingularityTolerance) {
    e.first = std::atan2(R(2, 1), R(2, 2));
    e.third = std::atan2(R(1, 0), R(0, 0));
    return e;
  }
  e.singular = true;
  e.first = 0.0;
  e.third = std::atan2(-R(0, 1), R(1, 1));
  if (R(2, 0) < 0.0) {
    e.second = kPi / 2;
    e.note =
        "roll-pitch-yaw singular at pitch = +90 deg (gimbal lock): only yaw - roll is defined (= " + degrees(e.third) +
        "); shown as roll = 0";
  } else {
    e.second = -kPi / 2;
    e.note =
        "roll-pitch-yaw singular at pitch = -90 deg (gimbal lock): only yaw + roll is defined (= " + degrees(e.third) +
        "); shown as roll = 0";
  }
  return e;
}

AxisAngle axisAngleFromRotation(const Eigen::Matrix3d& R) {
  AxisAngle result;
  const Eigen::AngleAxisd aa(R);
  result.angle = aa.angle();
  result.axis = aa.axis();
  if (result.angle < 1e-12) {
    result.singular = true;
    result.axis = Eigen::Vector3d::UnitZ();
    result.angle = 0.0;
    result.note = "axis-angle singular at angle 0 (identity): the axis is undefined; shown as z";
  } else if (kPi - result.angle < 1e-9) {
    result.singular = true;
    result.note = "axis-angle at angle 180 deg: the axis and its opposite give the same rotation";
  }
  return result;
}

Eigen::Quaterniond quaternionFromRotation(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return q;
}

}  // namespace kinelab
