// Running the kinelab executable as a user does, for the command-line tests: its output (stdout
// and stderr together) and exit status.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cstdio>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>

namespace kinelab::test {

struct CliRun {
  int status = -1;
  std::string out;  // stdout and stderr together
};

/// `kinelab ARGUMENTS` run through the shell (so `prefix` may hold `ulimit -f 64;` or `cd DIR &&`),
/// with `environment` ("NAME=value ...") set for it.
inline CliRun runKinelab(const std::string& arguments, const std::string& environment = "",
                         const std::string& prefix = "") {
  CliRun run;
  const std::string command = prefix + (environment.empty() ? "" : "env " + environment + " ") +
                              std::string(KINELAB_EXECUTABLE) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) run.out += buffer.data();
  const int raw = pclose(pipe);
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return run;
}

inline bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

/// The run's JSON: its first line (a --json command prints one line; a failing one its message on
/// stderr after it). A parse error fails the test that asked, with the output in the message.
inline nlohmann::json jsonOf(const CliRun& run) {
  try {
    return nlohmann::json::parse(run.out.substr(0, run.out.find('\n')));
  } catch (const nlohmann::json::parse_error& e) {
    ADD_FAILURE() << "not JSON (" << e.what() << "): " << run.out;
    return {};
  }
}

/// A JSON array of arrays as a matrix (rows x columns).
inline Eigen::MatrixXd matrixOf(const nlohmann::json& rows) {
  Eigen::MatrixXd m(rows.size(), rows.empty() ? 0 : rows[0].size());
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < rows[r].size(); ++c)
      m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = rows[r][c].get<double>();
  return m;
}

inline int lineCount(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

/// A command line that must be refused: exit status 2 and one line that says `message`.
struct RefusedCommand {
  const char* arguments;
  const char* message;
};
inline void expectRefused(std::initializer_list<RefusedCommand> cases) {
  for (const RefusedCommand& c : cases) {
    const CliRun run = runKinelab(c.arguments);
    EXPECT_EQ(run.status, 2) << c.arguments << "\n" << run.out;
    EXPECT_TRUE(contains(run.out, c.message)) << c.arguments << "\n" << run.out;
    EXPECT_EQ(lineCount(run.out), 1) << c.arguments << "\n" << run.out;
  }
}

}  // namespace kinelab::test
