// Deriving a D-H table from joint axes, and switching a robot's primary description.
#include "description_conversion.hpp"

#include <cmath>
#include <optional>

#include "angles.hpp"
#include "dh_conversion.hpp"
#include "forward_kinematics.hpp"
#include "orientation.hpp"

namespace kinelab {
namespace {

// Lengths below this count as zero (axes that meet, a flange on its axis); directions whose cross
// product is below it count as parallel. Both sit far above rounding and far below any real arm.
constexpr double kGeometric = 1e-9;

struct Line {
  Eigen::Vector3d point, direction;  ///< direction: unit
};

/// Rounding's traces taken out of a derived number, so that a table reads 90 deg and 0.39225 m
/// where the geometry says so (not 89.99999999999999 and 0.39225000000000004): lengths to 1e-12 m,
/// angles to 1e-9 deg. The FK moves by less than 1e-11 m per metre of reach.
double tidyLength(double metres) { return std::round(metres * 1e12) / 1e12; }
double tidyAngle(double radians) { return degToRad(std::round(radToDeg(radians) * 1e9) / 1e9); }

Eigen::Isometry3d tidy(const Eigen::Isometry3d& T) {
  const EulerAngles rpy = rpyFromRotation(T.linear());
  Eigen::Isometry3d tidied = Eigen::Isometry3d::Identity();
  tidied.linear() = rotationFromRpy(tidyAngle(rpy.first), tidyAngle(rpy.second), tidyAngle(rpy.third));
  tidied.translation() = T.translation().unaryExpr([](double x) { return tidyLength(x); });
  return tidied;
}

/// The same robot, with `info` (new visuals, base or tool), in its own primary description.
Robot rebuilt(const Robot& robot, Robot::Info info) {
  switch (robot.primary()) {
    case DescriptionKind::DenavitHartenberg: return Robot::fromDh(std::move(info), robot.joints(), *robot.dh());
    case DescriptionKind::ElementaryTransforms: return Robot::fromEts(std::move(info), robot.joints(), robot.ets());
    case DescriptionKind::Screws: break;
  }
  return Robot::fromScrews(std::move(info), robot.joints(), robot.screws());
}

Robot::Info infoOf(const Robot& robot) { return {robot.name(), robot.source(), robot.base(), robot.tool(), {}}; }

/// The link frames at q = 0, in the base frame both robots share.
FrameSet homeFrames(const Robot& robot) { return linkFrames(robot, Eigen::VectorXd::Zero(robot.dof())); }

/// `target` (built without visuals) with the visuals of `source`, re-expressed so that each stays
/// where it was (to the drawing's 1e-12 m): both robots' link frames are compared at q = 0.
Robot withVisualsOf(const Robot& source, const Robot& target) {
  const FrameSet from = homeFrames(source), to = homeFrames(target);
  Robot::Info info = infoOf(target);
  for (LinkVisual visual : source.visuals()) {
    const auto k = static_cast<std::size_t>(visual.link);
    visual.origin = tidy(to.link[k].inverse() * from.link[k] * visual.origin);
    info.visuals.push_back(visual);
  }
  return rebuilt(target, std::move(info));
}

/// The joint axes at q = 0 in frame 0, and the flange there.
std::vector<Line> homeAxes(const Robot& robot, Eigen::Isometry3d& flange) {
  const FrameSet home = homeFrames(robot);
  const Eigen::Isometry3d frame0_T_base = robot.base().inverse();
  std::vector<Line> axes;
  for (int i = 0; i < robot.dof(); ++i) {
    const Eigen::Isometry3d joint = frame0_T_base * home.joint[static_cast<std::size_t>(i)];
    axes.push_back(
        {joint.translation(), joint.linear().col(static_cast<int>(robot.links()[static_cast<std::size_t>(i)].axis))});
  }
  flange = frame0_T_base * home.link.back();
  return axes;
}

/// `v` made perpendicular to unit `z` and unit, or none when it lies along z.
std::optional<Eigen::Vector3d> perpendicularPart(const Eigen::Vector3d& v, const Eigen::Vector3d& z) {
  const Eigen::Vector3d p = v - v.dot(z) * z;
  if (p.norm() < kGeometric) return std::nullopt;
  return p.normalized();
}

/// The frame with origin `o`, z axis `z` and x axis `x` (both unit and perpendicular).
Eigen::Isometry3d frame(const Eigen::Vector3d& o, const Eigen::Vector3d& x, const Eigen::Vector3d& z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = z.cross(x);
  T.linear().col(2) = z;
  T.translation() = o;
  return T;
}

/// Builds the D-H frames one axis pair at a time, noting the free choices.
class CommonNormals {
 public:
  CommonNormals(const Robot& robot, DhSignRule rule) : robot_(robot), rule_(rule), axes_(homeAxes(robot, flange_)) {}

  DerivedRobot derive();

 private:
  Eigen::Isometry3d firstFrame();
  Eigen::Isometry3d nextFrame(std::size_t i, const Eigen::Isometry3d& previous);
  Eigen::Isometry3d lastFrame(const Eigen::Isometry3d& previous);
  static DhRow row(const Eigen::Isometry3d& previous, const Eigen::Isometry3d& next);
  void note(const std::string& text) { choices_.push_back(text); }
  /// Frame i's x along `x` or against it, as the sign rule says: against it when that keeps
  /// theta_i nearer 0 (x_{i-1} . x < 0), for ZeroOffsets.
  Eigen::Vector3d signed_x(const Eigen::Vector3d& x, const Eigen::Isometry3d& previous) const {
    return rule_ == DhSignRule::ZeroOffsets && previous.linear().col(0).dot(x) < -kGeometric ? Eigen::Vector3d(-x) : x;
  }

  const Robot& robot_;
  DhSignRule rule_;
  Eigen::Isometry3d flange_;
  std::vector<Line> axes_;
  std::vector<std::string> choices_;
};

Eigen::Isometry3d CommonNormals::firstFrame() {
  const Line& axis = axes_[0];
  const Eigen::Vector3d origin =
      axis.point - axis.point.dot(axis.direction) * axis.direction;  // nearest frame 0's origin
  std::optional<Eigen::Vector3d> x = perpendicularPart(Eigen::Vector3d::UnitX(), axis.direction);
  if (!x) x = perpendicularPart(Eigen::Vector3d::UnitY(), axis.direction);
  note(
      "frame 0: z0 along axis 1, its origin the point of axis 1 nearest the robot's frame 0, x0 the robot's frame-0 x "
      "made perpendicular to z0; the base takes the rest");
  return frame(origin, *x, axis.direction);
}

/// Frame i (1 <= i < n) on axis i+1, from frame i-1 on axis i.
Eigen::Isometry3d CommonNormals::nextFrame(std::size_t i, const Eigen::Isometry3d& previous) {
  const Eigen::Vector3d z_a = previous.linear().col(2), o_a = previous.translation();
  const Line& b = axes_[i];
  const Eigen::Vector3d cross = z_a.cross(b.direction);
  const std::string rows = "row " + std::to_string(i) + ": axes " + std::to_string(i) + " and " + std::to_string(i + 1);
  Eigen::Vector3d foot_a, foot_b;  // the common normal's ends on axis i and axis i+1
  if (cross.norm() > kGeometric) {
    // Closest points of two skew (or meeting) lines: the normal is perpendicular to both directions.
    const Eigen::Vector3d w = o_a - b.point;
    const double uv = z_a.dot(b.direction), denominator = 1.0 - uv * uv;
    const double s = (uv * b.direction.dot(w) - z_a.dot(w)) / denominator,
                 t = (b.direction.dot(w) - uv * z_a.dot(w)) / denominator;
    foot_a = o_a + s * z_a;
    foot_b = b.point + t * b.direction;
  } else {
    foot_a = o_a;  // parallel: any normal will do; the one through O_{i-1} makes d_i = 0
    foot_b = b.point + (o_a - b.point).dot(b.direction) * b.direction;
  }
  const Eigen::Vector3d normal = foot_b - foot_a;
  if (normal.norm() > kGeometric) {
    if (cross.norm() <= kGeometric)
      note(rows + " are parallel: x" + std::to_string(i) + " is their common normal through O" + std::to_string(i - 1) +
           " (d" + std::to_string(i) + " = 0)");
    return frame(foot_b, signed_x(normal.normalized(), previous), b.direction);
  }
  if (cross.norm() > kGeometric) {
    const Eigen::Vector3d x = signed_x(cross.normalized(), previous);
    note(rows + " meet: x" + std::to_string(i) + " = " + (x.dot(cross) < 0.0 ? "-" : "") + "z" + std::to_string(i - 1) +
         " x z" + std::to_string(i));
    return frame(foot_b, x, b.direction);
  }
  note(rows + " coincide: x" + std::to_string(i) + " = x" + std::to_string(i - 1) + " at q = 0");
  return frame(foot_b, *perpendicularPart(previous.linear().col(0), b.direction), b.direction);
}

/// Frame n at the flange, z_n along axis n.
Eigen::Isometry3d CommonNormals::lastFrame(const Eigen::Isometry3d& previous) {
  const Eigen::Vector3d z = previous.linear().col(2), o = previous.translation(), f = flange_.translation();
  const std::string n = std::to_string(axes_.size());
  if (const std::optional<Eigen::Vector3d> away = perpendicularPart(f - o, z)) {
    const Eigen::Vector3d x = signed_x(*away, previous);
    note("frame " + n + ": z" + n + " along axis " + n + ", its origin the flange's, x" + n +
         (x.dot(*away) < 0.0 ? " from the flange to axis " + n : " from axis " + n + " to the flange") +
         "; the tool takes the rest");
    return frame(f, x, z);
  }
  std::optional<Eigen::Vector3d> x = perpendicularPart(flange_.linear().col(0), z);
  if (!x) x = previous.linear().col(0);
  note("frame " + n + ": z" + n + " along axis " + n + ", its origin the flange's (on the axis), x" + n +
       " the flange's x made perpendicular to z" + n + "; the tool takes the rest");
  return frame(f, *x, z);
}

/// The row between two successive frames: x of `next` meets z of `previous` at a right angle.
DhRow CommonNormals::row(const Eigen::Isometry3d& previous, const Eigen::Isometry3d& next) {
  const Eigen::Vector3d x_a = previous.linear().col(0), z_a = previous.linear().col(2), x_b = next.linear().col(0),
                        z_b = next.linear().col(2);
  const Eigen::Vector3d foot_a = previous.translation() + (next.translation() - previous.translation()).dot(z_a) * z_a;
  DhRow r;
  r.d = (foot_a - previous.translation()).dot(z_a);
  r.theta = std::atan2(x_a.cross(x_b).dot(z_a), x_a.dot(x_b));
  r.a = (next.translation() - foot_a).dot(x_b);
  r.alpha = std::atan2(z_a.cross(z_b).dot(x_b), z_a.dot(z_b));
  return r;
}

DerivedRobot CommonNormals::derive() {
  const std::size_t n = axes_.size();
  std::vector<Eigen::Isometry3d> frames{firstFrame()};
  for (std::size_t i = 1; i < n; ++i) frames.push_back(nextFrame(i, frames.back()));
  frames.push_back(lastFrame(frames.back()));
  DhTable table{DhConvention::Standard, {}};
  for (std::size_t i = 0; i < n; ++i) {
    const DhRow r = row(frames[i], frames[i + 1]);
    table.rows.push_back({tidyLength(r.a), tidyAngle(r.alpha), tidyLength(r.d), tidyAngle(r.theta)});
  }
  Robot::Info info = infoOf(robot_);
  info.base = tidy(robot_.base() * frames[0]);
  info.tool = tidy(frames[n].inverse() * flange_ * robot_.tool());
  info.source = robot_.source() + " (D-H table derived by Kinelab)";
  const Robot bare = Robot::fromDh(info, robot_.joints(), std::move(table));
  return {withVisualsOf(robot_, bare), std::move(choices_)};
}

}  // namespace

DerivedRobot derivedDhRobot(const Robot& robot, DhConvention convention, DhSignRule rule) {
  DerivedRobot derived = CommonNormals(robot, rule).derive();
  if (rule == DhSignRule::ZeroOffsets)
    derived.choices.push_back(
        "each x_i points the way that keeps theta_i's offset at 0 where the zero pose allows (a "
        "may be negative: the rule of UR's and many datasheets' tables)");
  if (convention == DhConvention::Modified) {
    derived.robot = withOtherDhConvention(derived.robot);
    derived.choices.push_back(
        "the modified table is the standard one above, each a and alpha moved one row down (Craig's layout)");
  }
  return derived;
}

DerivedRobot withPrimaryDescription(const Robot& robot, DescriptionKind kind, DhConvention convention,
                                    DhSignRule rule) {
  switch (kind) {
    case DescriptionKind::DenavitHartenberg:
      if (robot.dh() && robot.dh()->convention == convention) return {robot, {}};
      if (robot.dh()) return {withOtherDhConvention(robot), {}};
      return derivedDhRobot(robot, convention, rule);
    case DescriptionKind::ElementaryTransforms:
      return {withVisualsOf(robot, Robot::fromEts(infoOf(robot), robot.joints(), robot.ets())), {}};
    case DescriptionKind::Screws: break;
  }
  return {withVisualsOf(robot, Robot::fromScrews(infoOf(robot), robot.joints(), robot.screws())), {}};
}

}  // namespace kinelab
