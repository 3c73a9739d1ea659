// libFuzzer target: the command line over every subcommand. The input is the arguments, one per
// line; each is parsed and checked as `kinelab` would (fk, ik and jacobian evaluated; clik,
// workspace, render and gui up to their checked request), and any error is one of Kinelab's own.
#include <cstddef>
#include <cstdint>
#include <new>
#include <sstream>
#include <string>
#include <vector>

#include "clik_commands.hpp"
#include "command_line.hpp"
#include "commands.hpp"
#include "convert_command.hpp"
#include "file_error.hpp"
#include "fuzz_support.hpp"
#include "gui_command.hpp"
#include "kinematics_commands.hpp"
#include "plot_command.hpp"
#include "render_options.hpp"
#include "usage_error.hpp"

namespace {

using namespace kinelab;

/// Reads and checks `line` as runCommand would, throwing the same errors, but runs nothing that
/// takes long or touches a display or the disk beyond reading: fk and jacobian are evaluated; ik,
/// clik, workspace, render and gui stop once their request is checked and loaded.
void checkCommand(const CommandLine& line) {
  std::ostringstream discarded;
  const std::string& c = line.command;
  if (c == "fk" || c == "jacobian" || c == "demo" || c == "presets" || c == "scenes") {
    runCommand(line, discarded, discarded);
  } else if (c == "ik") {
    parseIkRequest(line);
  } else if (c == "clik") {
    parseClikRequest(line);
  } else if (c == "workspace") {
    parseWorkspaceRequest(line);
  } else if (c == "render") {
    const RenderRequest request = parseRenderRequest(line);
    SceneDocument document = loadDocument(request.subject, request.urdf);
    ViewState view = initialView(document);
    applyRequest(request, document, view);
  } else if (c == "plot") {
    loadDocument(parsePlotRequest(line).subject);
  } else if (c == "convert") {
    parseConvertRequest(line);
  } else if (c == "gui" || c.empty()) {
    parseGuiRequest(line);
  } else {
    throw UsageError("unknown command '" + line.command + "'");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  // File arguments keep to real files: /dev/stdin would wait for input, which is not a bug.
  if (input.find("/dev") != std::string::npos || input.find("/proc") != std::string::npos) return 0;
  std::vector<std::string> arguments{"kinelab"};
  std::istringstream lines(input);
  for (std::string argument; std::getline(lines, argument) && arguments.size() < 64;) arguments.push_back(argument);
  std::vector<const char*> argv;
  for (const std::string& a : arguments) argv.push_back(a.c_str());
  try {
    const kinelab::CommandLine line = kinelab::parseCommandLine(
        static_cast<int>(argv.size()), argv.data(), kinelab::valuedOptions(arguments.size() > 1 ? arguments[1] : ""));
    if (line.command == "help" || line.flag("help")) return 0;
    checkCommand(line);
  } catch (const std::bad_alloc& e) {
    kinelab::fuzz::finding("an allocation failed instead of a size being checked", input);
  } catch (const std::exception& e) {
    kinelab::fuzz::checkOwnWords(e.what(), input);
  }
  return 0;
}
