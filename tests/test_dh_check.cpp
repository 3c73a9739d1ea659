// The D-H checker against hand-made student tables: one wrong parameter in each row of the Puma,
// the Stanford arm and the seed SCARA; equivalent tables (x flipped, UR-style negative a); a base
// turned 180°; the other convention; a joint typed R for P; a joint turning the other way.
#include <gtest/gtest.h>

#include "angles.hpp"
#include "description_conversion.hpp"
#include "dh_check.hpp"
#include "dh_conversion.hpp"
#include "robot_library.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

/// The robot's own table, changed by `edit`, as a student's file without base or tool.
StudentTable student(const Robot& robot, const std::function<void(DhTable&)>& edit = nullptr,
                     std::vector<Joint> joints = {}) {
  DhTable table = *robot.dh();
  if (edit) edit(table);
  Robot::Info info{"student", "", robot.base(), robot.tool(), {}};
  return {Robot::fromDh(info, joints.empty() ? robot.joints() : std::move(joints), table), false, false};
}

std::string describe(const DhCheckResult& r) {
  return r.message + " [row " + (r.first_wrong_row ? std::to_string(*r.first_wrong_row) : "none") + ", " +
         (r.parameter ? kDhCheckParameterNames.name(*r.parameter) : "none") + "]";
}

TEST(DhCheck, TheRobotsOwnTableIsCorrectAndNotDifferent) {
  for (const char* name : {"puma560", "stanford", "seed-scara"}) {
    const Robot robot = loadRobot(name);
    const DhCheckResult r = checkDhTable(student(robot), robot);
    EXPECT_TRUE(r.correct) << name << ": " << describe(r);
    EXPECT_FALSE(r.equivalent_but_different) << name;
    EXPECT_FALSE(r.first_wrong_row.has_value());
    EXPECT_CONTAINS(r.message, "correct: your table is the robot's");
  }
}

/// Which parameter a change of `field` in a row is, for that row's joint type.
DhCheckParameter parameterOf(int field, bool revolute) {
  if (field == 0) return DhCheckParameter::A;
  if (field == 1) return DhCheckParameter::Alpha;
  if (field == 2) return revolute ? DhCheckParameter::D : DhCheckParameter::Offset;
  return revolute ? DhCheckParameter::Offset : DhCheckParameter::Theta;
}

// Each of a, alpha, d, theta wrong in turn in each row. The first frame that no valid choice gives
// is the changed row's, with that parameter, except where the change is itself a valid choice: d
// of a row whose axes are parallel only slides its frame, theta of a row whose axes coincide only
// turns it, and a later row is named, with the same kind of parameter.
TEST(DhCheck, OneWrongParameterInEachRowNamesTheRowAndTheParameter) {
  for (const char* name : {"puma560", "stanford", "seed-scara"}) {
    const Robot robot = loadRobot(name);
    const int n = robot.dof();
    for (int k = 0; k < n; ++k)
      for (int field = 0; field < 4; ++field) {
        const DhCheckResult r = checkDhTable(student(robot,
                                                     [&](DhTable& t) {
                                                       DhRow& row = t.rows[k];
                                                       double* values[] = {&row.a, &row.alpha, &row.d, &row.theta};
                                                       *values[field] += field % 2 ? degToRad(30.0) : 0.1;
                                                     }),
                                             robot);
        const std::string where = std::string(name) + " row " + std::to_string(k + 1) + " field " +
                                  std::to_string(field) + ": " + describe(r);
        ASSERT_FALSE(r.correct) << where;
        ASSERT_TRUE(r.first_wrong_row && r.parameter) << where;
        ASSERT_GE(*r.first_wrong_row, 1) << where;  // no base or tool in the file: the rows are wrong
        ASSERT_LE(*r.first_wrong_row, n) << where;
        if (*r.first_wrong_row > k + 1) {
          EXPECT_TRUE(field >= 2) << where;  // a slide along parallel axes, a turn about coincident ones
          EXPECT_EQ(*r.parameter, parameterOf(field, robot.joints()[*r.first_wrong_row - 1].isRevolute())) << where;
        } else {
          EXPECT_EQ(*r.first_wrong_row, k + 1) << where;
          EXPECT_EQ(*r.parameter, parameterOf(field, robot.joints()[k].isRevolute())) << where;
        }
      }
  }
}

TEST(DhCheck, TheMessageSaysWhyInWords) {
  const Robot robot = loadRobot("puma560");
  const DhCheckResult r = checkDhTable(student(robot, [](DhTable& t) { t.rows[2].alpha = 0.0; }), robot);
  ASSERT_EQ(r.first_wrong_row, 3) << describe(r);
  EXPECT_EQ(r.parameter, DhCheckParameter::Alpha);
  EXPECT_CONTAINS(r.message, "row 3, alpha: z2 and z3 (the axes of joints 3 and 4) are at -90° (alpha3 = -90°)");
  EXPECT_CONTAINS(r.message, "but your alpha3 = 0° makes z3 parallel to z2");
}

TEST(DhCheck, AFlippedXIsEquivalentAndSaidSo) {
  const Robot robot = loadRobot("puma560");
  // x2 the other way: row 2 turns 180° more with a and alpha negated, row 3 turns 180° less
  const DhCheckResult r = checkDhTable(student(robot,
                                               [](DhTable& t) {
                                                 t.rows[1].theta += kPi;
                                                 t.rows[1].a = -t.rows[1].a;
                                                 t.rows[1].alpha = -t.rows[1].alpha;
                                                 t.rows[2].theta -= kPi;
                                               }),
                                       robot);
  EXPECT_TRUE(r.correct) << describe(r);
  EXPECT_TRUE(r.equivalent_but_different);
  EXPECT_CONTAINS(r.message, "a2 = -0.4318 (the robot's 0.4318)");
  EXPECT_CONTAINS(r.message, "your x2 points the other way");
}

TEST(DhCheck, AUrStyleTableWithNegativeAIsEquivalentToTheUrdf) {
  const Robot urdf = loadRobot(std::string(KINELAB_TEST_DATA) + "/ur5-like.urdf");
  const Robot datasheet = derivedDhRobot(urdf, DhConvention::Standard, DhSignRule::ZeroOffsets).robot;
  StudentTable table{datasheet, true, true};
  const DhCheckResult r = checkDhTable(table, urdf);
  EXPECT_TRUE(r.correct) << describe(r);
  EXPECT_TRUE(r.equivalent_but_different) << describe(r);
  EXPECT_CONTAINS(r.reference, "derived by common normals");
}

TEST(DhCheck, ATableMadeForAFrame0Turned180DegreesIsNamedAsTheBaseWithItsFix) {
  const Robot robot = loadRobot("puma560");
  // the student's x0 the other way, no base given: their theta1 offset is 180° off the robot's
  const DhCheckResult r = checkDhTable(student(robot, [](DhTable& t) { t.rows[0].theta -= kPi; }), robot);
  EXPECT_EQ(r.first_wrong_row, 0) << describe(r);
  EXPECT_EQ(r.parameter, DhCheckParameter::Base);
  EXPECT_CONTAINS(r.message,
                  "your frame 0 is Rz(180°) from the robot's frame 0; with base Rz(180°) your table is correct");
}

TEST(DhCheck, AGivenBaseTurned180DegreesIsNamedWithTheRobotsOwn) {
  const Robot robot = loadRobot("puma560");
  StudentTable table = student(robot);
  Robot::Info info{"student", "", robot.base() * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()), robot.tool(), {}};
  table.robot = Robot::fromDh(info, robot.joints(), *robot.dh());
  table.has_base = true;
  const DhCheckResult r = checkDhTable(table, robot);
  EXPECT_EQ(r.first_wrong_row, 0) << describe(r);
  EXPECT_EQ(r.parameter, DhCheckParameter::Base);
  EXPECT_CONTAINS(r.message,
                  "your frame 0 is Rz(180°) from the robot's frame 0; with the robot's own base the identity");
}

TEST(DhCheck, AModifiedTableWrittenAsStandardIsRecognised) {
  const Robot robot = loadRobot("puma560");
  const Robot modified = withOtherDhConvention(robot);
  const DhCheckResult r =
      checkDhTable(student(modified, [](DhTable& t) { t.convention = DhConvention::Standard; }), robot);
  EXPECT_FALSE(r.correct);
  EXPECT_CONTAINS(r.message, "your table is a modified table written as standard") << describe(r);
}

TEST(DhCheck, AStandardTableWrittenAsModifiedIsRecognisedWhereItsLastRowHasLength) {
  // planar-2r's a2 = 0.5 m: moving its table to modified and back would push a2 into the tool
  const Robot robot = loadRobot("planar-2r");
  const DhCheckResult r =
      checkDhTable(student(robot, [](DhTable& t) { t.convention = DhConvention::Modified; }), robot);
  EXPECT_CONTAINS(r.message, "your table is a standard table written as modified") << describe(r);
}

// The Panda's own table is modified (Craig): alpha wrong in a row names that row (or, where the
// axes leave that frame free, a later one), with alpha.
TEST(DhCheck, AWrongAlphaInAModifiedTableNamesItsRow) {
  const Robot robot = loadRobot("panda");
  for (int k = 1; k < robot.dof(); ++k) {
    const DhCheckResult r = checkDhTable(student(robot, [&](DhTable& t) { t.rows[k].alpha += degToRad(30.0); }), robot);
    ASSERT_TRUE(r.first_wrong_row) << describe(r);
    EXPECT_GE(*r.first_wrong_row, k + 1) << describe(r);
    if (*r.first_wrong_row == k + 1) {
      EXPECT_EQ(r.parameter, DhCheckParameter::Alpha) << describe(r);
    }
  }
}

TEST(DhCheck, AJointTypedRForPIsNamed) {
  const Robot robot = loadRobot("stanford");
  std::vector<Joint> joints = robot.joints();
  joints[2].type = JointType::Revolute;
  joints[2].lower = -kPi;
  joints[2].upper = kPi;
  const DhCheckResult r = checkDhTable(student(robot, nullptr, joints), robot);
  EXPECT_EQ(r.first_wrong_row, 3) << describe(r);
  EXPECT_EQ(r.parameter, DhCheckParameter::Type);
  EXPECT_CONTAINS(r.message, "joint 3 is prismatic (it slides along its axis), but your table makes it revolute");
}

TEST(DhCheck, AJointTurningTheOtherWayIsNamed) {
  const Robot robot = loadRobot("puma560");
  // z2 flipped: alpha2 half a turn more, and row 3 seen from the flipped frame
  const DhCheckResult r = checkDhTable(student(robot,
                                               [](DhTable& t) {
                                                 t.rows[1].alpha += kPi;
                                                 t.rows[2].theta = -t.rows[2].theta;
                                                 t.rows[2].d = -t.rows[2].d;
                                                 t.rows[2].alpha += kPi;
                                               }),
                                       robot);
  EXPECT_EQ(r.first_wrong_row, 3) << describe(r);
  EXPECT_EQ(r.parameter, DhCheckParameter::Direction);
  EXPECT_CONTAINS(r.message, "joint 3 moves the other way in your table");
}

TEST(DhCheck, AStudentRobotWithoutATableIsRefused) {
  const Robot robot = loadRobot("puma560");
  const Robot ets = withPrimaryDescription(robot, DescriptionKind::ElementaryTransforms).robot;
  EXPECT_THROW(checkDhTable({ets, false, false}, robot), std::invalid_argument);
}

}  // namespace
}  // namespace kinelab::test
