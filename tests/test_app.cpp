// The app's state without a window: edits queue actions that rebuild the robot or re-run CLIK,
// a bad edit is reported and leaves the last good robot, saved robots read back the same, settings
// survive corrupt files, and every view item a scene file may name is one the views know.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "forward_kinematics.hpp"
#include "robot_file.hpp"
#include "robot_file_writer.hpp"
#include "robot_library.hpp"
#include "test_support.hpp"
#include "ui/app_state.hpp"
#include "ui/settings.hpp"

namespace kinelab::test {
namespace {

TEST(AppState, EditingADhCellRebuildsTheRobotAndReRunsClik) {
  AppState state;
  loadSubject(state, "seed-inverse-ik-start", 1.5);
  ASSERT_TRUE(state.prepared) << state.status;
  const double before = state.prepared->run->rms_error_after_settling;
  state.draft.table->rows[0].a = 0.55;
  state.queue(ActionKind::RebuildRobot);
  applyPending(state, 1.5);
  EXPECT_TRUE(state.draft_error.empty()) << state.draft_error;
  EXPECT_DOUBLE_EQ(state.prepared->robot.dh()->rows[0].a, 0.55);
  EXPECT_DOUBLE_EQ(state.prepared->scene->robot.dh()->rows[0].a, 0.55);
  // The run is the new robot's: its logged tool position is the new FK of its logged joints.
  const ClikLog& log = state.prepared->run->log;
  Eigen::VectorXd q(4);
  for (int j = 0; j < 4; ++j) q[j] = log.at(1000, 1 + j);
  const Eigen::Vector3d logged(log.at(1000, log.column("x")), log.at(1000, log.column("y")), log.at(1000, log.column("z")));
  EXPECT_TRUE(matricesNear(forwardKinematics(state.prepared->robot, q).translation(), logged, 1e-12));
  EXPECT_NE(state.prepared->run->rms_error_after_settling, before);
}

TEST(AppState, ABadEditIsReportedAndKeepsTheLastGoodRobot) {
  AppState state;
  loadSubject(state, "seed-inverse", 1.5);
  state.draft.joints[1].lower = 1.0;  // above its upper limit (45 deg)
  state.queue(ActionKind::RebuildRobot);
  applyPending(state, 1.5);
  EXPECT_CONTAINS(state.draft_error, "q2");
  EXPECT_DOUBLE_EQ(state.prepared->robot.joints()[1].lower, loadRobot("seed-scara").joints()[1].lower);
}

TEST(AppState, GainChangeReRunsIntoTheSameStorage) {
  AppState state;
  loadSubject(state, "seed-transpose", 1.5);
  const double* storage = state.prepared->run->log.values.data();
  const double rms_500 = state.prepared->run->rms_error_after_settling;
  state.prepared->scene->clik.gain.fill(900.0);
  state.queue(ActionKind::Rerun);
  applyPending(state, 1.5);
  EXPECT_LT(state.prepared->run->rms_error_after_settling, rms_500);  // the transpose scheme tracks better at higher K
  EXPECT_EQ(state.prepared->run->log.values.data(), storage) << "a re-run allocated a fresh log";
}

TEST(AppState, MovingAWaypointRebuildsTheSegmentsThatMeetThere) {
  AppState state;
  loadSubject(state, "seed-inverse-ik-start", 1.5);
  const Eigen::Vector3d moved(0.72, 0.48, 0.61);
  ASSERT_TRUE(moveWaypoint(state, 1, moved));
  EXPECT_TRUE(matricesNear(state.prepared->scene->path.sample(10.0).position, moved, 1e-12));
  EXPECT_TRUE(matricesNear(state.prepared->scene->plan.waypoints[1], moved, 0.0));
  ASSERT_EQ(state.pending.size(), 1u);
  applyPending(state, 1.5);
  EXPECT_LT(state.prepared->run->rms_error_after_settling, 1e-6);  // CLIK tracks the new path
  // Onto the previous waypoint: a zero-length line is refused and the path stays as it was.
  EXPECT_FALSE(moveWaypoint(state, 1, state.prepared->scene->plan.waypoints[0]));
  EXPECT_CONTAINS(state.status, "P1");
  EXPECT_TRUE(matricesNear(state.prepared->scene->plan.waypoints[1], moved, 0.0));
  // The semicircle's end moves too: it stays a semicircle (centre at the new chord's middle).
  const Eigen::Vector3d end(0.9, 0.1, 0.9);
  ASSERT_TRUE(moveWaypoint(state, 4, end));
  const PathSegment& last = state.prepared->scene->path.segments().back();
  EXPECT_EQ(last.kind, SegmentKind::Semicircle);
  EXPECT_TRUE(matricesNear(state.prepared->scene->path.sample(40.0).position, end, 1e-12));
  EXPECT_FALSE(moveWaypoint(state, 9, end));  // no such waypoint: said, not thrown
  EXPECT_CONTAINS(state.status, "P9");
}

TEST(AppState, WaypointsAreInsertedReorderedAndDeleted) {
  AppState state;
  loadSubject(state, "seed-inverse-ik-start", 1.5);
  const PathPlan before = state.prepared->scene->plan;
  ASSERT_TRUE(editPath(state, "P4", [](PathPlan& p) { insertWaypointAfter(p, 4); }));  // past the end: a 5 s line
  EXPECT_DOUBLE_EQ(state.prepared->scene->path.duration(), 45.0);
  ASSERT_EQ(state.prepared->scene->plan.waypoints.size(), 6u);
  EXPECT_TRUE(matricesNear(state.prepared->scene->path.sample(45.0).position, state.prepared->scene->plan.waypoints[5], 1e-12));
  applyPending(state, 1.5);
  EXPECT_EQ(state.prepared->run->log.rows, 45001);
  ASSERT_TRUE(editPath(state, "P1", [](PathPlan& p) { swapWaypoints(p, 1); }));
  EXPECT_TRUE(matricesNear(state.prepared->scene->path.sample(10.0).position, before.waypoints[2], 1e-12));
  ASSERT_TRUE(editPath(state, "P1", [](PathPlan& p) { swapWaypoints(p, 1); }));
  ASSERT_TRUE(editPath(state, "P5", [](PathPlan& p) { removeWaypoint(p, 5); }));
  applyPending(state, 1.5);
  EXPECT_DOUBLE_EQ(state.prepared->scene->path.duration(), 40.0);
  EXPECT_EQ(state.prepared->run->log.rows, 40001);
  // An edit whose geometry fails (P3 onto P4 makes the semicircle's radius 0) keeps the path.
  EXPECT_FALSE(editPath(state, "P3", [&](PathPlan& p) { p.waypoints[3] = p.waypoints[4]; }));
  EXPECT_CONTAINS(state.status, "P3");
  EXPECT_TRUE(matricesNear(state.prepared->scene->plan.waypoints[3], before.waypoints[3], 0.0));
  EXPECT_FALSE(editPath(state, "P0", [](PathPlan& p) { removeWaypoint(p, 7); }));
}

TEST(AppState, ARobotOfElementaryTransformsIsEditedAsThem) {
  AppState state;
  loadSubject(state, std::string(KINELAB_TEST_DATA) + "/offset-arm-ets.yaml", 1.5);
  ASSERT_TRUE(state.prepared) << state.status;
  ASSERT_TRUE(state.draft.ets);
  EXPECT_FALSE(state.draft.table);
  const Robot before = state.prepared->robot;
  const Eigen::VectorXd q = before.midConfiguration();
  // tx(400 mm) -> tx(500 mm): the tool moves by 0.1 m along the frame that factor acts in.
  ElementaryTransform& reach = (*state.draft.ets)[3];
  ASSERT_FALSE(reach.rotation);
  ASSERT_NEAR(reach.value, 0.4, 1e-12);
  reach.value = 0.5;
  state.queue(ActionKind::RebuildRobot);
  applyPending(state, 1.5);
  EXPECT_TRUE(state.draft_error.empty()) << state.draft_error;
  const double moved = (forwardKinematics(state.prepared->robot, q).translation() - forwardKinematics(before, q).translation()).norm();
  EXPECT_NEAR(moved, 0.1, 1e-12);
  // Turning joint c's factor from ty into Rz makes c revolute; a NaN value is refused by name.
  ElementaryTransform& slide = (*state.draft.ets)[5];
  ASSERT_TRUE(slide.isJoint());
  slide.rotation = true;
  state.draft.joints[slide.joint].type = JointType::Revolute;
  state.queue(ActionKind::RebuildRobot);
  applyPending(state, 1.5);
  EXPECT_TRUE(state.prepared->robot.joints()[2].isRevolute()) << state.draft_error;
  (*state.draft.ets)[1].value = std::nan("");
  state.queue(ActionKind::RebuildRobot);
  applyPending(state, 1.5);
  EXPECT_CONTAINS(state.draft_error, "transform 2:");
  EXPECT_TRUE(state.prepared->robot.joints()[2].isRevolute());  // the last good robot stays
}

TEST(AppState, UnknownSubjectSaysSoAndKeepsWhatWasShown) {
  AppState state;
  loadSubject(state, "seed-inverse", 1.5);
  loadSubject(state, "no-such-scene", 1.5);
  EXPECT_TRUE(state.status_is_error);
  EXPECT_CONTAINS(state.status, "no-such-scene");
  EXPECT_EQ(state.subject, "seed-inverse");
}

TEST(AppState, ADtThatWouldOverflowTheLogIsRefusedAtOnceAndTheLastRunStays) {
  AppState state;
  loadSubject(state, "seed-inverse-ik-start", 1.5);
  const double* storage = state.prepared->run->log.values.data();
  state.prepared->scene->clik.dt = 1e-9;  // what a typed dt used to reach: 4e10 rows
  state.queue(ActionKind::Rerun);
  applyPending(state, 1.5);
  EXPECT_CONTAINS(state.status, "CLIK: dt = 1e-09 s over 40 s is 40,000,000,000 steps; the limit is 1,000,000");
  EXPECT_TRUE(state.status_is_error);
  EXPECT_EQ(state.prepared->run->log.rows, 40001);
  EXPECT_EQ(state.prepared->run->log.values.data(), storage);
  EXPECT_LT(state.last_update_ms, 500.0) << "the refusal took as long as a run";
}

TEST(AppState, AnUnstableGainRunsAndTheStatusSaysWhy) {
  // Files and the command line refuse K dt >= 2; the app runs it so that a class can watch it.
  AppState state;
  loadSubject(state, "seed-inverse-ik-start", 1.5);
  state.prepared->scene->clik.gain.fill(2500.0);
  state.queue(ActionKind::Rerun);
  applyPending(state, 1.5);
  EXPECT_CONTAINS(state.status, "(gain for x times dt is 2.5: Euler integration is unstable for K dt >= 2)");
  EXPECT_TRUE(state.status_is_error);
}

TEST(RobotFileWriter, SavedRobotsReadBackTheSame) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "kinelab-saved";
  std::filesystem::create_directories(folder);
  std::mt19937_64 rng(5);
  for (const char* preset : {"seed-scara", "puma560", "stanford", "panda", "planar-2r"}) {
    const Robot robot = loadRobot(preset);
    const std::string path = (folder / (std::string(preset) + ".yaml")).string();
    saveRobotFile(robot, path);
    const Robot back = loadRobotFile(path);
    ASSERT_EQ(back.dof(), robot.dof());
    EXPECT_EQ(back.visuals().size(), robot.visuals().size());
    for (int k = 0; k < 100; ++k) {
      const Eigen::VectorXd q = randomConfiguration(robot, rng);
      EXPECT_TRUE(matricesNear(forwardKinematics(back, q).matrix(), forwardKinematics(robot, q).matrix(), 1e-12)) << preset;
    }
    for (int j = 0; j < robot.dof(); ++j) EXPECT_NEAR(back.joints()[j].upper, robot.joints()[j].upper, 1e-12) << preset;
  }
  EXPECT_THROW(robotFileText(loadRobotFile(dataFile("seed-scara-ets.yaml")), "."), std::invalid_argument);
}

TEST(Settings, CorruptLinesAreSkippedAndNamed) {
  const std::string path = (std::filesystem::temp_directory_path() / "kinelab-settings-test.ini").string();
  std::ofstream(path) << "window_width = 1280\nui_scale = 9\nnonsense\nlight_theme = false\n";
  std::vector<std::string> problems;
  const UiSettings s = loadSettings(path, problems);
  EXPECT_EQ(s.window_width, 1280);
  EXPECT_FLOAT_EQ(s.ui_scale, 1.0f);  // 9 is outside 0.5 .. 3: the default stays
  EXPECT_FALSE(s.light_theme);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_CONTAINS(problems[0], ":2: ui_scale = '9'");
  EXPECT_CONTAINS(problems[1], ":3: expected key = value");
  std::string problem;
  ASSERT_TRUE(saveSettings(s, path, problem)) << problem;
  problems.clear();
  EXPECT_EQ(loadSettings(path, problems).window_width, 1280);
  EXPECT_TRUE(problems.empty());
  EXPECT_FALSE(saveSettings(s, "/proc/no/such/settings.ini", problem));
}

TEST(Settings, AFileFarTooLargeToBeSettingsIsIgnoredUnread) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "kinelab-settings-huge.ini";
  std::ofstream(path, std::ios::binary).seekp(1 << 30).put('\n');  // sparse: 1 GB on paper
  std::vector<std::string> problems;
  const UiSettings s = loadSettings(path.string(), problems);
  EXPECT_EQ(s.window_width, UiSettings{}.window_width);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], path.string() + ": larger than 64 kB, not a settings file; ignored");
  std::filesystem::remove(path);
}

TEST(ViewItems, EveryNameASceneFileMayUseSwitchesAViewOption) {
  for (const char* item : kViewItems) {
    ViewOptions on, off;
    EXPECT_TRUE(setViewItem(on, item, true)) << item;
    setViewItem(off, item, false);
    EXPECT_FALSE(on == off) << item << " switches nothing";
  }
  ViewOptions options;
  EXPECT_FALSE(setViewItem(options, "nonsense", true));
}

}  // namespace
}  // namespace kinelab::test
