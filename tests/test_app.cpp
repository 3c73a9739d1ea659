// The app's state without a window: edits of the draft commit documents whose results the worker
// computes off the frame, a bad edit is reported and leaves the last good robot, undo and redo walk
// the edits, and settings survive corrupt files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <thread>

#include "angles.hpp"
#include "derivation_sheet.hpp"
#include "dh_check.hpp"
#include "dh_conversion.hpp"
#include "fk_comparison.hpp"
#include "frame_scene.hpp"
#include "forward_kinematics.hpp"
#include "robot_file.hpp"
#include "robot_library.hpp"
#include "test_support.hpp"
#include "scene_document.hpp"
#include "app_state.hpp"
#include "lesson_check.hpp"
#include "lesson_authoring.hpp"
#include "lesson_player.hpp"
#include "lesson_slides.hpp"
#include "lesson_tasks.hpp"
#include "panels.hpp"
#include "ik_branches.hpp"
#include "path_authoring.hpp"
#include "settings.hpp"
#include "spherical_wrist_ik.hpp"

namespace kinelab::test {
namespace {

/// A loaded subject with its first results in.
void loadSettled(AppState& state, const std::string& subject) {
  loadSubject(state, subject, 1.5);
  settle(state);
}
/// The queued actions applied and their results in, as a frame and then the worker would.
void applySettled(AppState& state) {
  applyPending(state, 1.5);
  settle(state);
}
const SceneMotion& motion(const AppState& state) { return *state.open.document->motion; }
const ClikResult& run(const AppState& state) { return *state.open.results->run; }

TEST(AppState, EditingADhCellRebuildsTheRobotAndReRunsClik) {
  AppState state;
  loadSettled(state, "seed-inverse-ik-start");
  ASSERT_TRUE(state.ready()) << state.status;
  const double before = run(state).rms_error_after_settling;
  state.open.draft.robot.table->rows[0].a = 0.55;
  state.queueChange(kRobotPart, "D-H table");
  applySettled(state);
  EXPECT_TRUE(state.open.draft_fault.message.empty()) << state.open.draft_fault.message;
  EXPECT_DOUBLE_EQ(state.open.document->robot.dh()->rows[0].a, 0.55);
  EXPECT_EQ(state.open.results->document, state.open.document) << "the results are the new document's";
  // The run is the new robot's: its logged tool position is the new FK of its logged joints.
  const ClikLog& log = run(state).log;
  Eigen::VectorXd q(4);
  for (int j = 0; j < 4; ++j) q[j] = log.joint(1000, j);
  const Eigen::Vector3d logged(log.at(1000, log.column("x")), log.at(1000, log.column("y")),
                               log.at(1000, log.column("z")));
  EXPECT_TRUE(matricesNear(forwardKinematics(state.open.document->robot, q).translation(), logged, 1e-12));
  EXPECT_NE(run(state).rms_error_after_settling, before);
}

TEST(AppState, ABadEditIsReportedAndKeepsTheLastGoodRobot) {
  AppState state;
  loadSettled(state, "seed-inverse");
  const auto document = state.open.document;
  state.open.draft.robot.joints[1].lower = 1.0;  // above its upper limit (45 deg)
  state.queueChange(kRobotPart, "D-H table");
  applySettled(state);
  EXPECT_CONTAINS(state.open.draft_fault.message,
                  "joint 2 (q2): lower limit 1 > upper limit 0.785398 rad (57.2958 > 45 deg)");
  EXPECT_TRUE(state.open.draft_fault.at(RobotError::Part::Joint, 1)) << "the table marks q2's row";
  EXPECT_EQ(state.status_severity, Severity::Error) << "and the status line says it in red: " << state.status;
  EXPECT_CONTAINS(state.status, "lower limit 1 > upper limit");
  EXPECT_EQ(state.open.document, document) << "a refused edit commits nothing";
  EXPECT_DOUBLE_EQ(state.open.document->robot.joints()[1].lower, loadRobot("seed-scara").joints()[1].lower);
  EXPECT_TRUE(state.open.history.undoLabel().empty());
}

TEST(AppState, AGainChangeReRunsCLIKAloneAndReusesTheOtherBuffersLog) {
  AppState state;
  loadSettled(state, "seed-transpose");
  const SceneResults& first = *state.open.results;
  const double* storage = first.run->log.values.data();
  const auto feasibility = first.feasibility;
  const double rms_500 = first.run->rms_error_after_settling;
  for (const double gain : {900.0, 950.0}) {
    state.open.draft.motion->clik.gain.fill(gain);
    state.queueChange(kClikPart, "CLIK options");
    applySettled(state);
  }
  EXPECT_LT(run(state).rms_error_after_settling, rms_500);  // the transpose scheme tracks better at higher K
  EXPECT_EQ(state.open.results->feasibility, feasibility) << "a gain does not change the path's feasibility";
  // Double-buffered: the first re-run fills the second buffer while the first is shown, the
  // second re-run the first buffer again, so no re-run allocated a fresh log.
  EXPECT_EQ(run(state).log.values.data(), storage) << "a re-run allocated a fresh log";
}

TEST(AppState, MovingAWaypointRebuildsTheSegmentsThatMeetThere) {
  AppState state;
  loadSettled(state, "seed-inverse-ik-start");
  const Eigen::Vector3d moved(0.72, 0.48, 0.61);
  ASSERT_TRUE(moveWaypoint(state, 1, moved));
  EXPECT_TRUE(matricesNear(state.open.draft.motion->path.sample(10.0).position, moved, 1e-12));
  ASSERT_EQ(state.pending.size(), 1u);
  applySettled(state);
  EXPECT_TRUE(matricesNear(motion(state).plan.waypoints[1], moved, 0.0));
  EXPECT_LT(run(state).rms_error_after_settling, 1e-6);  // CLIK tracks the new path
  // Onto the previous waypoint: a zero-length line is refused and the path stays as it was.
  EXPECT_FALSE(moveWaypoint(state, 1, motion(state).plan.waypoints[0]));
  EXPECT_CONTAINS(state.status, "P1");
  EXPECT_TRUE(matricesNear(state.open.draft.motion->plan.waypoints[1], moved, 0.0));
  // The semicircle's end moves too: it stays a semicircle (centre at the new chord's middle).
  const Eigen::Vector3d end(0.9, 0.1, 0.9);
  ASSERT_TRUE(moveWaypoint(state, 4, end));
  applySettled(state);
  const PathSegment& last = motion(state).path.segments().back();
  EXPECT_EQ(last.kind, SegmentKind::Semicircle);
  EXPECT_TRUE(matricesNear(motion(state).path.sample(40.0).position, end, 1e-12));
  EXPECT_FALSE(moveWaypoint(state, 9, end));  // no such waypoint: said, not thrown
  EXPECT_CONTAINS(state.status, "P9");
}

TEST(AppState, WaypointsAreInsertedReorderedAndDeleted) {
  AppState state;
  loadSettled(state, "seed-inverse-ik-start");
  const PathPlan before = motion(state).plan;
  ASSERT_TRUE(editPath(state, "P4", [](PathPlan& p) { insertWaypointAfter(p, 4); }));  // past the end: a 5 s line
  applySettled(state);
  EXPECT_DOUBLE_EQ(motion(state).path.duration(), 45.0);
  ASSERT_EQ(motion(state).plan.waypoints.size(), 6u);
  EXPECT_TRUE(matricesNear(motion(state).path.sample(45.0).position, motion(state).plan.waypoints[5], 1e-12));
  EXPECT_EQ(run(state).log.rows, 45001);
  ASSERT_TRUE(editPath(state, "P1", [](PathPlan& p) { swapWaypoints(p, 1); }));
  EXPECT_TRUE(matricesNear(state.open.draft.motion->path.sample(10.0).position, before.waypoints[2], 1e-12));
  ASSERT_TRUE(editPath(state, "P1", [](PathPlan& p) { swapWaypoints(p, 1); }));
  ASSERT_TRUE(editPath(state, "P5", [](PathPlan& p) { removeWaypoint(p, 5); }));
  applySettled(state);
  EXPECT_DOUBLE_EQ(motion(state).path.duration(), 40.0);
  EXPECT_EQ(run(state).log.rows, 40001);
  // An edit whose geometry fails (P3 onto P4 makes the semicircle's radius 0) keeps the path.
  EXPECT_FALSE(editPath(state, "P3", [&](PathPlan& p) { p.waypoints[3] = p.waypoints[4]; }));
  EXPECT_CONTAINS(state.status, "P3");
  EXPECT_TRUE(matricesNear(state.open.draft.motion->plan.waypoints[3], before.waypoints[3], 0.0));
  EXPECT_FALSE(editPath(state, "P0", [](PathPlan& p) { removeWaypoint(p, 7); }));
}

TEST(AppState, ARobotOfElementaryTransformsIsEditedAsThem) {
  AppState state;
  loadSettled(state, std::string(KINELAB_TEST_DATA) + "/offset-arm-ets.yaml");
  ASSERT_TRUE(state.ready()) << state.status;
  ASSERT_TRUE(state.open.draft.robot.ets);
  EXPECT_FALSE(state.open.draft.robot.table);
  const Robot before = state.open.document->robot;
  const Eigen::VectorXd q = before.midConfiguration();
  // tx(400 mm) -> tx(500 mm): the tool moves by 0.1 m along the frame that factor acts in.
  ElementaryTransform& reach = (*state.open.draft.robot.ets)[3];
  ASSERT_FALSE(reach.rotation);
  ASSERT_NEAR(reach.value, 0.4, 1e-12);
  reach.value = 0.5;
  state.queueChange(kRobotPart, "elementary transforms");
  applySettled(state);
  EXPECT_TRUE(state.open.draft_fault.message.empty()) << state.open.draft_fault.message;
  const double moved =
      (forwardKinematics(state.open.document->robot, q).translation() - forwardKinematics(before, q).translation())
          .norm();
  EXPECT_NEAR(moved, 0.1, 1e-12);
  // Turning joint c's factor from ty into Rz makes c revolute; a NaN value is refused by name.
  ElementaryTransform& slide = (*state.open.draft.robot.ets)[5];
  ASSERT_TRUE(slide.isJoint());
  slide.rotation = true;
  state.open.draft.robot.joints[slide.joint].type = JointType::Revolute;
  state.queueChange(kRobotPart, "elementary transforms");
  applySettled(state);
  EXPECT_TRUE(state.open.document->robot.joints()[2].isRevolute()) << state.open.draft_fault.message;
  (*state.open.draft.robot.ets)[1].value = std::nan("");
  state.queueChange(kRobotPart, "elementary transforms");
  applySettled(state);
  EXPECT_CONTAINS(state.open.draft_fault.message, "transform 2:");
  EXPECT_TRUE(state.open.draft_fault.at(RobotError::Part::Transform, 1));
  EXPECT_TRUE(state.open.document->robot.joints()[2].isRevolute());  // the last good robot stays
}

TEST(AppState, ConvertingTheConventionKeepsTheToolAndTheMeshesWhereTheyWere) {
  AppState state;
  loadSettled(state, "seed-inverse-ik-start");
  const SceneResults before = *state.open.results;
  state.open.draft.robot = draftOf(withOtherDhConvention(state.open.document->robot));
  state.queueChange(kRobotPart, "convert to modified");
  applySettled(state);
  ASSERT_EQ(state.open.document->robot.dh()->convention, DhConvention::Modified);
  EXPECT_LT(std::abs(run(state).rms_error_after_settling - before.run->rms_error_after_settling), 1e-12);
  // Every mesh is placed on its new link frame so that it stays where it was (the files are not read again).
  const Eigen::VectorXd q = before.document->robot.midConfiguration();
  const FrameSet old_frames = linkFrames(before.document->robot, q),
                 new_frames = linkFrames(state.open.document->robot, q);
  ASSERT_EQ(state.open.results->link_meshes->size(), before.link_meshes->size());
  for (std::size_t i = 0; i < before.link_meshes->size(); ++i) {
    const LinkMesh& was = (*before.link_meshes)[i];
    const LinkMesh& is = (*state.open.results->link_meshes)[i];
    EXPECT_EQ(is.mesh, was.mesh) << "mesh " << i << " was read again";
    const Eigen::Matrix4d world_was = old_frames.link[was.link].matrix() * was.link_T_mesh.cast<double>();
    const Eigen::Matrix4d world_is = new_frames.link[is.link].matrix() * is.link_T_mesh.cast<double>();
    EXPECT_TRUE(matricesNear(world_is, world_was, 1e-6)) << "mesh " << i;  // link_T_mesh is float
  }
}

TEST(AppState, UnknownSubjectSaysSoAndKeepsWhatWasShown) {
  AppState state;
  loadSettled(state, "seed-inverse");
  loadSubject(state, "no-such-scene", 1.5);
  EXPECT_EQ(state.status_severity, Severity::Error);
  EXPECT_CONTAINS(state.status, "no-such-scene");
  EXPECT_EQ(state.open.subject, "seed-inverse");
  EXPECT_TRUE(state.ready());
}

TEST(AppState, ADtThatWouldOverflowTheLogIsRefusedAtOnceAndTheLastRunStays) {
  AppState state;
  loadSettled(state, "seed-inverse-ik-start");
  const auto results = state.open.results;
  state.open.draft.motion->clik.dt = 1e-9;  // what a typed dt used to reach: 4e10 rows
  state.queueChange(kClikPart, "CLIK options");
  applySettled(state);
  EXPECT_CONTAINS(state.status, "CLIK: dt = 1e-09 s over 40 s is 40,000,000,000 steps; the limit is 1,000,000");
  EXPECT_EQ(state.status_severity, Severity::Error);  // the edit was refused
  EXPECT_EQ(state.open.results, results) << "nothing was recomputed";
  EXPECT_EQ(run(state).log.rows, 40001);
  EXPECT_DOUBLE_EQ(state.open.draft.motion->clik.dt, 1e-3) << "the panel shows the dt the run uses";
}

TEST(AppState, AnUnstableGainRunsAndTheStatusSaysWhy) {
  // Files and the command line refuse K dt >= 2; the app runs it so that a class can watch it.
  AppState state;
  loadSettled(state, "seed-inverse-ik-start");
  state.open.draft.motion->clik.gain.fill(2500.0);
  state.queueChange(kClikPart, "CLIK options");
  applySettled(state);
  EXPECT_CONTAINS(state.status, "(gain for x times dt is 2.5: Euler integration is unstable for K dt >= 2)");
  EXPECT_EQ(state.status_severity, Severity::Warning);  // it ran, as asked: amber, not red
}

TEST(AppState, AnEditThatPutsThePathOutOfReachSaysWhereFirst) {
  // The lecture's edit: a2 = 0.3 makes P1 unreachable; CLIK then whirls the arm round.
  AppState state;
  loadSettled(state, "seed-inverse-ik-start");
  state.open.draft.robot.table->rows[1].a = 0.3;
  state.queueChange(kRobotPart, "D-H table");
  applySettled(state);
  EXPECT_EQ(state.status,
            "path out of reach: P1 is 0.8602 m from joint 1's axis; the arm reaches 0.8 m (the path is out of reach "
            "from t = 2.45 s, on the line P0 -> P1)");  // the app samples the path every 0.05 s
  EXPECT_EQ(state.status_severity, Severity::Warning);
  // The run ran away at about the same time; the trace in the view ends there.
  EXPECT_GT(run(state).runaway_time, 2.4);
  EXPECT_LT(run(state).runaway_time, 2.5);
  ViewState late = state.view;
  late.time = 30.0;
  const Scene scene = frameScene(*state.open.results, late);
  const ScenePalette palette = ScenePalette::light();
  const LineSet* trace = nullptr;
  for (const LineSet& lines : scene.lines)
    if (lines.colours.size() == 1 && lines.colours[0] == palette.trace) trace = &lines;
  ASSERT_TRUE(trace);
  const ClikLog& log = run(state).log;
  const int row = static_cast<int>(std::lround(run(state).runaway_time / 0.001));
  const Eigen::Vector3f at_runaway(float(log.at(row, log.column("x"))), float(log.at(row, log.column("y"))),
                                   float(log.at(row, log.column("z"))));
  EXPECT_LT((trace->points.back() - at_runaway).norm(), 1e-6f) << "the trace ends where the run ran away";
}

TEST(IkBranchChoice, ABranchOutsideTheLimitsIsShownOnlyWhenAskedFor) {
  const Robot robot = loadRobot("seed-scara");
  // The target: its q2 >= 0 elbow puts q2 at 77 deg against the limit of 45 deg.
  const IkBranches ik = *closedFormBranches(robot, {Eigen::Vector3d(0.6, 0.5, 0.5), 0.0, {}});
  ASSERT_EQ(ik.branches.size(), 2u);
  ASSERT_TRUE(ik.branches[0].within_limits);
  ASSERT_FALSE(ik.branches[1].within_limits);
  EXPECT_EQ(ik.branches[1].name, "q2 >= 0 elbow");
  EXPECT_EQ(branchToShow(ik, 1, false), 0) << "an outside branch not asked for falls back to one within the limits";
  EXPECT_EQ(branchToShow(ik, 1, true), 1) << "asked for by name, it is shown";
  EXPECT_EQ(branchToShow(ik, 0, false), 0);
  // Every branch outside the limits (z beyond the prismatic joint's range): the arm stays.
  const IkBranches none = *closedFormBranches(robot, {Eigen::Vector3d(0.6, 0.5, 1.5), 0.0, {}});
  ASSERT_FALSE(none.branches.empty());
  EXPECT_FALSE(branchToShow(none, 0, false));
  EXPECT_EQ(branchToShow(none, 0, true), 0);
}

/// Where f is least over [lo, hi], by golden section (f has one minimum there).
double goldenMinimum(const std::function<double(double)>& f, double lo, double hi) {
  for (int k = 0; k < 200; ++k) {
    const double a = hi - 0.618 * (hi - lo), b = lo + 0.618 * (hi - lo);
    if (f(a) < f(b))
      hi = b;
    else
      lo = a;
  }
  return (lo + hi) / 2.0;
}

TEST(IkBranchChoice, APumaTargetListsItsEightNamedBranchesAndThePandaHasNone) {
  const Robot puma = loadRobot("puma560");
  Eigen::VectorXd q(6);
  q << 0.3, 0.4, -0.6, 0.2, 0.7, -0.1;
  const Eigen::Isometry3d pose = forwardKinematics(puma, q);
  const JogTarget target = jogTargetAt(pose);
  EXPECT_TRUE(matricesNear(targetPose(puma, target, Eigen::Matrix3d::Identity()).matrix(), pose.matrix(), 1e-12));
  const IkBranches ik = *closedFormBranches(puma, target);
  ASSERT_EQ(ik.branches.size(), 8u);
  for (const IkBranch& branch : ik.branches) {
    EXPECT_TRUE(matricesNear(forwardKinematics(puma, branch.q).matrix(), pose.matrix(), 1e-10)) << branch.name;
    EXPECT_CONTAINS(branch.name, "shoulder ");
  }
  EXPECT_FALSE(closedFormBranches(loadRobot("panda"), target)) << "7 joints: the numerical solver serves";
  EXPECT_TRUE(ik.singularity.empty()) << ik.singularity;
  // At q = 0 the wrist is singular (q5 = 0): the list says so and why its count is what it is.
  const IkBranches home = *closedFormBranches(puma, jogTargetAt(forwardKinematics(puma, Eigen::VectorXd::Zero(6))));
  EXPECT_CONTAINS(home.singularity, "wrist singular (q5 = 0");
  // The shoulder singular: q3 chosen so that the wrist centre comes as close to joint 1's axis as
  // the shoulder offset lets it (the minimum of that distance over q3).
  const SphericalWristGeometry wrist = *SphericalWristGeometry::fromRobot(puma);
  auto withQ3 = [&](double q3) {
    Eigen::VectorXd at = q;
    at[2] = q3;
    return at;
  };
  auto wristCentre = [&](double q3) { return forwardKinematics(puma, withQ3(q3)) * wrist.wrist_in_tool; };
  const double nearest_axis = goldenMinimum(
      [&](double q3) {
        const Eigen::Vector3d w = wristCentre(q3) - wrist.axes[0].point;
        return (w - w.dot(wrist.axes[0].direction) * wrist.axes[0].direction).norm();
      },
      -2.0, 1.0);
  const IkBranches shoulder = *closedFormBranches(puma, jogTargetAt(forwardKinematics(puma, withQ3(nearest_axis))));
  EXPECT_CONTAINS(shoulder.singularity, "shoulder singular");
  EXPECT_EQ(shoulder.singularity.find("elbow singular"), std::string::npos) << shoulder.singularity;
  // The arm stretched out (q3 where the elbow's two branches meet): the elbow is singular.
  const double farthest =
      goldenMinimum([&](double q3) { return -(wristCentre(q3) - wrist.shoulder).norm(); }, -3.0, 0.5);
  const IkBranches elbow = *closedFormBranches(puma, jogTargetAt(forwardKinematics(puma, withQ3(farthest))));
  EXPECT_CONTAINS(elbow.singularity, "elbow singular");
  // "From the arm" highlights the branch the arm is in, for each of the eight (q1 a turn off too).
  for (const IkBranch& branch : ik.branches) {
    Eigen::VectorXd shown = branch.q;
    shown[0] += 2.0 * kPi;
    const std::optional<int> nearest = nearestBranch(puma, ik, shown);
    ASSERT_TRUE(nearest);
    EXPECT_EQ(ik.branches[static_cast<std::size_t>(*nearest)].name, branch.name);
  }
}

TEST(ExportPaths, ScreenshotsAreNumberedNeverOverwrittenAndPathsAreAbsolute) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "kinelab-exports-test";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  const ExportPlace place{folder.string(), "lesson"};
  EXPECT_EQ(exportFolderProblem(place), "");
  EXPECT_EQ(exportPath(place, "clik", ".csv"), (folder / "lesson-clik.csv").string());
  EXPECT_EQ(numberedExportPath(place, "screenshot", ".png"), (folder / "lesson-screenshot-001.png").string());
  std::ofstream(folder / "lesson-screenshot-001.png") << "taken";
  EXPECT_EQ(numberedExportPath(place, "screenshot", ".png"), (folder / "lesson-screenshot-002.png").string());
  EXPECT_TRUE(std::filesystem::path(exportPath(ExportPlace{"relative/folder", "x"}, "a", ".b")).is_absolute());
  EXPECT_NE(exportFolderProblem(ExportPlace{(folder / "missing").string(), "x"}).find("no folder"), std::string::npos);
  EXPECT_NE(exportFolderProblem(ExportPlace{folder.string(), "a/b"}).find("without '/'"), std::string::npos);
}

TEST(AppState, TheStatusColourMeansSeverityAndTheCaptionFollowsAnEdit) {
  AppState state;
  loadSettled(state, "seed-inverse-ik-start");  // the default scene: a clean run
  EXPECT_EQ(state.status_severity, Severity::Info) << state.status;
  loadSettled(state, "seed-inverse");  // the seed's singular start: joints leave their limits
  EXPECT_EQ(state.status_severity, Severity::Warning) << state.status;
  EXPECT_EQ(state.open.document->description, "Seed path, seed start, pseudo-inverse CLIK with K = 500/s");
  state.open.draft.motion->clik.method = ClikMethod::Transpose;
  state.open.draft.motion->clik.gain.fill(200.0);
  state.queueChange(kClikPart, "CLIK options");
  applySettled(state);
  // The file's "pseudo-inverse ... K = 500/s" would now be false: the caption says what runs.
  EXPECT_EQ(state.open.document->description, "edited: transpose CLIK with K = 200/s, dt = 1 ms");
  state.queue(ActionKind::Undo);
  applySettled(state);
  EXPECT_EQ(state.open.document->description, "Seed path, seed start, pseudo-inverse CLIK with K = 500/s");
}

TEST(AppState, UndoAndRedoWalkTheDocumentEditsAndADragIsOneStep) {
  AppState state;
  loadSettled(state, "seed-inverse-ik-start");
  const auto loaded = state.open.document;
  // A drag over three frames of the gain slider, then a D-H edit.
  for (int frame = 0; frame < 3; ++frame) {
    state.open.draft.motion->clik.gain.fill(600.0 + 100.0 * frame);
    state.queueChange(kClikPart, "CLIK options", frame > 0);
    applyPending(state, 1.5);
  }
  const auto dragged = state.open.document;
  state.open.draft.robot.table->rows[0].a = 0.55;
  state.queueChange(kRobotPart, "D-H table");
  applySettled(state);
  EXPECT_EQ(state.open.history.undoLabel(), "D-H table");
  state.queue(ActionKind::Undo);
  applySettled(state);
  EXPECT_EQ(state.open.document, dragged);
  EXPECT_DOUBLE_EQ(state.open.draft.robot.table->rows[0].a, 0.5) << "the draft follows the undo";
  EXPECT_EQ(state.open.results->document, dragged);
  EXPECT_EQ(state.open.history.redoLabel(), "D-H table");
  state.queue(ActionKind::Undo);  // the whole drag at once
  applySettled(state);
  EXPECT_EQ(state.open.document, loaded);
  EXPECT_DOUBLE_EQ(state.open.document->motion->clik.gain[0], 500.0);
  EXPECT_TRUE(state.open.history.undoLabel().empty());
  state.queue(ActionKind::Redo);
  state.queue(ActionKind::Redo);
  applySettled(state);
  EXPECT_DOUBLE_EQ(state.open.document->robot.dh()->rows[0].a, 0.55);
  EXPECT_DOUBLE_EQ(state.open.document->motion->clik.gain[0], 800.0);
  // A new edit after an undo forgets what could be redone.
  state.queue(ActionKind::Undo);
  applyPending(state, 1.5);
  state.open.draft.motion->clik.gain.fill(700.0);
  state.queueChange(kClikPart, "CLIK options");
  applySettled(state);
  EXPECT_TRUE(state.open.history.redoLabel().empty());
}

TEST(AppState, ResultsAlwaysCarryTheDocumentTheyWereComputedFrom) {
  // A frame draws from the results and their own document, so while a recompute is under way the
  // view shows the previous edit whole, never the new robot with the old run.
  AppState state;
  loadSettled(state, "seed-inverse");
  for (int i = 0; i < 20; ++i) {
    state.open.draft.robot.table->rows[0].a = 0.5 + 0.002 * i;
    state.queueChange(kRobotPart, "D-H table", i > 0);
    applyPending(state, 1.5);  // no waiting: the worker may be anywhere
    const SceneResults& shown = *state.open.results;
    const ClikLog& log = shown.run->log;
    Eigen::VectorXd q(4);
    for (int j = 0; j < 4; ++j) q[j] = log.joint(20000, j);
    const Eigen::Vector3d logged(log.at(20000, log.column("x")), log.at(20000, log.column("y")),
                                 log.at(20000, log.column("z")));
    ASSERT_TRUE(matricesNear(forwardKinematics(shown.document->robot, q).translation(), logged, 1e-12)) << "edit " << i;
  }
  settle(state);
  EXPECT_EQ(state.open.results->document, state.open.document);
  EXPECT_DOUBLE_EQ(state.open.results->document->robot.dh()->rows[0].a, 0.538);
}

/// The seed SCARA with a workspace of 5M samples coloured by manipulability: seconds of work.
SceneDocument slowDocument() {
  SceneDocument slow = loadDocument("seed-scara");
  slow.display.options[ViewItem::Workspace] = true;
  slow.display.workspace_samples = 5'000'000;
  slow.display.cloud_colouring = CloudColouring::Manipulability;
  return slow;
}

TEST(ResultsWorker, AComputationCancelledBeforeItStartsThrowsCancelled) {
  CancelFlag cancel{true};
  ComputeOptions options;
  options.cancel = &cancel;
  EXPECT_THROW(computeResults(std::make_shared<const SceneDocument>(slowDocument()), nullptr, options), Cancelled);
  EXPECT_THROW(computeResults(std::make_shared<const SceneDocument>(loadDocument("seed-inverse")), nullptr, options),
               Cancelled);
}

TEST(ResultsWorker, ANewerDocumentSupersedesALongComputation) {
  // Counted in work, not time (a loaded or sanitized machine is slow, not wrong): the slow document
  // (seconds of workspace on one thread) is started, cancelled once past kCancelAfter, and never
  // published; the newer one is computed and kept.
  ResultsWorker worker;
  worker.request(std::make_shared<const SceneDocument>(slowDocument()));
  for (int tries = 0; worker.counts().started == 0 && tries < 10000; ++tries)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_EQ(worker.counts().started, 1) << "the worker never started the slow document";
  std::this_thread::sleep_for(ResultsWorker::kCancelAfter * 2);
  const auto wanted = std::make_shared<const SceneDocument>(loadDocument("seed-transpose"));
  worker.request(wanted);
  worker.wait();
  const ResultsWorker::Counts counts = worker.counts();
  EXPECT_EQ(counts.started, 2);
  EXPECT_EQ(counts.cancelled, 1) << "the superseded computation was not dropped";
  EXPECT_EQ(counts.completed, 1) << "the superseded computation ran to its end";
  ASSERT_TRUE(worker.latest());
  EXPECT_EQ(worker.latest()->document, wanted) << "the newest document's results are the ones kept";
  EXPECT_EQ(worker.latest()->run->log.rows, 40001);
  EXPECT_FALSE(worker.busy());
}

// The window sleeps while results are computed: the worker wakes it, once per computation that
// ends, and what it published is counted for the frame to tell it is new.
TEST(ResultsWorker, ItWakesTheWindowWhenAComputationEnds) {
  ResultsWorker worker;
  std::atomic<int> wakes = 0;
  worker.setOnDone([&] { ++wakes; });
  EXPECT_TRUE(worker.wakesWhenDone());
  EXPECT_EQ(worker.published(), 0);
  worker.request(std::make_shared<const SceneDocument>(loadDocument("seed-inverse")));
  worker.wait();
  for (int i = 0; i < 100 && wakes == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(wakes, 1);  // wait() returns as the computation ends; its wake follows at once
  EXPECT_EQ(worker.published(), 1);
  worker.setOnDone({});
  EXPECT_FALSE(worker.wakesWhenDone());
}

TEST(ResultsWorker, EachResultsHaveAStampOfTheirOwn) {
  // Caches of what is drawn from results key on the stamp: the same document computed twice gives
  // two stamps, and a reused part keeps its identity.
  const auto document = std::make_shared<const SceneDocument>(loadDocument("seed-inverse"));
  const SceneResults first = computeResults(document, nullptr);
  const SceneResults second = computeResults(document, &first);
  EXPECT_NE(first.stamp, 0u);
  EXPECT_NE(first.stamp, second.stamp);
  EXPECT_EQ(first.run, second.run) << "an unchanged document reuses the run";
}

TEST(Settings, CorruptLinesAreSkippedAndNamed) {
  const std::string path = (std::filesystem::temp_directory_path() / "kinelab-settings-test.ini").string();
  std::ofstream(path) << "window_width = 1280\nui_scale = 9\nnonsense\nlight_theme = false\n";
  std::vector<std::string> problems;
  const UiSettings s = loadSettings(path, problems);
  EXPECT_EQ(s.window.width, 1280);
  EXPECT_FLOAT_EQ(s.ui_scale, 1.0f);  // 9 is outside 0.5 .. 3: the default stays
  EXPECT_FALSE(s.light_theme);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_CONTAINS(problems[0], ":2: ui_scale = '9'");
  EXPECT_CONTAINS(problems[1], ":3: expected key = value");
  std::string problem;
  ASSERT_TRUE(saveSettings(s, path, problem)) << problem;
  problems.clear();
  EXPECT_EQ(loadSettings(path, problems).window.width, 1280);
  EXPECT_TRUE(problems.empty());
  EXPECT_FALSE(saveSettings(s, "/proc/no/such/settings.ini", problem));
}

TEST(Settings, TheWindowsPlaceMonitorAndHiddenPanesReadBack) {
  const std::string path = (std::filesystem::temp_directory_path() / "kinelab-settings-place.ini").string();
  UiSettings s;
  s.window = {1920, 1080, -1280, 40, "HDMI-1"};
  s.shown = {false, true, false};
  std::string problem;
  ASSERT_TRUE(saveSettings(s, path, problem)) << problem;
  std::vector<std::string> problems;
  const UiSettings back = loadSettings(path, problems);
  EXPECT_TRUE(problems.empty()) << problems.front();
  EXPECT_EQ(back.window.width, 1920);
  EXPECT_EQ(back.window.x, -1280);
  EXPECT_EQ(back.window.y, 40);
  EXPECT_EQ(back.window.monitor, "HDMI-1");
  EXPECT_EQ(back.shown, s.shown);
  // A corner with one coordinate is no place; a coordinate out of range is refused and named.
  std::ofstream(path) << "window_x = 100\nwindow_y = 99999\nplot_pane_shown = maybe\n";
  problems.clear();
  const UiSettings half = loadSettings(path, problems);
  EXPECT_FALSE(half.window.x);
  EXPECT_FALSE(half.window.y);
  EXPECT_TRUE(half.shown.plots);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_CONTAINS(problems[0], ":2: window_y = '99999'");
  EXPECT_CONTAINS(problems[1], ":3: plot_pane_shown = 'maybe'");
}

TEST(Settings, AFileFarTooLargeToBeSettingsIsIgnoredUnread) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "kinelab-settings-huge.ini";
  std::ofstream(path, std::ios::binary).seekp(1 << 30).put('\n');  // sparse: 1 GB on paper
  std::vector<std::string> problems;
  const UiSettings s = loadSettings(path.string(), problems);
  EXPECT_EQ(s.window.width, UiSettings{}.window.width);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], path.string() + ": larger than 64 kB, not a settings file; ignored");
  std::filesystem::remove(path);
}

TEST(PathAuthoring, TheTrackedTaskIsWhatTheArmCanDo) {
  const auto names = [](const TaskSelection& task) {
    std::string text;
    for (int k = 0; k < 6; ++k)
      if (task[k]) text += std::string(text.empty() ? "" : " ") + taskComponentName(k);
    return text;
  };
  EXPECT_EQ(names(trackableComponents(loadRobot("planar-2r"))), "x y");
  EXPECT_EQ(names(trackableComponents(loadRobot("seed-scara"))), "x y z rz");
  EXPECT_EQ(names(trackableComponents(loadRobot("puma560"))), "x y z rx ry rz");
  EXPECT_EQ(names(trackableComponents(loadRobot("panda"))), "x y z rx ry rz");
}

TEST(AppState, ANewPathOnABarePumaStartsAtTheToolAndTracksTheFullPose) {
  AppState state;
  loadSettled(state, "puma560");
  ASSERT_FALSE(state.open.document->motion);
  state.queue(ActionKind::NewPath);
  applySettled(state);
  ASSERT_TRUE(state.open.document->motion) << state.status;
  // Its rest pose has q5 = 0, a singular wrist: the path starts a little off it.
  EXPECT_CONTAINS(motion(state).initial_note, "it was singular");
  const Eigen::Isometry3d tool = forwardKinematics(state.open.document->robot, motion(state).initial_q);
  const PathPlan& plan = motion(state).plan;
  ASSERT_EQ(plan.waypoints.size(), 2u);
  EXPECT_TRUE(matricesNear(plan.waypoints[0], tool.translation(), 1e-12));
  ASSERT_EQ(plan.rotations.size(), 2u);
  EXPECT_TRUE(matricesNear(plan.rotations[1], tool.linear(), 1e-12)) << "the tool's orientation is held";
  EXPECT_EQ(motion(state).clik.task, (TaskSelection{true, true, true, true, true, true}));
  ASSERT_TRUE(state.open.results->run);
  EXPECT_TRUE(run(state).stop_reason.empty()) << run(state).stop_reason;
  EXPECT_LT(run(state).rms_error_after_settling, 1e-6);
  // Undo takes the path back: the bare robot again.
  state.queue(ActionKind::Undo);
  applySettled(state);
  EXPECT_FALSE(state.open.document->motion);
}

TEST(AppState, AWaypointFromTheJoggedPoseACircleAndASaveThatReadsBack) {
  AppState state;
  loadSettled(state, "puma560");
  state.queue(ActionKind::NewPath);
  applySettled(state);
  // Jog the arm elsewhere, and add the waypoint where its tool is now.
  startJogging(state);
  state.view.pose << 0.3, 0.4, -0.5, 0.2, 0.6, -0.1;
  const Eigen::Isometry3d jogged = forwardKinematics(state.open.document->robot, state.view.pose);
  ASSERT_TRUE(addWaypoint(state, jogged.translation(), jogged.linear())) << state.status;
  applySettled(state);
  const PathPlan& plan = motion(state).plan;
  ASSERT_EQ(plan.waypoints.size(), 3u);
  EXPECT_TRUE(matricesNear(plan.waypoints[2], jogged.translation(), 1e-12));
  EXPECT_TRUE(matricesNear(plan.rotations[2], jogged.linear(), 1e-12));
  // The first segment becomes a full circle: it closes on a copy of P0, then the old line follows.
  ASSERT_TRUE(editPath(state, "segment P0-P1", [](PathPlan& p) { setSegmentKind(p, 0, SegmentKind::Circle); }))
      << state.status;
  applySettled(state);
  ASSERT_EQ(motion(state).plan.segments[0].kind, SegmentKind::Circle);
  EXPECT_EQ(motion(state).plan.waypoints.size(), 4u);
  EXPECT_TRUE(run(state).stop_reason.empty()) << run(state).stop_reason;
  // Saved as a scene, it reads back as the same robot (by name) and the same path.
  const std::string path = (std::filesystem::temp_directory_path() / "kinelab-app-saved-scene.yaml").string();
  state.queue(ActionKind::SaveScene, path);
  applySettled(state);
  EXPECT_CONTAINS(state.status, "saved the scene to");
  const SceneDocument back = loadDocument(path);
  EXPECT_EQ(back.robot_reference, "puma560");
  ASSERT_TRUE(back.motion);
  ASSERT_EQ(back.motion->plan.waypoints.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(back.motion->plan.waypoints[i], motion(state).plan.waypoints[i]);
  EXPECT_EQ(back.motion->plan.segments[0].kind, SegmentKind::Circle);
  EXPECT_TRUE(matricesNear(back.motion->initial_q, motion(state).initial_q, 1e-12));
  EXPECT_EQ(back.motion->clik.task, motion(state).clik.task);
}

// The D-H construction and a checked student's ghost frames reach the picture: the step's labels,
// and the student's frames from the first that differs, primed.
TEST(AppState, TheConstructionAndAStudentsGhostFramesAreDrawn) {
  AppState state;
  loadSettled(state, "puma560");
  const Robot& robot = state.open.document->robot;
  auto labels = [&] {
    std::vector<std::string> texts;
    for (const Label& l : frameScene(*state.open.results, state.view).labels) texts.push_back(l.text);
    return texts;
  };
  auto has = [](const std::vector<std::string>& texts, const std::string& text) {  // labels merge: "4', 5', 6'"
    return std::any_of(texts.begin(), texts.end(),
                       [&](const std::string& t) { return t.find(text) != std::string::npos; });
  };
  state.view.construction = ViewState::Construction{2, DhConvention::Standard};
  EXPECT_TRUE(has(labels(), "a2 = 0.4318 m"));
  state.view.construction = ViewState::Construction{9, DhConvention::Standard};  // a step of another robot's
  EXPECT_FALSE(has(labels(), "a2 = 0.4318 m"));
  state.view.construction.reset();
  DhTable table = *robot.dh();
  table.rows[2].alpha = 0.0;
  const DhCheckResult r = checkDhTable(
      {Robot::fromDh({"student", "", robot.base(), robot.tool(), {}}, robot.joints(), table), false, false}, robot);
  ASSERT_EQ(r.first_wrong_row, 3);
  state.view.ghost = ViewState::Ghost{r.checked, *r.first_wrong_row};
  const std::vector<std::string> ghosts = labels();
  EXPECT_TRUE(has(ghosts, "3'") && has(ghosts, "6'"));
  EXPECT_FALSE(has(ghosts, "2'")) << "frames before the first that differs are the robot's";
}

TEST(AppState, TheConstructionStepsWithinTheTableAndTheCaptionSaysItsRow) {
  // What the keys do in presentation mode (D, PageDown/PageUp, M), where the Robot panel is hidden:
  // the caption then carries the row's sentence.
  AppState state;
  loadSettled(state, "puma560");
  auto caption = [&] {
    std::string text;
    for (const std::string& line : frameScene(*state.open.results, state.view).caption) text += line + "\n";
    return text;
  };
  EXPECT_EQ(caption().find("D-H construction"), std::string::npos);
  showConstruction(state, true);
  ASSERT_TRUE(state.view.construction);
  EXPECT_EQ(state.view.construction->step, 1);
  stepConstruction(state, -1);
  EXPECT_EQ(state.view.construction->step, 1) << "no row before the first";
  stepConstruction(state, 10);
  EXPECT_EQ(state.view.construction->step, 6) << "no row past the last";
  stepConstruction(state, -4);
  switchConstructionConvention(state);
  EXPECT_EQ(state.view.construction->convention, DhConvention::Modified);
  EXPECT_NE(caption().find("D-H construction (modified), row 2 of 6: z1 and z2 meet"), std::string::npos) << caption();
  switchConstructionConvention(state);  // M's third press: both side by side
  ASSERT_TRUE(state.view.construction->both);
  EXPECT_NE(caption().find("D-H frames in both conventions"), std::string::npos) << caption();
  std::string labels;
  for (const Label& l : frameScene(*state.open.results, state.view).labels) labels += l.text + ";";
  EXPECT_NE(labels.find("S2"), std::string::npos) << labels;
  EXPECT_NE(labels.find("M2"), std::string::npos) << labels;
  EXPECT_EQ(labels.find("a2 = "), std::string::npos) << "no single row is built while both are shown: " << labels;
  switchConstructionConvention(state);
  EXPECT_FALSE(state.view.construction->both);
  EXPECT_EQ(state.view.construction->convention, DhConvention::Standard);
  state.view.caption = CaptionStyle::Off;
  EXPECT_EQ(caption(), "");
  showConstruction(state, false);
  EXPECT_FALSE(state.view.construction);
}

TEST(AppState, AnExerciseHidesTheAnswerAndChecksTheTypedTable) {
  AppState state;
  loadSettled(state, "puma560-line");  // its display shows the link frames
  const std::size_t lines = frameScene(*state.open.results, state.view).lines.size();
  showConstruction(state, true);
  state.settings.shown.derivation = true;
  setExercise(state, true);
  EXPECT_TRUE(state.panels.answerHidden());
  EXPECT_FALSE(state.view.construction);
  EXPECT_TRUE(state.settings.shown.derivation) << "the user's setting is kept; the pane is hidden by the layout";
  state.view.picture[ViewItem::LinkFrames] = true;  // as a URL or the Pose panel would ask
  EXPECT_LT(frameScene(*state.open.results, state.view).lines.size(), lines)
      << "a D-H robot's frames are its table drawn: not drawn in the exercise";
  // The typed table, as the panel lays it out for this robot: right, then one alpha wrong.
  const Robot& robot = state.open.document->robot;
  state.panels.typed_table = {
      state.open.document->stamps.loaded, DhConvention::Standard, {6, JointType::Revolute}, robot.dh()->rows};
  EXPECT_TRUE(checkDhTable(typedStudentTable(state), robot).correct);
  state.panels.typed_table.rows[2].alpha = 0.0;
  const DhCheckResult wrong = checkDhTable(typedStudentTable(state), robot);
  EXPECT_EQ(wrong.first_wrong_row, 3);
  EXPECT_EQ(wrong.parameter, DhCheckParameter::Alpha);
  EXPECT_NE(wrong.message.find("-90"), std::string::npos) << "the checker's own message quotes the robot's alpha3";
  EXPECT_EQ(exerciseVerdict(wrong).find("row 3, alpha"), 7u) << exerciseVerdict(wrong);
  EXPECT_EQ(exerciseVerdict(wrong).find("90"), std::string::npos) << "the exercise's verdict tells no number";
  state.panels.typed_table.rows.pop_back();
  EXPECT_THROW(typedStudentTable(state), std::invalid_argument) << "a table laid out for another robot";
  state.panels.typed_table.rows.push_back(robot.dh()->rows.back());
  state.panels.typed_table.types[1] = JointType::Prismatic;
  EXPECT_EQ(checkDhTable(typedStudentTable(state), robot).parameter, DhCheckParameter::Type);
  // The next robot is an exercise too, its answer hidden again.
  state.panels.exercise.answer_shown = true;
  loadSettled(state, "stanford");
  EXPECT_TRUE(state.panels.answerHidden());
  EXPECT_TRUE(state.view.answer_hidden);
  setExercise(state, false);
  EXPECT_FALSE(state.panels.answerHidden());
}

// Every built-in lesson loads and steps: each step shows its subject afresh, at its q and time,
// with its construction, its plot tab and a derivation step of the title it names.
TEST(AppState, EveryBuiltInLessonStepsThroughItsSteps) {
  for (const std::string& name : lessonNames()) {
    AppState state;
    loadSubject(state, name, 1.5);
    ASSERT_TRUE(state.lesson) << name << ": " << state.status;
    const Lesson& lesson = *state.lesson->lesson;
    for (std::size_t k = 0; k < lesson.steps.size(); ++k) {
      const LessonStep& step = lesson.steps[k];
      const std::string where = name + " step " + std::to_string(k + 1) + " (" + step.title + ")";
      if (k > 0) stepLesson(state, 1);
      settle(state);
      ASSERT_EQ(state.lesson->step, k) << where;
      ASSERT_TRUE(state.ready()) << where << ": " << state.status;
      EXPECT_EQ(state.open.subject, step.subject) << where;
      if (step.q) {
        const Eigen::VectorXd q = shownConfiguration(state);
        for (std::size_t i = 0; i < step.q->size(); ++i) {
          EXPECT_NEAR(q[static_cast<Eigen::Index>(i)], (*step.q)[i], 1e-12) << where;
        }
      } else if (step.is_scene) {
        EXPECT_DOUBLE_EQ(state.view.time, step.display.time) << where;
      }
      EXPECT_EQ(state.view.construction.has_value(), step.construction.has_value()) << where;
      if (step.plot) {
        EXPECT_EQ(state.panels.plot_tab, *step.plot) << where;
      }
      EXPECT_EQ(state.derivationShown(), !step.derivation.empty()) << where;
      if (step.derivation.empty()) continue;
      const DerivationSheet sheet = deriveSheet({state.open.document, {}, step.derivation_as, false});
      EXPECT_TRUE(std::any_of(sheet.steps.begin(), sheet.steps.end(),
                              [&](const DerivationStep& s) { return s.title == step.derivation; }))
          << where << ": no derivation step titled '" << step.derivation << "'";
    }
    stepLesson(state, 1);
    EXPECT_EQ(state.lesson->step, lesson.steps.size() - 1) << name << ": no step past the last";
  }
}

// Making a lesson: the view becomes a step (a scene at its time and camera, then another subject
// jogged: the lesson being made stays across the load), steps move and go, the lesson saved reads
// back as the same steps, and what a lesson file cannot say is refused with the reason.
TEST(LessonAuthoring, TheViewBecomesAStepAndTheLessonReadsBack) {
  AppState state;
  PanelState::LessonDraft& draft = state.panels.lesson_draft;
  loadSettled(state, "seed-inverse");
  state.view.time = 12.5;
  state.view.camera.view = ViewKind::Top;
  state.panels.plot_tab = PlotTab::Joints;
  draft.lesson.title = "Authored";
  draft.step_title = "The run at 12.5 s";
  draft.caption = "CLIK with $J^{-1}$;\n a second line.";
  addStepHere(state);
  ASSERT_EQ(draft.lesson.steps.size(), 1u) << state.status;
  EXPECT_EQ(state.status, "added step 1 to 'Authored'");
  EXPECT_TRUE(draft.step_title.empty() && draft.caption.empty()) << "the fields are the next step's";
  const LessonStep& first = draft.lesson.steps[0];
  EXPECT_TRUE(first.is_scene);
  EXPECT_EQ(first.subject, "seed-inverse");
  EXPECT_FALSE(first.q) << "a scene's moment is its time";
  EXPECT_EQ(first.display.time, 12.5);
  EXPECT_EQ(first.display.camera.view, ViewKind::Top);
  EXPECT_FALSE(first.display.camera.distance) << "the framing fits the distance to the screen";
  EXPECT_EQ(first.plot, PlotTab::Joints);

  loadSettled(state, "seed-scara");
  state.view.jogging = true;
  state.view.pose = Eigen::Vector4d(0.3, -0.6, 0.5, 0.1);
  draft.step_title = "Jogged";
  addStepHere(state);
  ASSERT_EQ(draft.lesson.steps.size(), 2u) << state.status;
  EXPECT_FALSE(draft.lesson.steps[1].is_scene);
  EXPECT_EQ(*draft.lesson.steps[1].q, (std::vector<double>{0.3, -0.6, 0.5, 0.1}));

  draft.step_title = "Bad maths";
  draft.caption = "$\\prod$";
  addStepHere(state);
  EXPECT_EQ(state.status_severity, Severity::Error);
  EXPECT_NE(state.status.find("no step added: the caption's maths does not read"), std::string::npos) << state.status;
  draft.caption.clear();
  state.view.pose[1] = 3.0;  // past q2's limits, as "show it anyway" leaves it
  addStepHere(state);
  EXPECT_EQ(state.status, "no step added: joint q2 is outside its limits: a lesson's q keeps to them");
  state.view.pose[1] = -0.6;
  state.open.draft.robot.table->rows[0].a = 0.6;
  state.queueChange(kRobotPart, "D-H table", false);
  applySettled(state);
  addStepHere(state);
  EXPECT_NE(state.status.find("the robot shows edits that seed-scara's file does not have: a step may change a "
                              "scene's run, not its robot"),
            std::string::npos)
      << state.status;
  ASSERT_EQ(draft.lesson.steps.size(), 2u);
  EXPECT_FALSE(draft.lesson.steps[0].motion || draft.lesson.steps[1].motion) << "unedited: the file's own run";

  moveDraftStep(state, 1, -1);
  EXPECT_EQ(draft.lesson.steps[0].title, "Jogged");
  moveDraftStep(state, 0, 5);
  EXPECT_EQ(draft.lesson.steps[1].title, "Jogged") << "held within the lesson";
  moveDraftStep(state, 1, -1);
  const std::string file =
      (std::filesystem::temp_directory_path() / ("kinelab-authored-" + std::to_string(::getpid()) + ".yaml")).string();
  draft.file = file;
  ASSERT_TRUE(saveDraftLesson(state)) << state.status;
  EXPECT_EQ(state.status, "saved the lesson (2 steps) to " + file);
  const Lesson back = loadLessonFile(file);
  ASSERT_EQ(back.steps.size(), 2u);
  EXPECT_EQ(back.title, "Authored");
  EXPECT_EQ(back.steps[0].title, "Jogged");
  EXPECT_EQ(back.steps[0].q, draft.lesson.steps[0].q) << "every digit kept";
  EXPECT_EQ(back.steps[1].caption, "CLIK with $J^{-1}$;\n a second line.");
  EXPECT_EQ(back.steps[1].display.time, 12.5);

  deleteDraftStep(state, 0);
  ASSERT_EQ(draft.lesson.steps.size(), 1u);
  EXPECT_EQ(draft.lesson.steps[0].title, "The run at 12.5 s");
  std::filesystem::remove(file);
}

// A step keeps the run as it was edited (here CLIK by the transpose, over the scene's inverse),
// which the saved lesson reads back and presents; a step made while presenting it keeps it too.
TEST(LessonAuthoring, AStepKeepsTheRunAsEditedAndShowsIt) {
  AppState state;
  loadSettled(state, "seed-inverse-ik-start");
  PanelState::LessonDraft& draft = state.panels.lesson_draft;
  state.open.draft.motion->clik.method = ClikMethod::Transpose;
  state.queueChange(kClikPart, "CLIK method", false);
  applySettled(state);
  draft.lesson.title = "Two schemes";
  draft.step_title = "The transpose";
  addStepHere(state);
  ASSERT_EQ(draft.lesson.steps.size(), 1u) << state.status;
  const LessonStep& made = draft.lesson.steps[0];
  EXPECT_TRUE(made.is_scene);
  ASSERT_TRUE(made.motion) << "the run as edited is the step's own";
  EXPECT_EQ(made.motion->clik.method, ClikMethod::Transpose);

  const std::string file =
      (std::filesystem::temp_directory_path() / ("kinelab-run-step-" + std::to_string(::getpid()) + ".yaml")).string();
  draft.file = file;
  ASSERT_TRUE(saveDraftLesson(state)) << state.status;
  const Lesson back = loadLessonFile(file);
  ASSERT_TRUE(back.steps[0].motion);
  const SceneMotion& run = *back.steps[0].motion;
  const AuthoredScene scene = loadScene("seed-inverse-ik-start");
  const SceneMotion& filed = *scene.motion;
  EXPECT_EQ(run.clik.method, ClikMethod::Transpose);
  EXPECT_EQ(run.clik.gain, filed.clik.gain);
  EXPECT_EQ(run.clik.dt, filed.clik.dt);
  EXPECT_EQ(run.initial_q, filed.initial_q) << "every digit kept";
  EXPECT_EQ(run.path.duration(), filed.path.duration());

  openLesson(state, file);
  settle(state);
  ASSERT_TRUE(state.lesson) << state.status;
  EXPECT_EQ(state.open.document->motion->clik.method, ClikMethod::Transpose) << "the step's run, not the file's";
  ASSERT_TRUE(state.open.results && state.open.results->run) << "the step's run is run";
  EXPECT_EQ(state.open.results->document->motion->clik.method, ClikMethod::Transpose);
  draft.lesson = {};
  draft.lesson.title = "Copied";
  draft.step_title = "As presented";
  addStepHere(state);
  ASSERT_EQ(draft.lesson.steps.size(), 1u) << state.status;
  ASSERT_TRUE(draft.lesson.steps[0].motion) << "a presented step's run is its own, not its file's";
  EXPECT_EQ(draft.lesson.steps[0].motion->clik.method, ClikMethod::Transpose);

  openLesson(state, "seed-report", 14);  // "CLIK with the inverse": the scene's own run
  settle(state);
  ASSERT_EQ(state.lesson->lesson->steps[14].title, "CLIK with the inverse");
  draft.step_title = "The inverse, as presented";
  addStepHere(state);
  ASSERT_EQ(draft.lesson.steps.size(), 2u) << state.status;
  EXPECT_FALSE(draft.lesson.steps[1].motion) << "a step presented without a run of its own gains none";

  loadSettled(state, "seed-scara");
  state.queue(ActionKind::NewPath);
  applySettled(state);
  ASSERT_TRUE(state.open.document->motion) << state.status;
  draft.step_title = "A bare robot's new path";
  addStepHere(state);
  ASSERT_EQ(draft.lesson.steps.size(), 3u) << state.status;
  const LessonStep& bare = draft.lesson.steps[2];
  EXPECT_FALSE(bare.is_scene);
  ASSERT_TRUE(bare.motion) << "the new path is the step's own run";
  ASSERT_TRUE(saveDraftLesson(state)) << state.status;
  const Lesson again = loadLessonFile(file);
  ASSERT_TRUE(again.steps[2].motion);
  EXPECT_EQ(again.steps[2].motion->plan.waypoints, bare.motion->plan.waypoints);
  std::filesystem::remove(file);
}

// The students' tasks checked: the distance to reach, a number, a D-H row (what is wrong named,
// never the value), and the branch the Cartesian jog takes (the limits decide it here).
TEST(LessonTasks, EachKindIsCheckedWithoutGivingTheAnswerAway) {
  const Robot robot = loadRobot("seed-scara");
  LessonTask reach;
  reach.position = forwardKinematics(robot, Eigen::Vector4d(0.3, -0.6, 0.5, 0.0)).translation();
  reach.within = 0.005;
  EXPECT_TRUE(reachVerdict(robot, reach, Eigen::Vector4d(0.3, -0.6, 0.5, 0.0)).right);
  const TaskVerdict far = reachVerdict(robot, reach, Eigen::Vector4d(0.3, -0.6, 0.4, 0.0));
  EXPECT_FALSE(far.right);
  EXPECT_EQ(far.text, "the tool is 100.0 mm from the target (within 5.0 mm counts)") << "d3 0.1 m short";

  LessonTask number;
  number.kind = TaskKind::Number;
  number.answer = 0.293;
  number.within = 0.01;
  EXPECT_TRUE(numberVerdict(number, 0.29).right);
  EXPECT_EQ(numberVerdict(number, 0.5).text, "not right yet: try again");
  EXPECT_FALSE(numberVerdict(number, std::nan("")).right);

  LessonTask row;
  row.kind = TaskKind::DhRow;
  row.row = 2;
  DhRow given = robot.dh()->rows[1];
  given.theta += 2.0 * kPi;  // a turn apart is the same angle
  EXPECT_TRUE(dhRowVerdict(robot, row, given).right);
  given.a += 0.1;
  given.alpha += degToRad(90);
  EXPECT_EQ(dhRowVerdict(robot, row, given).text, "not yet: a and alpha are not right");

  LessonTask branch;
  branch.kind = TaskKind::Branch;
  branch.position = Eigen::Vector3d(0.875, -0.235, 0.5);
  const BranchQuestion question = branchQuestion(robot, branch, Eigen::Vector4d(0.7, -1.2, 0.6, 0.3));
  ASSERT_EQ(question.names.size(), 2u);
  ASSERT_TRUE(question.taken) << question.reason;
  EXPECT_EQ(question.names[static_cast<std::size_t>(*question.taken)], "q2 < 0 elbow")
      << "q2 > 45 deg is past its limit";
  EXPECT_TRUE(branchVerdict(question, *question.taken).right);
  EXPECT_EQ(branchVerdict(question, 1 - *question.taken).text,
            "not that one: the jog takes q2 < 0 elbow, the first branch within the limits");
}

// A slide's file name sorts in the lesson's order and names its step in plain words.
TEST(LessonSlides, SlideNamesSortInOrderAndSayTheirStep) {
  EXPECT_EQ(slideStem(3, 19, "IK: two elbows"), "03-ik-two-elbows");
  EXPECT_EQ(slideStem(2, 7, "The wrist's axes meet"), "02-the-wrists-axes-meet");
  EXPECT_EQ(slideStem(12, 150, "Eq. 3.22, as printed"), "012-eq-3-22-as-printed") << "as many digits as the last";
  EXPECT_EQ(slideStem(1, 2, "θ₁ ≠ 0"), "01-0") << "letters beyond ASCII are left out";
  EXPECT_EQ(slideStem(1, 2, "  ?! "), "01") << "no words: the number alone";
  EXPECT_EQ(slideStem(1, 2, std::string(80, 'a') + " b"), "01-" + std::string(48, 'a')) << "at most 48 characters";
}

TEST(AppState, ALessonStepStartsAfreshAndAnotherSubjectLeavesTheLesson) {
  AppState state;
  loadSubject(state, "puma560-wrist", 1.5);
  settle(state);
  ASSERT_TRUE(state.lesson);
  state.view.pose[0] = 1.0;             // tried in the step
  goToStep(state, state.lesson->step);  // reset step
  settle(state);
  EXPECT_NEAR(shownConfiguration(state)[0], degToRad(20), 1e-12) << "reset step undoes what was tried";
  state.settings.shown.derivation = false;
  goToStep(state, 3);
  EXPECT_TRUE(state.derivationShown());
  EXPECT_FALSE(state.settings.shown.derivation) << "a lesson leaves the user's setting as it was";
  loadSettled(state, "seed-inverse");
  EXPECT_FALSE(state.lesson) << "another subject leaves the lesson";
  EXPECT_EQ(state.view.reserved_bottom, 0.0) << "and the lesson's bar with it";
  // A derivation step the derivation has not is named with the step (kinelab lesson checks it).
  const Lesson bad =
      parseLessonFile("lesson: L\nsteps:\n  - title: T\n    robot: planar-2r\n    derivation: \"A9\"\n", "l.yaml");
  try {
    checkLesson(bad);
    ADD_FAILURE() << "no step titled A9 was accepted";
  } catch (const FileError& e) {
    EXPECT_EQ(std::string(e.what()).substr(0, 82),
              "l.yaml:3: steps[0].derivation: the derivation has no step titled 'A9' (its steps: ");
  }
  EXPECT_NO_THROW(checkLesson(loadLesson("seed-report")));
}

TEST(AppState, PictureItemsAreTheViewsComputedItemsTheDocuments) {
  // The grid, frames, labels, path and trace only change the picture: toggled in the view, drawn
  // at once, no undo step and no recompute. A saved scene shows what the view shows.
  AppState state;
  loadSettled(state, "seed-inverse");
  const auto document = state.open.document;
  const std::uint64_t results = state.open.results->stamp;
  const std::size_t lines = frameScene(*state.open.results, state.view).lines.size();
  state.view.picture[ViewItem::Grid] = false;
  state.view.picture[ViewItem::Workspace] = false;  // not the view's to say: the document's holds
  EXPECT_LT(frameScene(*state.open.results, state.view).lines.size(), lines) << "the grid went at once";
  EXPECT_EQ(drawnOptions(document->display.options, state.view.picture)[ViewItem::Workspace],
            document->display.options[ViewItem::Workspace]);
  applySettled(state);
  EXPECT_EQ(state.open.document, document) << "no commit";
  EXPECT_EQ(state.open.results->stamp, results) << "no recompute";
  EXPECT_TRUE(state.open.history.undoLabel().empty()) << "no undo step";
  const std::string path = (std::filesystem::temp_directory_path() / "kinelab-app-picture.yaml").string();
  state.queue(ActionKind::SaveScene, path);
  applySettled(state);
  const SceneDocument back = loadDocument(path);
  EXPECT_FALSE(back.display.options[ViewItem::Grid]);
  EXPECT_EQ(back.display.options[ViewItem::Workspace], document->display.options[ViewItem::Workspace]);
  // The meshes are read by the worker: showing them is the document's, one undo step.
  state.open.draft.display.options[ViewItem::Meshes] = !document->display.options[ViewItem::Meshes];
  state.queueChange(kDisplayPart, "meshes");
  applySettled(state);
  EXPECT_EQ(state.open.history.undoLabel(), "meshes");
  EXPECT_NE(state.open.document->display.options[ViewItem::Meshes], document->display.options[ViewItem::Meshes]);
}

TEST(AppState, ASCARAsNewPathCarriesItsToolAngleAndAPlanarArmsStaysInItsPlane) {
  AppState state;
  loadSettled(state, "seed-scara");
  state.queue(ActionKind::NewPath);
  applySettled(state);
  ASSERT_TRUE(state.open.document->motion);
  EXPECT_EQ(motion(state).plan.tool_angles.size(), 2u);
  EXPECT_TRUE(run(state).stop_reason.empty()) << run(state).stop_reason;
  loadSettled(state, "planar-2r");
  startJogging(state);
  state.view.pose << 0.3, 0.8;  // off the stretched (singular) rest pose, as a user would jog first
  state.queue(ActionKind::NewPath);
  applySettled(state);
  ASSERT_TRUE(state.open.document->motion);
  EXPECT_TRUE(motion(state).plan.rotations.empty());
  EXPECT_DOUBLE_EQ(motion(state).plan.waypoints[1].z(), 0.0);
  EXPECT_LT(run(state).rms_error_after_settling, 1e-6);
}

TEST(AppState, ANewPathMovesOffASingularStartAndTakesAStepCLIKTracks) {
  // The UR5 at q = 0: arm stretched out, wrist axes 4 and 6 aligned; the task Jacobian loses rank.
  AppState state;
  loadSettled(state, dataFile("ur5-like.urdf"));
  startJogging(state);
  state.view.pose = Eigen::VectorXd::Zero(6);
  state.queue(ActionKind::NewPath);
  applySettled(state);
  ASSERT_TRUE(state.open.document->motion) << state.status;
  EXPECT_CONTAINS(state.open.document->motion->initial_note, "it was singular");
  const Eigen::VectorXd& start = motion(state).initial_q;
  EXPECT_GT(start.norm(), 0.1) << "the start moved off q = 0";
  EXPECT_LT(start.cwiseAbs().maxCoeff(), 0.61) << "by at most 0.6 rad per joint";
  EXPECT_TRUE(matricesNear(motion(state).plan.waypoints[0],
                           forwardKinematics(state.open.document->robot, start).translation(), 1e-12))
      << "P0 is the tool at the new start";
  EXPECT_TRUE(run(state).stop_reason.empty()) << run(state).stop_reason;
  EXPECT_LT(run(state).runaway_time, 0.0);
  EXPECT_TRUE(run(state).violations.empty());
  EXPECT_LT(run(state).max_error_after_settling, 1e-3) << "the step is tracked";
  ASSERT_TRUE(state.open.results->feasibility);
  EXPECT_TRUE(state.open.results->feasibility->feasible());
  // A regular start is kept as it is.
  const Eigen::VectorXd bent = start;
  startJogging(state);
  state.view.pose = bent;
  state.queue(ActionKind::NewPath);
  applySettled(state);
  EXPECT_TRUE(matricesNear(motion(state).initial_q, bent, 0.0));
  EXPECT_EQ(motion(state).initial_note, "the configuration the new path was started from");
}

TEST(AppState, ADroppedUrdfLoadsAndShowsItsDerivedTableWhichCanBecomeTheRobot) {
  AppState state;
  loadSettled(state, "seed-inverse");
  queueDroppedFiles(state, {dataFile("ur5-like.urdf")});
  applySettled(state);
  ASSERT_EQ(state.open.document->robot.name(), "ur5-like") << state.status;
  EXPECT_EQ(state.panels.file_box, dataFile("ur5-like.urdf"));
  ASSERT_TRUE(state.open.results->derived_table) << "the results derive the table of a robot without one";
  const DerivedTable& derived = *state.open.results->derived_table;
  EXPECT_EQ(derived.origin, "derived from URDF");
  // Both sign rules: a >= 0 with 180 deg offsets, and UR's datasheet table (a2 = -0.425 m, no offsets).
  for (const auto& [rule, name] : kDhSignRuleNames.entries) {
    const DerivedTable::ByRule& table = derived[rule];
    ASSERT_TRUE(table.derived) << name << ": " << table.error;
    EXPECT_LT(table.difference.position, 1e-12) << name;
    EXPECT_LT(table.difference.rotation, 1e-12) << name;
    EXPECT_EQ(table.difference.samples, 1000);
  }
  EXPECT_NEAR(derived[DhSignRule::PositiveA].derived->robot.dh()->rows[1].a, 0.425, 1e-12);
  EXPECT_NEAR(derived[DhSignRule::ZeroOffsets].derived->robot.dh()->rows[1].a, -0.425, 1e-12);
  EXPECT_NEAR(derived[DhSignRule::ZeroOffsets].derived->robot.dh()->rows[1].theta, 0.0, 1e-12);
  const DerivedTable::ByRule& table = derived[DhSignRule::PositiveA];
  // "use this table": the robot becomes its D-H description, with the same FK; undo goes back.
  state.open.draft.robot = draftOf(table.derived->robot);
  state.queueChange(kRobotPart, "D-H table derived");
  applySettled(state);
  ASSERT_TRUE(state.open.document->robot.dh().has_value()) << state.open.draft_fault.message;
  EXPECT_FALSE(deriveTable(state.open.document->robot)) << "a robot with its own table needs none derived";
  EXPECT_FALSE(state.open.results->derived_table);
  const Robot urdf = loadRobot(dataFile("ur5-like.urdf"));
  EXPECT_LT(largestFkDifference(urdf, state.open.document->robot).position, 1e-12);
  // Saved as URDF, it reads back the same.
  const std::string saved = (std::filesystem::temp_directory_path() / "kinelab-app-saved.urdf").string();
  state.queue(ActionKind::SaveRobot, saved);
  applySettled(state);
  EXPECT_LT(largestFkDifference(urdf, loadRobot(saved)).position, 1e-12);
  std::filesystem::remove(saved);
  // Several files: the first loads, the others are named as left alone.
  queueDroppedFiles(state, {"seed-scara", "panda"});
  applySettled(state);
  EXPECT_EQ(state.open.document->robot.name(), "seed-scara");
  EXPECT_EQ(state.status, "loaded seed-scara; 1 more dropped file(s) left alone: one robot or scene at a time");
  EXPECT_EQ(state.status_severity, Severity::Warning);
}

}  // namespace
}  // namespace kinelab::test
