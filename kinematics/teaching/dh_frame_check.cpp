// Frame by frame: frame k of the student's table is valid when it is the robot's frame k turned
// 180° about z_k (x_k the other way), slid along z_k where axes k and k+1 are parallel (the common
// normal is not unique), or turned and slid freely where they coincide. The first frame that is
// not valid names its row; the row's parameters, recomputed from the student's own frame k-1 to the
// nearest valid frame k, name the parameter that is wrong.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "angles.hpp"
#include "dh_check_detail.hpp"
#include "dh_table.hpp"

namespace kinelab::dh_check {
namespace {

enum class AxisPair { Apart, Parallel, Coincident };  ///< two joint axes: skew or meeting, parallel, one line

struct Line {
  Eigen::Vector3d point, direction;
};

AxisPair relation(const Line& a, const Line& b) {
  if (a.direction.cross(b.direction).norm() > 1e-9) return AxisPair::Apart;
  const Eigen::Vector3d d = b.point - a.point;
  return (d - a.direction * a.direction.dot(d)).norm() < kPoseTolerance ? AxisPair::Coincident : AxisPair::Parallel;
}

/// Joint k's axis (0-based) at q = 0: z of frame k-1 in the standard convention, of frame k in the modified.
Line jointAxis(const std::vector<Eigen::Isometry3d>& frames, DhConvention convention, int k) {
  const Eigen::Isometry3d& F = frames[convention == DhConvention::Standard ? k : k + 1];
  return {F.translation(), F.linear().col(2)};
}

/// The rotation about z and the slide along z that D is, if it is one.
std::optional<std::pair<double, double>> turnAndSlide(const Eigen::Isometry3d& D) {
  if ((D.linear().col(2) - Eigen::Vector3d::UnitZ()).norm() > 1e-9) return std::nullopt;
  if (D.translation().head<2>().norm() > kPoseTolerance) return std::nullopt;
  return std::pair{std::atan2(D.linear()(1, 0), D.linear()(0, 0)), D.translation().z()};
}

bool allowed(double turn, double slide, AxisPair pair) {
  if (pair == AxisPair::Coincident) return true;
  const bool half_turns = std::abs(turn) < 1e-9 || std::abs(std::abs(turn) - kPi) < 1e-9;
  return half_turns && (pair == AxisPair::Parallel || std::abs(slide) < kPoseTolerance);
}

/// Whether frame k of `mine` is a valid frame k of the robot's at every sampled q.
bool validFrame(const Robot& mine, const Robot& reference, const Configurations& qs, int k, AxisPair pair) {
  std::optional<Eigen::Isometry3d> first;
  for (std::size_t i = 0; i < qs.size(); i += std::max<std::size_t>(1, qs.size() / 8)) {  // a few: D is constant or not
    const Eigen::Isometry3d D = dhFrames(reference, qs[i])[k].inverse() * dhFrames(mine, qs[i])[k];
    if (!first) first = D;
    if (difference(D, *first) > kPoseTolerance) return false;
  }
  const auto motion = turnAndSlide(*first);
  return motion && allowed(motion->first, motion->second, pair);
}

/// The row that takes `from` to `to` in `convention`, if one does (Siciliano eq. 2.52, Craig eq. 3.6).
std::optional<DhRow> rowBetween(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to, DhConvention convention) {
  const Eigen::Matrix4d A = (from.inverse() * to).matrix();
  DhRow row;
  if (convention == DhConvention::Standard) {
    row.theta = std::atan2(A(1, 0), A(0, 0));
    row.alpha = std::atan2(A(2, 1), A(2, 2));
    row.d = A(2, 3);
    row.a = A(0, 3) * std::cos(row.theta) + A(1, 3) * std::sin(row.theta);
  } else {
    row.a = A(0, 3);
    row.alpha = std::atan2(-A(1, 2), A(2, 2));
    row.theta = std::atan2(-A(0, 1), A(0, 0));
    row.d = A(2, 3) * std::cos(row.alpha) - A(1, 3) * std::sin(row.alpha);
  }
  const Eigen::Isometry3d rebuilt = dhTransform(convention, row, JointType::Revolute, 0.0);
  if ((rebuilt.matrix() - A).cwiseAbs().maxCoeff() > 1e-9) return std::nullopt;
  return row;
}

/// The row's parameters that differ from `right`, in the order a, alpha, d, theta.
std::vector<DhCheckParameter> differing(const DhRow& mine, const DhRow& right) {
  std::vector<DhCheckParameter> out;
  if (std::abs(mine.a - right.a) > kPoseTolerance) out.push_back(DhCheckParameter::A);
  if (std::abs(wrapToPi(mine.alpha - right.alpha)) > 1e-9) out.push_back(DhCheckParameter::Alpha);
  if (std::abs(mine.d - right.d) > kPoseTolerance) out.push_back(DhCheckParameter::D);
  if (std::abs(wrapToPi(mine.theta - right.theta)) > 1e-9) out.push_back(DhCheckParameter::Theta);
  return out;
}

/// The valid row k nearest the student's: from their frame k-1 to each valid frame k.
std::pair<DhRow, std::vector<DhCheckParameter>> nearestRow(const Robot& mine, const Robot& reference, int k,
                                                           AxisPair pair) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(mine.dof());
  const auto my_frames = dhFrames(mine, zero), their_frames = dhFrames(reference, zero);
  const DhConvention convention = mine.dh()->convention;
  const DhRow& row = mine.dh()->rows[k - 1];
  // the student's own turn and slide from the robot's frame k, where the axes leave them free
  const auto own = turnAndSlide(their_frames[k].inverse() * my_frames[k]);
  std::vector<std::pair<double, double>> choices{{0.0, 0.0}, {kPi, 0.0}};
  if (own && pair != AxisPair::Apart) choices.push_back({0.0, own->second}), choices.push_back({kPi, own->second});
  if (own && pair == AxisPair::Coincident) choices.push_back(*own);
  std::optional<std::pair<DhRow, std::vector<DhCheckParameter>>> best;
  for (const auto& [turn, slide] : choices) {
    const Eigen::Isometry3d valid =
        their_frames[k] * Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(0.0, 0.0, slide);
    const std::optional<DhRow> right = rowBetween(my_frames[k - 1], valid, convention);
    if (!right) continue;
    std::vector<DhCheckParameter> wrong_ones = differing(row, *right);
    if (!best || wrong_ones.size() < best->second.size()) best = std::pair{*right, std::move(wrong_ones)};
  }
  if (!best) return {row, {}};
  return *best;
}

/// Why, in words, with the z axes' own numbers: "row 3, alpha: z2 and z3 (the axes of joints 3 and
/// 4) are at -90° (alpha3 = -90°), but your alpha3 = 0° makes z3 parallel to z2". Standard row k
/// joins z(k-1) and z(k) by a_k, alpha_k along x_k, and d_k, theta_k along and about z(k-1);
/// modified row k the same z axes by a_(k-1), alpha_(k-1) along x_(k-1), and d_k, theta_k along
/// and about z_k.
std::string explanation(const Robot& mine, int k, DhCheckParameter parameter, const DhRow& right) {
  const DhRow& row = mine.dh()->rows[k - 1];
  const bool standard = mine.dh()->convention == DhConvention::Standard, revolute = mine.joints()[k - 1].isRevolute();
  const std::string own = std::to_string(k), previous = std::to_string(k - 1);
  const std::string link = standard ? own : previous;           // a's and alpha's index, and x's
  const std::string along = "z" + (standard ? previous : own);  // d's and theta's axis
  const std::string axes = "z" + previous + " and z" + own + " (the axes of joints " +
                           std::to_string(standard ? k : k - 1) + " and " + std::to_string(standard ? k + 1 : k) + ")";
  const std::string start = "row " + own + ", " + std::string(kDhCheckParameterNames.name(parameter)) + ": ";
  const std::string zero_pose = ", which leaves a different zero pose";
  if (parameter == DhCheckParameter::Alpha) {
    const bool parallel = std::abs(std::sin(row.alpha)) < 1e-9;
    return start + axes + " are at " + degreesText(right.alpha) + " (alpha" + link + " = " + degreesText(right.alpha) +
           "), but your alpha" + link + " = " + degreesText(row.alpha) + " makes z" + own +
           (parallel ? " parallel to z" + previous : " " + degreesText(row.alpha) + " from z" + previous);
  }
  if (parameter == DhCheckParameter::A)
    return start + "the common normal of " + axes + " is " + valueText(right.a) + " m long along x" + link + " (a" +
           link + " = " + valueText(right.a) + "), but your a" + link + " = " + valueText(row.a);
  const bool length = parameter == DhCheckParameter::D || (parameter == DhCheckParameter::Offset && !revolute);
  if (length)
    return start + "along " + along + " the common normals are " + valueText(right.d) + " m apart (d" + own + " = " +
           valueText(right.d) + "), but your d" + own + " = " + valueText(row.d) + (revolute ? "" : zero_pose);
  return start + "at q = 0, x turns " + degreesText(right.theta) + " about " + along + " (theta" + own + " = " +
         degreesText(right.theta) + "), but your theta" + own + " = " + degreesText(row.theta) +
         (revolute ? zero_pose : "");
}

/// A's and alpha's names stay; the joint's own variable column is its offset.
DhCheckParameter named(DhCheckParameter parameter, bool revolute) {
  if (parameter == DhCheckParameter::Theta && revolute) return DhCheckParameter::Offset;
  if (parameter == DhCheckParameter::D && !revolute) return DhCheckParameter::Offset;
  return parameter;
}

DhCheckResult rowMistake(DhCheckResult out, const Robot& mine, const Robot& reference, int k, AxisPair pair) {
  const auto [right, wrong_ones] = nearestRow(mine, reference, k, pair);
  if (wrong_ones.empty()) {  // no one parameter of this row makes frame k valid: say so, name none
    out.first_wrong_row = k;
    out.message = "row " + std::to_string(k) + ": frame " + std::to_string(k) +
                  " is none the robot's axes allow, and no one parameter of the row makes it so";
    return out;
  }
  const DhCheckParameter parameter = named(wrong_ones.front(), mine.joints()[k - 1].isRevolute());
  std::string message = explanation(mine, k, parameter, right);
  if (wrong_ones.size() > 1) message += " (and " + std::to_string(wrong_ones.size() - 1) + " more in this row)";
  return wrong(std::move(out), k, parameter, message);
}

}  // namespace

DhCheckResult firstWrongFrame(DhCheckResult out, const Robot& mine, const Robot& reference, const Configurations& qs) {
  const int n = mine.dof();
  const auto frames = dhFrames(reference, Eigen::VectorXd::Zero(n));
  const DhConvention convention = mine.dh()->convention;
  for (int k = 1; k < n; ++k) {
    const AxisPair pair = relation(jointAxis(frames, convention, k - 1), jointAxis(frames, convention, k));
    if (!validFrame(mine, reference, qs, k, pair)) return rowMistake(std::move(out), mine, reference, k, pair);
  }
  // frames 1 to n-1 are the robot's: the last row (or the base and tool together) is wrong
  return rowMistake(std::move(out), mine, reference, n, AxisPair::Apart);
}

}  // namespace kinelab::dh_check
