// The D-H table checker: the whole pose first (correct, or equivalent with other free choices),
// then the wholesale mistakes it can name (a joint's type, the other convention, the base, the
// tool, a joint's direction), then frame by frame (dh_frame_check.cpp).
#include "dh_check.hpp"

#include <algorithm>
#include <functional>
#include <random>
#include <stdexcept>

#include "angles.hpp"
#include "description_conversion.hpp"
#include "dh_check_detail.hpp"
#include "dh_conversion.hpp"
#include "forward_kinematics.hpp"
#include "orientation.hpp"
#include "random_configuration.hpp"

namespace kinelab {
namespace dh_check {

Configurations samples(const Robot& robot) {
  // over a whole turn and at least a metre of slide: the kinematics do not depend on the limits,
  // and a joint whose limits leave it one value would let a wrong offset pass
  std::mt19937_64 rng(26);
  Configurations out;
  for (int i = 0; i < 1000; ++i) {
    Eigen::VectorXd q(robot.dof());
    for (int j = 0; j < robot.dof(); ++j) {
      const Joint& joint = robot.joints()[j];
      const double middle = 0.5 * (joint.lower + joint.upper), half = std::max(0.5, 0.5 * (joint.upper - joint.lower));
      q[j] = joint.isRevolute() ? kPi * (2.0 * uniform01(rng) - 1.0) : middle + half * (2.0 * uniform01(rng) - 1.0);
    }
    out.push_back(std::move(q));
  }
  return out;
}

double difference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

bool samePoses(const Robot& mine, const Robot& robot, const Configurations& qs, const QMap& map) {
  return std::all_of(qs.begin(), qs.end(), [&](const Eigen::VectorXd& q) {
    return difference(forwardKinematics(mine, map ? map(q) : q), forwardKinematics(robot, q)) < kPoseTolerance;
  });
}

std::vector<Eigen::Isometry3d> dhFrames(const Robot& robot, const Eigen::VectorXd& q) {
  const DhTable& table = *robot.dh();
  std::vector<Eigen::Isometry3d> frames{robot.base()};
  for (int k = 0; k < robot.dof(); ++k)
    frames.push_back(frames.back() * dhTransform(table.convention, table.rows[k], robot.joints()[k].type, q[k]));
  return frames;
}

DhCheckResult wrong(DhCheckResult out, int row, DhCheckParameter parameter, std::string message) {
  out.first_wrong_row = row;
  out.parameter = parameter;
  out.message = std::move(message);
  return out;
}

}  // namespace dh_check

namespace {

using namespace dh_check;

/// The robot's table in `convention`, and a sentence saying which it is.
std::pair<Robot, std::string> referenceTable(const Robot& robot, DhConvention convention) {
  const std::string name = dhConventionName(convention);
  if (robot.dh() && robot.dh()->convention == convention) return {robot, "its own " + name + " table"};
  if (robot.dh()) return {withOtherDhConvention(robot), "its own table, moved into the " + name + " convention"};
  return {derivedDhRobot(robot, convention).robot, "a " + name + " table derived by common normals (kinelab convert)"};
}

/// The student's table with the robot's frame 0 and flange-to-tool where the file gives none.
Robot studentRobot(const StudentTable& student, const Robot& reference, const DhTable& table) {
  Robot::Info info{student.robot.name(),
                   student.robot.source(),
                   student.has_base ? student.robot.base() : reference.base(),
                   student.has_tool ? student.robot.tool() : reference.tool(),
                   {}};
  return Robot::fromDh(std::move(info), student.robot.joints(), table);
}

std::optional<DhCheckResult> typeMistake(const DhCheckResult& out, const Robot& student, const Robot& robot) {
  const int n = robot.dof();
  if (student.dof() != n)
    return wrong(
        out, std::min(student.dof(), n) + 1, DhCheckParameter::Type,
        "your table has " + std::to_string(student.dof()) + " rows; the robot has " + std::to_string(n) + " joints");
  for (int k = 0; k < n; ++k) {
    const Joint& theirs = robot.joints()[k];
    if (student.joints()[k].type == theirs.type) continue;
    const std::string row = std::to_string(k + 1);
    return wrong(
        out, k + 1, DhCheckParameter::Type,
        "row " + row + ", type: joint " + row + " is " +
            (theirs.isRevolute() ? "revolute (it turns about its axis)" : "prismatic (it slides along its axis)") +
            ", but your table makes it " + (theirs.isRevolute() ? "prismatic" : "revolute"));
  }
  return std::nullopt;
}

/// "a2 = -0.4318 (the robot's 0.4318)" for each number of the row that differs, with what a sign
/// flip of a or alpha means.
std::string rowDifferences(DhConvention convention, int k, const DhRow& mine, const DhRow& theirs) {
  const bool standard = convention == DhConvention::Standard;
  const std::string own = std::to_string(k + 1), before = std::to_string(standard ? k + 1 : k);
  std::string text;
  auto add = [&](const std::string& name, const std::string& value, const std::string& robot_value) {
    text += (text.empty() ? "" : ", ") + name + " = " + value + " (the robot's " + robot_value + ")";
  };
  if (std::abs(mine.a - theirs.a) > kPoseTolerance) add("a" + before, valueText(mine.a), valueText(theirs.a));
  if (std::abs(wrapToPi(mine.alpha - theirs.alpha)) > kPoseTolerance)
    add("alpha" + before, degreesText(mine.alpha), degreesText(theirs.alpha));
  if (std::abs(mine.d - theirs.d) > kPoseTolerance) add("d" + own, valueText(mine.d), valueText(theirs.d));
  if (std::abs(wrapToPi(mine.theta - theirs.theta)) > kPoseTolerance)
    add("theta" + own, degreesText(mine.theta), degreesText(theirs.theta));
  const bool flipped = (std::abs(theirs.a) > kPoseTolerance && std::abs(mine.a + theirs.a) < kPoseTolerance) ||
                       (std::abs(wrapToPi(theirs.alpha)) > kPoseTolerance &&
                        std::abs(wrapToPi(mine.alpha + theirs.alpha)) < kPoseTolerance);
  if (flipped) text += " (your x" + before + " points the other way)";
  return text.empty() ? text : "row " + own + ": " + text;
}

DhCheckResult equivalence(DhCheckResult out, const Robot& mine, const Robot& reference) {
  out.correct = true;
  const DhTable& table = *mine.dh();
  std::string differences;
  for (int k = 0; k < mine.dof(); ++k) {
    const std::string row = rowDifferences(table.convention, k, table.rows[k], reference.dh()->rows[k]);
    if (!row.empty()) differences += (differences.empty() ? "" : "; ") + row;
  }
  if (difference(mine.base(), reference.base()) > kPoseTolerance)
    differences += (differences.empty() ? "" : "; ") + std::string("your base differs, and your table makes up for it");
  out.equivalent_but_different = !differences.empty();
  out.message = out.equivalent_but_different
                    ? "equivalent: the same tool pose at every q, with other free choices: " + differences
                    : "correct: your table is the robot's (" + out.reference + ")";
  return out;
}

/// The student's numbers read in the other convention, against the robot's own table in that
/// convention (from the robot itself: moving a table there and back would shift its end rows into
/// the base and the tool).
std::optional<DhCheckResult> otherConvention(const DhCheckResult& out, const StudentTable& student, const Robot& robot,
                                             const Configurations& qs) {
  DhTable other = *student.robot.dh();
  other.convention = other.convention == DhConvention::Standard ? DhConvention::Modified : DhConvention::Standard;
  auto [other_reference, ignored] = referenceTable(robot, other.convention);
  if (!samePoses(studentRobot(student, other_reference, other), other_reference, qs)) return std::nullopt;
  const std::string written = dhConventionName(student.robot.dh()->convention), is = dhConventionName(other.convention);
  return wrong(out, 1, DhCheckParameter::A,
               "your table is a " + is + " table written as " + written + ": read as " + is +
                   " it is correct (standard frame i sits on axis i+1, modified frame i on axis i, so a and alpha "
                   "sit one row apart)");
}

/// "Rz(180°)" for a turn about a coordinate axis, "the identity", else its translation and
/// roll-pitch-yaw.
std::string transformText(const Eigen::Isometry3d& T) {
  const Eigen::AngleAxisd turn(T.linear());
  const Eigen::Vector3d p = T.translation();
  const bool turned = std::abs(turn.angle()) > 1e-9;
  if (p.norm() < kPoseTolerance) {
    if (!turned) return "the identity";
    for (int axis = 0; axis < 3; ++axis)
      if (std::abs(std::abs(turn.axis()[axis]) - 1.0) < 1e-9)
        return std::string("R") + "xyz"[axis] + "(" + degreesText(turn.angle() * turn.axis()[axis]) + ")";
  }
  std::string text = "translation [" + valueText(p.x()) + ", " + valueText(p.y()) + ", " + valueText(p.z()) + "] m";
  if (!turned) return text;
  const EulerAngles rpy = rpyFromRotation(T.linear());
  return text + ", rpy [" + degreesText(rpy.first) + ", " + degreesText(rpy.second) + ", " + degreesText(rpy.third) +
         "]";
}

/// Whether T is a half turn about z, perhaps with a slide along it: frame 0 or the flange with its
/// x the other way, the free choice a table left without a base or tool may have made.
bool halfTurnAboutZ(const Eigen::Isometry3d& T) {
  const Eigen::Isometry3d half_turn(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()));
  return T.translation().head<2>().norm() < kPoseTolerance &&
         (T.linear() - half_turn.linear()).cwiseAbs().maxCoeff() < kPoseTolerance;
}

/// Whether frame 0's half turn is also row 1's theta offset: a revolute joint 1 whose row starts
/// with Rz(theta1) (standard, or modified with a0 = alpha0 = 0), and no slide along z.
bool offsetTurnsFrame0(const Robot& mine, const Eigen::Isometry3d& frame0) {
  const DhRow& first = mine.dh()->rows.front();
  const bool starts_with_theta = mine.dh()->convention == DhConvention::Standard ||
                                 (std::abs(first.a) < kPoseTolerance && std::abs(wrapToPi(first.alpha)) < 1e-9);
  return mine.joints().front().isRevolute() && starts_with_theta && std::abs(frame0.translation().z()) < kPoseTolerance;
}

/// "with base Rz(180°)", or the robot's own where that is the fix.
std::string fixText(const char* part, const Eigen::Isometry3d& fix, const Eigen::Isometry3d& robots) {
  return std::string("with ") + (difference(fix, robots) < kPoseTolerance ? "the robot's own " : "") + part + " " +
         transformText(fix);
}

/// The base or the tool, when a constant change of it alone makes the table correct: a base or tool
/// the file gives that is not the robot's, or, where it gives none, frame 0 or the flange turned
/// half a turn about z. (Any other difference at a part the file leaves out is the rows': the
/// frames name it. A half turn of frame 0 is also theta1's offset 180° off; both are said.)
std::optional<DhCheckResult> baseOrTool(const DhCheckResult& out, const StudentTable& student, const Robot& mine,
                                        const Robot& reference, const Configurations& qs) {
  const Eigen::VectorXd& q0 = qs.front();
  const Eigen::Isometry3d mine0 = forwardKinematics(mine, q0), theirs0 = forwardKinematics(reference, q0);
  auto everywhere = [&](const std::function<Eigen::Isometry3d(const Eigen::Isometry3d&)>& fixed) {
    return std::all_of(qs.begin(), qs.end(), [&](const Eigen::VectorXd& q) {
      return difference(fixed(forwardKinematics(mine, q)), forwardKinematics(reference, q)) < kPoseTolerance;
    });
  };
  const Eigen::Isometry3d base = (theirs0 * mine0.inverse()) * mine.base(),
                          tool = mine.tool() * (mine0.inverse() * theirs0);
  const Eigen::Isometry3d frame0 = reference.base().inverse() * base, flange = reference.tool() * tool.inverse();
  const bool base_suspect =
      student.has_base ? difference(mine.base(), reference.base()) > kPoseTolerance : halfTurnAboutZ(frame0);
  if (base_suspect && everywhere([&](const Eigen::Isometry3d& T) { return base * mine.base().inverse() * T; }))
    return wrong(
        out, 0, DhCheckParameter::Base,
        "your frame 0 is " + transformText(reference.base().inverse() * (student.has_base ? mine.base() : base)) +
            " from the robot's frame 0; " + fixText("base", base, reference.base()) + " your table is correct" +
            (student.has_base || !offsetTurnsFrame0(mine, frame0) ? "" : " (the same as theta1's offset 180° off)"));
  const bool tool_suspect =
      student.has_tool ? difference(mine.tool(), reference.tool()) > kPoseTolerance : halfTurnAboutZ(flange);
  if (tool_suspect && everywhere([&](const Eigen::Isometry3d& T) { return T * mine.tool().inverse() * tool; }))
    return wrong(out, mine.dof() + 1, DhCheckParameter::Tool,
                 "your tool is " + transformText(tool.inverse() * mine.tool()) + " from the robot's; " +
                     fixText("tool", tool, reference.tool()) + " your table is correct");
  return std::nullopt;
}

std::optional<DhCheckResult> direction(const DhCheckResult& out, const Robot& mine, const Robot& reference,
                                       const Configurations& qs) {
  for (int k = 0; k < mine.dof(); ++k) {
    const QMap reversed = [k](const Eigen::VectorXd& q) {
      Eigen::VectorXd turned = q;
      turned[k] = -q[k];
      return turned;
    };
    if (!samePoses(mine, reference, qs, reversed)) continue;
    const std::string row = std::to_string(k + 1);
    const bool standard = mine.dh()->convention == DhConvention::Standard;
    return wrong(out, k + 1, DhCheckParameter::Direction,
                 "row " + row + ", direction: joint " + row + " moves the other way in your table: your z" +
                     std::to_string(standard ? k : k + 1) + " points against the robot's axis " + row);
  }
  return std::nullopt;
}

}  // namespace

DhCheckResult checkDhTable(const StudentTable& student, const Robot& robot) {
  if (!student.robot.dh())
    throw std::invalid_argument("the student's robot " + student.robot.name() + " has no D-H table");
  const DhTable& table = *student.robot.dh();
  auto [reference, description] = referenceTable(robot, table.convention);
  DhCheckResult out;
  out.reference = description;
  if (auto type = typeMistake(out, student.robot, reference)) return *type;
  const Robot mine = studentRobot(student, reference, table);
  out.checked = std::make_shared<const Robot>(mine);
  const Configurations qs = samples(reference);
  if (samePoses(mine, reference, qs)) return equivalence(std::move(out), mine, reference);
  if (auto other = otherConvention(out, student, robot, qs)) return *other;
  if (auto ends = baseOrTool(out, student, mine, reference, qs)) return *ends;
  if (auto turned = direction(out, mine, reference, qs)) return *turned;
  return firstWrongFrame(std::move(out), mine, reference, qs);
}

}  // namespace kinelab
