// Lesson files written and read back: every built-in lesson and a lesson of a course's own files
// (its subjects written relative to wherever the lesson is saved) come back as the same steps.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "lesson_file.hpp"
#include "lesson_file_writer.hpp"

namespace kinelab::test {
namespace {

namespace fs = std::filesystem;

void expectSameDisplay(const DisplaySettings& a, const DisplaySettings& b, const std::string& where) {
  EXPECT_TRUE(a.options == b.options) << where;
  EXPECT_EQ(a.camera.view, b.camera.view) << where;
  EXPECT_EQ(a.camera.projection, b.camera.projection) << where;
  EXPECT_EQ(a.camera.azimuth, b.camera.azimuth) << where;
  EXPECT_EQ(a.camera.elevation, b.camera.elevation) << where;
  EXPECT_EQ(a.camera.distance, b.camera.distance) << where;
  EXPECT_EQ(a.cloud_colouring, b.cloud_colouring) << where;
  EXPECT_EQ(a.workspace_samples, b.workspace_samples) << where;
  EXPECT_EQ(a.time, b.time) << where;
}

void expectSameRun(const std::optional<SceneMotion>& a, const std::optional<SceneMotion>& b, const std::string& where) {
  ASSERT_EQ(a.has_value(), b.has_value()) << where;
  if (!a) return;
  EXPECT_EQ(a->initial_q, b->initial_q) << where;
  EXPECT_EQ(a->plan.waypoints, b->plan.waypoints) << where;
  EXPECT_EQ(a->path.duration(), b->path.duration()) << where;
  const ClikOptions &s = a->clik, &t = b->clik;
  EXPECT_EQ(s.method, t.method) << where;
  EXPECT_EQ(s.dt, t.dt) << where;
  EXPECT_EQ(s.gain, t.gain) << where;
  EXPECT_EQ(s.task, t.task) << where;
  EXPECT_EQ(s.relaxed, t.relaxed) << where;
  EXPECT_EQ(s.secondary, t.secondary) << where;
  EXPECT_EQ(s.settle_time, t.settle_time) << where;
  EXPECT_EQ(s.damping, t.damping) << where;
  EXPECT_EQ(s.k0, t.k0) << where;
  EXPECT_EQ(s.divergence_bound, t.divergence_bound) << where;
  EXPECT_EQ(s.joint_rate_limit.has_value(), t.joint_rate_limit.has_value()) << where;
  EXPECT_EQ(s.joint_rate_override, t.joint_rate_override) << where;
  EXPECT_EQ(a->plan.segments.size(), b->plan.segments.size()) << where;
  EXPECT_EQ(a->plan.rotations.size(), b->plan.rotations.size()) << where;
  ASSERT_EQ(s.obstacles.size(), t.obstacles.size()) << where;
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    EXPECT_EQ(s.obstacles[i].centre, t.obstacles[i].centre) << where;
    EXPECT_EQ(s.obstacles[i].radius, t.obstacles[i].radius) << where;
  }
}

void expectSameLesson(const Lesson& a, const Lesson& b) {
  EXPECT_EQ(a.title, b.title);
  EXPECT_EQ(a.description, b.description);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t k = 0; k < a.steps.size(); ++k) {
    const LessonStep &s = a.steps[k], &t = b.steps[k];
    const std::string where = a.title + " step " + std::to_string(k + 1);
    EXPECT_EQ(s.title, t.title) << where;
    EXPECT_EQ(fs::weakly_canonical(s.subject), fs::weakly_canonical(t.subject)) << where;
    EXPECT_EQ(s.is_scene, t.is_scene) << where;
    EXPECT_EQ(s.q, t.q) << where << ": every digit kept";
    expectSameRun(s.motion, t.motion, where);
    expectSameDisplay(s.display, t.display, where);
    EXPECT_EQ(s.caption, t.caption) << where;
    EXPECT_EQ(s.notes, t.notes) << where;
    EXPECT_EQ(s.derivation, t.derivation) << where;
    EXPECT_EQ(s.derivation_as, t.derivation_as) << where;
    ASSERT_EQ(s.construction.has_value(), t.construction.has_value()) << where;
    if (s.construction) {
      EXPECT_EQ(s.construction->both, t.construction->both) << where;
      if (!s.construction->both) {
        EXPECT_EQ(s.construction->row, t.construction->row) << where;
        EXPECT_EQ(s.construction->convention, t.construction->convention) << where;
      }
    }
    EXPECT_EQ(s.plot, t.plot) << where;
    ASSERT_EQ(s.task.has_value(), t.task.has_value()) << where;
    if (s.task) {
      EXPECT_EQ(s.task->kind, t.task->kind) << where;
      EXPECT_EQ(s.task->prompt, t.task->prompt) << where;
      EXPECT_EQ(s.task->position, t.task->position) << where;
      EXPECT_EQ(s.task->answer, t.task->answer) << where;
      EXPECT_EQ(s.task->within, t.task->within) << where;
      EXPECT_EQ(s.task->row, t.task->row) << where;
      EXPECT_EQ(s.task->tool_angle, t.task->tool_angle) << where;
      EXPECT_EQ(s.task->rpy.has_value(), t.task->rpy.has_value()) << where;
    }
  }
}

fs::path scratch(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("kinelab-lesson-writer-" + std::to_string(::getpid()));
  fs::create_directories(folder / "elsewhere");
  return folder / name;
}

TEST(LessonFileWriter, EveryBuiltInLessonReadsBackTheSame) {
  for (const std::string& name : lessonNames()) {
    const Lesson lesson = loadLesson(name);
    const fs::path file = scratch(name + ".yaml");
    saveLessonFile(lesson, file.string());
    expectSameLesson(lesson, loadLessonFile(file.string()));
  }
}

TEST(LessonFileWriter, ACoursesOwnFilesAreNamedFromWhereTheLessonIsSaved) {
  const Lesson lesson = loadLesson(KINELAB_TEST_DATA "/lesson-own-files/lessons/course.yaml");
  const fs::path file = scratch("elsewhere/course.yaml");
  saveLessonFile(lesson, file.string());
  const Lesson back = loadLessonFile(file.string());
  expectSameLesson(lesson, back);
  const std::string text = lessonFileText(lesson, file.parent_path().string());
  EXPECT_NE(text.find("robot: \"../../"), std::string::npos) << "a relative path, not an absolute one:\n" << text;
}

// A step's own run is written as what it changes of its subject's: what it takes away (the
// obstacles, the objective) said as none; a run a step cannot say is refused.
TEST(LessonFileWriter, AStepsOwnRunReadsBackTheSame) {
  const Lesson lesson = parseLessonFile(
      "lesson: Runs\nunits: {angle: deg, length: m}\nsteps:\n"
      "  - {title: T, scene: seed-inverse-ik-start, clik: {method: transpose, gain: {x: 50}}}\n"
      "  - {title: O, scene: seed-obstacle, clik: {secondary: {objective: none}}, obstacles: []}\n"
      "  - {title: L, robot: seed-scara, initial: {q: [10, -20, 0.5, 0]}, path: {waypoints: [[0.6, 0.5, 0.5], "
      "[0.7, 0.4, 0.6]], segments: [{type: line, duration: 4}]}}\n",
      "runs.yaml");
  const fs::path file = scratch("runs.yaml");
  saveLessonFile(lesson, file.string());
  expectSameLesson(lesson, loadLessonFile(file.string()));
  const std::string text = lessonFileText(lesson, file.parent_path().string());
  EXPECT_NE(text.find("obstacles: []"), std::string::npos) << text;
  const std::string first_step =
      text.substr(text.find("title: \"T\""), text.find("title: \"O\"") - text.find("title: \"T\""));
  EXPECT_EQ(first_step.find("initial:"), std::string::npos) << "the scene's own start is left to it:\n" << first_step;
  EXPECT_EQ(first_step.find("path:"), std::string::npos) << "the scene's own path is left to it:\n" << first_step;
  EXPECT_NE(first_step.find("clik:"), std::string::npos) << first_step;
  EXPECT_NE(text.find("objective: none"), std::string::npos) << text;

  Lesson dropped = parseLessonFile(
      "lesson: Runs\nunits: {angle: deg, length: m}\nsteps:\n  - {title: W, scene: seed-as-written, clik: {dt: "
      "0.001}}\n",
      "runs.yaml");
  ASSERT_TRUE(dropped.steps[0].motion && dropped.steps[0].motion->clik.joint_rate_override);
  dropped.steps[0].motion->clik.joint_rate_override.reset();
  try {
    lessonFileText(dropped, file.parent_path().string());
    ADD_FAILURE() << "a rate override taken away was written";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the run has no rate override where its scene has one"), std::string::npos)
        << e.what();
  }
}

TEST(LessonFileWriter, CaptionsOfSeveralLinesReadBackAndWhatWouldNotIsRefused) {
  Lesson lesson = loadLesson("puma560-wrist");
  lesson.steps[0].caption = "Two lines:\n$\\theta_1$ and $d_3$, with a \"quote\" and a # not a comment.";
  const fs::path file = scratch("captions.yaml");
  saveLessonFile(lesson, file.string());
  EXPECT_EQ(loadLessonFile(file.string()).steps[0].caption, lesson.steps[0].caption);
  lesson.steps[0].caption = " starts with a space\nand goes on";  // a YAML block would not read this back
  saveLessonFile(lesson, file.string());
  EXPECT_EQ(loadLessonFile(file.string()).steps[0].caption, lesson.steps[0].caption);
  (*lesson.steps[0].q)[1] = 10.0;  // rad: past q2's limits
  try {
    saveLessonFile(lesson, scratch("refused.yaml").string());
    FAIL() << "a lesson that does not read back was written";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the lesson was not saved, since it would not read back: "), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("steps[0].q[1]"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(scratch("refused.yaml")));
  lesson.steps.clear();
  EXPECT_THROW(lessonFileText(lesson, "."), std::invalid_argument);
}

}  // namespace
}  // namespace kinelab::test
