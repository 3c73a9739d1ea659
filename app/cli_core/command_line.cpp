// Parsing of the command line.
#include "command_line.hpp"

#include <algorithm>

#include "file_error.hpp"

namespace kinelab {

void CommandLine::allowOnly(const std::vector<std::string>& allowed) const {
  for (const auto& [name, value] : options) {
    if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) continue;
    std::string takes;
    for (const std::string& option : allowed) takes += (takes.empty() ? "--" : ", --") + option;
    throw UsageError("unknown option --" + name + " for " + (command.empty() ? "plain kinelab" : "'" + command + "'") +
                     " (it takes " + (takes.empty() ? "none" : takes) + ")");
  }
}

double CommandLine::number(std::size_t index, const std::string& what, const NumberRange& range, double scale) const {
  return checkedNumber(positional.at(index), what, range, scale);
}

double CommandLine::numberOption(const std::string& name, double fallback, const NumberRange& range) const {
  const auto it = options.find(name);
  return it == options.end() ? fallback : checkedNumber(it->second, "--" + name, range);
}

std::string CommandLine::textOption(const std::string& name, const std::string& fallback) const {
  const auto it = options.find(name);
  return it == options.end() ? fallback : it->second;
}

CommandLine parseCommandLine(int argc, const char* const argv[], const std::vector<std::string>& valued_options) {
  CommandLine line;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--", 0) == 0 && arg.size() > 2) {
      std::string name = arg.substr(2), value;
      if (const auto eq = name.find('='); eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
      } else if (std::find(valued_options.begin(), valued_options.end(), name) != valued_options.end()) {
        if (i + 1 >= argc) throw UsageError("option --" + name + " needs a value");
        value = argv[++i];
      }
      if (!line.options.emplace(name, value).second) throw UsageError("option --" + name + " is given twice");
    } else if (arg == "-h") {
      line.options["help"] = "";
    } else if (arg == "-o" || arg == "-n") {  // short forms of --output and --samples
      const std::string name = arg == "-o" ? "output" : "samples";
      if (i + 1 >= argc) throw UsageError("option " + arg + " needs a value");
      if (!line.options.emplace(name, argv[++i]).second)
        throw UsageError("option --" + name + " (" + arg + ") is given twice");
    } else if (line.command.empty()) {
      line.command = arg;
    } else {
      line.positional.push_back(arg);
    }
  }
  return line;
}

}  // namespace kinelab
