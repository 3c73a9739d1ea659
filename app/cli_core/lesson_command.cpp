// The lesson commands: each step said on one line, what it shows in brackets.
#include "lesson_command.hpp"

#include "lesson_check.hpp"
#include "lesson_file.hpp"
#include "usage_error.hpp"

namespace kinelab {
namespace {

constexpr const char* kLessonsHelp = R"(kinelab lessons
  The built-in lessons (assets/lessons/), each with its title and number of steps. Present one
  with kinelab gui LESSON.
)";

constexpr const char* kLessonHelp = R"(kinelab lesson LESSON
  Reads the lesson (a built-in lesson's name or a lesson file; the format is
  assets/lessons/README.md), checks every step against the scene or robot it shows (its q within
  the limits, its time within the run, its construction row, its caption's maths, and that its
  derivation has the step the lesson names), and lists the
  steps: each one's subject and what it shows. A bad lesson file is named with its line and key.
  Present it with kinelab gui LESSON.
)";

/// "seed-inverse; q; construction row 2 (standard); derivation 'A1: joint 1's transform'; plot error".
std::string shows(const LessonStep& step) {
  std::string text = (step.is_scene ? "scene " : "robot ") + step.subject;
  if (step.q) text += "; q given";
  if (const auto& c = step.construction)
    text += c->both ? "; both conventions"
                    : "; construction row " + std::to_string(c->row) + " (" + dhConventionName(c->convention) + ")";
  if (!step.derivation.empty())
    text += "; derivation '" + step.derivation + "'" +
            (step.derivation_as ? std::string(" as ") + descriptionKindName(*step.derivation_as) : "");
  if (step.plot) text += std::string("; plot ") + kPlotTabNames.name(*step.plot);
  return text;
}

}  // namespace

int runLessons(const CommandLine& line, std::ostream& out) {
  line.allowOnly({});
  for (const std::string& name : lessonNames()) {
    const Lesson lesson = loadLesson(name);
    out << name << ": " << lesson.title << " (" << lesson.steps.size() << " steps)\n";
  }
  return 0;
}

int runLesson(const CommandLine& line, std::ostream& out) {
  line.allowOnly({});
  if (line.positional.size() != 1) throw UsageError("'lesson' takes one LESSON (a built-in lesson or a lesson file)");
  const Lesson lesson = loadLesson(line.positional[0]);
  checkDerivationTitles(lesson);
  out << lesson.title << ": " << lesson.steps.size() << " steps\n";
  for (std::size_t k = 0; k < lesson.steps.size(); ++k)
    out << "  " << k + 1 << ". " << lesson.steps[k].title << "  [" << shows(lesson.steps[k]) << "]\n";
  return 0;
}

const char* lessonCommandHelp(const std::string& command) {
  if (command == "lessons") return kLessonsHelp;
  if (command == "lesson") return kLessonHelp;
  return nullptr;
}

}  // namespace kinelab
