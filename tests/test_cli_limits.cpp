// The command line's behaviour at its limits: joint values outside their limits are evaluated but
// flagged (text and JSON), every numeric option is checked whether or not it is used, and a write
// that fails midway leaves the file that was there. The messages themselves are in tests/data/bad.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_runner.hpp"

namespace kinelab::test {
namespace {

namespace fs = std::filesystem;

std::string contentOf(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream content;
  content << in.rdbuf();
  return content.str();
}

TEST(CliLimits, FkAndJacobianSayWhichJointIsOutsideItsLimits) {
  const CliRun fk = runKinelab("fk seed-scara 0 100 2 0 --deg");
  EXPECT_EQ(fk.status, 0) << fk.out;
  EXPECT_TRUE(contains(fk.out, "warning: q2 = 100 deg is outside its limits [-90, 45] deg\n")) << fk.out;
  EXPECT_TRUE(contains(fk.out, "warning: d3 = 2 m is outside its limits [0.25, 1] m\n")) << fk.out;
  const CliRun json = runKinelab("jacobian seed-scara 0 0 2 0 --json");
  EXPECT_EQ(json.status, 0) << json.out;
  EXPECT_EQ(jsonOf(json)["outside_limits"],
            nlohmann::json::parse(R"([{"joint": "d3", "value": 2, "lower": 0.25, "upper": 1}])"));
  const CliRun inside = runKinelab("fk seed-scara 0 0 0.5 0 --json");
  EXPECT_TRUE(jsonOf(inside)["outside_limits"].empty()) << inside.out;
}

TEST(CliLimits, MatrixColumnsStaySeparateForLargeValues) {
  // d3 = 999 m is within the documented lengths but far outside the arm's limits.
  const CliRun fk = runKinelab("fk seed-scara 0 0 999 0");
  EXPECT_EQ(fk.status, 0) << fk.out;
  EXPECT_TRUE(contains(fk.out, "  [   1.000000   0.000000   0.000000   1.000000 ]\n")) << fk.out;
  EXPECT_TRUE(contains(fk.out, "  [   0.000000   0.000000  -1.000000 999.000000 ]\n")) << fk.out;
}

TEST(CliLimits, OptionsAreCheckedEvenWhenTheClosedFormAnswers) {
  const CliRun run = runKinelab("ik seed-scara 0.6 0.5 0.5 --max-iter 0");
  EXPECT_EQ(run.status, 2) << run.out;
  EXPECT_TRUE(contains(run.out, "--max-iter: must be from 1 to 100,000, got 0")) << run.out;
  EXPECT_EQ(runKinelab("ik seed-scara 0.6 0.5 0.5 --max-iter 50").status, 0);
}

TEST(CliLimits, AWriteThatFailsMidwayLeavesTheFileThatWasThere) {
  const fs::path folder = fs::temp_directory_path() / "kinelab-cli-limits";
  fs::remove_all(folder);
  fs::create_directories(folder);
  struct Case {
    std::string file, arguments;
  };
  for (const Case& c : {Case{"cloud.ply", "workspace seed-scara -n 100000"}, Case{"log.csv", "clik seed-inverse"},
                        Case{"picture.png", "render seed-inverse --size 640x360"}}) {
    const fs::path file = folder / c.file;
    { std::ofstream(file) << "what was there\n"; }
    // 16 blocks of 1 kB: every one of these outputs is larger.
    const CliRun run = runKinelab(c.arguments + " -o " + file.string(), "", "ulimit -f 16; ");
    EXPECT_EQ(run.status, 2) << c.arguments << "\n" << run.out;
    EXPECT_TRUE(contains(run.out, "cannot write " + file.string() + ": File too large (the file was left as it was)"))
        << run.out;
    EXPECT_EQ(contentOf(file), "what was there\n") << c.arguments;
  }
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"cloud.ply", "log.csv", "picture.png"}))
      << "a temporary file was left behind";
}

}  // namespace
}  // namespace kinelab::test
