// Each listed command through runCoreCommand, as `kinelab` would run it.
#include "self_check.hpp"

#include <fstream>
#include <sstream>

#include "core_commands.hpp"

namespace kinelab {

void runSelfCheck(const std::string& list_path, std::ostream& out) {
  std::ifstream list(list_path);
  if (!list) out << "error: no command list " << list_path << '\n';
  for (std::string text; std::getline(list, text);) {
    if (text.empty() || text[0] == '#') continue;
    std::ostringstream result, errors;
    try {
      runCoreCommandText(text, result, errors);
    } catch (const std::exception& e) {
      errors << "error: " << e.what() << '\n';
    }
    out << "selftest> " << text << '\n' << result.str() << errors.str() << std::flush;
  }
  out << "selftest done" << std::endl;
}

}  // namespace kinelab
