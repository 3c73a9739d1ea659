// The Paden-Kahan subproblems 1, 2 and 3.
#include "rotation_subproblems.hpp"

#include <algorithm>
#include <cmath>

#include "fast_trig.hpp"

namespace kinelab {
namespace {

// Below this (m, or m^2 for squared lengths) a length counts as zero: far below any arm's size,
// far above rounding in coordinates of order 1 m.
constexpr double kTiny = 1e-12;

Eigen::Vector3d acrossAxis(const Eigen::Vector3d& direction, const Eigen::Vector3d& v) {
  return v - direction * direction.dot(v);
}

}  // namespace

Turn turnOnto(const RotationAxis& axis, const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
  const Eigen::Vector3d& w = axis.direction;
  const Eigen::Vector3d u = acrossAxis(w, p - axis.point), v = acrossAxis(w, q - axis.point);
  if (u.squaredNorm() < kTiny * kTiny || v.squaredNorm() < kTiny * kTiny) return {};
  // (x, y) = |u| |v| (cos, sin) of the angle.
  const double y = w.dot(u.cross(v)), x = u.dot(v);
  // atan2Fast: a few ulp, at half libm's cost (IK calls it dozens of times).
  const double angle = atan2Fast(y, x);
  // cos = x / r and sin = y / r through the smaller over the larger, t: an angle within an ulp of
  // an axis gets exactly 1 there (1 + t^2 rounds to 1), as sinCos would give. x / sqrt(x^2 + y^2)
  // can be an ulp off 1, which near a singular wrist (subproblem 2's gamma^2 ~ 0) grows to its
  // square root in the next angle.
  if (std::abs(y) <= std::abs(x)) {
    const double t = y / x, c = std::copysign(1.0 / std::sqrt(1.0 + t * t), x);
    return {angle, c, t * c};
  }
  const double t = x / y, s = std::copysign(1.0 / std::sqrt(1.0 + t * t), y);
  return {angle, t * s, s};
}

AnglePairs anglesOnto(const RotationAxis& first, const RotationAxis& second, const Eigen::Vector3d& p,
                      const Eigen::Vector3d& q) {
  const Eigen::Vector3d& w1 = first.direction;
  const Eigen::Vector3d& w2 = second.direction;
  const Eigen::Vector3d& r = first.point;
  const Eigen::Vector3d u = p - r, v = q - r;
  const double c = w1.dot(w2);
  const Eigen::Vector3d normal = w1.cross(w2);
  AnglePairs out;
  // The intermediate point z = Rot(second, b) u = Rot(first, -a) v: z = alpha w1 + beta w2 + gamma (w1 x w2).
  const double alpha = (c * w2.dot(u) - w1.dot(v)) / (c * c - 1.0);
  const double beta = (c * w1.dot(v) - w2.dot(u)) / (c * c - 1.0);
  const double gamma_squared =
      (u.squaredNorm() - alpha * alpha - beta * beta - 2.0 * alpha * beta * c) / normal.squaredNorm();
  if (gamma_squared < -1e-9) return out;  // no rotation pair carries u onto v
  const double gamma = std::sqrt(std::max(gamma_squared, 0.0));
  for (const double sign : {1.0, -1.0}) {
    const Eigen::Vector3d z = alpha * w1 + beta * w2 + sign * gamma * normal;
    const Turn b = turnOnto({w2, Eigen::Vector3d::Zero()}, u, z);
    const Turn a = turnOnto({w1, Eigen::Vector3d::Zero()}, z, v);
    out.turns[out.count++] = {a, b};
    if (gamma == 0.0) break;
  }
  return out;
}

AngleSet anglesToDistance(const RotationAxis& axis, const Eigen::Vector3d& p, const Eigen::Vector3d& q,
                          double distance) {
  const Eigen::Vector3d& w = axis.direction;
  const Eigen::Vector3d u = p - axis.point, v = q - axis.point;
  const Eigen::Vector3d u_across = acrossAxis(w, u), v_across = acrossAxis(w, v);
  const double along = w.dot(u - v);
  const double planar_squared = distance * distance - along * along;  // what is left in the plane normal to the axis
  AngleSet out;
  const double ru = u_across.norm(), rv = v_across.norm();
  if (ru < kTiny || planar_squared < -kTiny) return out;  // p on the axis: its distance to q never changes
  const double theta0 = atan2Fast(w.dot(u_across.cross(v_across)), u_across.dot(v_across));
  if (rv < kTiny) {  // q on the axis: every angle or none
    if (std::abs(ru * ru - std::max(planar_squared, 0.0)) > 1e-9) return out;
    out.angles[out.count++] = 0.0;
    return out;
  }
  const double cosine = (ru * ru + rv * rv - std::max(planar_squared, 0.0)) / (2.0 * ru * rv);
  if (std::abs(cosine) > 1.0 + 1e-9) return out;
  const double spread = std::acos(std::clamp(cosine, -1.0, 1.0));
  out.angles[out.count++] = theta0 - spread;
  if (spread > 0.0) out.angles[out.count++] = theta0 + spread;
  return out;
}

}  // namespace kinelab
