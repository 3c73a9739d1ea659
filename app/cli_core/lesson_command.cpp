// The lesson commands: each step said on one line, what it shows in brackets.
#include "lesson_command.hpp"

#include "lesson_check.hpp"
#include "lesson_file.hpp"
#include "scene_document.hpp"
#include "usage_error.hpp"

namespace kinelab {
namespace {

constexpr const char* kLessonsHelp = R"(kinelab lessons
  The built-in lessons (assets/lessons/), each with its title and number of steps. Present one
  with kinelab gui LESSON.
)";

constexpr const char* kLessonHelp = R"(kinelab lesson LESSON [--html FILE] [--slides DIR [--size WxH] [--ui-scale S]]
  Reads the lesson (a built-in lesson's name or a lesson file; the format is
  assets/lessons/README.md), checks every step against the scene or robot it shows (its q within
  the limits, its time within the run, its construction row, its caption's maths, and that its
  derivation has the step the lesson names), and lists the steps: each one's subject and what it
  shows. A bad lesson file is named with its line and key. Present it with kinelab gui LESSON.
  --slides DIR  write each step's presentation-mode picture, caption and all, headless (EGL), as
                DIR/NN-title.png (the folder is made when missing), and beside it
                NN-title-plot.svg where the step shows a plot, NN-title-formula.svg where it shows
                a derivation step: for a PDF or a slide deck.
  --html FILE  write the lesson as one self-contained HTML file (at most 3 MB): the page, its data,
                the lesson and the lesson's own scenes, robots and meshes inline, compressed. It
                opens from disk (double-click, a USB stick), offline, in a browser with WebGL2 and
                DecompressionStream; FILE?step=K opens at step K. The built-in scenes and robots
                are the page's own, as it was built (./setup.sh web builds it; KINELAB_SITE names
                another build's site folder). Meshes go in as STL or OBJ, which the page reads.
  --size WxH  the slides' size (default 1920x1080; each side 16 to 3840 px, at most 3840x2160);
  --ui-scale S  the panels' and captions' scale (default 1). Files of the slides' names are
                replaced; others in DIR are left.
)";

/// "scene seed-inverse; q given; its own run: transpose CLIK with K = 500/s, dt = 1 ms; construction row 2 (standard);
/// derivation 'A1: joint 1's transform'; plot error".
std::string shows(const LessonStep& step) {
  std::string text = (step.is_scene ? "scene " : "robot ") + step.subject;
  if (step.q) text += "; q given";
  if (step.motion) text += "; its own run: " + clikSummary(step.motion->clik);
  if (const auto& c = step.construction)
    text += c->both ? "; both conventions"
                    : "; construction row " + std::to_string(c->row) + " (" + dhConventionName(c->convention) + ")";
  if (!step.derivation.empty())
    text += "; derivation '" + step.derivation + "'" +
            (step.derivation_as ? std::string(" as ") + descriptionKindName(*step.derivation_as) : "");
  if (step.plot) text += std::string("; plot ") + kPlotTabNames.name(*step.plot);
  if (step.task) text += std::string("; task ") + kTaskKindNames.name(step.task->kind);
  return text;
}

}  // namespace

const std::vector<std::string>& lessonValuedOptions() {
  static const std::vector<std::string> names = {"slides", "size", "ui-scale", "html"};
  return names;
}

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
  checkLesson(lesson);
  out << lesson.title << ": " << lesson.steps.size() << (lesson.steps.size() == 1 ? " step\n" : " steps\n");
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
