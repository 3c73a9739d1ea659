// Lesson files: a lecture as an ordered list of steps, each a scene or robot shown at a moment, in
// a view, with a caption (inline LaTeX between $...$), presenter notes, and what the step shows
// (a derivation step, a construction row, a plot tab). YAML, told apart from scenes and robot
// files by its top-level `lesson:` key (assets/lessons/; the format is assets/lessons/README.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "description_conversion.hpp"
#include "display_settings.hpp"
#include "file_error.hpp"
#include "lesson_task.hpp"
#include "number_range.hpp"
#include "scene_file.hpp"

namespace kinelab {

/// The D-H construction a step shows: one row in a convention, or both conventions side by side.
struct LessonConstruction {
  int row = 1;  ///< 1..n; unused with `both`
  DhConvention convention = DhConvention::Standard;
  bool both = false;
};

struct LessonStep {
  std::string title;
  int line = 0;           ///< where the step starts in its file, for messages
  std::string subject;    ///< a built-in scene's or robot's name, or a file's path (from the lesson's folder)
  bool is_scene = false;  ///< `scene:`, not `robot:`
  /// The arm's configuration (SI: rad, m): shown jogged, off the run. None: the scene's moment.
  std::optional<std::vector<double>> q;
  /// The step's own run where it edits its subject's (`path:`, `initial:`, `clik:`, `obstacles:`, as
  /// a scene file has them, over the subject's run) or gives a bare robot one (a `path:`); none: the
  /// subject's own run, if any.
  std::optional<SceneMotion> motion;
  DisplaySettings display;                       ///< the subject's own `display:`, the step's `display:` over it
  std::string caption;                           ///< text with $...$ maths; may span lines
  std::string notes;                             ///< the presenter's, shown in the panels
  std::string derivation;                        ///< the title of a derivation step to show beside the arm, or empty
  std::optional<DescriptionKind> derivation_as;  ///< the derivation in this description; none: the robot's own
  std::optional<LessonConstruction> construction;
  std::optional<PlotTab> plot;
  std::optional<LessonTask> task;  ///< for the students, checked by the app
};

struct Lesson {
  std::string title;
  std::string description;
  std::string file;  ///< where it was read from
  std::vector<LessonStep> steps;
};

/// Lessons of more steps are refused: a lecture of 200 slides is two (ranges::kLessonStep).
inline constexpr std::size_t kMaxLessonSteps = static_cast<std::size_t>(ranges::kLessonStep.highest);

/// Reads a lesson file. Throws FileError naming file, line and key for any problem: an unknown key,
/// a subject that does not load, a q of the wrong size or out of the joint's range, a time outside
/// the run, a caption whose maths does not read, a construction row the robot does not have, a
/// task that is not one of the kinds or lacks what its kind needs, an edit of the run that a scene
/// file would refuse.
Lesson loadLessonFile(const std::string& path);
Lesson parseLessonFile(const std::string& text, const std::string& file);

/// Names of the built-in lessons (assets/lessons/*.yaml), sorted.
std::vector<std::string> lessonNames();
/// A lesson by built-in name or file path; throws std::invalid_argument naming the lessons otherwise.
Lesson loadLesson(const std::string& name_or_path);
/// True when `name_or_path` is a built-in lesson's name or a YAML file with a top-level `lesson`
/// key. Reads the file; false when it cannot.
bool namesLesson(const std::string& name_or_path);

/// The caption's parts in order: plain text, and the maths between $...$ (without the dollars).
/// Throws std::invalid_argument for an unclosed $.
struct CaptionPart {
  std::string text;
  bool math = false;
};
std::vector<CaptionPart> captionParts(const std::string& caption);
/// Why the caption's maths does not read (an unclosed $, or LaTeX outside the typesetter's subset);
/// empty when it reads.
std::string captionMathsProblem(const std::string& caption);

}  // namespace kinelab
