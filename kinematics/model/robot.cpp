// The immutable description of a serial robot and the conversions between its descriptions.
#include "robot.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "angles.hpp"
#include "number_range.hpp"
#include "rigid_transform.hpp"

namespace kinelab {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument(what); }

/// Runs `check` and names the part at fault when it throws: a RobotError of the same message.
template <class Check>
void checkPart(RobotError::Part part, int index, Check check) {
  try {
    check();
  } catch (const RobotError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw RobotError(e.what(), part, index);
  }
}

std::string jointLabel(const std::vector<Joint>& joints, int i) {
  std::ostringstream out;
  out << "joint " << (i + 1);
  if (i < static_cast<int>(joints.size()) && !joints[i].name.empty()) out << " (" << joints[i].name << ")";
  return out.str();
}

void checkTransform(const Eigen::Isometry3d& T, const std::string& what) {
  if (!T.matrix().allFinite()) fail(what + ": transform has a non-finite entry (NaN or infinity)");
  for (int k = 0; k < 3; ++k) checkInRange(ranges::kLength, T.translation()[k], what + ": translation " + "xyz"[k]);
  const std::string defect = rotationDefect(T.linear());
  if (!defect.empty()) fail(what + ": " + defect);
  const Eigen::RowVector4d last_row = T.matrix().row(3);
  if ((last_row - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-12)
    fail(what + ": last row of the homogeneous transform must be [0 0 0 1]");
}

void checkJoints(const std::vector<Joint>& joints) {
  if (joints.empty()) fail("robot has zero joints; a serial chain needs at least one");
  if (joints.size() > static_cast<std::size_t>(kMaxJoints))
    fail("robot has " + std::to_string(joints.size()) + " joints; at most " + std::to_string(kMaxJoints) +
         " are supported");
  for (int i = 0; i < static_cast<int>(joints.size()); ++i) {
    const Joint& j = joints[i];
    checkPart(RobotError::Part::Joint, i, [&] {
      if (j.continuous && (!j.isRevolute() || j.lower != -kPi || j.upper != kPi))
        fail(jointLabel(joints, i) + ": a continuous joint is revolute, with the one turn [-pi, pi] as its range");
      if (!std::isfinite(j.lower) || !std::isfinite(j.upper))
        fail(jointLabel(joints, i) + ": limits must be finite numbers");
      const NumberRange& range = j.isRevolute() ? ranges::kAngle : ranges::kLength;
      checkInRange(range, j.lower, jointLabel(joints, i) + ": lower limit");
      checkInRange(range, j.upper, jointLabel(joints, i) + ": upper limit");
      if (j.lower > j.upper) {
        std::ostringstream out;
        out << jointLabel(joints, i) << ": lower limit " << j.lower << " > upper limit " << j.upper << ' ' << j.unit();
        if (j.isRevolute()) out << " (" << radToDeg(j.lower) << " > " << radToDeg(j.upper) << " deg)";
        fail(out.str());
      }
    });
  }
}

/// Standard: joint motion first, then the row's constant part. Modified: constant, motion, Tz(d).
ChainLink linkFromDhRow(DhConvention convention, const DhRow& row, JointType type) {
  ChainLink link;
  link.type = type;
  link.axis = Axis::Z;
  const bool revolute = type == JointType::Revolute;
  link.offset = revolute ? row.theta : row.d;
  if (convention == DhConvention::Standard) {
    link.after = (revolute ? translation(0, 0, row.d) : rotZ(row.theta)) * translation(row.a, 0, 0) * rotX(row.alpha);
  } else {
    link.before =
        rotX(row.alpha) * translation(row.a, 0, 0) * (revolute ? Eigen::Isometry3d::Identity() : rotZ(row.theta));
    link.after = revolute ? translation(0, 0, row.d) : Eigen::Isometry3d::Identity();
  }
  return link;
}

/// Elementary factors of one D-H row (the same products as dhTransform, written as an ETS).
void appendDhRow(ElementaryTransformSequence& ets, DhConvention convention, const DhRow& row, JointType type,
                 int joint) {
  const bool revolute = type == JointType::Revolute;
  auto add = [&](bool rotation, Axis axis, double value, bool is_joint) {
    if (value != 0.0 || is_joint) ets.push_back({rotation, axis, value, is_joint ? joint : -1});
  };
  if (convention == DhConvention::Modified) {
    add(true, Axis::X, row.alpha, false);
    add(false, Axis::X, row.a, false);
  }
  add(true, Axis::Z, row.theta, revolute);
  add(false, Axis::Z, row.d, !revolute);
  if (convention == DhConvention::Standard) {
    add(false, Axis::X, row.a, false);
    add(true, Axis::X, row.alpha, false);
  }
}

}  // namespace

Robot::Robot(Info info, std::vector<Joint> joints, DescriptionKind primary)
    : info_(std::move(info)), joints_(std::move(joints)), primary_(primary) {
  checkJoints(joints_);
  checkTransform(info_.base, "base");
  checkTransform(info_.tool, "tool");
  for (std::size_t v = 0; v < info_.visuals.size(); ++v) {
    const LinkVisual& visual = info_.visuals[v];
    const std::string what = "visual " + std::to_string(v + 1) + " (" + visual.label() + ")";
    if (visual.link < 0 || visual.link > static_cast<int>(joints_.size()))
      fail(what + ": link " + std::to_string(visual.link) + " outside 0.." + std::to_string(joints_.size()));
    checkTransform(visual.origin, what + " origin");
    if (!visual.scale.allFinite() || (visual.scale.array() <= 0.0).any()) fail(what + ": scale must be positive");
  }
}

Robot Robot::fromDh(Info info, std::vector<Joint> joints, DhTable table) {
  Robot robot(std::move(info), std::move(joints), DescriptionKind::DenavitHartenberg);
  if (table.rows.size() != robot.joints_.size()) {
    std::ostringstream out;
    out << "D-H table has " << table.rows.size() << " rows for " << robot.joints_.size() << " joints";
    fail(out.str());
  }
  for (int i = 0; i < robot.dof(); ++i) {
    const DhRow& r = table.rows[i];
    checkPart(RobotError::Part::DhRow, i, [&] {
      if (!std::isfinite(r.a) || !std::isfinite(r.alpha) || !std::isfinite(r.d) || !std::isfinite(r.theta))
        fail("D-H row " + std::to_string(i + 1) + ": a, alpha, d and theta must be finite numbers");
      const std::string row = "D-H row " + std::to_string(i + 1) + ": ";
      checkInRange(ranges::kLength, r.a, row + "a");
      checkInRange(ranges::kLength, r.d, row + "d");
      checkInRange(ranges::kAngle, r.alpha, row + "alpha");
      checkInRange(ranges::kAngle, r.theta, row + "theta");
    });
    robot.links_.push_back(linkFromDhRow(table.convention, r, robot.joints_[i].type));
    appendDhRow(robot.ets_, table.convention, r, robot.joints_[i].type, i);
  }
  robot.dh_ = std::move(table);
  robot.deriveScrewsFromLinks();
  return std::move(robot.finish());
}

Robot Robot::fromEts(Info info, std::vector<Joint> joints, ElementaryTransformSequence ets) {
  Robot robot(std::move(info), std::move(joints), DescriptionKind::ElementaryTransforms);
  // Constants accumulate into the next joint's `before`; trailing ones into the last link's `after`.
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();
  int next_joint = 0;
  for (std::size_t k = 0; k < ets.size(); ++k) {
    const ElementaryTransform& e = ets[k];
    checkPart(RobotError::Part::Transform, static_cast<int>(k), [&] {
      if (!std::isfinite(e.value)) fail("elementary transform " + std::to_string(k + 1) + ": value must be finite");
      checkInRange(e.rotation ? ranges::kAngle : ranges::kLength, e.value,
                   "elementary transform " + std::to_string(k + 1) + ": value");
    });
    if (!e.isJoint()) {
      pending = pending * e.transform();
      continue;
    }
    if (e.joint != next_joint) {
      std::ostringstream out;
      out << "elementary transform " << (k + 1) << ": expected the variable of "
          << jointLabel(robot.joints_, next_joint) << " next (each joint once, in order)";
      throw RobotError(out.str(), RobotError::Part::Transform, static_cast<int>(k));
    }
    const Joint& joint = robot.joints_[next_joint];
    if (e.rotation != joint.isRevolute())
      throw RobotError("elementary transform " + std::to_string(k + 1) + ": " + jointLabel(robot.joints_, next_joint) +
                           " is " + jointTypeName(joint.type) + " but its factor is a " +
                           (e.rotation ? "rotation" : "translation"),
                       RobotError::Part::Transform, static_cast<int>(k));
    ChainLink link;
    link.before = pending;
    link.axis = e.axis;
    link.type = joint.type;
    link.offset = e.value;
    robot.links_.push_back(link);
    pending = Eigen::Isometry3d::Identity();
    ++next_joint;
  }
  if (next_joint != robot.dof()) {
    std::ostringstream out;
    out << "elementary transforms carry " << next_joint << " joint variables for " << robot.dof() << " joints";
    fail(out.str());
  }
  robot.links_.back().after = pending;
  robot.ets_ = std::move(ets);
  robot.deriveScrewsFromLinks();
  return std::move(robot.finish());
}

Robot Robot::fromScrews(Info info, std::vector<Joint> joints, ScrewModel screws) {
  Robot robot(std::move(info), std::move(joints), DescriptionKind::Screws);
  if (screws.axes.size() != robot.joints_.size()) {
    std::ostringstream out;
    out << "screw model has " << screws.axes.size() << " axes for " << robot.joints_.size() << " joints";
    fail(out.str());
  }
  checkTransform(screws.home, "screw home pose");
  // exp([S] q) = F Rz(q) F^-1 (or F Tz(q) F^-1), F a frame whose z axis is the screw axis.
  Eigen::Isometry3d previous_inverse = Eigen::Isometry3d::Identity();
  for (int i = 0; i < robot.dof(); ++i) {
    const Vector6d& S = screws.axes[i];
    const std::string what = "screw axis of " + jointLabel(robot.joints_, i);
    if (!S.allFinite()) fail(what + ": entries must be finite numbers");
    for (int k = 3; k < 6; ++k) checkInRange(ranges::kLength, S[k], what + ": v");
    const Eigen::Vector3d omega = S.head<3>(), v = S.tail<3>();
    Eigen::Vector3d direction, point = Eigen::Vector3d::Zero();
    if (robot.joints_[i].isRevolute()) {
      if (std::abs(omega.norm() - 1.0) > 1e-9) fail(what + ": a revolute joint needs a unit omega");
      if (std::abs(omega.dot(v)) > 1e-9) fail(what + ": omega . v must be 0 (a revolute joint has zero pitch)");
      direction = omega;
      point = omega.cross(v);  // the axis point nearest the origin
    } else {
      if (omega.norm() > 1e-12) fail(what + ": a prismatic joint needs omega = 0");
      if (std::abs(v.norm() - 1.0) > 1e-9) fail(what + ": a prismatic joint needs a unit v");
      direction = v;
    }
    Eigen::Isometry3d F = Eigen::Isometry3d::Identity();
    F.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), direction).toRotationMatrix();
    F.translation() = point;
    appendConstant(robot.ets_, previous_inverse * F);
    robot.ets_.push_back({robot.joints_[i].isRevolute(), Axis::Z, 0.0, i});
    ChainLink link;
    link.before = previous_inverse * F;
    link.type = robot.joints_[i].type;
    robot.links_.push_back(link);
    previous_inverse = F.inverse();
  }
  const Eigen::Isometry3d last = previous_inverse * screws.home;
  appendConstant(robot.ets_, last);
  robot.links_.back().after = last;
  robot.screws_ = std::move(screws);
  return std::move(robot.finish());
}

Robot&& Robot::finish() {
  folded_ = foldChain(links_, info_.base, info_.tool);
  return std::move(*this);
}

void Robot::deriveScrewsFromLinks() {
  // At q = 0 every joint axis is a line in frame 0: S = (z, -z x p) or (0, z).
  screws_.axes.clear();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (const ChainLink& link : links_) {
    T = T * link.before;
    const Eigen::Vector3d axis = T.linear().col(static_cast<int>(link.axis));
    Vector6d S;
    if (link.type == JointType::Revolute) {
      S << axis, -axis.cross(T.translation());
    } else {
      S << Eigen::Vector3d::Zero(), axis;
    }
    screws_.axes.push_back(S);
    T = T * jointMotion(link, link.offset) * link.after;
  }
  screws_.home = T;
}

std::vector<std::string> Robot::jointNames() const {
  std::vector<std::string> names;
  for (const Joint& j : joints_) names.push_back(j.name);
  return names;
}

Eigen::VectorXd Robot::midConfiguration() const {
  Eigen::VectorXd q(dof());
  for (int i = 0; i < dof(); ++i) q[i] = 0.5 * (joints_[i].lower + joints_[i].upper);
  return q;
}

void Robot::checkConfiguration(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  if (q.size() != dof()) {
    std::ostringstream out;
    out << name() << " has " << dof() << " joints but the configuration has " << q.size() << " values";
    fail(out.str());
  }
  for (int i = 0; i < dof(); ++i) {
    if (!std::isfinite(q[i])) fail(jointLabel(joints_, i) + ": joint value is not a finite number");
  }
}

}  // namespace kinelab
