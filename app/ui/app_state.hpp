// The interactive app's state: what is shown (a prepared scene, the view, the camera, the time),
// the robot as the Robot panel edits it, and the actions the panels queue. Panels change plain
// fields; actions that restructure (load a robot, re-run CLIK) are applied at one point per frame.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "prepared_scene.hpp"
#include "ui/settings.hpp"

namespace kinelab {

/// The robot as the Robot panel edits it: joints and its primary description (a D-H table or
/// elementary transforms; a screw-described robot is shown, not edited), base and tool.
struct RobotDraft {
  Robot::Info info;
  std::vector<Joint> joints;
  std::optional<DhTable> table;                  ///< editable when the robot is described by one
  std::optional<ElementaryTransformSequence> ets;  ///< editable when the robot is described by them
  bool editable() const { return table || ets; }
};
RobotDraft draftOf(const Robot& robot);
/// The robot the draft describes; throws std::invalid_argument naming the field at fault.
Robot robotFromDraft(const RobotDraft& draft, const Robot& current);

enum class ActionKind {
  Load,            ///< text: a scene or robot name or path
  RebuildRobot,    ///< from the draft: re-runs everything that depends on the robot
  Rerun,           ///< CLIK settings changed (text "path": the path did, so feasibility is re-checked)
  Resample,        ///< workspace density or colouring changed
  Screenshot,      ///< text: the PNG path
  ExportLog,       ///< text: the CSV path
  ExportCloud,     ///< text: the PLY path
  KeepComparison,  ///< keep the current run as the plots' overlay
  SaveRobot,       ///< text: the robot file path
};
struct Action {
  ActionKind kind;
  std::string text;
};

struct AppState {
  std::string subject;  ///< what was loaded
  std::unique_ptr<PreparedScene> prepared;
  ViewChoice view;
  Camera camera;
  double time = 0.0;  ///< s, the shown moment of the run
  bool playing = false;
  double speed = 1.0;  ///< run seconds per wall second
  bool jogging = false;  ///< the arm follows the Jog panel, not the run

  std::string file_box;  ///< the Robot panel's path box
  std::string export_box = "kinelab";  ///< stem of exported files (PNG, CSV, PLY)

  RobotDraft draft;
  std::string draft_error;  ///< why the draft is not a robot, shown next to the table

  // Cartesian jog target (SCARA: position and tool angle; others: position and roll-pitch-yaw).
  Eigen::Vector3d jog_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d jog_rpy = Eigen::Vector3d::Zero();
  double jog_heading = 0.0;
  int ik_branch = 0;
  std::string ik_message;

  bool plot_log_scale = true;
  std::optional<ClikLog> comparison;  ///< a kept run drawn under the current one in the plots
  std::string comparison_label;

  std::string status;  ///< the status line: the latest warning, error or result
  bool status_is_error = false;
  std::vector<Action> pending;
  UiSettings settings;
  double last_update_ms = 0.0;  ///< time the last applied actions took (shown in the status line)
  unsigned generation = 0;      ///< counts applied actions: what the 3-D view shows may have changed
  int dragged_waypoint = -1;    ///< being dragged in the viewport
  bool quit = false;            ///< Ctrl+Q: the window closes after this frame
  bool show_timings = true;     ///< off for stills that must come out the same every time (goldens)

  void queue(ActionKind kind, std::string text = "") { pending.push_back({kind, std::move(text)}); }
  void say(std::string message, bool error = false) {
    status = std::move(message);
    status_is_error = error;
  }
};

/// Loads the scene or robot; on failure keeps what was shown and says why in the status line.
void loadSubject(AppState& state, const std::string& name_or_path, double aspect);
/// Applies the queued actions in order (nothing throws out of it: failures go to the status line).
void applyPending(AppState& state, double aspect);
/// Applies `edit` to the scene's path plan and rebuilds the path from it, then queues the re-run.
/// When the edit throws or the new plan does not build (a zero-length line, collinear arc points,
/// a centre arc whose ends leave its plane), the path stays as it was, the status line says why
/// (prefixed with `what`, e.g. "P2"), and the result is false. False too for a bare robot.
bool editPath(AppState& state, const std::string& what, const std::function<void(PathPlan&)>& edit);
/// Moves waypoint `index`; the segments that meet there keep their kinds and shapes (a
/// three-point arc keeps its middle point, a centre arc its angle).
bool moveWaypoint(AppState& state, std::size_t index, const Eigen::Vector3d& point);

/// The arm's configuration shown now.
Eigen::VectorXd shownConfiguration(const AppState& state);

}  // namespace kinelab
