// Robot files: every validation error names file, line and key; presets load with their sources.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "angles.hpp"
#include "forward_kinematics.hpp"
#include "robot_file.hpp"
#include "robot_file_writer.hpp"
#include "robot_library.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

// A valid two-joint robot; each test breaks one thing. Line numbers below refer to this text.
const std::string kValid = R"(name: test-arm
source: "unit test"
units: {angle: deg, length: m}
joints:
  - {name: q1, type: revolute, limits: [-90, 90]}
  - {name: d2, type: prismatic, limits: [0.1, 0.5]}
dh:
  convention: standard
  rows:
    - {a: 0.5, alpha: 0, d: 0}
    - {a: 0, alpha: 0, theta: 0}
tool:
  translation: [0, 0, 0.1]
)";

std::string replaced(const std::string& from, const std::string& to) { return replacedIn(kValid, from, to); }

/// The FileError message for `text`, or a failure when it loads.
std::string errorOf(const std::string& text) {
  return fileErrorOf([](const std::string& t, const std::string& f) { parseRobotFile(t, f); }, text, "test.yaml");
}

TEST(RobotFile, ValidFileLoads) {
  const Robot robot = parseRobotFile(kValid, "test.yaml");
  EXPECT_EQ(robot.name(), "test-arm");
  EXPECT_EQ(robot.dof(), 2);
  EXPECT_DOUBLE_EQ(robot.joints()[0].upper, kPi / 2);
  EXPECT_DOUBLE_EQ(robot.joints()[1].lower, 0.1);
}

TEST(RobotFile, UnknownKeyNamesTheKeyAndItsLine) {
  EXPECT_CONTAINS(errorOf(replaced("source:", "colour: red\nsource:")), "test.yaml:2: colour: unknown key");
  EXPECT_CONTAINS(errorOf(replaced("{a: 0.5, alpha: 0, d: 0}", "{a: 0.5, alpha: 0, d: 0, lenght: 3}")),
                  "test.yaml:10: dh.rows[0].lenght: unknown key");
}

TEST(RobotFile, MissingFieldsAreNamed) {
  EXPECT_CONTAINS(errorOf(replaced("units: {angle: deg, length: m}\n", "")), "units: missing (required)");
  EXPECT_CONTAINS(errorOf(replaced("{a: 0.5, alpha: 0, d: 0}", "{a: 0.5, alpha: 0}")),
                  "test.yaml:10: dh.rows[0].d: missing");
  EXPECT_CONTAINS(errorOf(replaced("type: prismatic, ", "")), "test.yaml:6: joints[1].type: missing");
}

TEST(RobotFile, NanAndInfinityAreRejected) {
  EXPECT_CONTAINS(errorOf(replaced("a: 0.5", "a: .nan")),
                  "test.yaml:10: dh.rows[0].a: must be a finite number, got '.nan'");
  EXPECT_CONTAINS(errorOf(replaced("[0.1, 0.5]", "[0.1, .inf]")), "joints[1].limits[1]: must be a finite number");
  EXPECT_CONTAINS(errorOf(replaced("a: 0.5", "a: half")), "dh.rows[0].a: expected a number, got 'half'");
}

TEST(RobotFile, ReversedLimitsAreRejected) {
  EXPECT_CONTAINS(errorOf(replaced("[0.1, 0.5]", "[0.5, 0.1]")),
                  "test.yaml:6: joints[1].limits: lower 0.5 > upper 0.1");
}

TEST(RobotFile, SeedEquation16IsRejectedAsAReflection) {
  // The seed's T_e^3 (eq. 1.6) at theta4 = 0: a 2-D rotation with -1 at (3,3), determinant -1.
  const std::string text = replaced("tool:\n  translation: [0, 0, 0.1]\n",
                                    "tool:\n  matrix: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1, 0], [0, 0, 0, 1]]\n");
  const std::string message = errorOf(text);
  EXPECT_CONTAINS(message, "test.yaml:13: tool.matrix: rotation is a reflection (determinant -1)");
  EXPECT_CONTAINS(message, "Rz(a)*Rx(180 deg)");
}

TEST(RobotFile, NonOrthonormalRotationIsRejected) {
  const std::string text = replaced("translation: [0, 0, 0.1]", "rotation: [[1, 0.2, 0], [0, 1, 0], [0, 0, 1]]");
  EXPECT_CONTAINS(errorOf(text), "tool.rotation: rotation is not orthonormal");
  EXPECT_CONTAINS(
      errorOf(replaced("translation: [0, 0, 0.1]", "matrix: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1]]")),
      "tool.matrix[3]: last row of a homogeneous transform must be [0, 0, 0, 1]");
}

TEST(RobotFile, ZeroJointsAreRejected) {
  std::string text = kValid;
  text = text.substr(0, text.find("joints:")) + "joints: []\nets: []\n";
  EXPECT_CONTAINS(errorOf(text), "test.yaml:4: joints: a robot needs at least one joint (zero joints given)");
}

TEST(RobotFile, StructuralMistakes) {
  EXPECT_CONTAINS(errorOf(replaced("    - {a: 0, alpha: 0, theta: 0}\n", "")), "dh.rows: has 1 rows for 2 joints");
  EXPECT_CONTAINS(errorOf(replaced("convention: standard", "convention: craig")),
                  "dh.convention: 'craig' is not one of: standard, modified");
  EXPECT_CONTAINS(errorOf(replaced("angle: deg", "angle: grad")), "units.angle: 'grad' is not one of: deg, rad");
  EXPECT_CONTAINS(errorOf(replaced("name: d2", "name: q1")), "joints[1].name: joint name 'q1' is used twice");
  EXPECT_CONTAINS(errorOf(replaced("{a: 0, alpha: 0, theta: 0}", "{a: 0, alpha: 0, d: 0.2}")),
                  "dh.rows[1].d: unknown key");
  EXPECT_CONTAINS(errorOf(kValid + "ets: [\"Rz(q1)\"]\n"),
                  "give exactly one kinematic description: dh, ets or screws (2 given)");
  EXPECT_CONTAINS(errorOf("name: [unclosed\n"), "test.yaml:");
  EXPECT_CONTAINS(errorOf("- just\n- a list\n"), "a robot file is a map");
  EXPECT_CONTAINS(errorOf(replaced("translation: [0, 0, 0.1]", "translation: [0, 0]")),
                  "tool.translation: expected a list of 3 numbers");
}

TEST(RobotFile, ElementaryTransformMistakes) {
  const std::string head = kValid.substr(0, kValid.find("dh:"));
  EXPECT_CONTAINS(errorOf(head + "ets: [\"Rz(q1)\", \"tx(0.5)\", \"tz(d9)\"]\n"),
                  "ets[2]: 'tz(d9)': no joint named 'd9'");
  EXPECT_CONTAINS(errorOf(head + "ets: [\"Rz(q1)\", \"Rw(3)\", \"tz(d2)\"]\n"),
                  "ets[1]: 'Rw(3)' is not an elementary transform");
  EXPECT_CONTAINS(errorOf(head + "ets: [\"Rz(q1)\", \"Rz(d2)\"]\n"),
                  "joint 2 (d2) is prismatic but its factor is a rotation");
  EXPECT_CONTAINS(errorOf(head + "ets: [\"tz(d2)\", \"Rz(q1)\"]\n"), "expected the variable of joint 1 (q1) next");
  EXPECT_CONTAINS(errorOf(head + "ets: [\"Rz(q1)\"]\n"), "elementary transforms carry 1 joint variables for 2 joints");
  const Robot ok = parseRobotFile(head + "ets: [\"Rz(q1 + 90)\", \"tx(0.5)\", \"tz(d2 - 0.05)\"]\n", "test.yaml");
  EXPECT_NEAR(ok.ets()[0].value, kPi / 2, 1e-15);
  EXPECT_NEAR(ok.ets()[2].value, -0.05, 1e-15);
}

TEST(RobotFile, ScrewMistakes) {
  const std::string head = kValid.substr(0, kValid.find("dh:"));
  const std::string home = "  home: {translation: [0.5, 0, 0]}\n";
  EXPECT_CONTAINS(errorOf(head + "screws:\n  axes: [[0, 0, 2, 0, 0, 0], [0, 0, 0, 0, 0, 1]]\n" + home),
                  "screws: screw axis of joint 1 (q1): a revolute joint needs a unit omega");
  EXPECT_CONTAINS(errorOf(head + "screws:\n  axes: [[0, 0, 1, 0, 0, 0.3], [0, 0, 0, 0, 0, 1]]\n" + home), "zero pitch");
  EXPECT_CONTAINS(errorOf(head + "screws:\n  axes: [[0, 0, 1, 0, 0, 0], [0, 0, 1, 0, 0, 0]]\n" + home),
                  "a prismatic joint needs omega = 0");
  EXPECT_CONTAINS(errorOf(head + "screws:\n  axes: [[0, 0, 1, 0, 0, 0]]\n" + home),
                  "screws.axes: has 1 screw axes for 2 joints");
}

TEST(RobotFile, LengthsInMillimetresAndAnglesInRadians) {
  std::string text = replaced("units: {angle: deg, length: m}", "units: {angle: rad, length: mm}");
  text = replaced("[-90, 90]", "[-1.5, 1.5]").replace(0, 0, "");
  text =
      "name: mm-arm\nunits: {angle: rad, length: mm}\njoints:\n  - {name: q1, type: revolute, limits: [-1.5, 1.5]}\n"
      "dh:\n  convention: standard\n  rows:\n    - {a: 500, alpha: 0, d: 0}\n";
  const Robot robot = parseRobotFile(text, "mm.yaml");
  EXPECT_DOUBLE_EQ(robot.joints()[0].upper, 1.5);
  EXPECT_TRUE(matricesNear(forwardKinematics(robot, Eigen::VectorXd::Zero(1)).translation(), Eigen::Vector3d(0.5, 0, 0),
                           1e-15));
}

TEST(RobotFile, MissingFileAndUnknownPresetSayWhat) {
  try {
    loadRobotFile("/nonexistent/robot.yaml");
    FAIL();
  } catch (const FileError& e) {
    EXPECT_CONTAINS(e.what(), "/nonexistent/robot.yaml: cannot open the file for reading");
  }
  try {
    loadRobot("no-such-robot");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_CONTAINS(
        e.what(),
        "no robot file or preset named 'no-such-robot' (presets: panda, planar-2r, puma560, seed-scara, stanford)");
  }
}

TEST(RobotFile, EveryPresetStatesItsSource) {
  for (const char* name : kPresets) {
    const Robot robot = loadRobot(name);
    EXPECT_EQ(robot.name(), name);
    EXPECT_FALSE(robot.source().empty()) << name;
  }
  EXPECT_EQ(loadRobot("panda").dh()->convention, DhConvention::Modified);
  EXPECT_EQ(loadRobot("panda").dof(), 7);
}

TEST(RobotFile, NumbersOutsideTheDocumentedRangesAreRefusedWhereTheyAre) {
  // 1e300 m links made FK overflow to infinity and the Jacobian's SVD return NaN.
  EXPECT_CONTAINS(errorOf(replaced("a: 0.5", "a: 1e300")),
                  "test.yaml:10: dh.rows[0].a: must lie in [-1000, 1000] m, got 1e+300 m");
  EXPECT_CONTAINS(errorOf(replaced("[0.1, 0.5]", "[0.1, 5000]")),
                  "test.yaml:6: joints[1].limits[1]: must lie in [-1000, 1000] m, got 5000 m");
  EXPECT_CONTAINS(errorOf(replaced("translation: [0, 0, 0.1]", "translation: [0, 0, 2000]")),
                  "test.yaml:13: tool.translation[2]: must lie in [-1000, 1000] m, got 2000 m");
  // In millimetres the range is still 1000 m: 2e6 mm is 2000 m.
  const std::string mm = replacedIn(replaced("length: m", "length: mm"), "a: 0.5", "a: 2e6");
  EXPECT_CONTAINS(errorOf(mm), "dh.rows[0].a: must lie in [-1000, 1000] m, got 2000 m");
}

TEST(RobotFile, KeysGivenTwiceAreRefusedWithBothLines) {
  EXPECT_CONTAINS(errorOf(replaced("{a: 0.5, alpha: 0, d: 0}", "{a: 0.5, alpha: 0, d: 0, a: 0.7}")),
                  "test.yaml:10: dh.rows[0].a: given twice in one map (first at line 10); keep one");
  EXPECT_CONTAINS(errorOf(replaced("tool:\n", "units: {angle: rad, length: m}\ntool:\n")),
                  "test.yaml:12: units: given twice in one map (first at line 3); keep one");
}

TEST(RobotModel, FactoriesRefuseNumbersOutsideTheDocumentedRanges) {
  // The app's Robot panel builds robots without a file: the same ranges hold there.
  const std::vector<Joint> joints{Joint{"q", JointType::Revolute, -1.0, 1.0}};
  EXPECT_EQ(invalidArgumentMessage([&] {
              Robot::fromDh({}, joints, DhTable{DhConvention::Standard, {DhRow{2000.0, 0, 0, 0}}});
            }),
            "D-H row 1: a must lie in [-1000, 1000] m, got 2000 m");
  EXPECT_EQ(
      invalidArgumentMessage([&] {
        Robot::fromDh({}, {Joint{"q", JointType::Revolute, -1e4, 1.0}}, DhTable{DhConvention::Standard, {DhRow{}}});
      }),
      "joint 1 (q): lower limit must lie in [-1000, 1000] rad, got -10000 rad");
  EXPECT_EQ(invalidArgumentMessage([&] {
              Robot::fromEts({}, joints, {{false, Axis::X, 1e4, -1}, {true, Axis::Z, 0.0, 0}});
            }),
            "elementary transform 1: value must lie in [-1000, 1000] m, got 10000 m");
}

TEST(RobotModel, FactoriesValidateWithoutAFile) {
  Robot::Info info;
  info.name = "direct";
  DhTable table{DhConvention::Standard, {DhRow{}}};
  EXPECT_THROW(Robot::fromDh(info, {}, table), std::invalid_argument);
  EXPECT_THROW(Robot::fromDh(info, {Joint{"q", JointType::Revolute, 1.0, -1.0}}, table), std::invalid_argument);
  info.tool.linear() = Eigen::Vector3d(1, 1, -1).asDiagonal();
  EXPECT_THROW(Robot::fromDh(info, {Joint{"q", JointType::Revolute, -1.0, 1.0}}, table), std::invalid_argument);
}

TEST(RobotFileWriter, SavedRobotsReadBackTheSame) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "kinelab-saved";
  std::filesystem::create_directories(folder);
  std::mt19937_64 rng(5);
  for (const char* preset : {"seed-scara", "puma560", "stanford", "panda", "planar-2r"}) {
    const Robot robot = loadRobot(preset);
    const std::string path = (folder / (std::string(preset) + ".yaml")).string();
    saveRobotFile(robot, path);
    const Robot back = loadRobotFile(path);
    ASSERT_EQ(back.dof(), robot.dof());
    EXPECT_EQ(back.visuals().size(), robot.visuals().size());
    for (int k = 0; k < 100; ++k) {
      const Eigen::VectorXd q = randomConfiguration(robot, rng);
      EXPECT_TRUE(matricesNear(forwardKinematics(back, q).matrix(), forwardKinematics(robot, q).matrix(), 1e-12))
          << preset;
    }
    for (int j = 0; j < robot.dof(); ++j) EXPECT_NEAR(back.joints()[j].upper, robot.joints()[j].upper, 1e-12) << preset;
  }
}

TEST(RobotFileWriter, EtsAndScrewRobotsReadBackInTheirOwnDescription) {
  std::mt19937_64 rng(6);
  for (const char* file : {"seed-scara-ets.yaml", "seed-scara-screws.yaml"}) {
    const Robot robot = loadRobotFile(dataFile(file));
    const Robot back = parseRobotFile(robotFileText(robot, "."), "written.yaml");
    EXPECT_EQ(back.primary(), robot.primary()) << file;
    EXPECT_EQ(back.ets().size(), robot.ets().size()) << file;
    for (int k = 0; k < 100; ++k) {
      const Eigen::VectorXd q = randomConfiguration(robot, rng);
      // 1e-12: degrees written with every digit convert back to rad within a few ulps.
      EXPECT_TRUE(matricesNear(forwardKinematics(back, q).matrix(), forwardKinematics(robot, q).matrix(), 1e-12))
          << file;
    }
  }
}

TEST(RobotFileWriter, NamesWithYamlsSpecialCharactersReadBackExactly) {
  const Robot seed = loadRobot("seed-scara");
  Robot::Info info{"arm: \"quoted\" # not a comment\nsecond line", "a\\b\tc", seed.base(), seed.tool(), {}};
  const Robot robot = Robot::fromDh(info, seed.joints(), *seed.dh());
  const Robot back = parseRobotFile(robotFileText(robot, "."), "written.yaml");
  EXPECT_EQ(back.name(), robot.name());
  EXPECT_EQ(back.source(), robot.source());
}

TEST(RobotFile, AContinuousJointHasNoLimitsAndReadsBackAsOne) {
  const Robot robot = parseRobotFile(
      replaced("{name: q1, type: revolute, limits: [-90, 90]}", "{name: q1, type: continuous}"), "test.yaml");
  EXPECT_TRUE(robot.joints()[0].continuous);
  EXPECT_TRUE(robot.joints()[0].withinLimits(7.0));
  EXPECT_FALSE(robot.joints()[1].continuous);
  const Robot back = parseRobotFile(robotFileText(robot, "."), "written.yaml");
  EXPECT_TRUE(back.joints()[0].continuous);
  EXPECT_CONTAINS(errorOf(replaced("{name: q1, type: revolute, limits: [-90, 90]}",
                                   "{name: q1, type: continuous, limits: [-90, 90]}")),
                  "test.yaml:5: joints[0].limits: a continuous joint has no limits");
  EXPECT_CONTAINS(errorOf(replaced("type: revolute", "type: hinge")), "revolute, prismatic, continuous");
  Joint sliding = Joint::unlimited("d");
  sliding.type = JointType::Prismatic;
  EXPECT_CONTAINS(invalidArgumentMessage([&] {
                    Robot::fromDh({}, {sliding}, DhTable{DhConvention::Standard, {DhRow{}}});
                  }),
                  "joint 1 (d): a continuous joint is revolute");
}

TEST(RobotFile, PrimitiveVisualsReadBackTheirSizes) {
  const std::string text =
      kValid +
      "visuals:\n  - {link: 0, cylinder: [0.1, 0.3], colour: [1, 0, 0]}\n  - {link: 1, box: [0.5, 0.1, 0.05]}\n"
      "  - {link: 2, sphere: 0.04, origin: {translation: [0, 0, 0.1]}}\n";
  const Robot robot = parseRobotFile(text, "test.yaml");
  ASSERT_EQ(robot.visuals().size(), 3u);
  EXPECT_EQ(robot.visuals()[0].shape, VisualShape::Cylinder);
  EXPECT_TRUE(matricesNear(robot.visuals()[0].scale, Eigen::Vector3d(0.1, 0.1, 0.3), 0.0));
  EXPECT_TRUE(matricesNear(robot.visuals()[1].scale, Eigen::Vector3d(0.5, 0.1, 0.05), 0.0));
  EXPECT_TRUE(matricesNear(robot.visuals()[2].scale, Eigen::Vector3d::Constant(0.04), 0.0));
  const Robot back = parseRobotFile(robotFileText(robot, "."), "written.yaml");
  ASSERT_EQ(back.visuals().size(), 3u);
  for (std::size_t v = 0; v < 3; ++v) {
    EXPECT_EQ(back.visuals()[v].shape, robot.visuals()[v].shape);
    EXPECT_TRUE(matricesNear(back.visuals()[v].scale, robot.visuals()[v].scale, 0.0));
    EXPECT_TRUE(matricesNear(back.visuals()[v].origin.matrix(), robot.visuals()[v].origin.matrix(), 1e-15));
  }
  EXPECT_CONTAINS(errorOf(kValid + "visuals:\n  - {link: 0, box: [1, 1, 1], sphere: 1}\n"),
                  "test.yaml:15: visuals[0]: a visual needs exactly one of mesh, box, cylinder or sphere");
  EXPECT_CONTAINS(errorOf(kValid + "visuals:\n  - {link: 0, sphere: 0}\n"),
                  "visuals[0].sphere: a sphere's dimensions must be positive");
  EXPECT_CONTAINS(errorOf(kValid + "visuals:\n  - {link: 0, sphere: 1, scale: 2}\n"),
                  "visuals[0].scale: scale is for meshes");
}

}  // namespace
}  // namespace kinelab::test
