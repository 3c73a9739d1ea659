// The kinelab executable as a user runs it: outputs, JSON, exit statuses and one-line errors.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>

#include "cli_runner.hpp"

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
  auto word = [&](int at) { return (header[at] << 24) | (header[at + 1] << 16) | (header[at + 2] << 8) | header[at + 3]; };
  return {word(16), word(20)};
}


TEST(Cli, DefaultRunWritesAScreenshotOfTheDefaultScene) {
  std::remove("kinelab-seed-inverse.png");
  // Without a display (the window needs one) the default job is the screenshot.
  const CliRun run = runKinelab("", "-u DISPLAY -u WAYLAND_DISPLAY");
  EXPECT_EQ(run.status, 0) << run.out;
  EXPECT_TRUE(contains(run.out, "Wrote kinelab-seed-inverse.png (1280x720, t = 20 s)")) << run.out;
  EXPECT_EQ(pngSize("kinelab-seed-inverse.png"), std::make_pair(1280, 720));
}

TEST(Cli, DemoShowsPoseJacobianAndIkOfTheSeedScara) {
  const CliRun run = runKinelab("demo");
  EXPECT_EQ(run.status, 0) << run.out;
  EXPECT_TRUE(contains(run.out, "seed-scara: 4 joints")) << run.out;
  EXPECT_TRUE(contains(run.out, "Geometric Jacobian J_base")) << run.out;
  EXPECT_TRUE(contains(run.out, "[within limits] q1 = 0.523599 rad (30.0000 deg), q2 = -1.047198 rad")) << run.out;
}

TEST(Cli, FkJsonGivesThePoseAsRows) {
  const CliRun run = runKinelab("fk seed-scara 0 0 0.5 0 --json");
  ASSERT_EQ(run.status, 0) << run.out;
  EXPECT_TRUE(contains(run.out, "\"position\":[1,0,0.5]")) << run.out;
  EXPECT_TRUE(contains(run.out, "\"pose\":[[1,0,0,1],[0,-1,")) << run.out;
  EXPECT_TRUE(contains(run.out, "\"zyz\":{\"phi\":")) << run.out;
  EXPECT_TRUE(contains(run.out, "\"singular\":true,\"note\":\"ZYZ singular at theta = 180 deg")) << run.out;
}

TEST(Cli, FkInDegreesMatchesRadians) {
  const CliRun deg = runKinelab("fk puma560 0 45 -90 0 30 0 --deg --json");
  const CliRun rad = runKinelab("fk puma560 0 0.7853981633974483 -1.5707963267948966 0 0.5235987755982988 0 --json");
  ASSERT_EQ(deg.status, 0) << deg.out;
  const auto pose = [](const std::string& s) { return s.substr(s.find("\"pose\""), s.find("\"zyz\"") - s.find("\"pose\"")); };
  // The two differ only in rounding of the last digits: compare the first 12 characters of each number.
  EXPECT_EQ(pose(deg.out).substr(0, 12), pose(rad.out).substr(0, 12));
}

TEST(Cli, IkListsEverySolutionWithItsLimitFlag) {
  const CliRun run = runKinelab("ik seed-scara 0.6 0.5 0.5 --json");
  ASSERT_EQ(run.status, 0) << run.out;
  EXPECT_TRUE(contains(run.out, "\"status\":\"solved\"")) << run.out;
  EXPECT_TRUE(contains(run.out, "\"within_limits\":true,\"elbow\":\"q2<0\"")) << run.out;
  EXPECT_TRUE(contains(run.out, "\"within_limits\":false,\"elbow\":\"q2>=0\",\"violated\":[\"q2\"]")) << run.out;
}

TEST(Cli, IkFailsWithTheReasonAndANonZeroStatus) {
  const CliRun far = runKinelab("ik seed-scara 1.5 0 0.5");
  EXPECT_EQ(far.status, 1);
  EXPECT_TRUE(contains(far.out, "kinelab: ik: no solution: too far: r = 1.5 m > a1 + a2 = 1 m")) << far.out;
  const CliRun high = runKinelab("ik seed-scara 0.6 0.5 1.5 --json");
  EXPECT_EQ(high.status, 1);
  EXPECT_TRUE(contains(high.out, "\"status\":\"outside joint limits\"")) << high.out;
  const CliRun puma = runKinelab("ik puma560 3 0 0");
  EXPECT_EQ(puma.status, 1);
  EXPECT_TRUE(contains(puma.out, "not converged")) << puma.out;
}

TEST(Cli, NumericalIkOnSixJointArms) {
  const CliRun run = runKinelab("ik puma560 0.5 0.2 0.3 180 0 0 --deg --json");
  ASSERT_EQ(run.status, 0) << run.out;
  EXPECT_TRUE(contains(run.out, "\"solver\":\"numerical (damped least squares)\",\"status\":\"solved\"")) << run.out;
}

TEST(Cli, JacobianReportsTheZyzAnalyticalJacobianAsUndefinedOnTheScara) {
  const CliRun run = runKinelab("jacobian seed-scara 0.3 -0.5 0.5 0 --json");
  ASSERT_EQ(run.status, 0) << run.out;
  EXPECT_TRUE(contains(run.out, "\"zyz\":{\"defined\":false,\"reason\":\"analytical Jacobian undefined")) << run.out;
  EXPECT_TRUE(contains(run.out, "\"rpy\":{\"defined\":true")) << run.out;
  EXPECT_TRUE(contains(run.out, "\"J_base\":[[")) << run.out;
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
  EXPECT_TRUE(contains(header.data(), "t,q1,q2,d3,q4,q1_dot,q2_dot,d3_dot,q4_dot,x_d,y_d,z_d,x,y,z,err_x,err_y,err_z,err_norm,manipulability"))
      << header.data();
  EXPECT_EQ(lines, 40002);
  const CliRun json = runKinelab("clik seed-inverse --json");
  EXPECT_TRUE(contains(json.out, "\"warnings\":[\"singular start")) << json.out;
  const CliRun bad = runKinelab("clik seed-inverse --method newton");
  EXPECT_EQ(bad.status, 2);
  EXPECT_TRUE(contains(bad.out, "--method: 'newton' is not one of")) << bad.out;
  EXPECT_EQ(runKinelab("clik seed-inverse -o /nonexistent/dir/log.csv").status, 2);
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
  for (const char* command : {"fk", "ik", "jacobian", "presets", "clik", "workspace", "scenes", "render"}) {
    const CliRun run = runKinelab(std::string(command) + " --help");
    EXPECT_EQ(run.status, 0);
    EXPECT_TRUE(contains(run.out, std::string("kinelab ") + command)) << run.out;
    EXPECT_EQ(runKinelab(std::string("help ") + command).out, run.out);
  }
  EXPECT_TRUE(contains(runKinelab("presets").out, "source: Franka Emika"));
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
  struct Case {
    const char* arguments;
    const char* message;
  };
  for (const Case& c : {Case{"render seed-inverse -o /no/such/folder/x.png", "no folder /no/such/folder"},
                        Case{"render seed-inverse -o x.png --time 99", "--time 99 s is outside the run [0, 40] s"},
                        Case{"render seed-scara -o x.png --q 1,2", "seed-scara has 4 joints, 2 values given"},
                        Case{"render seed-inverse -o x.png --show nonsense", "unknown view item 'nonsense'"},
                        Case{"render seed-inverse -o x.png --camera sideways", "--camera: 'sideways' is not one of orbit"},
                        Case{"render seed-inverse -o x.png --size 12x9000", "--size width: must be from 16 to 3,840 px, got 12 px"},
                        Case{"render seed-inverse -o x.jpg", "the output must be a .png file"},
                        Case{"render no-such-thing -o x.png", "no-such-thing"},
                        Case{"render seed-inverse", "needs -o FILE.png"}}) {
    const CliRun run = runKinelab(c.arguments);
    EXPECT_EQ(run.status, 2) << c.arguments << "\n" << run.out;
    EXPECT_TRUE(contains(run.out, c.message)) << c.arguments << "\n" << run.out;
    EXPECT_EQ(lineCount(run.out), 1) << run.out;
  }
}

TEST(Cli, RenderWithoutAnEglDeviceSaysSo) {
  // glvnd with no vendor library to load: what a machine without Mesa's EGL looks like.
  const CliRun run = runKinelab("render seed-inverse -o no-egl.png", "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json");
  EXPECT_EQ(run.status, 2) << run.out;
  EXPECT_TRUE(contains(run.out, "kinelab: render: EGL: ")) << run.out;
  EXPECT_EQ(lineCount(run.out), 1) << run.out;
}

}  // namespace
}  // namespace kinelab::test
