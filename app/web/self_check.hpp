// The page's self-check (?selftest): the commands of web/selftest-commands.txt run by the same
// code as the native command line, each printed with its words, for tests/web/ to compare with
// the native build's numbers.
#pragma once

#include <ostream>
#include <string>

namespace kinelab {

/// Runs every command of `list_path` ('#' comments and blank lines skipped), writing "selftest> "
/// and its words, then its output (JSON for --json commands), then "selftest done". A command that
/// fails writes "error: " and why in place of its output; the rest still run.
void runSelfCheck(const std::string& list_path, std::ostream& out);

}  // namespace kinelab
