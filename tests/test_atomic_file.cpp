// Every file Kinelab writes is all or nothing: a write that fails midway (a full disk, a file-size
// limit, an error in the writer) leaves the file that was there, and no temporary file behind.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "atomic_file.hpp"

namespace kinelab::test {
namespace {

namespace fs = std::filesystem;

/// A fresh, empty folder for one test.
fs::path freshFolder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("kinelab-atomic-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::string contentOf(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream content;
  content << in.rdbuf();
  return content.str();
}

/// The names in `folder`: a failed write must leave no temporary file there.
std::vector<std::string> namesIn(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(AtomicFile, WritesTheWholeFileWithTheUsualPermissions) {
  const fs::path folder = freshFolder("whole");
  const fs::path file = folder / "out.csv";
  const mode_t old_mask = ::umask(022);
  writeFileAtomically(file.string(), [](std::ostream& out) {
    for (int i = 0; i < 100000; ++i) out << i << '\n';  // several buffers' worth
  });
  ::umask(old_mask);
  const std::string content = contentOf(file);
  EXPECT_EQ(content.substr(0, 6), "0\n1\n2\n");
  EXPECT_EQ(content.size(), 588890u);
  struct stat info {};
  ASSERT_EQ(::stat(file.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0644u);
  EXPECT_EQ(namesIn(folder), std::vector<std::string>{"out.csv"});
}

TEST(AtomicFile, AWriterThatFailsMidwayLeavesTheOldFile) {
  const fs::path folder = freshFolder("throws");
  const fs::path file = folder / "robot.yaml";
  writeFileAtomically(file.string(), std::string("the old robot\n"));
  EXPECT_THROW(writeFileAtomically(file.string(),
                                   [](std::ostream& out) {
                                     out << std::string(1 << 20, 'x');
                                     throw std::runtime_error("the writer failed");
                                   }),
               std::runtime_error);
  EXPECT_EQ(contentOf(file), "the old robot\n");
  EXPECT_EQ(namesIn(folder), std::vector<std::string>{"robot.yaml"});
}

TEST(AtomicFile, AFileSizeLimitFailsTheWriteWithItsReasonAndLeavesTheOldFile) {
  const fs::path folder = freshFolder("limit");
  const fs::path file = folder / "cloud.ply";
  writeFileAtomically(file.string(), std::string("the old cloud\n"));
  // In a child process: the limit applies to the whole process.
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    reportFileSizeLimitAsAnError();
    const rlimit limit{64 * 1024, 64 * 1024};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    try {
      writeFileAtomically(file.string(), std::string(1 << 20, 'x'));
    } catch (const std::runtime_error& e) {
      const std::string expected = "cannot write " + file.string() + ": File too large (the file was left as it was)";
      ::_exit(std::string(e.what()) == expected ? 0 : 2);
    }
    ::_exit(1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "the child was killed (SIGXFSZ?)";
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: the write did not fail; 2: another message";
  EXPECT_EQ(contentOf(file), "the old cloud\n");
  EXPECT_EQ(namesIn(folder), std::vector<std::string>{"cloud.ply"});
}

TEST(AtomicFile, AMissingFolderIsNamed) {
  try {
    writeFileAtomically("/no/such/folder/out.png", std::string("x"));
    ADD_FAILURE() << "wrote into a missing folder";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot write /no/such/folder/out.png: No such file or directory (the file was left as it was)");
  }
}

}  // namespace
}  // namespace kinelab::test
