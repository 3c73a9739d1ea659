// Running the kinelab executable as a user does, for the command-line tests: its output (stdout
// and stderr together) and exit status.
#pragma once

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>

namespace kinelab::test {

struct CliRun {
  int status = -1;
  std::string out;  // stdout and stderr together
};

/// `kinelab ARGUMENTS` run through the shell (so `prefix` may hold `ulimit -f 64;` or `cd DIR &&`),
/// with `environment` ("NAME=value ...") set for it.
inline CliRun runKinelab(const std::string& arguments, const std::string& environment = "", const std::string& prefix = "") {
  CliRun run;
  const std::string command = prefix + (environment.empty() ? "" : "env " + environment + " ") + std::string(KINELAB_EXECUTABLE) +
                              " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) run.out += buffer.data();
  const int raw = pclose(pipe);
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return run;
}

inline bool contains(const std::string& haystack, const std::string& needle) { return haystack.find(needle) != std::string::npos; }

inline int lineCount(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

}  // namespace kinelab::test
