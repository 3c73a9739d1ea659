// `kinelab lessons` (the built-in lessons) and `kinelab lesson LESSON` (a lesson file read and
// checked, its steps listed: what each shows).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "command_line.hpp"

namespace kinelab {

/// The options `kinelab lesson` takes with a value (its exports': --html, --slides, --size, --ui-scale).
const std::vector<std::string>& lessonValuedOptions();

int runLessons(const CommandLine& line, std::ostream& out);
/// Bad input (a lesson file that does not read, with its file, line and key) throws (status 2).
int runLesson(const CommandLine& line, std::ostream& out);

/// The help text of lessons or lesson, or null for another command.
const char* lessonCommandHelp(const std::string& command);

}  // namespace kinelab
