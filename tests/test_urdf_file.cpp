// URDF files: each test arm's FK equals its preset (or its published D-H table) and a KDL chain
// built from its joint origins by a reader of the test's own, on 1000 configurations to 1e-10; bad
// files are refused with the file, the line and the element.
#include <gtest/gtest.h>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <tinyxml2.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "angles.hpp"
#include "forward_kinematics.hpp"
#include "robot_library.hpp"
#include "test_support.hpp"
#include "text_file.hpp"
#include "urdf_file.hpp"

namespace kinelab::test {
namespace {

// 1e-10 m and per matrix entry: both sides multiply a dozen transforms of order 1 m, so rounding
// stays near 1e-15; a wrong sign, axis or origin is off by far more.
constexpr double kSameFk = 1e-10;

KDL::Vector vectorAttribute(const tinyxml2::XMLElement* e, const char* name, KDL::Vector fallback) {
  if (!e || !e->Attribute(name)) return fallback;
  std::istringstream in(e->Attribute(name));
  double x, y, z;
  in >> x >> y >> z;
  return KDL::Vector(x, y, z);
}

/// The chain as kdl_parser builds it: per joint a segment whose joint turns about origin.M * axis
/// through origin.p and whose tip is the origin. Joints are taken in file order (the test files
/// list them root to tip).
KDL::Chain kdlChainFromUrdf(const std::string& path) {
  tinyxml2::XMLDocument document;
  EXPECT_EQ(document.LoadFile(path.c_str()), tinyxml2::XML_SUCCESS);
  KDL::Chain chain;
  for (const tinyxml2::XMLElement* j = document.RootElement()->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    const tinyxml2::XMLElement* origin = j->FirstChildElement("origin");
    const KDL::Vector xyz = vectorAttribute(origin, "xyz", KDL::Vector::Zero());
    const KDL::Vector rpy = vectorAttribute(origin, "rpy", KDL::Vector::Zero());
    const KDL::Frame frame(KDL::Rotation::RPY(rpy.x(), rpy.y(), rpy.z()), xyz);
    const std::string type = j->Attribute("type");
    const KDL::Vector axis = vectorAttribute(j->FirstChildElement("axis"), "xyz", KDL::Vector(1, 0, 0));
    if (type == "fixed")
      chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), frame));
    else
      chain.addSegment(KDL::Segment(KDL::Joint(j->Attribute("name"), frame.p, frame.M * axis,
                                               type == "prismatic" ? KDL::Joint::TransAxis : KDL::Joint::RotAxis),
                                    frame));
  }
  return chain;
}

Eigen::Matrix4d kdlPose(const KDL::Chain& chain, const Eigen::VectorXd& q) {
  KDL::ChainFkSolverPos_recursive solver(chain);
  KDL::JntArray joints(static_cast<unsigned>(q.size()));
  joints.data = q;
  KDL::Frame pose;
  EXPECT_GE(solver.JntToCart(joints, pose), 0);
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T(r, c) = pose.M(r, c);
    T(r, 3) = pose.p[r];
  }
  return T;
}

/// UR5's published standard D-H parameters, the table the ur5-like URDF is written from.
Robot ur5FromDh(const Robot& urdf) {
  DhTable table{DhConvention::Standard, {}};
  const double d[6] = {0.089159, 0, 0, 0.10915, 0.09465, 0.0823}, a[6] = {0, -0.425, -0.39225, 0, 0, 0};
  const double alpha[6] = {kPi / 2, 0, 0, kPi / 2, -kPi / 2, 0};
  for (int i = 0; i < 6; ++i) table.rows.push_back(DhRow{a[i], alpha[i], d[i], 0.0});
  Robot::Info info;
  info.name = "ur5 dh";
  return Robot::fromDh(info, urdf.joints(), table);
}

struct UrdfCase {
  const char* file;
  const char* reference;  ///< the preset it must equal, or "ur5-dh"
};

class UrdfArms : public ::testing::TestWithParam<UrdfCase> {};

TEST_P(UrdfArms, FkEqualsTheReferenceAndAKdlChainFromTheJointOrigins) {
  const std::string path = dataFile(GetParam().file);
  const Robot robot = loadRobot(path);
  const std::string reference_name = GetParam().reference;
  const Robot reference = reference_name == "ur5-dh" ? ur5FromDh(robot) : loadRobot(reference_name);
  ASSERT_EQ(robot.dof(), reference.dof());
  for (int j = 0; j < robot.dof(); ++j) {
    EXPECT_EQ(robot.joints()[j].type, reference.joints()[j].type) << j;
    EXPECT_NEAR(robot.joints()[j].lower, reference.joints()[j].lower, 1e-12) << j;
    EXPECT_NEAR(robot.joints()[j].upper, reference.joints()[j].upper, 1e-12) << j;
  }
  const KDL::Chain chain = kdlChainFromUrdf(path);
  ASSERT_EQ(static_cast<int>(chain.getNrOfJoints()), robot.dof());
  std::mt19937_64 rng(31);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::VectorXd q = randomConfiguration(robot, rng);
    const Eigen::Matrix4d T = forwardKinematics(robot, q).matrix();
    ASSERT_TRUE(matricesNear(T, forwardKinematics(reference, q).matrix(), kSameFk)) << "q = " << q.transpose();
    ASSERT_TRUE(matricesNear(T, kdlPose(chain, q), kSameFk)) << "q = " << q.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(TestData, UrdfArms,
                         ::testing::Values(UrdfCase{"seed-scara.urdf", "seed-scara"}, UrdfCase{"panda.urdf", "panda"},
                                           UrdfCase{"ur5-like.urdf", "ur5-dh"}));

const std::string kArm = R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base"/>
  <link name="upper"/>
  <link name="tip"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper"/><child link="tip"/>
    <origin xyz="0.4 0 0"/>
    <axis xyz="0 1 1"/>
    <limit lower="-2" upper="2"/>
  </joint>
</robot>
)";

std::string errorOf(const std::string& text) {
  return fileErrorOf([](const std::string& t, const std::string& f) { parseUrdf(t, f); }, text, "arm.urdf");
}
std::string replaced(const std::string& from, const std::string& to) { return replacedIn(kArm, from, to); }

TEST(UrdfFile, AnAxisAlongNoFrameAxisTurnsAboutItself) {
  const Robot robot = parseUrdf(kArm, "arm.urdf");
  EXPECT_EQ(robot.dof(), 2);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2);
  Eigen::VectorXd q(2);
  q << 0.0, 0.7;
  // The elbow turns the (empty) tip about (0, 1, 1)/sqrt 2 through (0.4, 0, 0.3): the tip frame turns, its origin
  // stays.
  const Eigen::Isometry3d at = forwardKinematics(robot, q), home = forwardKinematics(robot, zero);
  EXPECT_TRUE(matricesNear(at.translation(), home.translation(), 1e-15));
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0, 1, 1).normalized()).toRotationMatrix();
  EXPECT_TRUE(matricesNear(at.linear(), turn, 1e-14));
}

TEST(UrdfFile, BadFilesNameTheFileTheLineAndTheElement) {
  EXPECT_CONTAINS(errorOf(replaced("<parent link=\"upper\"/>", "<parent link=\"uper\"/>")),
                  "arm.urdf:13: joint 'elbow' parent: no link named 'uper'");
  EXPECT_CONTAINS(errorOf(replaced("<parent link=\"upper\"/><child link=\"tip\"/>", "<child link=\"tip\"/>")),
                  "arm.urdf:12: joint 'elbow': needs a <parent link=\"...\"/>");
  EXPECT_CONTAINS(errorOf(replaced("type=\"revolute\">\n    <parent link=\"upper\"",
                                   "type=\"hinge\">\n    <parent link=\"upper\"")),
                  "arm.urdf:12: joint 'elbow': unknown joint type 'hinge'");
  EXPECT_CONTAINS(errorOf(replaced("<axis xyz=\"0 1 1\"/>", "<axis xyz=\"0 1 1\"/><mimic joint=\"shoulder\"/>")),
                  "arm.urdf:15: joint 'elbow': a mimic joint is not supported");
  EXPECT_CONTAINS(errorOf(replaced("xyz=\"0.4 0 0\"", "xyz=\"0.4 nan 0\"")),
                  "arm.urdf:14: joint 'elbow' origin xyz: 'nan' is not a finite number");
  EXPECT_CONTAINS(errorOf(replaced("<axis xyz=\"0 1 1\"/>", "<axis xyz=\"0 0 0\"/>")),
                  "arm.urdf:15: joint 'elbow' axis: the axis is the zero vector");
  EXPECT_CONTAINS(errorOf(replaced("lower=\"-2\" upper=\"2\"", "lower=\"2\" upper=\"-2\"")),
                  "arm.urdf:16: joint 'elbow' limit: lower 2 > upper -2");
  EXPECT_CONTAINS(errorOf(replaced("<limit lower=\"-2\" upper=\"2\"/>", "")),
                  "joint 'elbow': a revolute joint needs <limit");
  EXPECT_CONTAINS(errorOf(replaced("type=\"revolute\">\n    <parent link=\"upper\"",
                                   "type=\"floating\">\n    <parent link=\"upper\"")),
                  "arm.urdf:12: joint 'elbow': a floating joint is not supported");
  // The tree: two roots, a loop, a link with two parents, several leaves.
  EXPECT_CONTAINS(errorOf(replaced("<link name=\"tip\"/>", "<link name=\"tip\"/>\n  <link name=\"stray\"/>")),
                  "robot: two or more root links ('base', 'stray'): a robot has one");
  EXPECT_CONTAINS(
      errorOf(replaced(
          "</robot>",
          "  <joint name=\"back\" type=\"fixed\"><parent link=\"tip\"/><child link=\"base\"/></joint>\n</robot>")),
      "every link has a parent joint: the joints make a loop");
  EXPECT_CONTAINS(
      errorOf(replaced(
          "</robot>",
          "  <joint name=\"again\" type=\"fixed\"><parent link=\"base\"/><child link=\"tip\"/></joint>\n</robot>")),
      "arm.urdf:18: joint 'again': link 'tip' already has a parent joint, 'elbow': not a tree");
  EXPECT_CONTAINS(errorOf(replaced("</robot>",
                                   "  <link name=\"tool\"/>\n  <joint name=\"t\" type=\"fixed\"><parent "
                                   "link=\"upper\"/><child link=\"tool\"/></joint>\n</robot>")),
                  "several leaf links ('tip', 'tool'): Kinelab reads one serial chain; pick its end with --tip LINK");
  EXPECT_CONTAINS(errorOf(replaced("<link name=\"base\"/>", "<link name=\"base\">")), "arm.urdf:");
  EXPECT_CONTAINS(errorOf(replaced("<link name=\"base\"/>", "<link name=\"base\">")), "not well-formed XML");
  EXPECT_CONTAINS(errorOf("<robt name=\"x\"/>"), "arm.urdf:1: a URDF file's root element is <robot>");
}

TEST(UrdfFile, AContinuousJointIsUnlimitedAndWraps) {
  const Robot robot = parseUrdf(
      replaced("type=\"revolute\">\n    <parent link=\"upper\"", "type=\"continuous\">\n    <parent link=\"upper\""),
      "arm.urdf");
  const Joint& elbow = robot.joints()[1];
  EXPECT_TRUE(elbow.continuous);
  EXPECT_EQ(elbow.lower, -kPi);
  EXPECT_EQ(elbow.upper, kPi);
  EXPECT_TRUE(elbow.withinLimits(25.0)) << "no limit to leave";
  EXPECT_FALSE(robot.joints()[0].continuous);
  Eigen::VectorXd q(2), turned(2);
  q << 0.2, 0.5;
  turned << 0.2, 0.5 + 2.0 * kPi;
  EXPECT_TRUE(matricesNear(forwardKinematics(robot, q).matrix(), forwardKinematics(robot, turned).matrix(), 1e-14));
}

/// kArm with a second leaf, "tool", fixed below the upper arm.
std::string withTool() {
  return replaced("</robot>",
                  "  <link name=\"tool\"><visual><origin xyz=\"0 0 0.05\"/><geometry><sphere "
                  "radius=\"0.02\"/></geometry></visual></link>\n"
                  "  <joint name=\"t\" type=\"fixed\"><parent link=\"upper\"/><child link=\"tool\"/><origin xyz=\"0.1 "
                  "0 0\"/></joint>\n</robot>");
}

TEST(UrdfFile, TheTipPicksTheChainsEndAmongSeveralLeaves) {
  EXPECT_CONTAINS(errorOf(withTool()), "pick its end with --tip LINK");
  EXPECT_EQ(parseUrdf(withTool(), "arm.urdf", {"tip", {}}).dof(), 2);
  const Robot to_tool = parseUrdf(withTool(), "arm.urdf", {"tool", {}});
  ASSERT_EQ(to_tool.dof(), 1);
  EXPECT_TRUE(matricesNear(forwardKinematics(to_tool, Eigen::VectorXd::Zero(1)).translation(),
                           Eigen::Vector3d(0.1, 0, 0.3), 1e-15));
  EXPECT_CONTAINS(fileErrorOf(
                      [](const std::string& t, const std::string& f) {
                        parseUrdf(t, f, {"nose", {}});
                      },
                      withTool(), "arm.urdf"),
                  "--tip: no link named 'nose' (links: 'base', 'tip', 'tool', 'upper')");
}

/// Where a visual is drawn: its body's link frame times its origin, in the base frame.
Eigen::Isometry3d drawnAt(const Robot& robot, const LinkVisual& visual, const Eigen::VectorXd& q) {
  return linkFrames(robot, q).link[static_cast<std::size_t>(visual.link)] * visual.origin;
}

TEST(UrdfFile, ALinkOffTheChainHangsFromTheLinkItBranchesFrom) {
  const Robot robot = parseUrdf(withTool(), "arm.urdf", {"tip", {}});
  ASSERT_EQ(robot.visuals().size(), 1u);
  const LinkVisual& ball = robot.visuals()[0];
  EXPECT_EQ(ball.shape, VisualShape::Sphere);
  EXPECT_EQ(ball.link, 1) << "the upper arm's body";
  Eigen::VectorXd q(2);
  q << kPi / 2, 0.9;
  // The shoulder turns the upper arm a quarter turn about z through (0, 0, 0.3): the ball's (0.1, 0, 0.05) becomes (0,
  // 0.1, 0.05).
  EXPECT_TRUE(matricesNear(drawnAt(robot, ball, q).translation(), Eigen::Vector3d(0, 0.1, 0.35), 1e-15));
}

/// The test's own reading of every <visual>'s pose at q: the KDL chain's frame of the link it
/// belongs to (joints in file order, root to tip, one segment each) times the visual's origin.
std::vector<Eigen::Matrix4d> kdlVisualPoses(const std::string& path, const Eigen::VectorXd& q) {
  tinyxml2::XMLDocument document;
  EXPECT_EQ(document.LoadFile(path.c_str()), tinyxml2::XML_SUCCESS);
  const KDL::Chain chain = kdlChainFromUrdf(path);
  KDL::ChainFkSolverPos_recursive solver(chain);
  KDL::JntArray joints(static_cast<unsigned>(q.size()));
  joints.data = q;
  std::vector<std::string> chain_links{"base_link"};
  for (const tinyxml2::XMLElement* j = document.RootElement()->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint"))
    chain_links.push_back(j->FirstChildElement("child")->Attribute("link"));
  std::vector<Eigen::Matrix4d> poses;
  for (const tinyxml2::XMLElement* link = document.RootElement()->FirstChildElement("link"); link;
       link = link->NextSiblingElement("link")) {
    const auto at = std::find(chain_links.begin(), chain_links.end(), link->Attribute("name"));
    KDL::Frame frame;
    solver.JntToCart(joints, frame, static_cast<int>(at - chain_links.begin()));
    for (const tinyxml2::XMLElement* v = link->FirstChildElement("visual"); v; v = v->NextSiblingElement("visual")) {
      const KDL::Vector xyz = vectorAttribute(v->FirstChildElement("origin"), "xyz", KDL::Vector::Zero());
      const KDL::Vector rpy = vectorAttribute(v->FirstChildElement("origin"), "rpy", KDL::Vector::Zero());
      const KDL::Frame pose = frame * KDL::Frame(KDL::Rotation::RPY(rpy.x(), rpy.y(), rpy.z()), xyz);
      Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) T(r, c) = pose.M(r, c);
        T(r, 3) = pose.p[r];
      }
      poses.push_back(T);
    }
  }
  return poses;
}

TEST(UrdfFile, PrimitivesAreSizedAndDrawnWhereTheirLinksAre) {
  const std::string path = dataFile("ur5-like.urdf");
  const Robot robot = loadRobot(path);
  ASSERT_EQ(robot.visuals().size(), 7u);
  const LinkVisual& base = robot.visuals()[0];
  EXPECT_EQ(base.shape, VisualShape::Cylinder);
  EXPECT_TRUE(matricesNear(base.scale, Eigen::Vector3d(0.075, 0.075, 0.04), 0.0)) << "radius, radius, length";
  EXPECT_EQ(robot.visuals()[2].shape, VisualShape::Box);
  EXPECT_TRUE(matricesNear(robot.visuals()[2].scale, Eigen::Vector3d(0.425, 0.1, 0.1), 0.0));
  EXPECT_EQ(robot.visuals()[4].shape, VisualShape::Sphere);
  EXPECT_TRUE(matricesNear(robot.visuals()[4].scale, Eigen::Vector3d::Constant(0.05), 0.0));
  std::mt19937_64 rng(5);
  for (int k = 0; k < 100; ++k) {
    const Eigen::VectorXd q = randomConfiguration(robot, rng);
    const std::vector<Eigen::Matrix4d> expected = kdlVisualPoses(path, q);
    ASSERT_EQ(expected.size(), robot.visuals().size());
    for (std::size_t v = 0; v < expected.size(); ++v)
      ASSERT_TRUE(matricesNear(drawnAt(robot, robot.visuals()[v], q).matrix(), expected[v], kSameFk))
          << "visual " << v << " q = " << q.transpose();
  }
}

/// A scratch package, kinelab_arm/{urdf/arm.urdf, meshes/body.obj}, whose URDF draws the seed's
/// base mesh on the upper arm as package://kinelab_arm/meshes/body.obj. In a folder named after the
/// test: ctest runs the tests that make one side by side.
struct ScratchPackage {
  std::filesystem::path root =
      std::filesystem::temp_directory_path() /
      ("kinelab-urdf-packages-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  std::filesystem::path urdf = root / "kinelab_arm" / "urdf" / "arm.urdf";
  std::filesystem::path mesh = root / "kinelab_arm" / "meshes" / "body.obj";

  explicit ScratchPackage(const std::string& uri = "package://kinelab_arm/meshes/body.obj") {
    std::filesystem::remove_all(root);
    std::filesystem::create_directories(urdf.parent_path());
    std::filesystem::create_directories(mesh.parent_path());
    std::filesystem::copy_file(assetDirectory() + "/meshes/seed-scara/base.obj", mesh);
    std::ofstream(urdf) << replacedIn(
        kArm, "<link name=\"upper\"/>",
        "<material name=\"orange\"><color rgba=\"1 0.5 0 1\"/></material>\n"
        "  <link name=\"upper\"><visual><origin xyz=\"0.2 0 0\" rpy=\"0 1.5707963267948966 0\"/>"
        "<geometry><mesh filename=\"" +
            uri +
            "\" scale=\"0.001 0.001 0.002\"/></geometry>"
            "<material name=\"orange\"/></visual></link>");
  }
  ~ScratchPackage() { std::filesystem::remove_all(root); }
};

TEST(UrdfFile, MeshesAreFoundThroughPackagePathsAndBesideTheFile) {
  const ScratchPackage package;
  const Robot beside = loadUrdfFile(package.urdf.string());  // the package's own folder, two levels up
  ASSERT_EQ(beside.visuals().size(), 1u);
  const LinkVisual& body = beside.visuals()[0];
  EXPECT_EQ(std::filesystem::path(body.mesh_file), package.mesh.lexically_normal());
  EXPECT_TRUE(matricesNear(body.scale, Eigen::Vector3d(0.001, 0.001, 0.002), 0.0));
  ASSERT_TRUE(body.colour.has_value()) << "the robot's named material";
  EXPECT_TRUE(matricesNear(*body.colour, Eigen::Vector3d(1, 0.5, 0), 0.0));
  EXPECT_TRUE(matricesNear(body.origin.translation(), Eigen::Vector3d(0.2, 0, 0), 1e-15));
  // Moved away from its package, the URDF finds the mesh through --package-path, then ROS_PACKAGE_PATH.
  const std::filesystem::path away = std::filesystem::temp_directory_path() / "kinelab-urdf-away" / "away.urdf";
  std::filesystem::remove_all(away.parent_path());
  std::filesystem::create_directories(away.parent_path());
  std::filesystem::copy_file(package.urdf, away);
  EXPECT_CONTAINS(fileErrorOf([](const std::string& t, const std::string& f) { parseUrdf(t, f); },
                              readTextFile(away.string()), away.string()),
                  "away.urdf:5: link 'upper' visual mesh: no such mesh file 'package://kinelab_arm/meshes/body.obj' "
                  "(no --package-path");
  EXPECT_EQ(loadUrdfFile(away.string(), {"", {package.root.string()}}).visuals()[0].mesh_file, body.mesh_file);
  ::setenv("ROS_PACKAGE_PATH", ("/nowhere:" + (package.root / "kinelab_arm").string()).c_str(), 1);
  EXPECT_EQ(loadUrdfFile(away.string()).visuals()[0].mesh_file, body.mesh_file)
      << "a ROS_PACKAGE_PATH entry that is the package";
  ::unsetenv("ROS_PACKAGE_PATH");
  std::filesystem::remove_all(away.parent_path());
}

TEST(UrdfFile, AMissingMeshIsNamedWithItsLine) {
  const ScratchPackage package("../meshes/gone.stl");
  EXPECT_CONTAINS(fileErrorOf([](const std::string& t, const std::string& f) { parseUrdf(t, f); },
                              readTextFile(package.urdf.string()), package.urdf.string()),
                  "arm.urdf:5: link 'upper' visual mesh: no such mesh file '../meshes/gone.stl' (paths are relative to "
                  "the URDF's folder)");
  EXPECT_CONTAINS(errorOf(replaced("<link name=\"upper\"/>",
                                   "<link name=\"upper\"><visual><geometry><cone/></geometry></visual></link>")),
                  "arm.urdf:4: link 'upper' visual: unknown geometry <cone>");
  EXPECT_CONTAINS(
      errorOf(replaced("<link name=\"upper\"/>",
                       "<link name=\"upper\"><visual><geometry><box size=\"1 0 1\"/></geometry></visual></link>")),
      "link 'upper' visual box size: must be positive");
}

TEST(UrdfFile, AHundredThousandLinksReadInLinearTime) {
  // A chain of 100,000 fixed joints and one revolute at its end (a 9 MB file), and a loop apart
  // from the root: the tree checks walk each link once (walking to the root from every link took
  // 5e9 steps here).
  constexpr int kLinks = 100'000;
  std::string text = "<robot name=\"long\">\n";
  for (int i = 0; i <= kLinks; ++i) text += "<link name=\"l" + std::to_string(i) + "\"/>\n";
  for (int i = 0; i < kLinks; ++i)
    text += "<joint name=\"j" + std::to_string(i) + "\" type=\"" + (i + 1 == kLinks ? "revolute" : "fixed") +
            "\"><parent link=\"l" + std::to_string(i) + "\"/><child link=\"l" + std::to_string(i + 1) +
            "\"/><origin xyz=\"0.00001 0 0\"/><axis xyz=\"0 0 1\"/>" + "<limit lower=\"-1\" upper=\"1\"/></joint>\n";
  const Robot robot = parseUrdf(text + "</robot>\n", "long.urdf");
  ASSERT_EQ(robot.dof(), 1);
  EXPECT_NEAR(forwardKinematics(robot, Eigen::VectorXd::Zero(1)).translation().x(), 1.0, 1e-9);
  const std::string loop =
      "<link name=\"a\"/><link name=\"b\"/><joint name=\"ab\" type=\"fixed\"><parent link=\"a\"/><child "
      "link=\"b\"/></joint>"
      "<joint name=\"ba\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint>\n";
  EXPECT_CONTAINS(fileErrorOf([](const std::string& t, const std::string& f) { parseUrdf(t, f); },
                              text + loop + "</robot>\n", "long.urdf"),
                  "lies on a loop of links");
}

}  // namespace
}  // namespace kinelab::test
