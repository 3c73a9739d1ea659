// Applying the app's actions: loads, document commits with undo and redo, exports; and taking the
// worker's results into the view.
#include "app_state.hpp"

#include <algorithm>
#include <sstream>

#include "atomic_file.hpp"
#include "cloud_export.hpp"
#include "csv_export.hpp"
#include "frame_scene.hpp"
#include "glyph_atlas.hpp"
#include "lesson_player.hpp"
#include "panels.hpp"
#include "path_authoring.hpp"
#include "forward_kinematics.hpp"
#include "robot_file_writer.hpp"
#include "urdf_file.hpp"
#include "urdf_file_writer.hpp"
#include "scene_file_writer.hpp"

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

DocumentDraft draftOf(const SceneDocument& document) {
  return {draftOf(document.robot), document.motion, document.display};
}

namespace {

void summariseRun(AppState& state) {
  const SceneResults& r = *state.open.results;
  if (!r.run) return;
  const ClikOptions& clik = r.document->motion->clik;
  // The app runs an unstable gain (files and the command line refuse one) so that a class can
  // watch Euler integration diverge; the status says why it does.
  const std::string unstable = clikStabilityProblem(clik);
  const std::string why = unstable.empty() ? "" : " (" + unstable + ")";
  // A path out of reach explains what CLIK does after it (a tangle, huge joint angles): said first.
  if (r.feasibility && r.feasibility->problem) {
    state.say("path out of reach: " + r.feasibility->problem->message, Severity::Warning);
    return;
  }
  if (!r.run->stop_reason.empty()) {
    state.say("CLIK: " + r.run->stop_reason + why, Severity::Warning);
    return;
  }
  std::ostringstream out;
  out.precision(3);
  out << "CLIK " << clikMethodName(clik.method) << ": RMS error " << r.run->rms_error_after_settling << " m after "
      << r.run->settle_time << " s, max " << r.run->max_error_after_settling << " m";
  if (!r.run->violations.empty()) out << "; " << r.run->violations.size() << " joint(s) left their limits";
  if (!r.run->warnings.empty()) out << "; warning: " << r.run->warnings.front();
  const bool warn = !r.run->violations.empty() || !unstable.empty() || !r.run->warnings.empty();
  state.say(out.str() + why, warn ? Severity::Warning : Severity::Info);
}

/// What a newly loaded document's first results settle: the camera, the Cartesian jog target.
void frameLoaded(AppState& state) {
  const SceneResults& r = *state.open.results;
  state.view.camera = cameraFor(r, state.view, r.document->display.camera, state.view_aspect, state.view_height);
  state.panels.jog_target = jogTargetAt(forwardKinematics(r.document->robot, shownConfiguration(state)));
  state.frame_camera = false;
  if (state.lesson) {  // reframed with its bar and its panes while untouched
    state.lesson->framed = state.view.camera;
    state.lesson->framed_aspect = state.view_aspect;
  }
  state.say("loaded " + state.open.subject);
}

/// Takes the worker's newest results when they are new.
void adoptResults(AppState& state) {
  std::shared_ptr<const SceneResults> latest = state.open.worker.latest();
  if (!latest || latest == state.open.results) return;
  const bool new_run = !state.open.results || latest->run != state.open.results->run;
  state.open.results = std::move(latest);
  const bool loaded = state.frame_camera && state.ready();
  if (loaded) frameLoaded(state);
  if (!state.open.results->problems.empty()) {
    std::string text;
    for (const std::string& problem : state.open.results->problems) text += (text.empty() ? "" : "; ") + problem;
    state.say(text, Severity::Error);
  } else if (new_run) {
    summariseRun(state);
  }
  if (loaded &&
      (!state.open.load_note.empty() || !state.open.glyph_note.empty())) {  // after what the first results said
    state.say(state.status + state.open.load_note + state.open.glyph_note,
              std::max(state.status_severity, Severity::Warning));
    state.open.load_note.clear();
    state.open.glyph_note.clear();
  }
}

/// Takes the jog's numerical IK answer when it is in, if it was solved for the robot shown: the
/// arm goes there, or the jog panel says why it cannot.
void adoptJogAnswer(AppState& state) {
  const std::optional<JogAnswer> answer = state.panels.jog_solver.poll();
  if (!answer || !state.open.results || answer->robot_stamp != state.open.results->document->stamps.robot) return;
  if (answer->ik.status != IkStatus::Solved) {
    state.panels.ik_message = "unreachable: " + answer->ik.reason;
    return;
  }
  startJogging(state);
  state.view.pose = answer->ik.q;
  state.panels.ik_message.clear();
}

/// Makes `document` the committed one and asks for its results.
void commit(AppState& state, std::shared_ptr<const SceneDocument> document) {
  state.open.document = std::move(document);
  state.open.worker.request(state.open.document);
}

/// The draft's `parts` into a new document; refused (the document stays, the status or the table
/// says why) when the robot does not build or CLIK would refuse the options.
void changeDocument(AppState& state, const Action& action) {
  const SceneDocument& current = *state.open.document;
  SceneDocument next = current;
  if (action.parts & kRobotPart) {
    // A refused draft is shown next to the table with its row marked; the last good robot stays.
    // The status line says so in red too: the table may be scrolled or folded away.
    try {
      next.robot = robotFromDraft(state.open.draft.robot, current.robot);
    } catch (const RobotError& e) {
      state.open.draft_fault = {e.what(), e.part(), e.index()};
      state.say(std::string("edit refused (the last good robot stays): ") + e.what(), Severity::Error);
      return;
    } catch (const std::exception& e) {
      state.open.draft_fault = {e.what()};
      state.say(std::string("edit refused (the last good robot stays): ") + e.what(), Severity::Error);
      return;
    }
    state.open.draft_fault = {};
    next.stamps.robot = freshStamp();
    next.robot_reference.clear();  // no longer the preset or file it was loaded from
    next.robot_tip.clear();
  }
  if (next.motion && state.open.draft.motion) {
    if (action.parts & kPathPart) {
      next.motion->plan = state.open.draft.motion->plan;
      next.motion->path = state.open.draft.motion->path;
      next.stamps.path = freshStamp();
    }
    if (action.parts & kClikPart) {
      next.motion->clik = state.open.draft.motion->clik;
      next.stamps.clik = freshStamp();
    }
    if (const std::string problem = clikOptionsProblem(next.robot, next.motion->path, next.motion->clik);
        !problem.empty()) {
      state.say(problem, Severity::Error);
      state.open.draft.motion = current.motion;  // the panels show what the run uses
      return;
    }
  }
  // The file's description may no longer be true of an edited robot, path or run: the caption says what it now is.
  if (action.parts & (kRobotPart | kPathPart | kClikPart)) next.description = editedDescription(next);
  if (action.parts & (kWorkspacePart | kDisplayPart)) next.display = state.open.draft.display;
  if (action.parts & kWorkspacePart) next.stamps.workspace = freshStamp();
  state.open.history.record(state.open.document, action.text, action.continuing);
  commit(state, std::make_shared<const SceneDocument>(std::move(next)));
}

/// Undo or redo: `document` (null when there is nothing to take back) becomes the committed one.
void restore(AppState& state, std::shared_ptr<const SceneDocument> document, const std::string& what) {
  if (!document) return;
  state.view.time = std::min(state.view.time, documentDuration(*document));
  replaceDocument(state, std::move(document));
  state.say(what);
}

void exportLog(AppState& state, const std::string& path) {
  settle(state);  // the log of what the document says now, not of the run before an edit
  const std::shared_ptr<const ClikResult>& run = state.open.results->run;
  if (!run) {
    state.say("no CLIK run to export: load a scene", Severity::Warning);
    return;
  }
  writeFileAtomically(path, [&](std::ostream& out) { writeClikCsv(run->log, out); });
  state.say("wrote the CLIK log to " + path + " (" + std::to_string(run->log.rows) + " rows)");
}

void exportCloud(AppState& state, const std::string& path) {
  settle(state);
  const std::shared_ptr<const WorkspaceCloud>& cloud = state.open.results->workspace;
  if (!cloud) {
    state.say("no workspace sampled: switch it on in the Workspace panel", Severity::Warning);
    return;
  }
  writeCloud(*cloud, path);
  state.say("wrote the workspace to " + path + " (" + std::to_string(cloud->points.size()) + " points)");
}

void keepComparison(AppState& state) {
  if (!state.open.results->run) return;
  const ClikOptions& clik = state.open.results->document->motion->clik;
  state.panels.comparison = state.open.results->run->log;
  state.panels.comparison_label =
      std::string(clikMethodName(clik.method)) + ", K = " + std::to_string(static_cast<int>(clik.gain[0])) + "/s";
  state.panels.comparisonChanged();
}

/// A new path from where the tool is shown, one undo step: the run starts there, at t = 0.
void newPath(AppState& state) {
  SceneDocument next = *state.open.document;
  NewPath made = newPathAt(next.robot, shownConfiguration(state));
  next.motion = std::move(made.motion);
  next.stamps.path = freshStamp();
  next.stamps.clik = freshStamp();
  if (!state.open.document->motion) next.name = next.robot.name() + " path";
  next.description = editedDescription(next);
  state.open.history.record(state.open.document, "new path", false);
  state.open.draft = draftOf(next);
  state.view.jogging = false;
  state.view.time = 0.0;
  state.view.target.reset();
  for (const ViewItem item : {ViewItem::Path, ViewItem::Waypoints, ViewItem::Trace}) state.view.picture[item] = true;
  commit(state, std::make_shared<const SceneDocument>(std::move(next)));
  if (!made.problem.empty()) {
    state.say("new path at the tool: " + made.problem, Severity::Warning);
    return;
  }
  state.say("new path at the tool" + (made.moved.empty() ? "" : " (" + made.moved + ")") +
            ": add waypoints at the tool (jog there first), typed, or Shift+click in the top, side or front view");
}

void apply(AppState& state, const Action& action, double aspect) {
  switch (action.kind) {
    case ActionKind::Load: loadSubject(state, action.text, aspect); return;
    case ActionKind::ChangeDocument: changeDocument(state, action); return;
    case ActionKind::Undo: {
      const std::string label = state.open.history.undoLabel();
      restore(state, state.open.history.undo(state.open.document), "undid " + label);
      return;
    }
    case ActionKind::Redo: {
      const std::string label = state.open.history.redoLabel();
      restore(state, state.open.history.redo(state.open.document), "redid " + label);
      return;
    }
    case ActionKind::Screenshot:
    case ActionKind::ViewScreenshot:
    case ActionKind::PlotPng:
    case ActionKind::PlotSvg:
    case ActionKind::PlotCsv:
    case ActionKind::FormulaPng:
    case ActionKind::FormulaSvg: return;  // left queued by applyPending for the frame code (isFrameExport)
    case ActionKind::ExportLog: exportLog(state, action.text); return;
    case ActionKind::ExportCloud: exportCloud(state, action.text); return;
    case ActionKind::SaveRobot:
      if (isUrdfPath(action.text))
        saveUrdfFile(state.open.document->robot, action.text);
      else
        saveRobotFile(state.open.document->robot, action.text);
      state.say("saved the robot to " + action.text);
      return;
    case ActionKind::SaveScene: {
      // The file shows what the view shows: the document's computed items, the view's picture.
      SceneDocument saved = *state.open.document;
      saved.display.options = drawnOptions(saved.display.options, state.view.picture);
      saveSceneFile(saved, action.text);
      state.say("saved the scene to " + action.text);
      return;
    }
    case ActionKind::NewPath: newPath(state); return;
    case ActionKind::GoToStep:
      if (state.lesson) goToStep(state, std::stoul(action.text));
      return;
    case ActionKind::KeepComparison: keepComparison(state); return;
    case ActionKind::DropComparison:
      state.panels.comparison.reset();
      state.panels.comparison_label.clear();
      state.panels.comparisonChanged();
      return;
  }
}

}  // namespace

void loadSubject(AppState& state, const std::string& name_or_path, double aspect) {
  if (namesLesson(name_or_path)) return openLesson(state, name_or_path);
  try {
    auto document = std::make_shared<const SceneDocument>(loadDocument(name_or_path, state.open.urdf));
    state.lesson.reset();  // another subject than the lesson's steps: the lesson is left, and its bar
    state.view.reserved_bottom = 0.0;
    showDocument(state, name_or_path, std::move(document), aspect);
  } catch (const std::exception& e) {
    state.say(e.what(), Severity::Error);
  }
}

namespace {

/// The document's texts that the panels and the view print: the first character among them the
/// font lacks, named with where it is ("" when every one can be drawn).
std::string missingGlyphNote(const SceneDocument& document) {
  std::vector<std::pair<std::string, std::string>> texts;
  if (document.motion) texts = {{"the scene's name", document.name}, {"the scene's description", document.description}};
  texts.emplace_back("the robot's name", document.robot.name());
  texts.emplace_back("the robot's source", document.robot.source());
  for (const std::string& joint : document.robot.jointNames()) texts.emplace_back("a joint's name", joint);
  for (const auto& [where, text] : texts)
    if (const auto missing = firstMissingGlyph(text)) return "; in " + where + ", " + missingGlyphNotice(*missing);
  return "";
}

}  // namespace

void showDocument(AppState& state, const std::string& subject, std::shared_ptr<const SceneDocument> document,
                  double aspect) {
  state.open.glyph_note = missingGlyphNote(*document);  // of this document only, however many loads were superseded
  state.open.subject = subject;
  state.open.as_filed = {document->stamps, document->motion.has_value()};
  state.open.history.clear();
  // The look (text size, theme, caption) is the app's settings', not the document's: it stays.
  ViewState view = initialView(*document);
  view.text_scale = state.view.text_scale;
  view.pixel_scale = state.view.pixel_scale;
  view.dark = state.view.dark;
  view.caption = state.view.caption;
  view.caption_corner = state.view.caption_corner;
  view.reserved_bottom = state.view.reserved_bottom;  // a lesson's bar: the next step frames above it too
  state.view = std::move(view);
  state.frame_camera = true;
  state.view_aspect = aspect;
  state.panels.comparison.reset();
  state.panels.comparisonChanged();
  state.panels.plot_views.clear();
  state.panels.ik_message.clear();
  state.open.convention_offer.reset();
  state.panels.dragged.reset();
  state.say("loading " + subject + " ...");
  replaceDocument(state, std::move(document));
  if (state.panels.exercise.on) setExercise(state, true);  // the next robot's exercise, its answer hidden
}

void queueDroppedFiles(AppState& state, const std::vector<std::string>& paths) {
  if (paths.empty()) return;
  state.panels.file_box = paths.front();
  state.queue(ActionKind::Load, paths.front());
  if (paths.size() > 1)
    state.open.load_note =
        "; " + std::to_string(paths.size() - 1) + " more dropped file(s) left alone: one robot or scene at a time";
}

void frameAll(AppState& state) {
  Camera& camera = state.view.camera;
  const CameraChoice framing{camera.view,      camera.projection, camera.azimuth,
                             camera.elevation, std::nullopt,      std::nullopt};
  camera = cameraFor(*state.open.results, state.view, framing, state.view_aspect, state.view_height);
}

void replaceDocument(AppState& state, std::shared_ptr<const SceneDocument> document) {
  state.open.draft = draftOf(*document);
  state.open.draft_fault = {};
  commit(state, std::move(document));
}

void applyPending(AppState& state, double aspect) {
  state.view_aspect = aspect;
  if (!state.pending.empty() && state.open.document) {
    std::vector<Action> actions;
    actions.swap(state.pending);
    for (const Action& action : actions) {
      if (isFrameExport(action.kind)) {  // this frame's end writes it, however early it was queued
        state.pending.push_back(action);
        continue;
      }
      try {
        apply(state, action, aspect);
      } catch (const std::exception& e) {
        state.say(e.what(), Severity::Error);
      }
    }
  }
  adoptResults(state);
  adoptJogAnswer(state);
}

void settle(AppState& state) {
  state.open.worker.wait();
  state.open.derivations.wait();
  adoptResults(state);
}

bool editPath(AppState& state, const std::string& what, const std::function<void(PathPlan&)>& edit, bool continuing) {
  if (!state.open.draft.motion) return false;
  SceneMotion& motion = *state.open.draft.motion;
  PathPlan plan = motion.plan;
  try {
    edit(plan);
    Path path = buildPath(plan);
    motion.plan = std::move(plan);
    motion.path = std::move(path);
  } catch (const std::exception& e) {  // invalid_argument from the geometry, out_of_range from an index
    state.say(what + ": " + e.what(), Severity::Error);
    return false;
  }
  state.view.time = std::min(state.view.time, motion.path.duration());
  state.queueChange(kPathPart, what, continuing);
  return true;
}

bool addWaypoint(AppState& state, const Eigen::Vector3d& point, const std::optional<Eigen::Matrix3d>& tool) {
  const std::size_t index = state.open.draft.motion ? state.open.draft.motion->plan.waypoints.size() : 0;
  return editPath(state, "P" + std::to_string(index), [&](PathPlan& plan) { appendWaypoint(plan, point, tool); });
}

bool moveWaypoint(AppState& state, std::size_t index, const Eigen::Vector3d& point, bool continuing) {
  return editPath(
      state, "P" + std::to_string(index), [&](PathPlan& plan) { moveWaypoint(plan, index, point); }, continuing);
}

Eigen::VectorXd shownConfiguration(const AppState& state) {
  return shownConfiguration(*state.open.results, state.view);
}

void startJogging(AppState& state) {
  if (state.view.jogging) return;
  state.view.pose = shownConfiguration(state);
  state.view.jogging = true;
  state.view.playing = false;
}

}  // namespace kinelab
