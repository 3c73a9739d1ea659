#include "ui/app_state.hpp"

#include <chrono>
#include <exception>
#include <future>
#include <cstdio>
#include <sstream>

#include "atomic_file.hpp"
#include "cloud_export.hpp"
#include "csv_export.hpp"
#include "forward_kinematics.hpp"
#include "robot_file_writer.hpp"

namespace kinelab {

RobotDraft draftOf(const Robot& robot) {
  RobotDraft draft;
  draft.info.name = robot.name();
  draft.info.source = robot.source();
  draft.info.base = robot.base();
  draft.info.tool = robot.tool();
  draft.info.visuals = robot.visuals();
  draft.joints = robot.joints();
  draft.table = robot.dh();
  if (robot.primary() == DescriptionKind::ElementaryTransforms) draft.ets = robot.ets();
  return draft;
}

Robot robotFromDraft(const RobotDraft& draft, const Robot& current) {
  if (draft.table) return Robot::fromDh(draft.info, draft.joints, *draft.table);
  if (draft.ets) return Robot::fromEts(draft.info, draft.joints, *draft.ets);
  return current;
}

namespace {

/// Re-runs CLIK into the run's storage; the feasibility check only when the robot or the path
/// changed (a gain or method change leaves it as it was).
/// The CLIK run on this thread; the feasibility check and the workspace, which do not depend on
/// the run, on the second core meanwhile (they touch other members of `p`).
void rerun(PreparedScene& p, const ViewChoice& view, bool geometry_changed) {
  if (p.scene && !p.run) p.run.emplace();  // so prepare() below leaves the run to this thread
  const bool recheck = p.scene && (geometry_changed || !p.feasibility);
  if (!recheck && (p.workspace || !view.options.workspace)) {  // a gain or method change: the run alone
    if (p.scene) runClik(p.robot, p.scene->path, p.scene->initial_q, p.scene->clik, *p.run);
    prepare(p, view);
    return;
  }
  auto side = std::async(std::launch::async, [&] {
    if (recheck) p.feasibility = checkPathFeasibility(p.robot, p.scene->path, 0.05);
    prepare(p, view);
  });
  std::exception_ptr failure;
  try {
    if (p.scene) runClik(p.robot, p.scene->path, p.scene->initial_q, p.scene->clik, *p.run);
  } catch (...) {
    failure = std::current_exception();
  }
  side.get();  // rethrows the side's failure, after it has finished with `p`
  if (failure) std::rethrow_exception(failure);
}

void summariseRun(AppState& state) {
  const PreparedScene& p = *state.prepared;
  if (!p.run) return;
  // The app runs an unstable gain (files and the command line refuse one) so that a class can
  // watch Euler integration diverge; the status says why it does.
  const std::string unstable = clikStabilityProblem(p.scene->clik);
  const std::string why = unstable.empty() ? "" : " (" + unstable + ")";
  if (!p.run->stop_reason.empty()) {
    state.say("CLIK: " + p.run->stop_reason + why, true);
    return;
  }
  std::ostringstream out;
  out.precision(3);
  out << "CLIK " << clikMethodName(p.scene->clik.method) << ": RMS error " << p.run->rms_error_after_settling << " m after "
      << p.run->settle_time << " s, max " << p.run->max_error_after_settling << " m";
  if (!p.run->violations.empty()) out << "; " << p.run->violations.size() << " joint(s) left their limits";
  if (!p.run->warnings.empty()) out << "; warning: " << p.run->warnings.front();
  state.say(out.str() + why, !p.run->violations.empty() || !unstable.empty());
}

void apply(AppState& state, const Action& action, double aspect) {
  PreparedScene& p = *state.prepared;
  switch (action.kind) {
    case ActionKind::Load: loadSubject(state, action.text, aspect); return;
    case ActionKind::RebuildRobot: {
      try {
        Robot robot = robotFromDraft(state.draft, p.robot);
        state.draft_error.clear();
        p.robot = robot;
        if (p.scene) p.scene->robot = robot;
        p.workspace.reset();
        p.pose = p.pose.size() == robot.dof() ? p.pose : robot.midConfiguration();
        rerun(p, state.view, true);
        summariseRun(state);
      } catch (const std::exception& e) {
        state.draft_error = e.what();  // shown next to the table; the last good robot stays
      }
      return;
    }
    case ActionKind::Rerun:
      rerun(p, state.view, action.text == "path");
      summariseRun(state);
      return;
    case ActionKind::Resample:
      p.workspace.reset();
      p.workspace_points.reset();
      p.workspace_surface.reset();
      prepare(p, state.view);
      return;
    case ActionKind::Screenshot: return;  // taken by the frame code, which owns the framebuffer
    case ActionKind::ExportLog: {
      if (!p.run) {
        state.say("no CLIK run to export: load a scene", true);
        return;
      }
      writeFileAtomically(action.text, [&](std::ostream& out) { writeClikCsv(p.run->log, out); });
      state.say("wrote the CLIK log to " + action.text + " (" + std::to_string(p.run->log.rows) + " rows)");
      return;
    }
    case ActionKind::ExportCloud: {
      if (!p.workspace) {
        state.say("no workspace sampled: switch it on in the Workspace panel", true);
        return;
      }
      writeCloud(*p.workspace, action.text);
      state.say("wrote the workspace to " + action.text + " (" + std::to_string(p.workspace->points.size()) + " points)");
      return;
    }
    case ActionKind::SaveRobot:
      saveRobotFile(p.robot, action.text);
      state.say("saved the robot to " + action.text);
      return;
    case ActionKind::KeepComparison:
      if (p.run) {
        state.comparison = p.run->log;
        state.comparison_label = std::string(clikMethodName(p.scene->clik.method)) + ", K = " +
                                 std::to_string(static_cast<int>(p.scene->clik.gain[0])) + "/s";
      }
      return;
  }
}

}  // namespace

void loadSubject(AppState& state, const std::string& name_or_path, double aspect) {
  try {
    ViewChoice view;
    auto prepared = std::make_unique<PreparedScene>(loadPreparedScene(name_or_path, view));
    prepare(*prepared, view);
    state.prepared = std::move(prepared);
    ++state.generation;
    state.view = view;
    state.subject = name_or_path;
    state.camera = cameraFor(*state.prepared, state.view, aspect);
    state.time = state.view.time;
    state.playing = false;
    state.jogging = !state.prepared->scene;
    state.draft = draftOf(state.prepared->robot);
    state.draft_error.clear();
    state.comparison.reset();
    const Eigen::Isometry3d pose = forwardKinematics(state.prepared->robot, shownConfiguration(state));
    state.jog_position = pose.translation();
    state.say("loaded " + name_or_path);
    summariseRun(state);
  } catch (const std::exception& e) {
    state.say(e.what(), true);
  }
}

void applyPending(AppState& state, double aspect) {
  if (state.pending.empty() || !state.prepared) return;
  const auto start = std::chrono::steady_clock::now();
  std::vector<Action> actions;
  actions.swap(state.pending);
  ++state.generation;
  for (const Action& action : actions) {
    try {
      apply(state, action, aspect);
    } catch (const std::exception& e) {
      state.say(e.what(), true);
    }
  }
  state.last_update_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

bool editPath(AppState& state, const std::string& what, const std::function<void(PathPlan&)>& edit) {
  if (!state.prepared || !state.prepared->scene) return false;
  SceneFile& scene = *state.prepared->scene;
  PathPlan plan = scene.plan;
  try {
    edit(plan);
    Path path = buildPath(plan);
    scene.plan = std::move(plan);
    scene.path = std::move(path);
  } catch (const std::exception& e) {  // invalid_argument from the geometry, out_of_range from an index
    state.say(what + ": " + e.what(), true);
    return false;
  }
  state.time = std::min(state.time, scene.path.duration());
  state.queue(ActionKind::Rerun, "path");
  return true;
}

bool moveWaypoint(AppState& state, std::size_t index, const Eigen::Vector3d& point) {
  return editPath(state, "P" + std::to_string(index), [&](PathPlan& plan) { plan.waypoints.at(index) = point; });
}

Eigen::VectorXd shownConfiguration(const AppState& state) {
  const PreparedScene& p = *state.prepared;
  if (state.jogging || !p.run) return p.pose;
  return configurationAt(&p.run->log, p.robot.dof(), state.time, p.pose);
}

}  // namespace kinelab
