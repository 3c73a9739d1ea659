// The YAML reader refuses what yaml-cpp would accept silently or report in its own words: keys given
// twice (block and flow maps), keys that are lists, maps or aliases, nesting and size beyond the
// limits, a second document, files too large to read; every message names the file and the line.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "robot_file.hpp"
#include "robot_library.hpp"
#include "test_support.hpp"
#include "yaml_fields.hpp"

namespace kinelab::test {
namespace {

std::string yamlError(const std::string& text) {
  return fileErrorOf([](const std::string& t, const std::string& f) { parseYamlDocument(t, f); }, text, "f.yaml");
}

TEST(YamlDocument, KeysGivenTwiceAreRefusedInBlockAndFlowMaps) {
  EXPECT_EQ(yamlError("name: a\nunits: {angle: deg}\nname: b\n"),
            "f.yaml:3: name: given twice in one map (first at line 1); keep one");
  EXPECT_EQ(yamlError("joints:\n  - {name: q1, type: revolute, name: q2}\n"),
            "f.yaml:2: joints[0].name: given twice in one map (first at line 2); keep one");
  // The same key in two different maps is fine.
  EXPECT_NO_THROW(parseYamlDocument("a: {x: 1}\nb: {x: 2}\n", "f.yaml"));
}

TEST(YamlDocument, KeysMustBePlainNames) {
  EXPECT_EQ(yamlError("? [a, b]\n: 1\n"), "f.yaml:1: a key must be a plain name, not a list or a map");
  EXPECT_EQ(yamlError("dh:\n  ? {a: 1}\n  : 2\n"), "f.yaml:2: dh: a key must be a plain name, not a list or a map");
  EXPECT_EQ(yamlError("a: &k x\n*k : 2\n"), "f.yaml:2: an alias (*name) cannot be a key; keys are plain names");
  EXPECT_EQ(yamlError("~: 2\n"), "f.yaml:1: a key is missing or null here; keys are plain names");
}

TEST(YamlDocument, NestingAndSizeAreBoundedWithoutRecursingIntoYamlCpp) {
  const std::string deep = "a: " + std::string(100000, '[') + std::string(100000, ']') + "\n";
  EXPECT_EQ(yamlError(deep), "f.yaml:1: lists and maps nest more than 64 levels deep here");
  std::string wide = "a: [";
  for (std::size_t i = 0; i <= kMaxYamlNodes; ++i) wide += "1,";
  wide += "1]\n";
  EXPECT_EQ(yamlError(wide), "f.yaml:1: a: more than 1000000 values: too large for a Kinelab file");
}

TEST(YamlDocument, AliasesShareTheirAnchorsNodeAndMayNotContainIt) {
  const auto document = parseYamlDocument("a: &x [1, 2]\nb: *x\n", "f.yaml");
  EXPECT_EQ(document->root->find("a"), document->root->find("b"));
  EXPECT_EQ(yamlError("a: &x [1, *x]\n"), "f.yaml:1: a: the alias refers to the list or map that contains it");
  EXPECT_EQ(yamlError("a: *nowhere\n"), "f.yaml:1: YAML syntax: the alias (*name) names no anchor (&name) above it");
  // Found by the scene-file fuzzer: an alias to an anchored key read past the end of the anchors.
  const auto keyed = parseYamlDocument("&k name: 1\nother: *k\n", "f.yaml");
  ASSERT_NE(keyed->root->find("other"), nullptr);
  EXPECT_EQ(keyed->root->find("other")->scalar, "name");
}

TEST(YamlDocument, SyntaxErrorsAreInKinelabsWordsWithTheLine) {
  EXPECT_EQ(yamlError("a: [1, 2\nb: 3\n"), "f.yaml:2: YAML syntax: a '[' list is not closed with ']'");
  // yaml-cpp first sees "{a: 1" as a map used as a key: the syntax error is the one reported.
  EXPECT_EQ(yamlError("{a: 1\n"), "f.yaml:2: YAML syntax: a '{' map is not closed with '}'");
  EXPECT_EQ(yamlError("a:\n  b: 1\n c: 2\n"),
            "f.yaml:3: YAML syntax: a map ends unexpectedly: check the indentation of the lines here");
  EXPECT_EQ(yamlError("a: 1\n---\nb: 2\n"),
            "f.yaml:2: a second YAML document starts here (after a '---' line, or where a top-level list ends); a file "
            "holds one");
  EXPECT_EQ(yamlError("- a\nb: 1\n"),
            "f.yaml:2: a second YAML document starts here (after a '---' line, or where a top-level list ends); a file "
            "holds one");
  EXPECT_EQ(yamlError("a:\n\tb: 1\n"),
            "f.yaml:2: YAML syntax: a 'key: value' is not where a map can be (check the indentation, or quote a value "
            "that holds ': ')");
  const auto empty = parseYamlDocument("", "f.yaml");
  EXPECT_TRUE(empty->root->isNull());
}

TEST(YamlDocument, RobotAndSceneReadersReportDuplicatesWithTheirKeyPath) {
  const std::string robot = readTextFile(assetDirectory() + "/robots/seed-scara.yaml");
  const std::string doubled = replacedIn(robot, "name: seed-scara", "name: seed-scara\nname: other");
  EXPECT_CONTAINS(
      fileErrorOf([](const std::string& t, const std::string& f) { parseRobotFile(t, f); }, doubled, "r.yaml"),
      "r.yaml:5: name: given twice in one map (first at line 4); keep one");
}

std::filesystem::path temporaryFile(const std::string& name) { return std::filesystem::temp_directory_path() / name; }

TEST(ReadTextFile, FilesAboveTheLimitAreRefusedBeforeTheyAreRead) {
  const std::filesystem::path big = temporaryFile("kinelab-too-large.yaml");
  {
    std::ofstream out(big, std::ios::binary);
    out.seekp(static_cast<std::streamoff>(kMaxInputFileBytes));  // a sparse file: one byte past the limit
    out.put('\n');
  }
  try {
    readTextFile(big.string());
    ADD_FAILURE() << "read a file above the limit";
  } catch (const FileError& e) {
    EXPECT_EQ(std::string(e.what()), big.string() + ": larger than 16 MB: too large for a robot or scene file");
  }
  std::filesystem::remove(big);
}

TEST(ReadTextFile, FoldersAndMissingFilesAreNamed) {
  const std::string folder = std::filesystem::temp_directory_path().string();
  try {
    readTextFile(folder);
    ADD_FAILURE();
  } catch (const FileError& e) {
    EXPECT_EQ(std::string(e.what()), folder + ": is a folder, not a file");
  }
  try {
    readTextFile("/no/such/robot.yaml");
    ADD_FAILURE();
  } catch (const FileError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/no/such/robot.yaml: cannot open the file for reading (No such file or directory)");
  }
}

TEST(ReadTextFile, APipeIsReadUpToTheLimitOnly) {
  // /dev/zero has no size to ask for: the reader must stop one piece past the limit.
  try {
    readTextFile("/dev/zero");
    ADD_FAILURE();
  } catch (const FileError& e) {
    EXPECT_EQ(std::string(e.what()), "/dev/zero: larger than 16 MB: too large for a robot or scene file");
  }
}

}  // namespace
}  // namespace kinelab::test
