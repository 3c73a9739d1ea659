// `kinelab lesson LESSON --slides DIR --html FILE`: a lesson's steps as slides, headless, and the
// lesson as one HTML file (the listing without
// an export is cli_core's lesson command).
#pragma once

#include <ostream>

#include "command_line.hpp"

namespace kinelab {

/// True when `line` (a `lesson` command) asks for an export, which needs GL or the built page: --slides, --html.
bool asksForLessonExport(const CommandLine& line);

/// Writes the HTML file and the slides, and says what was written. Throws UsageError for bad options,
/// std::runtime_error naming the step that cannot be shown (status 2).
int runLessonExport(const CommandLine& line, std::ostream& out);

}  // namespace kinelab
