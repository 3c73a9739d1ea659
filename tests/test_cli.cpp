// The kinelab executable as a user runs it: outputs, JSON, exit statuses and one-line errors.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "angles.hpp"
#include "cli_runner.hpp"
#include "forward_kinematics.hpp"
#include "jacobian.hpp"
#include "robot_library.hpp"
#include "text_file.hpp"

namespace kinelab::test {
namespace {

/// Width and height from a PNG's header, or (0, 0) when the file is missing or not a PNG.
std::pair<int, int> pngSize(const std::string& path) {
  FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) return {0, 0};
  unsigned char header[24] = {};
  const std::size_t got = std::fread(header, 1, sizeof header, file);
  std::fclose(file);
  if (got != sizeof header || header[1] != 'P' || header[2] != 'N' || header[3] != 'G') return {0, 0};
  auto word = [&](int at) {
    return (header[at] << 24) | (header[at + 1] << 16) | (header[at + 2] << 8) | header[at + 3];
  };
  return {word(16), word(20)};
}

TEST(Cli, DefaultRunWritesAScreenshotOfTheDefaultScene) {
  std::remove("kinelab-seed-inverse-ik-start.png");
  // Without a display (the window needs one) the default job is the screenshot.
  const CliRun run = runKinelab("", "-u DISPLAY -u WAYLAND_DISPLAY");
  EXPECT_EQ(run.status, 0) << run.out;
  EXPECT_TRUE(contains(run.out, "Wrote kinelab-seed-inverse-ik-start.png (1280x720, t = 20 s)")) << run.out;
  EXPECT_EQ(pngSize("kinelab-seed-inverse-ik-start.png"), std::make_pair(1280, 720));
  // An option it does not take is refused, not ignored (it wrote the screenshot for '--version').
  std::remove("kinelab-seed-inverse-ik-start.png");
  const CliRun version = runKinelab("--version", "-u DISPLAY -u WAYLAND_DISPLAY");
  EXPECT_EQ(version.status, 2);
  EXPECT_TRUE(contains(version.out, "unknown option --version for plain kinelab (it takes none)")) << version.out;
  EXPECT_FALSE(std::filesystem::exists("kinelab-seed-inverse-ik-start.png")) << "no screenshot was written";
}

TEST(Cli, DemoShowsPoseJacobianAndIkOfTheSeedScara) {
  const CliRun run = runKinelab("demo");
  EXPECT_EQ(run.status, 0) << run.out;
  EXPECT_TRUE(contains(run.out, "seed-scara: 4 joints")) << run.out;
  EXPECT_TRUE(contains(run.out, "Geometric Jacobian J_base")) << run.out;
  EXPECT_TRUE(contains(run.out, "[within limits] q1 = 0.523599 rad (30.0000 deg), q2 = -1.047198 rad")) << run.out;
}

/// The library's FK of `q` for a preset: the reference the command line's numbers are held to.
Eigen::Isometry3d referencePose(const std::string& preset, const std::vector<double>& q) {
  return forwardKinematics(loadRobot(preset),
                           Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size())));
}

// Tolerances: the JSON prints 17 significant digits, so the numbers read back within rounding
// (1e-12 leaves room for the degree-to-radian conversion on the command line).
constexpr double kPrinted = 1e-12;

TEST(Cli, FkJsonGivesThePoseAsRows) {
  const CliRun run = runKinelab("fk seed-scara 0 0 0.5 0 --json");
  ASSERT_EQ(run.status, 0) << run.out;
  const nlohmann::json json = jsonOf(run);
  const Eigen::Matrix4d expected = referencePose("seed-scara", {0, 0, 0.5, 0}).matrix();
  EXPECT_LT((matrixOf(json["pose"]) - expected).cwiseAbs().maxCoeff(), kPrinted);
  EXPECT_EQ(json["position"], nlohmann::json({1, 0, 0.5}));
  EXPECT_EQ(json["zyz"]["singular"], true);
  EXPECT_TRUE(json["zyz"]["note"].get<std::string>().starts_with("ZYZ singular at theta = 180 deg")) << json["zyz"];
  EXPECT_NEAR(json["rpy"]["roll"].get<double>(), M_PI, kPrinted);
}

TEST(Cli, FkInDegreesMatchesRadians) {
  const CliRun deg = runKinelab("fk puma560 0 45 -90 0 30 0 --deg --json");
  const CliRun rad = runKinelab("fk puma560 0 0.7853981633974483 -1.5707963267948966 0 0.5235987755982988 0 --json");
  ASSERT_EQ(deg.status, 0) << deg.out;
  ASSERT_EQ(rad.status, 0) << rad.out;
  // The two differ only in the rounding of degrees to radians: every entry within 1e-12.
  const Eigen::MatrixXd in_degrees = matrixOf(jsonOf(deg)["pose"]), in_radians = matrixOf(jsonOf(rad)["pose"]);
  ASSERT_EQ(in_degrees.rows(), 4);
  EXPECT_LT((in_degrees - in_radians).cwiseAbs().maxCoeff(), kPrinted) << in_degrees << "\n\n" << in_radians;
  const double q[] = {0, 45, -90, 0, 30, 0};
  std::vector<double> radians;
  for (const double degrees : q) radians.push_back(degToRad(degrees));
  EXPECT_LT((in_degrees - referencePose("puma560", radians).matrix()).cwiseAbs().maxCoeff(), kPrinted);
}

TEST(Cli, IkListsEverySolutionWithItsLimitFlag) {
  const CliRun run = runKinelab("ik seed-scara 0.6 0.5 0.5 --json");
  ASSERT_EQ(run.status, 0) << run.out;
  const nlohmann::json json = jsonOf(run);
  EXPECT_EQ(json["status"], "solved");
  const nlohmann::json& solutions = json["solutions"];
  ASSERT_EQ(solutions.size(), 2u) << solutions;
  EXPECT_EQ(solutions[0]["within_limits"], true);
  EXPECT_EQ(solutions[0]["elbow"], "q2<0");
  EXPECT_EQ(solutions[1]["within_limits"], false);
  EXPECT_EQ(solutions[1]["elbow"], "q2>=0");
  EXPECT_EQ(solutions[1]["violated"], nlohmann::json({"q2"}));
  // Both branches put the tool on the target (FK of the library, 1e-12 m).
  for (const nlohmann::json& solution : solutions) {
    const Eigen::Vector3d p = referencePose("seed-scara", solution["q"].get<std::vector<double>>()).translation();
    EXPECT_LT((p - Eigen::Vector3d(0.6, 0.5, 0.5)).norm(), kPrinted) << solution;
  }
}

TEST(Cli, IkFailsWithTheReasonAndANonZeroStatus) {
  const CliRun far = runKinelab("ik seed-scara 1.5 0 0.5");
  EXPECT_EQ(far.status, 1);
  EXPECT_TRUE(contains(far.out, "kinelab: ik: no solution: too far: r = 1.5 m > a1 + a2 = 1 m")) << far.out;
  const CliRun high = runKinelab("ik seed-scara 0.6 0.5 1.5 --json");
  EXPECT_EQ(high.status, 1);
  EXPECT_EQ(jsonOf(high)["status"], "outside joint limits");
  const CliRun puma = runKinelab("ik puma560 3 0 0");
  EXPECT_EQ(puma.status, 1);
  EXPECT_TRUE(contains(puma.out, "not converged")) << puma.out;
}

TEST(Cli, AUrdfFileIsARobotWhereverAPresetIs) {
  const CliRun urdf =
      runKinelab(std::string("fk ") + KINELAB_TEST_DATA + "/seed-scara.urdf 30 -60 0.5 10 --deg --json");
  const CliRun preset = runKinelab("fk seed-scara 30 -60 0.5 10 --deg --json");
  ASSERT_EQ(urdf.status, 0) << urdf.out;
  const auto a = jsonOf(urdf)["pose"].get<std::vector<std::vector<double>>>(),
             b = jsonOf(preset)["pose"].get<std::vector<std::vector<double>>>();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(a[r][c], b[r][c], 1e-12) << r << ", " << c;  // rounding of two chains
}

TEST(Cli, ConvertWritesADerivedTableAndAUrdfThatReadBackWithTheSameFk) {
  const std::string folder = (std::filesystem::temp_directory_path() / "kinelab-cli-convert").string();
  std::filesystem::create_directories(folder);
  const CliRun yaml = runKinelab(std::string("convert ") + KINELAB_TEST_DATA + "/ur5-like.urdf -o " + folder +
                                 "/ur5.yaml --dh modified");
  ASSERT_EQ(yaml.status, 0) << yaml.out;
  EXPECT_TRUE(contains(yaml.out, "as a modified D-H table")) << yaml.out;
  EXPECT_TRUE(contains(yaml.out, "row 2: axes 2 and 3 are parallel")) << yaml.out;
  EXPECT_TRUE(contains(yaml.out, "Largest FK difference from the source, read back from the file:")) << yaml.out;
  const std::string text = readTextFile(folder + "/ur5.yaml");
  EXPECT_TRUE(contains(text, "# Choice: row 1: axes 1 and 2 meet")) << text;
  EXPECT_TRUE(contains(text, "convention: modified")) << text;
  // The derived file and a URDF of it give the URDF's pose.
  const CliRun urdf = runKinelab("convert " + folder + "/ur5.yaml -o " + folder + "/ur5.urdf");
  ASSERT_EQ(urdf.status, 0) << urdf.out;
  const auto pose = [](const CliRun& run) { return jsonOf(run)["pose"].get<std::vector<std::vector<double>>>(); };
  const auto a =
      pose(runKinelab(std::string("fk ") + KINELAB_TEST_DATA + "/ur5-like.urdf 10 20 30 40 50 60 --deg --json"));
  const auto b = pose(runKinelab("fk " + folder + "/ur5.yaml 10 20 30 40 50 60 --deg --json"));
  const auto c = pose(runKinelab("fk " + folder + "/ur5.urdf 10 20 30 40 50 60 --deg --json"));
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(a[r][k], b[r][k], 1e-10) << r << ", " << k;
      EXPECT_NEAR(a[r][k], c[r][k], 1e-10) << r << ", " << k;
    }
  // The datasheet rule: UR's own table, no offsets (the file's rows read a, alpha, d, theta).
  const CliRun datasheet = runKinelab(std::string("convert ") + KINELAB_TEST_DATA + "/ur5-like.urdf -o " + folder +
                                      "/ur5-datasheet.yaml --dh-rule zero-offsets");
  ASSERT_EQ(datasheet.status, 0) << datasheet.out;
  EXPECT_TRUE(contains(datasheet.out, "keeps theta_i's offset at 0")) << datasheet.out;
  const auto q = [](const CliRun& run) { return jsonOf(run)["pose"].get<std::vector<std::vector<double>>>(); };
  const auto d = q(runKinelab("fk " + folder + "/ur5-datasheet.yaml 10 20 30 40 50 60 --deg --json"));
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(a[r][k], d[r][k], 1e-10) << r << ", " << k;
  EXPECT_EQ(runKinelab("convert seed-scara -o " + folder + "/x.yaml --dh-rule zero-offsets").status, 2)
      << "the seed has a table of its own: nothing is derived";
  EXPECT_EQ(runKinelab("convert seed-scara -o " + folder + "/x.urdf --dh standard").status, 2);
  EXPECT_EQ(runKinelab("convert seed-scara -o " + folder + "/x.txt").status, 2);
  EXPECT_EQ(runKinelab("convert seed-scara -o " + folder + "/x.yaml --as ets --dh standard").status, 2);
  const CliRun ets = runKinelab("convert puma560 -o " + folder + "/puma-ets.yaml --as ets");
  EXPECT_EQ(ets.status, 0) << ets.out;
  EXPECT_TRUE(contains(readTextFile(folder + "/puma-ets.yaml"), "ets: [")) << readTextFile(folder + "/puma-ets.yaml");
  std::filesystem::remove_all(folder);
}

TEST(Cli, TipPicksTheChainOfAUrdfWithSeveralLeaves) {
  const std::string file = (std::filesystem::temp_directory_path() / "kinelab-two-leaves.urdf").string();
  std::ofstream(file)
      << ("<robot name=\"y\"><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>"
          "<joint name=\"j1\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/><origin xyz=\"0 0 "
          "1\"/></joint>"
          "<joint name=\"j2\" type=\"fixed\"><parent link=\"a\"/><child link=\"c\"/><origin xyz=\"1 0 "
          "0\"/></joint></robot>");
  const CliRun refused = runKinelab("fk " + file + " 0");
  EXPECT_NE(refused.status, 0);
  EXPECT_TRUE(contains(refused.out, "several leaf links ('b', 'c')")) << refused.out;
  const CliRun to_b = runKinelab("fk " + file + " 0 --tip b --json");
  ASSERT_EQ(to_b.status, 0) << to_b.out;
  EXPECT_NEAR(jsonOf(to_b)["position"][2].get<double>(), 1.0, 1e-15);
  std::filesystem::remove(file);
}

TEST(Cli, RenderFindsAUrdfsPackageMeshesThroughThePackagePath) {
  const std::filesystem::path root = std::filesystem::temp_directory_path() / "kinelab-cli-packages";
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root / "kpkg" / "meshes");
  // The URDF sits apart from the package, so that the search beside it does not find the mesh.
  const std::filesystem::path apart = std::filesystem::temp_directory_path() / "kinelab-cli-urdf-apart";
  std::filesystem::create_directories(apart);
  std::filesystem::copy_file(assetDirectory() + "/meshes/seed-scara/link1.obj", root / "kpkg" / "meshes" / "link1.obj");
  const std::string urdf = (apart / "arm.urdf").string();
  std::ofstream(urdf)
      << "<robot name=\"arm\"><link name=\"a\"/><link name=\"b\"><visual><geometry>"
         "<mesh filename=\"package://kpkg/meshes/link1.obj\"/></geometry></visual></link>\n"
         "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 1\"/>"
         "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint></robot>\n";
  const std::string png = (root / "arm.png").string();
  const CliRun missing = runKinelab("render " + urdf + " -o " + png + " --size 64x64");
  EXPECT_EQ(missing.status, 2);
  EXPECT_TRUE(
      contains(missing.out, "arm.urdf:1: link 'b' visual mesh: no such mesh file 'package://kpkg/meshes/link1.obj'"))
      << missing.out;
  const CliRun found =
      runKinelab("render " + urdf + " -o " + png + " --size 64x64 --package-path /nowhere:" + root.string());
  EXPECT_EQ(found.status, 0) << found.out;
  EXPECT_TRUE(std::filesystem::exists(png));
  std::filesystem::remove_all(root);
  std::filesystem::remove_all(apart);
}

TEST(Cli, ClosedFormIkOnSphericalWristArmsListsEveryNamedBranch) {
  const CliRun run = runKinelab("ik puma560 0.5 0.2 0.3 180 0 0 --deg --json");
  ASSERT_EQ(run.status, 0) << run.out;
  const nlohmann::json json = jsonOf(run);
  EXPECT_EQ(json["solver"], "closed-form spherical wrist");
  ASSERT_EQ(json["solutions"].size(), 8u) << json;
  std::set<std::string> branches;
  for (const auto& solution : json["solutions"]) {
    branches.insert(solution["branch"].get<std::string>());
    const Eigen::Isometry3d reached = referencePose("puma560", solution["q"].get<std::vector<double>>());  // KDL's FK
    EXPECT_LT((reached.translation() - Eigen::Vector3d(0.5, 0.2, 0.3)).norm(), 1e-10) << solution;
    EXPECT_LT((reached.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-10) << solution;
  }
  EXPECT_EQ(branches.size(), 8u);
  EXPECT_TRUE(json["solutions"][0]["within_limits"].get<bool>());
  const CliRun text = runKinelab("ik stanford 0.6 0.2 0.1 180 0 0 --deg");
  EXPECT_TRUE(contains(text.out, "Closed-form IK (spherical wrist, Pieper's case): solved, 8 solution(s)")) << text.out;
  EXPECT_TRUE(contains(text.out, "OUTSIDE limits: d3")) << "the reversed branches slide d3 below 0: " << text.out;
}

TEST(Cli, NumericalIkOnSixJointArms) {
  const CliRun run = runKinelab("ik puma560 0.5 0.2 0.3 180 0 0 --deg --json --numerical");
  ASSERT_EQ(run.status, 0) << run.out;
  const nlohmann::json json = jsonOf(run);
  EXPECT_EQ(json["solver"], "numerical (damped least squares)");
  EXPECT_EQ(json["status"], "solved");
  ASSERT_FALSE(json["solutions"].empty()) << json;
  // The solution reaches the pose: position within the solver's tolerance, tool z pointing down.
  const Eigen::Isometry3d reached = referencePose("puma560", json["solutions"][0]["q"].get<std::vector<double>>());
  EXPECT_LT((reached.translation() - Eigen::Vector3d(0.5, 0.2, 0.3)).norm(), 1e-6) << json;
  EXPECT_LT((reached.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-6) << json;
}

TEST(Cli, JacobianReportsTheZyzAnalyticalJacobianAsUndefinedOnTheScara) {
  const CliRun run = runKinelab("jacobian seed-scara 0.3 -0.5 0.5 0 --json");
  ASSERT_EQ(run.status, 0) << run.out;
  const nlohmann::json json = jsonOf(run);
  const nlohmann::json& analytical = json["analytical"];
  EXPECT_EQ(analytical["zyz"]["defined"], false);
  EXPECT_TRUE(analytical["zyz"]["reason"].get<std::string>().starts_with("analytical Jacobian undefined"))
      << analytical;
  EXPECT_EQ(analytical["rpy"]["defined"], true);
  const Eigen::VectorXd q = (Eigen::VectorXd(4) << 0.3, -0.5, 0.5, 0).finished();
  const Eigen::MatrixXd J = matrixOf(json["J_base"]);
  ASSERT_EQ(J.rows(), 6);
  EXPECT_LT((J - geometricJacobian(loadRobot("seed-scara"), q)).cwiseAbs().maxCoeff(), kPrinted) << J;
  const CliRun text = runKinelab("jacobian seed-scara 0 0 0.5 0");
  EXPECT_TRUE(contains(text.out, "warning: kinematic singularity")) << text.out;
}

TEST(Cli, BadInputIsOneLineAndStatusTwo) {
  for (const char* arguments : {"fk seed-scara 0 0 0.5", "fk seed-scara 0 0 zero 0", "fk nowhere 0", "frobnicate",
                                "fk seed-scara 0 0 0.5 0 --colour", "ik seed-scara 0.5", "fk seed-scara 0 nan 0.5 0",
                                "fk /nonexistent.yaml 1"}) {
    const CliRun run = runKinelab(arguments);
    EXPECT_EQ(run.status, 2) << arguments << ": " << run.out;
    EXPECT_EQ(lineCount(run.out), 1) << arguments << ": " << run.out;
    EXPECT_TRUE(contains(run.out, "kinelab: ")) << run.out;
  }
  EXPECT_TRUE(contains(runKinelab("fk seed-scara 0 0 0.5").out, "seed-scara has 4 joints; 3 joint values given"));
  EXPECT_TRUE(contains(runKinelab("fk nowhere 0").out, "no robot file or preset named 'nowhere'"));
}

TEST(Cli, BadRobotFileNamesFileLineAndKey) {
  const CliRun run = runKinelab(std::string("fk ") + KINELAB_TEST_DATA + "/broken-limits.yaml 0");
  EXPECT_EQ(run.status, 2);
  EXPECT_TRUE(contains(run.out, "broken-limits.yaml:7: joints[0].limits: lower 90 > upper -90")) << run.out;
}

TEST(Cli, ClikWritesItsLogAndSummary) {
  const std::string log = ::testing::TempDir() + "kinelab-clik.csv";
  const CliRun run = runKinelab("clik seed-inverse-ik-start -o " + log);
  ASSERT_EQ(run.status, 0) << run.out;
  EXPECT_TRUE(contains(run.out, "40001 steps")) << run.out;
  EXPECT_TRUE(contains(run.out, "Log: " + log + " (40001 rows")) << run.out;
  FILE* file = std::fopen(log.c_str(), "r");
  ASSERT_NE(file, nullptr);
  std::array<char, 512> header{};
  ASSERT_NE(std::fgets(header.data(), header.size(), file), nullptr);
  int lines = 1;
  for (int c; (c = std::fgetc(file)) != EOF;) lines += c == '\n';
  std::fclose(file);
  EXPECT_TRUE(
      contains(header.data(),
               "t,q1,q2,d3,q4,q1_dot,q2_dot,d3_dot,q4_dot,x_d,y_d,z_d,x,y,z,err_x,err_y,err_z,err_norm,manipulability"))
      << header.data();
  EXPECT_EQ(lines, 40002);
  const nlohmann::json json = jsonOf(runKinelab("clik seed-inverse --json"));
  ASSERT_FALSE(json["warnings"].empty()) << json;
  EXPECT_TRUE(json["warnings"][0].get<std::string>().starts_with("singular start")) << json["warnings"];
  const CliRun bad = runKinelab("clik seed-inverse --method newton");
  EXPECT_EQ(bad.status, 2);
  EXPECT_TRUE(contains(bad.out, "--method: 'newton' is not one of")) << bad.out;
  EXPECT_EQ(runKinelab("clik seed-inverse -o /nonexistent/dir/log.csv").status, 2);
}

TEST(Cli, ClikTextAndJsonTellTheSamePathFeasibility) {
  const CliRun text = runKinelab("clik infeasible-line");
  const nlohmann::json json = jsonOf(runKinelab("clik infeasible-line --json"));
  const nlohmann::json& path = json["path"];
  ASSERT_FALSE(path["feasible"].get<bool>()) << json;
  const std::string reason = path["reason"].get<std::string>();
  ASSERT_FALSE(reason.empty());
  std::ostringstream time;
  time << path["first_infeasible_time"].get<double>();
  EXPECT_TRUE(contains(text.out, "first infeasible point at t = " + time.str() + " s")) << text.out;
  EXPECT_TRUE(contains(text.out, reason)) << text.out;
  const std::string why = path["explanation"].get<std::string>();
  EXPECT_TRUE(why.starts_with("P1 is out of reach")) << why;  // the line ends past q1's limit
  EXPECT_TRUE(contains(text.out, "why: " + why)) << text.out;
  EXPECT_TRUE(jsonOf(runKinelab("clik seed-inverse-ik-start --json"))["path"]["feasible"].get<bool>());
}

TEST(Cli, WorkspaceWritesAPlyCloudAndItsSummary) {
  const std::string cloud = ::testing::TempDir() + "kinelab-cloud.ply";
  const CliRun run = runKinelab("workspace seed-scara --grid 50,46,5 -o " + cloud);
  ASSERT_EQ(run.status, 0) << run.out;
  EXPECT_TRUE(contains(run.out, "11500 workspace points (grid)")) << run.out;
  EXPECT_TRUE(contains(run.out, "r in [0.707107, 1] m")) << run.out;
  EXPECT_TRUE(contains(run.out, "Tool orientation does not matter for reach")) << run.out;
  FILE* file = std::fopen(cloud.c_str(), "rb");
  ASSERT_NE(file, nullptr);
  std::array<char, 64> first{};
  ASSERT_NE(std::fgets(first.data(), first.size(), file), nullptr);
  std::fclose(file);
  EXPECT_STREQ(first.data(), "ply\n");
  EXPECT_EQ(runKinelab("workspace seed-scara -o cloud.xyz").status, 2);
  EXPECT_EQ(runKinelab("workspace seed-scara --grid 5,x -o " + cloud).status, 2);
}

TEST(Cli, HelpForEveryCommand) {
  EXPECT_TRUE(contains(runKinelab("--help").out, "Usage:"));
  for (const char* command :
       {"fk", "ik", "jacobian", "derive", "check-dh", "presets", "clik", "workspace", "scenes", "render"}) {
    const CliRun run = runKinelab(std::string(command) + " --help");
    EXPECT_EQ(run.status, 0);
    EXPECT_TRUE(contains(run.out, std::string("kinelab ") + command)) << run.out;
    EXPECT_EQ(runKinelab(std::string("help ") + command).out, run.out);
  }
  EXPECT_TRUE(contains(runKinelab("presets").out, "source: Franka Emika"));
}

TEST(Cli, EachCommandsHelpNamesEveryOptionItTakes) {
  // The help texts sit beside the options each command allows; an unknown option's message lists
  // those options, and each must appear in the help (-o for --output), so the two stay in step.
  for (const char* command : {"fk", "ik", "jacobian", "derive", "check-dh", "presets", "demo", "clik", "workspace",
                              "scenes", "render", "plot", "gui", "convert"}) {
    const CliRun refused = runKinelab(std::string(command) + " --no-such-option");
    EXPECT_EQ(refused.status, 2) << command;
    const std::size_t list = refused.out.find("(it takes ");
    ASSERT_NE(list, std::string::npos) << refused.out;
    const std::string help = runKinelab(std::string("help ") + command).out;
    std::istringstream options(refused.out.substr(list + 10, refused.out.find(')', list) - list - 10));
    for (std::string option; std::getline(options >> std::ws, option, ',');) {
      if (option == "none") continue;
      const std::string named = option == "--output" ? "-o " : option;
      EXPECT_TRUE(contains(help, named)) << "kinelab help " << command << " does not name " << option << ":\n" << help;
    }
  }
}

TEST(Cli, DeriveWritesTheSeedScarasJacobianAndRefusesBadOptionsByName) {
  const CliRun run = runKinelab("derive seed-scara --what jacobian --keep a1,a2");
  ASSERT_EQ(run.status, 0) << run.out;
  EXPECT_TRUE(contains(run.out, "Kept parameters: a1 = 0.5, a2 = 0.5")) << run.out;
  EXPECT_TRUE(contains(run.out, "[vx vy vz] = [-a1*sin(q1) - a2*sin(q1+q2), a1*cos(q1) + a2*cos(q1+q2), 0]"))
      << run.out;
  EXPECT_TRUE(contains(run.out, "det J[vx vy vz wz] = a1*a2*sin(q2)")) << run.out;
  EXPECT_TRUE(contains(run.out, "singular where a1 = 0 or a2 = 0 or sin(q2) = 0")) << run.out;
  const std::string ur5 = std::string("derive ") + KINELAB_TEST_DATA + "/ur5-like.urdf";
  const CliRun urdf = runKinelab(ur5);  // its origins as numbers, in elementary transforms
  ASSERT_EQ(urdf.status, 0) << urdf.out;
  EXPECT_TRUE(contains(urdf.out, "ur5-like: elementary transforms")) << urdf.out;
  const CliRun table = runKinelab(ur5 + " --as dh --dh modified --keep a2,d4");
  ASSERT_EQ(table.status, 0) << table.out;
  EXPECT_TRUE(contains(table.out, "modified D-H table, derived by common normals")) << table.out;
  EXPECT_TRUE(contains(table.out, "Kept parameters: a2 = ")) << table.out;
  for (const auto& [options, message] : std::vector<std::pair<std::string, std::string>>{
           {"--keep a9", "'a9' is not one of seed-scara's parameters"},
           {"--as screws --keep a1", "'a1' is not one of seed-scara's parameters (its screws have none)"},
           {"--as ets --dh modified", "--dh chooses a D-H table's convention"},
           {"--keep d3", "'d3' is seed-scara's joint variable"},
           {"--what speed", "--what: 'speed' is not one of fk, frames, jacobian, analytical, ik, all"},
           {"--format json --abbreviate", "--abbreviate is for reading"},
           {"--standalone", "--standalone goes with --format latex"}}) {
    const CliRun refused = runKinelab("derive seed-scara " + options);
    EXPECT_EQ(refused.status, 2) << options;
    EXPECT_TRUE(contains(refused.out, message)) << options << ": " << refused.out;
  }
}

TEST(Cli, CheckDhSaysCorrectOrWhatIsWrongAndGradesAFolder) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "kinelab-check-dh-test";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  const std::string right = (folder / "right.yaml").string(), wrong = (folder / "wrong.yaml").string();
  ASSERT_EQ(runKinelab("convert puma560 -o " + right).status, 0);
  std::string text = readTextFile(right);  // row 3's alpha -90 made 0
  const std::string row3 = "{a: 0.0203, alpha: -90, d: 0.15005, offset: 0}";
  ASSERT_NE(text.find(row3), std::string::npos) << text;
  text.replace(text.find(row3), row3.size(), "{a: 0.0203, alpha: 0, d: 0.15005, offset: 0}");
  std::ofstream(wrong) << text;

  const CliRun correct = runKinelab("check-dh " + right + " --against puma560");
  EXPECT_EQ(correct.status, 0) << correct.out;
  EXPECT_TRUE(contains(correct.out, "correct: your table is the robot's")) << correct.out;
  const CliRun json = runKinelab("check-dh " + wrong + " --against puma560 --json");
  EXPECT_EQ(json.status, 1) << json.out;
  EXPECT_TRUE(contains(json.out,
                       "\"correct\":false,\"equivalent_but_different\":false,\"first_wrong_row\":3,"
                       "\"parameter\":\"alpha\""))
      << json.out;
  EXPECT_TRUE(contains(json.out, "makes z3 parallel to z2")) << json.out;

  const std::string marks = (folder / "marks.csv").string();
  const CliRun graded = runKinelab("check-dh " + folder.string() + " --against puma560 --csv " + marks);
  EXPECT_EQ(graded.status, 1) << graded.out;  // one of the two is wrong
  const std::string csv = readTextFile(marks);
  EXPECT_TRUE(contains(csv, "file,correct,equivalent_but_different,first_wrong_row,parameter,message\n")) << csv;
  EXPECT_TRUE(contains(csv, "right.yaml,true,false,,,")) << csv;
  EXPECT_TRUE(contains(csv, "wrong.yaml,false,false,3,alpha,")) << csv;

  for (const auto& [arguments, message] : std::vector<std::pair<std::string, std::string>>{
           {right, "'check-dh' needs --against ROBOT"},
           {std::string(KINELAB_TEST_DATA) + "/seed-scara-ets.yaml --against seed-scara", "has no D-H table"},
           {right + " --against puma560 --csv " + marks, "--csv grades a FOLDER"},
           {folder.string() + " --against puma560", "graded with --csv"}}) {
    const CliRun refused = runKinelab("check-dh " + arguments);
    EXPECT_EQ(refused.status, 2) << arguments << ": " << refused.out;
    EXPECT_TRUE(contains(refused.out, message)) << arguments << ": " << refused.out;
  }
  std::filesystem::remove_all(folder);
}

TEST(Cli, RenderWritesAPngOfTheAskedSize) {
  std::remove("render-small.png");
  const CliRun run = runKinelab("render seed-inverse -o render-small.png --size 320x180 --time 12.5 --camera top");
  ASSERT_EQ(run.status, 0) << run.out;
  EXPECT_TRUE(contains(run.out, "Wrote render-small.png (320x180, t = 12.5 s)")) << run.out;
  EXPECT_EQ(pngSize("render-small.png"), std::make_pair(320, 180));
}

TEST(Cli, RenderFramesWritesASequenceOverTheRun) {
  for (int k = 0; k < 3; ++k) std::remove(("seq_000" + std::to_string(k) + ".png").c_str());
  const CliRun run = runKinelab("render seed-transpose -o seq.png --size 160x90 --frames 3");
  ASSERT_EQ(run.status, 0) << run.out;
  EXPECT_TRUE(contains(run.out, "Wrote 3 frames seq_0000.png .. seq_0002.png over 0 .. 40 s")) << run.out;
  for (int k = 0; k < 3; ++k) EXPECT_EQ(pngSize("seq_000" + std::to_string(k) + ".png"), std::make_pair(160, 90));
}

TEST(Cli, RenderBenchReportsFrameTimes) {
  const CliRun run = runKinelab("render seed-inverse --bench 3 --size 320x180");
  ASSERT_EQ(run.status, 0) << run.out;
  EXPECT_TRUE(contains(run.out, "3 frames at 320x180")) << run.out;
  EXPECT_TRUE(contains(run.out, "mean")) << run.out;
  EXPECT_TRUE(contains(run.out, "20000 workspace points")) << run.out;
}

TEST(Cli, RenderBadInputIsOneClearLine) {
  expectRefused(
      {{"render seed-inverse -o /no/such/folder/x.png", "no folder /no/such/folder"},
       {"render seed-inverse -o x.png --time 99", "--time 99 s is outside the run [0, 40] s"},
       {"render seed-scara -o x.png --q 1,2", "seed-scara has 4 joints, 2 values given"},
       {"render seed-inverse -o x.png --show nonsense", "unknown view item 'nonsense'"},
       {"render seed-inverse -o x.png --camera sideways", "--camera: 'sideways' is not one of orbit"},
       {"render seed-inverse -o x.png --size 12x9000", "--size width: must be from 16 to 3,840 px, got 12 px"},
       {"render seed-inverse -o x.jpg", "the output must be a .png file"},
       {"render no-such-thing -o x.png", "no-such-thing"},
       {"render seed-inverse", "needs -o FILE.png"}});
}

TEST(Cli, RenderWithoutAnEglDeviceSaysSo) {
  // glvnd with no vendor library to load: what a machine without Mesa's EGL looks like.
  const CliRun run =
      runKinelab("render seed-inverse -o no-egl.png", "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json");
  EXPECT_EQ(run.status, 2) << run.out;
  EXPECT_TRUE(contains(run.out, "kinelab: render: EGL: ")) << run.out;
  EXPECT_EQ(lineCount(run.out), 1) << run.out;
}

TEST(Cli, PlotWritesAPngThroughEglAndAnSvgWithoutIt) {
  std::remove("plot-small.png");
  std::remove("plot-small.svg");
  const CliRun png = runKinelab("plot seed-inverse --series q1,d3 --size 640x300 -o plot-small.png");
  ASSERT_EQ(png.status, 0) << png.out;
  EXPECT_TRUE(contains(png.out, "Wrote plot-small.png (640x300, 2 series)")) << png.out;
  EXPECT_EQ(pngSize("plot-small.png"), std::make_pair(640, 300));
  // The SVG needs no EGL at all: the same machine without a GL vendor still writes it.
  const CliRun svg =
      runKinelab("plot seed-inverse --log -o plot-small.svg", "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json");
  ASSERT_EQ(svg.status, 0) << svg.out;
  std::ifstream in("plot-small.svg");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_TRUE(contains(text, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1280\" height=\"480\""))
      << text.substr(0, 200);
  EXPECT_TRUE(contains(text, ">position error (m)</text>"));
  EXPECT_TRUE(contains(text, ">1e-9</text>"));  // log decades, labelled
  EXPECT_TRUE(contains(text, ">time (s)</text>"));
}

TEST(Cli, PlotBadInputIsOneClearLine) {
  expectRefused(
      {{"plot seed-inverse", "needs -o FILE.png or -o FILE.svg"},
       {"plot seed-inverse -o x.jpg", "needs -o FILE.png or -o FILE.svg"},
       {"plot seed-inverse -o x.png --series err_nrom", "this run has no series 'err_nrom'; it has q1, q2, d3"},
       {"plot seed-inverse -o x.png --series q1,d3,q1_dot", "at most two units"},
       {"plot seed-inverse -o x.png --size 8x8", "--size width"},
       {"plot puma560 -o x.png", "puma560 is a bare robot"},
       {"plot seed-inverse -o /no/such/folder/x.png", "no folder /no/such/folder"}});
}

}  // namespace
}  // namespace kinelab::test
