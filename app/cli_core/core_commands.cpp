// The GL-free commands by name.
#include "core_commands.hpp"

#include <sstream>

#include "check_dh_command.hpp"
#include "clik_commands.hpp"
#include "derive_command.hpp"
#include "kinematics_commands.hpp"
#include "lesson_command.hpp"
#include "robot_argument.hpp"

namespace kinelab {

const std::vector<std::string>& coreValuedOptions() {
  static const std::vector<std::string> names =
      withUrdfOptions({"max-iter", "output", "method", "gain", "dt", "k0", "grid", "samples", "seed", "dh", "as",
                       "dh-rule", "what", "keep", "format", "against", "csv"});
  return names;
}

std::optional<int> runCoreCommand(const CommandLine& line, std::ostream& out, std::ostream& err) {
  const std::string& c = line.command;
  if (c == "demo") return runDemo(line, out);
  if (c == "fk") return runFk(line, out);
  if (c == "derive") return runDerive(line, out);
  if (c == "check-dh") return runCheckDh(line, out);
  if (c == "ik") return runIk(line, out, err);
  if (c == "jacobian") return runJacobian(line, out);
  if (c == "presets") return runPresets(line, out);
  if (c == "clik") return runClikCommand(line, out);
  if (c == "scenes") return runScenes(line, out);
  if (c == "lessons") return runLessons(line, out);
  if (c == "lesson") return runLesson(line, out);
  if (c == "workspace") return runWorkspace(line, out);
  return std::nullopt;
}

int runCoreCommandText(const std::string& text, std::ostream& out, std::ostream& err) {
  std::istringstream split(text);
  std::vector<std::string> words{"kinelab"};
  for (std::string word; split >> word;) words.push_back(word);
  std::vector<const char*> argv;
  for (const std::string& word : words) argv.push_back(word.c_str());
  const CommandLine line = parseCommandLine(static_cast<int>(argv.size()), argv.data(), coreValuedOptions());
  if (const std::optional<int> status = runCoreCommand(line, out, err)) return *status;
  throw UsageError("'" + line.command + "' is not one of the commands without GL or video");
}

}  // namespace kinelab
