// URDF out: every test robot written as URDF reads back with the same FK and picture, and Debian's
// check_urdf (liburdfdom-tools) accepts the file (skipped without it, outside CI); the round trips URDF -> D-H
// YAML, URDF -> URDF and D-H -> URDF -> D-H keep the FK.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "description_conversion.hpp"
#include "robot_comparison.hpp"
#include "robot_file.hpp"
#include "robot_file_writer.hpp"
#include "robot_library.hpp"
#include "text_file.hpp"
#include "urdf_file.hpp"
#include "urdf_file_writer.hpp"

namespace kinelab::test {
namespace {

namespace fs = std::filesystem;

/// "name.urdf" for a preset or a test file's path.
std::string fileName(const std::string& source, const char* extension) {
  return fs::path(source).stem().string() + extension;
}

std::vector<std::string> sources() {
  std::vector<std::string> names = presetNames();
  for (const char* file : {"seed-scara.urdf", "panda.urdf", "ur5-like.urdf", "seed-scara-screws.yaml"})
    names.push_back(dataFile(file));
  return names;
}

/// check_urdf's verdict on `path`: its exit status is 0 when urdfdom parses the file.
bool checkUrdfAccepts(const fs::path& path) {
  const std::string command =
      std::string("'") + KINELAB_CHECK_URDF + "' '" + path.string() + "' > '" + path.string() + ".check' 2>&1";
  return std::system(command.c_str()) == 0;
}

/// Each test writes into a folder of its own (ctest runs them side by side).
class UrdfWriterTest : public ::testing::Test {
 protected:
  void SetUp() override { fs::create_directories(kFolder); }
  void TearDown() override { fs::remove_all(kFolder); }
  const fs::path kFolder =
      fs::temp_directory_path() /
      ("kinelab-written-urdf-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
};

TEST_F(UrdfWriterTest, EveryRobotReadsBackTheSame) {
  for (const std::string& source : sources()) {
    const Robot robot = loadRobot(source);
    const fs::path path = kFolder / fileName(source, ".urdf");
    saveUrdfFile(robot, path.string());
    expectSameRobot(robot, loadUrdfFile(path.string()), source + " -> URDF");
  }
}

TEST_F(UrdfWriterTest, CheckUrdfAcceptsEveryWrittenRobot) {
  // Configure finds check_urdf (liburdfdom-tools); CI's configure fails without it, elsewhere this skips.
  if (std::string(KINELAB_CHECK_URDF).empty()) GTEST_SKIP() << "check_urdf is not installed (liburdfdom-tools)";
  for (const std::string& source : sources()) {
    const fs::path path = kFolder / fileName(source, ".urdf");
    saveUrdfFile(loadRobot(source), path.string());
    EXPECT_TRUE(checkUrdfAccepts(path)) << path << ":\n" << readTextFile(path.string() + ".check");
  }
}

TEST_F(UrdfWriterTest, RoundTripsKeepTheFk) {
  for (const char* file : {"ur5-like.urdf", "panda.urdf", "seed-scara.urdf"}) {
    const Robot urdf = loadRobot(dataFile(file));
    // URDF -> D-H YAML, both conventions.
    for (const DhConvention convention : {DhConvention::Standard, DhConvention::Modified}) {
      const fs::path yaml = kFolder / fileName(file, dhConventionName(convention));
      saveRobotFile(derivedDhRobot(urdf, convention).robot, yaml.string());
      const Robot back = loadRobotFile(yaml.string());
      EXPECT_EQ(back.dh()->convention, convention);
      expectSameRobot(urdf, back, std::string(file) + " -> D-H " + dhConventionName(convention));
    }
    // URDF -> URDF.
    const fs::path again = kFolder / fileName(file, ".again.urdf");
    saveUrdfFile(urdf, again.string());
    expectSameRobot(urdf, loadUrdfFile(again.string()), std::string(file) + " -> URDF");
  }
  // D-H -> URDF -> D-H: the preset's own table comes back from its URDF.
  for (const char* preset : {"seed-scara", "puma560", "stanford", "panda"}) {
    const Robot robot = loadRobot(preset);
    const fs::path urdf = kFolder / (std::string(preset) + ".urdf");
    saveUrdfFile(robot, urdf.string());
    const DerivedRobot back = derivedDhRobot(loadUrdfFile(urdf.string()), robot.dh()->convention);
    expectSameRobot(robot, back.robot, std::string(preset) + " -> URDF -> D-H");
  }
}

TEST_F(UrdfWriterTest, NamesAreEscapedAndAContinuousJointStaysOne) {
  const Robot seed = loadRobot("seed-scara");
  std::vector<Joint> joints = seed.joints();
  joints[0] = Joint::unlimited("shoulder \"&<1>\"");
  joints[3].name = "tool_joint";
  const Robot robot =
      Robot::fromDh({"arm <&> \"x\"", "test", seed.base(), seed.tool(), seed.visuals()}, joints, *seed.dh());
  const fs::path path = kFolder / "escaped.urdf";
  saveUrdfFile(robot, path.string());
  const Robot back = loadUrdfFile(path.string());
  EXPECT_EQ(back.name(), robot.name());
  EXPECT_EQ(back.joints()[0].name, joints[0].name);
  EXPECT_TRUE(back.joints()[0].continuous);
  expectSameRobot(robot, back, "escaped");
  if (std::string(KINELAB_CHECK_URDF).empty())
    GTEST_SKIP() << "check_urdf is not installed: the file was only read back";
  EXPECT_TRUE(checkUrdfAccepts(path)) << readTextFile(path.string() + ".check");
}

}  // namespace
}  // namespace kinelab::test
