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
