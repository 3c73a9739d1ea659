// Scene files: every built-in scene loads; mistakes name file, line, key and what is wrong.
#include <gtest/gtest.h>

#include "angles.hpp"
#include "scene_file.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

const std::string kValid = R"(name: test-scene
robot: seed-scara
units: {angle: deg, length: m}
initial: {from: path-start, elbow: negative}
path:
  waypoints: [[0.6, 0.5, 0.5], [0.7, 0.5, 0.6]]
  segments:
    - {type: line, duration: 10, timing: quintic}
clik: {method: pseudo-inverse, dt: 0.001, gain: 500, task: [x, y, z]}
)";

std::string replaced(const std::string& from, const std::string& to) { return replacedIn(kValid, from, to); }

/// The FileError message for `text`, or a failure when it loads.
std::string errorOf(const std::string& text) {
  return fileErrorOf([](const std::string& t, const std::string& f) { parseSceneFile(t, f); }, text, "scene.yaml");
}

TEST(AuthoredScene, EveryBuiltInSceneLoads) {
  const std::vector<std::string> names = sceneNames();
  for (const char* expected : {"seed-inverse", "seed-transpose", "seed-as-written", "seed-relax-z-joint-limits",
                               "seed-relax-phi", "seed-obstacle"})
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  for (const std::string& name : names) {
    const AuthoredScene scene = loadScene(name);
    if (!name.starts_with("seed-")) continue;  // the seed's path, in every seed scene
    EXPECT_DOUBLE_EQ(scene.motion->path.duration(), 40.0) << name;
    EXPECT_EQ(scene.motion->plan.waypoints.size(), 5u) << name;
  }
}

TEST(AuthoredScene, InitialFromIkStartsOnThePath) {
  const AuthoredScene scene = parseSceneFile(kValid, "scene.yaml");
  EXPECT_LT(scene.motion->initial_q[1], 0.0);  // the requested elbow
  EXPECT_NE(scene.motion->initial_note.find("closed-form IK"), std::string::npos);
}

TEST(AuthoredScene, MistakesNameFileLineAndKey) {
  EXPECT_CONTAINS(errorOf(replaced("timing: quintic", "timing: sudden")),
                  "scene.yaml:8: path.segments[0].timing: 'sudden' is not one of");
  EXPECT_CONTAINS(errorOf(replaced("[0.7, 0.5, 0.6]", "[0.6, 0.5, 0.5]")),
                  "scene.yaml:8: path.segments[0]: zero-length line segment");
  EXPECT_CONTAINS(errorOf(replaced("duration: 10", "duration: 0")),
                  "path.segments[0].duration: must lie in (0, 3600] s, got 0 s");
  EXPECT_CONTAINS(errorOf(replaced("gain: 500", "gain: 2500")), "clik: gain for x times dt is 2.5");
  EXPECT_CONTAINS(errorOf(replaced("task: [x, y, z]", "task: [x, y, z], relax: [rz]")),
                  "clik.relax[0]: 'rz' is not in the task");
  EXPECT_CONTAINS(errorOf(replaced("task: [x, y, z]", "task: [x, y, z, rz]")),
                  "task component rz needs a path orientation");
  EXPECT_CONTAINS(errorOf(replaced("robot: seed-scara", "robot: seed-scarab")),
                  "scene.yaml:2: robot: no robot file or preset named 'seed-scarab'");
  EXPECT_CONTAINS(errorOf(replaced("[0.7, 0.5, 0.6]]", "[0.7, 0.5, 0.6], [0.8, 0.5, 0.6]]")),
                  "path.segments: has 1 segments for 3 waypoints");
  EXPECT_CONTAINS(errorOf(replaced("[0.6, 0.5, 0.5], [0.7, 0.5, 0.6]", "[1.6, 0.5, 0.5], [0.7, 0.5, 0.6]")),
                  "initial: no IK solution within the joint limits at the path start");
  EXPECT_CONTAINS(errorOf(replaced("name: test-scene", "name: test-scene\ncolour: blue")),
                  "scene.yaml:2: colour: unknown key");
  EXPECT_CONTAINS(errorOf(replaced("{type: line, duration: 10, timing: quintic}",
                                   "{type: arc-through, duration: 10, via: [0.65, 0.5, 0.55]}")),
                  "the three arc points are collinear");
  EXPECT_CONTAINS(errorOf(replaced("clik: {", "display: {time: 50}\nclik: {")),
                  "display.time: must lie within the path's duration");
}

TEST(AuthoredScene, NumbersBeyondWhatARunCanHoldAreRefusedAtTheirLine) {
  EXPECT_CONTAINS(errorOf(replaced("dt: 0.001", "dt: 1e-7")),
                  "scene.yaml:9: clik.dt: dt = 1e-07 s over 10 s is 100,000,000 steps; the limit is 1,000,000 (dt >= "
                  "1e-05 s for this path)");
  EXPECT_CONTAINS(errorOf(replaced("gain: 500", "gain: 500, settle_time: -1")),
                  "scene.yaml:9: clik.settle_time: must lie within the path's duration [0, 10] s, got -1 s");
  EXPECT_CONTAINS(errorOf(replaced("gain: 500", "gain: 500, settle_time: 11")),
                  "clik.settle_time: must lie within the path's duration [0, 10] s, got 11 s");
  EXPECT_CONTAINS(errorOf(replaced("duration: 10", "duration: 4000")),
                  "path.segments[0].duration: must lie in (0, 3600] s, got 4000 s");
  EXPECT_CONTAINS(errorOf(replaced("[0.7, 0.5, 0.6]]", "[0.7, 0.5, 6e3]]")),
                  "scene.yaml:6: path.waypoints[1][2]: must lie in [-1000, 1000] m, got 6000 m");
  EXPECT_CONTAINS(errorOf(replaced("task: [x, y, z]}", "task: [x, y, z]}\nclik: {dt: 0.002}")),
                  "scene.yaml:10: clik: given twice in one map (first at line 9); keep one");
}

TEST(AuthoredScene, TheWholePathsDurationIsBounded) {
  std::string waypoints = "[0.6, 0.5, 0.5]", segments;
  for (int i = 0; i < 4; ++i) {
    waypoints += i % 2 ? ", [0.6, 0.5, 0.5]" : ", [0.7, 0.5, 0.6]";
    segments += "    - {type: line, duration: 1000}\n";
  }
  const std::string text = replacedIn(replaced("[[0.6, 0.5, 0.5], [0.7, 0.5, 0.6]]", "[" + waypoints + "]"),
                                      "    - {type: line, duration: 10, timing: quintic}\n", segments);
  EXPECT_CONTAINS(errorOf(text), "path: the whole path's duration must lie in (0, 3600] s, got 4000 s");
}

TEST(AuthoredScene, AFullCircleIsCheckedRuleByRuleAtItsLine) {
  const std::string circle = replaced("[[0.6, 0.5, 0.5], [0.7, 0.5, 0.6]]", "[[0.6, 0.5, 0.5], [0.6, 0.5, 0.5]]");
  const auto with = [&](const std::string& segment) {
    return replacedIn(circle, "{type: line, duration: 10, timing: quintic}", segment);
  };
  const AuthoredScene scene = parseSceneFile(
      with("{type: circle, centre: [0.6, 0.4, 0.5], axis: [0, 0, 1], turns: 2, duration: 10, timing: quintic}"),
      "scene.yaml");
  ASSERT_EQ(scene.motion->plan.segments[0].kind, SegmentKind::Circle);
  EXPECT_DOUBLE_EQ(scene.motion->plan.segments[0].turns, 2.0);
  EXPECT_NEAR((scene.motion->path.sample(5.0).position - Eigen::Vector3d(0.6, 0.4, 0.5)).norm(), 0.1, 1e-12);
  EXPECT_CONTAINS(errorOf(with("{type: circle, centre: [0.6, 0.4, 0.6], duration: 10}")),
                  "scene.yaml:8: path.segments[0].centre: the circle's start lies -0.1 m off the plane");
  EXPECT_CONTAINS(errorOf(with("{type: circle, centre: [0.6, 0.5, 0.5], duration: 10}")),
                  "path.segments[0].centre: arc radius is 0");
  EXPECT_CONTAINS(errorOf(with("{type: circle, centre: [0.6, 0.4, 0.5], turns: -1, duration: 10}")),
                  "path.segments[0].turns: must lie in (0, 100], got -1");
  EXPECT_CONTAINS(errorOf(with("{type: circle, centre: [0.6, 0.4, 0.5], axis: [0, 0, 0], duration: 10}")),
                  "arc axis is the zero vector");
  EXPECT_CONTAINS(errorOf(with("{type: circle, duration: 10}")), "path.segments[0].centre: missing (required)");
  EXPECT_CONTAINS(
      errorOf(with("{type: circle, centre: [0.6, 0.4, 0.5], turns: 1.5, duration: 10}")),
      "scene.yaml:6: path.waypoints[1]: segment 1 is a circle of 1.5 turns from P0, so it ends at (0.6 0.3 0.5)");
  EXPECT_CONTAINS(errorOf(replaced("{type: line, duration: 10, timing: quintic}",
                                   "{type: circle, centre: [0.6, 0.4, 0.5], duration: 10}")),
                  "path.waypoints[1]: segment 1 is a circle of 1 turns from P0, so it ends at (0.6 0.5 0.5): this "
                  "waypoint must be there (whole turns return to the start)");
}

TEST(AuthoredScene, ASphericalWristArmStartsOnTheBranchItsFileNames) {
  const std::string puma = R"(name: puma-branch
robot: puma560
units: {angle: deg, length: m}
initial: {from: path-start, branch: "shoulder right, elbow up, wrist flip"}
path:
  waypoints: [[0.45, -0.2, 0.3], [0.45, 0.2, 0.3]]
  rpy: [[180, 0, 0], [180, 0, 0]]
  segments:
    - {type: line, duration: 5, timing: quintic}
clik: {method: pseudo-inverse, dt: 0.001, gain: 500, task: [x, y, z, rx, ry, rz]}
)";
  const AuthoredScene scene = parseSceneFile(puma, "scene.yaml");
  EXPECT_EQ(scene.motion->initial_note, "closed-form IK at the path start, shoulder right, elbow up, wrist flip");
  EXPECT_NEAR(scene.motion->initial_q[0], degToRad(-6.2220), 1e-4);  // facing P0
  const auto error = [&](const std::string& from, const std::string& to) {
    return fileErrorOf([](const std::string& t, const std::string& f) { parseSceneFile(t, f); },
                       replacedIn(puma, from, to), "scene.yaml");
  };
  EXPECT_CONTAINS(
      error("wrist flip\"}", "wrist twist\"}"),
      "scene.yaml:4: initial.branch: no branch 'shoulder right, elbow up, wrist twist' at the path start (branches: ");
  EXPECT_CONTAINS(error("wrist flip\"}", "wrist no flip\"}"),
                  "initial.branch: branch 'shoulder right, elbow up, wrist no flip' breaks a joint limit");
  EXPECT_CONTAINS(error("robot: puma560", "robot: panda"),
                  "initial.branch: 'branch' applies to arms with a spherical wrist");
}

}  // namespace
}  // namespace kinelab::test
