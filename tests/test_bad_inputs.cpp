// The bad-input corpus (tests/data/bad/cases.txt): every malformed file or argument gets exit status
// 2 and exactly the first line the corpus records — one message in Kinelab's words naming the
// file, line and key or the option, never a crash, a hang or a library's own text.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace kinelab::test {
namespace {

namespace fs = std::filesystem;

struct BadCase {
  std::string name, arguments, first_line;
};

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(' ');
  const auto last = text.find_last_not_of(' ');
  return first == std::string::npos ? "" : text.substr(first, last - first + 1);
}

std::vector<BadCase> readCases() {
  std::vector<BadCase> cases;
  std::ifstream in(std::string(KINELAB_TEST_DATA) + "/bad/cases.txt");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto bar1 = line.find(" | "), bar2 = line.find(" | ", bar1 + 3);
    if (bar2 == std::string::npos) {
      cases.push_back({"malformed_line", "", line});  // fails visibly below
      continue;
    }
    cases.push_back({trimmed(line.substr(0, bar1)), trimmed(line.substr(bar1 + 3, bar2 - bar1 - 3)),
                     trimmed(line.substr(bar2 + 3))});
  }
  return cases;
}

std::string replacedAll(std::string text, const std::string& from, const std::string& to) {
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

/// Writes `file` through a temporary and a rename: ctest runs cases in parallel processes, and a
/// case must never read another's half-written input.
void writeWhole(const fs::path& file, const std::function<void(std::ofstream&)>& write) {
  const fs::path temporary = file.string() + "." + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary);
    write(out);
  }
  fs::rename(temporary, file);
}

/// The inputs too large to commit: a sparse file one megabyte past the 16 MB limit and a list of
/// just over a million values.
std::string generatedFolder() {
  static const std::string folder = [] {
    const fs::path path = fs::path(KINELAB_BAD_GENERATED);
    fs::create_directories(path);
    writeWhole(path / "huge.yaml", [](std::ofstream& out) { out.seekp(17 << 20).put('\n'); });
    writeWhole(path / "million-values.yaml", [](std::ofstream& out) {
      out << "name: x\nvalues: [";
      for (int i = 0; i < 1'000'000; ++i) out << "1,";
      out << "1]\n";
    });
    return path.string();
  }();
  return folder;
}

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, IsRefusedWithItsRecordedMessage) {
  const BadCase& c = GetParam();
  const std::string folder = generatedFolder();
  const CliRun run = runKinelab(replacedAll(c.arguments, "{generated}", folder), "",
                                "cd '" + std::string(KINELAB_TEST_DATA) + "/bad' && ");
  EXPECT_EQ(run.status, 2) << c.arguments << "\n" << run.out;
  const std::string first_line = run.out.substr(0, run.out.find('\n'));
  EXPECT_EQ(first_line, replacedAll(c.first_line, "{generated}", folder)) << c.arguments;
  EXPECT_EQ(lineCount(run.out), 1) << c.arguments << "\n" << run.out;
}

std::string caseName(const ::testing::TestParamInfo<BadCase>& info) {
  std::string name = info.param.name;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(readCases()), caseName);

TEST(BadInputCorpus, EveryFileInTheFolderIsUsedByACase) {
  std::string all_arguments;
  for (const BadCase& c : readCases()) all_arguments += c.arguments + "\n";
  for (const auto& entry : fs::directory_iterator(std::string(KINELAB_TEST_DATA) + "/bad")) {
    const std::string name = entry.path().filename().string();
    if (name == "cases.txt") continue;
    const bool named =
        all_arguments.find(name) != std::string::npos ||
        // a robot file that only a scene names, a mesh that only a URDF names
        (name == "robot-long-ets.yaml" || name == "robot-64-joints.yaml" || name == "mesh-nan-corner.stl");
    EXPECT_TRUE(named) << name << " is not used by any case in cases.txt";
  }
}

}  // namespace
}  // namespace kinelab::test
