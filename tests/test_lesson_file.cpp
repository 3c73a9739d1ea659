// Lesson files: a step's subject (inherited from the step before), its q in the file's units,
// its display over the subject's own, its caption's maths, and what it shows; and the mistakes a
// lesson file can make, each named with its file, line and key.
#include <gtest/gtest.h>

#include <algorithm>

#include "angles.hpp"
#include "lesson_file.hpp"
#include "forward_kinematics.hpp"
#include "robot_library.hpp"
#include "scene_file.hpp"

namespace kinelab::test {
namespace {

Lesson parse(const std::string& steps, const std::string& header = "lesson: Test\nunits: {angle: deg, length: m}\n") {
  return parseLessonFile(header + "steps:\n" + steps, "l.yaml");
}

std::string problem(const std::string& steps,
                    const std::string& header = "lesson: Test\nunits: {angle: deg, length: m}\n") {
  try {
    parse(steps, header);
  } catch (const FileError& e) {
    return e.what();
  }
  return "no error";
}

TEST(LessonFile, StepsReadTheirSubjectQDisplayAndWhatTheyShow) {
  const Lesson lesson = parse(
      "  - title: One\n    robot: seed-scara\n    q: [30, -60, 0.5, 0]\n    construction: {row: 2, convention: "
      "modified}\n"
      "    caption: |\n      first line $T_0^4 = A_1 A_2$\n      second line\n    notes: say it\n"
      "  - title: Two\n    derivation: {step: \"T: the tool pose\", as: screws}\n"
      "  - title: Three\n    scene: seed-inverse\n    display: {time: 12, camera: top, show: [workspace]}\n"
      "    plot: joints\n");
  ASSERT_EQ(lesson.steps.size(), 3u);
  const LessonStep& one = lesson.steps[0];
  EXPECT_EQ(one.subject, "seed-scara");
  EXPECT_FALSE(one.is_scene);
  ASSERT_TRUE(one.q);
  EXPECT_NEAR((*one.q)[0], degToRad(30), 1e-15);
  EXPECT_DOUBLE_EQ((*one.q)[2], 0.5) << "a slide in the file's length unit";
  ASSERT_TRUE(one.construction);
  EXPECT_EQ(one.construction->row, 2);
  EXPECT_EQ(one.construction->convention, DhConvention::Modified);
  EXPECT_EQ(one.caption, "first line $T_0^4 = A_1 A_2$\nsecond line") << "a caption may span lines";
  EXPECT_EQ(one.notes, "say it");
  EXPECT_EQ(lesson.steps[1].subject, "seed-scara") << "a step without a subject shows the last one";
  EXPECT_EQ(lesson.steps[1].derivation, "T: the tool pose");
  EXPECT_EQ(lesson.steps[1].derivation_as, DescriptionKind::Screws);
  const LessonStep& three = lesson.steps[2];
  EXPECT_TRUE(three.is_scene);
  EXPECT_DOUBLE_EQ(three.display.time, 12.0);
  EXPECT_EQ(three.display.camera.view, ViewKind::Top);
  EXPECT_TRUE(three.display.options[ViewItem::Workspace]);
  EXPECT_EQ(three.plot, PlotTab::Joints);
}

TEST(LessonFile, ACaptionSplitsIntoTextAndMaths) {
  const std::vector<CaptionPart> parts = captionParts("a $x^2$ and $y$.");
  ASSERT_EQ(parts.size(), 5u);
  EXPECT_EQ(parts[1].text, "x^2");
  EXPECT_TRUE(parts[1].math);
  EXPECT_EQ(parts[4].text, ".");
  EXPECT_THROW(captionParts("an open $x"), std::invalid_argument);
}

TEST(LessonFile, MistakesAreNamedWithLineAndKey) {
  EXPECT_EQ(problem("  - title: A\n    robot: seed-scara\n    colour: red\n"),
            "l.yaml:6: steps[0].colour: unknown key (allowed here: title, scene, robot, q, path, initial, clik, "
            "obstacles, display, caption, notes, derivation, construction, plot, task)");
  EXPECT_EQ(problem("  - title: A\n"), "l.yaml:4: steps[0]: the first step needs a 'scene' or a 'robot'");
  EXPECT_EQ(problem("  - title: A\n    robot: seed-scara\n    q: [0, 0, 0.5]\n"),
            "l.yaml:6: steps[0].q: expected a list of 4 numbers");
  EXPECT_EQ(problem("  - title: A\n    robot: seed-scara\n    q: [0, 60, 0.5, 0]\n"),
            "l.yaml:6: steps[0].q[1]: q2 = 60 is outside its limits [-90, 45] (in the lesson's units)");
  EXPECT_EQ(problem("  - title: A\n    scene: seed-inverse\n    display: {time: 50}\n"),
            "l.yaml:6: steps[0].display.time: must lie within the path's duration [0, 40] s, got 50 s");
  EXPECT_EQ(problem("  - title: A\n    robot: seed-scara\n    display: {time: 5}\n"),
            "l.yaml:6: steps[0].display.time: a bare robot has no run to show a time of (a scene has)");
  EXPECT_EQ(problem("  - title: A\n    robot: seed-scara\n    caption: \"$\\\\frac{1}$\"\n").substr(0, 45),
            "l.yaml:6: steps[0].caption: its maths does no");
  EXPECT_EQ(problem("  - title: A\n    robot: seed-scara\n    caption: \"$x\"\n"),
            "l.yaml:6: steps[0].caption: its maths does not read: the $ at character 1 opens maths that no $ "
            "closes");
  EXPECT_EQ(problem("  - title: A\n    robot: seed-scara\n    construction: {row: 5}\n"),
            "l.yaml:6: steps[0].construction.row: a row of this robot's table is a whole number from 1 to 4");
  EXPECT_EQ(problem("  - title: A\n    robot: seed-scara\n    plot: error\n"),
            "l.yaml:6: steps[0].plot: a bare robot has no run to plot (a scene has, or a step's own path)");
  EXPECT_EQ(problem("  - title: A\n    robot: seed-scara\n    scene: seed-inverse\n"),
            "l.yaml:5: steps[0].robot: a step shows a scene or a robot, not both");
  EXPECT_EQ(problem("  - title: |\n      two\n      lines\n    robot: seed-scara\n"),
            "l.yaml:4: steps[0].title: a title, description or notes fit on one line (a caption is the one text "
            "that may span lines)");
  EXPECT_EQ(problem("  - title: A\n    robot: seed-scara\n    q: [0, 0, 0.5, 0]\n", "lesson: Test\n"),
            "l.yaml:5: steps[0].q: needs the lesson's 'units' (angle deg or rad, length m or mm)");
  EXPECT_EQ(problem("  - title: A\n    robot: no-such-robot\n").substr(0, 30), "l.yaml:5: steps[0].robot: no r");
  EXPECT_EQ(problem("  []\n").substr(0, 9), "l.yaml:4:");
}

// A step's task: each kind with what it needs, in the lesson's units; and its mistakes, named.
TEST(LessonFile, TasksReadEachKindAndNameTheirMistakes) {
  const Lesson lesson = parse(
      "  - {title: R, robot: seed-scara, task: {reach: [700, 400, 700], within: 5, prompt: Reach it}}\n"
      "  - {title: N, task: {number: 0.293, within: 0.01, prompt: 'How wide?'}}\n"
      "  - {title: D, task: {dh_row: 2, prompt: Row 2}}\n"
      "  - {title: B, task: {branch: [875, -235, 500], tool_angle: 30, prompt: 'Which elbow?'}}\n",
      "lesson: Test\nunits: {angle: deg, length: mm}\n");
  const LessonTask& reach = *lesson.steps[0].task;
  EXPECT_EQ(reach.kind, TaskKind::Reach);
  EXPECT_TRUE(reach.position.isApprox(Eigen::Vector3d(0.7, 0.4, 0.7)));
  EXPECT_DOUBLE_EQ(reach.within, 0.005) << "in the lesson's length unit";
  EXPECT_EQ(reach.prompt, "Reach it");
  EXPECT_DOUBLE_EQ(lesson.steps[1].task->within, 0.01) << "a number's tolerance is in its own unit";
  EXPECT_EQ(lesson.steps[2].task->row, 2);
  EXPECT_DOUBLE_EQ(*lesson.steps[3].task->tool_angle, degToRad(30));
  EXPECT_EQ(problem("  - {title: T, robot: seed-scara, task: {reach: [0.7, 0, 0], number: 1, prompt: x}}\n"),
            "l.yaml:4: steps[0].task.number: a task is one of reach, number, dh_row or branch, not two");
  EXPECT_EQ(problem("  - {title: T, robot: seed-scara, task: {prompt: x}}\n"),
            "l.yaml:4: steps[0].task: a task needs one of reach, number, dh_row or branch");
  EXPECT_EQ(problem("  - {title: T, robot: seed-scara, task: {number: 1, prompt: x}}\n"),
            "l.yaml:4: steps[0].task.within: missing (required)");
  EXPECT_EQ(problem("  - {title: T, robot: seed-scara, task: {dh_row: 5, prompt: x}}\n"),
            "l.yaml:4: steps[0].task.dh_row: a row of this robot's table is a whole number from 1 to 4");
  EXPECT_EQ(problem("  - {title: T, robot: seed-scara, task: {branch: [0.875, -0.235, 0.5], prompt: x}}\n"),
            "l.yaml:4: steps[0].task: a branch task's target turns the tool as the step's q does: give the step a q, "
            "or the target a tool_angle or rpy");
  EXPECT_EQ(problem("  - {title: T, robot: seed-scara, task: {reach: [0.7, 0, 0], within: 0, prompt: x}}\n"),
            "l.yaml:4: steps[0].task.within: must lie in (0, 1000], got 0");
}

// A step's run: the scene file's own keys over its subject's run. CLIK keys change only what they
// name; obstacles and a path replace; a bare robot gets a run from a path, shown at its end.
TEST(LessonFile, AStepChangesItsSubjectsRunWithTheSceneFilesKeys) {
  const Lesson lesson = parse(
      "  - title: Transpose\n    scene: seed-inverse-ik-start\n    clik: {method: transpose}\n"
      "  - title: Unedited\n"
      "  - title: No obstacle\n    scene: seed-obstacle\n    clik: {secondary: {objective: none}}\n"
      "    obstacles: []\n"
      "  - title: Its own line\n    robot: seed-scara\n    initial: {from: path-start}\n"
      "    path: {waypoints: [[0.6, 0.5, 0.5], [0.7, 0.4, 0.6]], segments: [{type: line, duration: 4}]}\n"
      "    plot: error\n");
  const AuthoredScene scene = loadScene("seed-inverse-ik-start");
  const SceneMotion& filed = *scene.motion;
  ASSERT_TRUE(lesson.steps[0].motion);
  const SceneMotion& transpose = *lesson.steps[0].motion;
  EXPECT_EQ(transpose.clik.method, ClikMethod::Transpose);
  EXPECT_EQ(transpose.clik.gain, filed.clik.gain) << "what the step does not name is the scene's";
  EXPECT_EQ(transpose.clik.task, filed.clik.task);
  EXPECT_EQ(transpose.initial_q, filed.initial_q);
  EXPECT_EQ(transpose.path.duration(), filed.path.duration());
  EXPECT_FALSE(lesson.steps[1].motion) << "a step without run keys shows its subject's run, not the last step's";

  ASSERT_TRUE(lesson.steps[2].motion);
  EXPECT_EQ(lesson.steps[2].motion->clik.secondary, SecondaryObjective::None);
  EXPECT_TRUE(lesson.steps[2].motion->clik.obstacles.empty());
  EXPECT_FALSE(loadScene("seed-obstacle").motion->clik.obstacles.empty()) << "the scene keeps its own";

  const LessonStep& line = lesson.steps[3];
  EXPECT_FALSE(line.is_scene);
  ASSERT_TRUE(line.motion);
  EXPECT_EQ(line.motion->path.duration(), 4.0);
  EXPECT_EQ(line.display.time, 4.0) << "shown at the path's end, as a scene without a time is";
  EXPECT_LT((forwardKinematics(loadRobot("seed-scara"), line.motion->initial_q).translation() -
             Eigen::Vector3d(0.6, 0.5, 0.5))
                .norm(),
            1e-9)
      << "started on the path by IK";
  EXPECT_EQ(line.motion->clik.method, ClikOptions{}.method) << "a new run's CLIK is a scene's default";
}

TEST(LessonFile, AStepsRunIsCheckedAsASceneFilesIs) {
  const std::string scene = "  - title: A\n    scene: seed-inverse-ik-start\n";
  EXPECT_EQ(problem(scene + "    clik: {gain: -5}\n"),
            "l.yaml:6: steps[0].clik.gain: must lie in (0, 1000000] 1/s, got -5 1/s");
  EXPECT_EQ(problem(scene + "    clik: {task: [x, y], relax: [z]}\n"),
            "l.yaml:6: steps[0].clik.relax[0]: 'z' is not in the task, so it cannot be relaxed");
  EXPECT_EQ(problem(scene + "    clik: {task: [x, y, z, rz]}\n"),
            "l.yaml:6: steps[0].clik: task component rz needs a path orientation (tool_angle or rpy)");
  EXPECT_EQ(problem("  - title: A\n    scene: seed-obstacle\n    obstacles: []\n"),
            "l.yaml:6: steps[0].obstacles: the obstacle objective needs an 'obstacles' list")
      << "the scene's objective, with the step's (no) obstacles";
  EXPECT_EQ(problem("  - title: A\n    robot: seed-scara\n    clik: {method: transpose}\n"),
            "l.yaml:6: steps[0].clik: a bare robot has no run to change: give the step a 'path', or show a scene");
  EXPECT_EQ(problem(scene + "    initial: {q: [0, 0, 0.5]}\n"),
            "l.yaml:6: steps[0].initial.q: expected a list of 4 numbers");
  EXPECT_EQ(problem(scene + "    clik: {method: transpose}\n", "lesson: Test\n"),
            "l.yaml:5: steps[0].clik: needs the lesson's 'units' (angle deg or rad, length m or mm)");
  EXPECT_EQ(problem(scene + "    path: {waypoints: [[0.6, 0.5, 0.5], [0.7, 0.4, 0.6]], segments: [{type: line, "
                            "duration: 4}]}\n    display: {time: 10}\n"),
            "l.yaml:7: steps[0].display.time: must lie within the path's duration [0, 4] s, got 10 s");
}

TEST(LessonFile, BuiltInLessonsAreToldApartFromScenesAndRobots) {
  for (const std::string& name : lessonNames()) EXPECT_TRUE(namesLesson(name)) << name;
  EXPECT_FALSE(namesLesson("seed-inverse"));
  EXPECT_FALSE(namesLesson("puma560"));
  const std::vector<std::string> names = lessonNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "seed-report"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "puma560-wrist"), names.end());
}

}  // namespace
}  // namespace kinelab::test
