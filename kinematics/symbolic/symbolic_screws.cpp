// The product of exponentials e^[S1]q1 ... e^[Sn]qn M multiplied out: each exponential by
// Rodrigues' formula, its cos and sin those of the joint's variable.
#include <stdexcept>

#include "symbolic_chain.hpp"

namespace kinelab::symbolic {
namespace {

Polynomial number(double value) { return Polynomial::constant(folded(value)); }

/// e^[S]q for joint j: R = I + s[w] + (1 - c)[w]^2 and p = s v + (1 - c) w x v for a revolute
/// screw (w . v = 0: no pitch), R = I and p = v q for a prismatic one (w = 0).
Transform exponential(const Vector6d& S, int j) {
  const Eigen::Vector3d w = S.head<3>(), v = S.tail<3>();
  Transform T = Transform::identity();
  const std::uint64_t bit = std::uint64_t{1} << j;
  if (w.isZero()) {
    const Polynomial slide = Polynomial::factor(Factor::slide(static_cast<std::uint64_t>(j)));
    for (int i = 0; i < 3; ++i) T.m[i][3] = number(v[i]) * slide;
    return T;
  }
  const Polynomial c = Polynomial::factor(Factor::cos(bit, 0)), s = Polynomial::factor(Factor::sin(bit, 0));
  const Polynomial one_minus_c = Polynomial::constant(1.0) - c;
  Eigen::Matrix3d W;
  W << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  const Eigen::Matrix3d W2 = W * W;
  const Eigen::Vector3d wxv = w.cross(v);
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k)
      T.m[i][k] = number(i == k ? 1.0 : 0.0) + number(W(i, k)) * s + number(W2(i, k)) * one_minus_c;
    T.m[i][3] = number(v[i]) * s + number(wxv[i]) * one_minus_c;
  }
  return T;
}

Vector3 rotated(const Transform& T, const Eigen::Vector3d& u) {
  Vector3 out;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) out[i] += T.m[i][k] * number(u[k]);
  return out;
}

Vector3 transformed(const Transform& T, const Eigen::Vector3d& point) {
  Vector3 out = rotated(T, point);
  for (int i = 0; i < 3; ++i) out[i] += T.m[i][3];
  return out;
}

}  // namespace

SymbolicForwardKinematics deriveScrews(const Robot& robot) {
  SymbolicForwardKinematics out;
  out.description = DescriptionKind::Screws;
  out.base = Transform::numeric(robot.base());
  Transform T = out.base;
  const ScrewModel& screws = robot.screws();
  for (int j = 0; j < robot.dof(); ++j) {
    const Vector6d& S = screws.axes[static_cast<std::size_t>(j)];
    const Eigen::Vector3d w = S.head<3>(), v = S.tail<3>();
    if (std::abs(w.dot(v)) > 1e-9)
      throw std::invalid_argument(robot.name() + ": screw " + std::to_string(j + 1) + " has a pitch (w . v = " +
                                  std::to_string(w.dot(v)) + "); a joint's screw turns or slides, not both");
    // the axis, moved by the joints before it: w through w x v (revolute), v (prismatic)
    out.axes.push_back(rotated(T, w.isZero() ? v : w));
    out.points.push_back(transformed(T, w.cross(v)));
    out.joint.push_back(exponential(S, j));
    T = T * out.joint.back();
    out.cumulative.push_back(T);
    checkSize(T, robot.name(), j);
  }
  out.tool = T * Transform::numeric(screws.home) * Transform::numeric(robot.tool());
  return out;
}

}  // namespace kinelab::symbolic
