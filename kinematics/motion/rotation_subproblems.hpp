// The Paden-Kahan subproblems (Murray, Li, Sastry, "A Mathematical Introduction to Robotic
// Manipulation", ch. 3.3): rotations about known axes that carry one point onto another, in closed
// form. Closed-form IK of arms with intersecting axes is assembled from them.
#pragma once

#include <Eigen/Geometry>
#include <array>

namespace kinelab {

/// A rotation axis: unit direction and a point on it, base frame.
struct RotationAxis {
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

/// An angle (rad) with its cosine and sine, found together from the geometry: a rotation built
/// from them needs no sine or cosine call.
struct Turn {
  double angle = 0.0, cos = 1.0, sin = 0.0;
};

/// Subproblem 1: the angle that turns p onto q about the axis (their components along it are
/// taken as equal). When p lies on the axis any angle does: the result is 0.
Turn turnOnto(const RotationAxis& axis, const Eigen::Vector3d& p, const Eigen::Vector3d& q);
inline double angleOnto(const RotationAxis& axis, const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
  return turnOnto(axis, p, q).angle;
}

/// Up to two answers; `count` says how many (0: none exists).
struct AnglePairs {
  std::array<std::array<Turn, 2>, 2> turns{};  ///< {first axis, second axis} per answer
  int count = 0;
};
/// Subproblem 2: angles (a, b) with Rot(first, a) Rot(second, b) p = q, for non-parallel axes
/// through one point (`first.point` is used). Two answers in general, one when the intermediate
/// point lies in the axes' plane (|p| = |q| within 1e-9 m assumed). None when no rotation does it.
AnglePairs anglesOnto(const RotationAxis& first, const RotationAxis& second, const Eigen::Vector3d& p,
                      const Eigen::Vector3d& q);

struct AngleSet {
  std::array<double, 2> angles{};
  int count = 0;
};
/// Subproblem 3: angles that turn p about the axis to lie at `distance` from q. Two in general,
/// one at the extremes, none beyond them (the reach the circle of p allows).
AngleSet anglesToDistance(const RotationAxis& axis, const Eigen::Vector3d& p, const Eigen::Vector3d& q,
                          double distance);

}  // namespace kinelab
