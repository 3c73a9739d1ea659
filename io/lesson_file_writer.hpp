// A lesson as a lesson file (YAML, the format of assets/lessons/README.md): what the app's "save
// lesson" writes. Degrees and metres with every digit kept, so that the file reads back as the same
// lesson (the same steps, subjects, configurations, views, captions and what each step shows).
#pragma once

#include <string>

#include "lesson_file.hpp"

namespace kinelab {

/// The file's text. A step's subject is a built-in's name as it is, or a file written relative to
/// `folder`, the lesson file's folder; its whole display is written (the time a scene's only), so
/// that the step shows what it showed whatever its subject's own display becomes.
/// Throws std::invalid_argument for a lesson of no steps, or past kMaxLessonSteps; FileError or
/// std::invalid_argument when a step's subject does not load (its joints say which values are angles).
std::string lessonFileText(const Lesson& lesson, const std::string& folder);
/// Writes it to `path` all or nothing, once the text reads back as a lesson (from `path`'s folder);
/// throws std::runtime_error naming the file when it cannot, or why the lesson would not read back.
void saveLessonFile(const Lesson& lesson, const std::string& path);

}  // namespace kinelab
