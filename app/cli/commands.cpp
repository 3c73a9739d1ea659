// The command line's subcommands: their valued options, and running them.
#include "commands.hpp"

#include <cstdlib>

#include "check_dh_command.hpp"
#include "convert_command.hpp"
#include "clik_commands.hpp"
#include "core_commands.hpp"
#include "derive_command.hpp"
#include "kinematics_commands.hpp"
#include "lesson_command.hpp"
#include "lesson_export_command.hpp"
#include "render_command.hpp"
#include "render_options.hpp"
#include "gui_command.hpp"
#include "plot_command.hpp"

namespace kinelab {
namespace {

bool hasDisplay() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (x11 && *x11) || (wayland && *wayland);
}

[[noreturn]] void unknownCommand(const CommandLine& line) {
  throw UsageError("unknown command '" + line.command + "'");
}

}  // namespace

const std::vector<std::string>& valuedOptions(const std::string& command) {
  if (command == "render") return renderValuedOptions();
  if (command == "plot") return plotValuedOptions();
  if (command == "lesson") return lessonValuedOptions();
  return command == "gui" ? guiValuedOptions() : coreValuedOptions();
}

int runCommand(const CommandLine& line, std::ostream& out, std::ostream& err) {
  const std::string& c = line.command;
  if (c.empty()) {
    if (hasDisplay()) return runGuiCommand(line, out);
    line.allowOnly({});  // the headless default job has no options: '--version' must not write a screenshot
    return runDefaultScreenshot(out);
  }
  if (c == "gui") return runGuiCommand(line, out);
  if (c == "lesson" && asksForLessonExport(line)) return runLessonExport(line, out);
  if (const std::optional<int> status = runCoreCommand(line, out, err)) return *status;
  if (c == "render") return runRender(line, out);
  if (c == "plot") return runPlot(line, out);
  if (c == "convert") return runConvert(line, out);
  unknownCommand(line);
}

const char* commandHelp(const std::string& command) {
  for (const auto help : {kinematicsCommandHelp, deriveCommandHelp, checkDhCommandHelp, lessonCommandHelp,
                          clikCommandHelp, renderCommandHelp, plotCommandHelp, guiCommandHelp, convertCommandHelp})
    if (const char* text = help(command)) return text;
  return nullptr;
}

}  // namespace kinelab
