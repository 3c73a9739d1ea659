// The interactive app's state, in parts: the open document (committed, drafted, its history and
// its results computed off the frame), the view, what the panels keep, and the test hooks; then
// the status line and the actions the panels queue. Panels change the draft and queue one
// action; actions are applied at one point per frame.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "caption_text.hpp"
#include "clik_figures.hpp"
#include "derivation_worker.hpp"
#include "document_history.hpp"
#include "lesson_file.hpp"
#include "lesson_tasks.hpp"
#include "export_paths.hpp"
#include "ik_branches.hpp"
#include "jog_solver.hpp"
#include "math_picture.hpp"
#include "plot_interaction.hpp"
#include "results_worker.hpp"
#include "view_state.hpp"
#include "settings.hpp"

namespace kinelab {

/// The robot as the Robot panel edits it: joints and its primary description (a D-H table or
/// elementary transforms; a screw-described robot is shown, not edited), base and tool.
struct RobotDraft {
  Robot::Info info;
  std::vector<Joint> joints;
  std::optional<DhTable> table;                    ///< editable when the robot is described by one
  std::optional<ElementaryTransformSequence> ets;  ///< editable when the robot is described by them
  bool editable() const { return table || ets; }
};
RobotDraft draftOf(const Robot& robot);
/// The robot the draft describes; throws std::invalid_argument naming the field at fault.
Robot robotFromDraft(const RobotDraft& draft, const Robot& current);

/// Why the draft's robot is not a robot, and the row at fault when there is one.
struct DraftFault {
  std::string message;  ///< empty: the draft builds
  RobotError::Part part = RobotError::Part::Robot;
  int index = -1;
  bool at(RobotError::Part where, std::size_t i) const {
    return !message.empty() && part == where && index == static_cast<int>(i);
  }
};

/// What the panels edit: the document's editable parts, committed by a ChangeDocument action.
struct DocumentDraft {
  RobotDraft robot;
  std::optional<SceneMotion> motion;
  DisplaySettings display;
};
DocumentDraft draftOf(const SceneDocument& document);

/// The parts of a document an edit touches (a bit set): each re-stamps what depends on it.
enum DocumentPart : unsigned {
  kRobotPart = 1u << 0,      ///< the draft's robot is rebuilt
  kPathPart = 1u << 1,       ///< the draft's plan and path (already built by editPath)
  kClikPart = 1u << 2,       ///< CLIK options and obstacles
  kWorkspacePart = 1u << 3,  ///< what the workspace cloud is sampled and drawn with
  kDisplayPart = 1u << 4,    ///< the meshes shown (the worker reads them); the picture's own items are the view's
};

enum class ActionKind {
  Load,            ///< text: a scene or robot name or path
  ChangeDocument,  ///< parts: commit those parts of the draft (text: the edit's name, for undo)
  Undo,
  Redo,
  Screenshot,      ///< text: the PNG path (the whole window)
  ViewScreenshot,  ///< text: the PNG path (the 3-D view alone)
  PlotPng,         ///< text: the PNG path (the plot shown as a figure: PanelState::figure, no tooltip)
  PlotSvg,         ///< text: the SVG path (the same figure: its hidden series off, its zoom)
  PlotCsv,         ///< text: the CSV path (the plot's shown series over its shown time)
  FormulaPng,      ///< text: the PNG path (the Derivation pane's step shown, typeset)
  FormulaSvg,      ///< text: the SVG path (the same)
  ExportLog,       ///< text: the CSV path
  ExportCloud,     ///< text: the PLY path
  KeepComparison,  ///< keep the current run as the plots' overlay
  DropComparison,  ///< forget the kept run
  SaveRobot,       ///< text: the robot file path
  SaveScene,       ///< text: the scene file path
  NewPath,         ///< a new path (replacing any) from the tool where the arm is shown, with CLIK on it
  GoToStep,        ///< text: the lesson's step (0-based) to show afresh
};
/// The actions the frame code writes at the end of a frame, from that frame's pixels or with its
/// font (screenshots, the plot as SVG or CSV): applyPending leaves them queued for it.
inline constexpr bool isFrameExport(ActionKind kind) {
  return kind == ActionKind::Screenshot || kind == ActionKind::ViewScreenshot || kind == ActionKind::PlotPng ||
         kind == ActionKind::PlotSvg || kind == ActionKind::PlotCsv || kind == ActionKind::FormulaPng ||
         kind == ActionKind::FormulaSvg;
}

struct Action {
  ActionKind kind;
  std::string text;
  unsigned parts = 0;
  bool continuing = false;  ///< a further frame of the same drag: no new undo step
};

/// How much a status line matters: information (neutral), a warning (amber: a run that left its
/// limits, diverged or starts singular) or an error (red: what the user asked for failed).
enum class Severity { Info, Warning, Error };
inline constexpr NameTable<Severity, 3> kSeverityNames{
    {{{Severity::Info, "info"}, {Severity::Warning, "warning"}, {Severity::Error, "error"}}}};

/// The document open in the app: as committed, as the panels are drafting it, its undo history,
/// and its results computed off the frame.
struct OpenDocument {
  std::string subject;                            ///< what was loaded
  std::shared_ptr<const SceneDocument> document;  ///< committed; the worker computes its results
  DocumentDraft draft;
  DraftFault draft_fault;                        ///< shown next to the table, its row marked
  std::optional<DhConvention> convention_offer;  ///< the other convention picked: convert or reinterpret?
  DocumentHistory history;
  ResultsWorker worker;
  DerivationWorker derivations;                 ///< the Derivation pane's sheets, off the frame
  std::shared_ptr<const SceneResults> results;  ///< what the views show: the newest complete
  UrdfOptions urdf;                             ///< how URDF files are read (gui --tip, --package-path)
  /// The parts as the subject's file has them (equal stamps: unedited since), and whether the file
  /// is a scene. A lesson step's own run is not its file's: its path and CLIK stamps are none.
  struct AsFiled {
    DocumentStamps stamps;
    bool is_scene = false;
  } as_filed;
  std::string load_note;   ///< a warning said with the next "loaded" (files dropped but not opened)
  std::string glyph_note;  ///< ... and the loaded document's first character the font lacks, if any
  /// True once the views have results of the loaded document (before that, only its name is shown).
  bool ready() const { return results && document && results->document->stamps.loaded == document->stamps.loaded; }
};

/// The Derivation pane's choices and what it has laid out.
struct DerivationPanelState {
  std::uint64_t loaded = 0;                    ///< the load the choices were made for (a new robot starts afresh)
  std::vector<std::string> keep;               ///< parameters kept as symbols
  std::optional<DescriptionKind> description;  ///< the robot's own when empty
  bool abbreviate = false;                     ///< c_12 for cos(q1+q2)
  bool substitute = false;                     ///< the step's matrix at the shown q too
  bool all_steps = false;                      ///< every step in order, not one at a time
  bool fit = true;                             ///< wide formulas smaller, to the pane's width
  std::size_t step = 0;                        ///< the step shown
  std::string step_title;                      ///< its title: found again in a new sheet, whose steps may move
  std::optional<int> show_joint;               ///< a joint clicked in the 3-D view: its A_i is shown next
  /// The steps laid out, for one sheet at one size: laid out anew only when either changes.
  struct Laid {
    std::shared_ptr<const DerivationSheet> sheet;
    float px = 0;
    bool large = false;   ///< in the large font (presentation mode)
    float fit_width = 0;  ///< the width wide formulas were fitted to (0: not fitted)
    /// Each step's picture, laid out the first time it is shown (a drag brings a sheet a frame).
    std::vector<std::optional<typeset::MathPicture>> pictures;
    /// "substitute q": a step's matrix at the q it was laid out for, laid out again when q moves.
    struct Substituted {
      Eigen::VectorXd q;
      std::optional<typeset::MathPicture> picture;  ///< none: the step has no matrix
    };
    std::map<std::size_t, Substituted> substituted;
  } laid;
};

/// What the panels keep between frames that is neither the document nor the view: fields being
/// typed, the jog's target and branch, the plots' tabs, zoom and kept comparison, a drag under way.
struct PanelState {
  std::string file_box;  ///< the Robot panel's path box
  /// The platform's own file chooser, where it has one instead of paths to type (the page: the
  /// browser's picker, whose files arrive through queueDroppedFiles); empty elsewhere.
  std::function<void()> open_file_dialog;
  ExportPlace exports;  ///< where screenshots, logs, clouds, plots and robots go

  /// A student's table to check against the robot, given as a robot file or typed into a copy of
  /// the D-H table (a row per joint: its type, a, alpha, d, theta in SI), and what the check said.
  struct TypedTable {
    std::uint64_t loaded = 0;  ///< the load its rows were laid out for (the next robot starts afresh)
    DhConvention convention = DhConvention::Standard;
    std::vector<JointType> types;
    std::vector<DhRow> rows;
  } typed_table;
  std::string student_file;
  /// The platform's chooser for a student's file (the page's picker), which sets student_file and
  /// asks for its check; empty where the path is typed.
  std::function<void()> pick_student_file;
  bool student_check_asked = false;
  std::string student_verdict;
  bool student_correct = false;
  std::uint64_t student_checked_robot = 0;  ///< the robot part's stamp the verdict is about
  /// An exercise: the robot's table, its construction and its derivation hidden until the answer
  /// is shown, for the student to write the table and check it.
  struct Exercise {
    bool on = false;
    bool answer_shown = false;
  } exercise;
  bool answerHidden() const { return exercise.on && !exercise.answer_shown; }
  /// The D-H construction playing through its steps: the next step's time (ImGui's clock, s).
  struct ConstructionPlay {
    bool playing = false;
    double next_at = 0.0;
  } construction_play;

  JogTarget jog_target;  ///< the Cartesian jog's (SCARA: position and tool angle; others: position and roll-pitch-yaw)
  int ik_branch = 0;
  bool ik_anyway = false;  ///< the chosen branch is shown although it breaks a limit (asked for)
  std::string ik_message;
  JogSolver jog_solver;  ///< the numerical IK of targets without a closed form, off the frame

  bool plot_log_scale = true;         ///< the error tab's axis
  std::optional<ClikLog> comparison;  ///< a kept run drawn under the current one in the plots
  std::string comparison_label;
  PlotTab plot_tab = PlotTab::Error;
  /// The plot exported as a figure (PNG, SVG): its size (that of `kinelab plot`), and whether it
  /// shows the time cursor.
  struct FigureExport {
    int width = 1280, height = 480;
    bool cursor = false;
  } figure;
  std::map<PlotTab, PlotInteraction> plot_views;  ///< each tab's zoom and hidden series
  /// The tabs' figures, made once per results (a figure copies its columns out of the log).
  struct PlotFigures {
    std::uint64_t results = 0;  ///< their stamp (0: none)
    bool log_scale = true;
    std::map<PlotTab, plot::Figure> figures;
  } plot_figures;
  void comparisonChanged() { plot_figures.results = 0; }

  /// What is being dragged in the viewport: a waypoint, or a three-point arc's via point.
  struct DragHandle {
    bool via = false;
    std::size_t index = 0;  ///< the waypoint, or the arc's segment
  };
  std::optional<DragHandle> dragged;
  Eigen::Vector3d typed_waypoint = Eigen::Vector3d::Zero();  ///< the Path panel's "add this point" field
  bool keys_shown = false;                                   ///< the keys overlay (F1, ?)
  DhSignRule dh_sign_rule = DhSignRule::PositiveA;           ///< which derived D-H table the Robot panel shows
  DerivationPanelState derivation;
  /// The lesson being made ("Make a lesson"): its steps, kept across loads (each step may show
  /// another subject), the next step's title and caption, and the file it is saved to (empty: the
  /// export folder's STEM-lesson.yaml).
  struct LessonDraft {
    Lesson lesson{"A new lesson", "", "", {}};
    std::string step_title;
    std::string caption;
    std::string file;
  } lesson_draft;
};

/// What the tests that drive the app from outside ask of it, and nothing else does.
struct TestHooks {
  bool show_timings = true;  ///< off for stills that must come out the same every time (goldens)
  /// Where the last frame drew the items a window test drives (name -> x0, y0, x1, y1 in window
  /// pixels), recorded only when asked (`gui --places FILE`), so the test never hard-codes a layout.
  bool record_places = false;
  std::map<std::string, std::array<float, 4>> places;
};

/// A lesson being presented (lesson_player.hpp): its steps, the one shown, the blank screen (B),
/// each subject's document as first read (a step starts from it afresh), and the step's caption
/// laid out.
struct LessonRun {
  std::string name;  ///< as it was opened: a built-in's name or a file's path
  std::shared_ptr<const Lesson> lesson;
  std::size_t step = 0;
  bool blank = false;
  bool derivation_shown = false;  ///< the step's derivation beside the arm (F5 toggles it)
  std::optional<Camera> framed;   ///< the camera the step was framed with (moved since: the user's)
  double framed_aspect = 0.0;     ///< the 3-D view's aspect it was framed for
  std::map<std::string, std::shared_ptr<const SceneDocument>> documents;
  LaidCaption caption;
  /// The step's task as the students answer it (SI), and what its check said; afresh each step.
  struct TaskAnswer {
    double number = 0.0;
    DhRow row;
    int branch = -1;  ///< none chosen yet
    std::optional<TaskVerdict> verdict;
  } task;
};

struct AppState {
  OpenDocument open;
  ViewState view;
  bool frame_camera = false;        ///< frame the camera on the first results of a newly loaded document
  double view_aspect = 16.0 / 9.0;  ///< of the 3-D view, for framing
  double view_height = 720.0;       ///< of the 3-D view, framebuffer px: how much of it the caption takes
  bool presentation = false;        ///< F11 / --fullscreen: no panels, a large caption, a thin plot strip
  std::optional<LessonRun> lesson;  ///< the lesson presented, if one is
  /// Whether the Derivation pane is shown: a lesson's step says so for itself, else the settings
  /// (a lesson leaves the user's choice as it was).
  bool& derivationShown() { return lesson ? lesson->derivation_shown : settings.shown.derivation; }
  bool derivationShown() const { return lesson ? lesson->derivation_shown : settings.shown.derivation; }
  PanelState panels;
  TestHooks hooks;
  UiSettings settings;

  std::string status;  ///< the status line: the latest warning, error or result
  Severity status_severity = Severity::Info;
  std::vector<Action> pending;
  bool quit = false;  ///< Ctrl+Q: the window closes after this frame

  void queue(ActionKind kind, std::string text = "") { pending.push_back({kind, std::move(text)}); }
  /// Commits `parts` of the draft at the next applyPending; `what` names the edit for undo.
  void queueChange(unsigned parts, std::string what, bool continuing = false) {
    pending.push_back({ActionKind::ChangeDocument, std::move(what), parts, continuing});
  }
  void say(std::string message, Severity severity = Severity::Info) {
    status = std::move(message);
    status_severity = severity;
  }
  /// Says why an action did not happen, as an error; false, for the action's result.
  bool refuse(std::string why) {
    say(std::move(why), Severity::Error);
    return false;
  }
  bool ready() const { return open.ready(); }
};

/// Loads the scene or robot and asks for its results (a lesson: opens it at its first step, and
/// another subject leaves the lesson); on failure keeps what was shown and says why in the status
/// line. `aspect` is the 3-D view's, for framing the camera.
void loadSubject(AppState& state, const std::string& name_or_path, double aspect);
/// `document`, read from `subject`, shown afresh: its initial view (the look kept), no undo
/// history, the panels' choices for the last document cleared, the camera framed on its first results.
void showDocument(AppState& state, const std::string& subject, std::shared_ptr<const SceneDocument> document,
                  double aspect);
/// Files dropped onto the window: the first (a scene, robot or URDF file) is loaded at the next
/// applyPending, as if typed into the Robot panel's path box; the others are named as left alone.
void queueDroppedFiles(AppState& state, const std::vector<std::string>& paths);
/// The camera framed anew on what the view shows and its caption leaves room for, from where it
/// looks now ("frame all").
void frameAll(AppState& state);
/// Makes `document` the committed one without an undo step (a load, an undo, a still's request):
/// the draft follows it and its results are asked for.
void replaceDocument(AppState& state, std::shared_ptr<const SceneDocument> document);
/// Applies the queued actions in order, then takes the worker's newest results if there are new
/// ones, and the jog's IK answer (nothing throws out of it: failures go to the status line).
void applyPending(AppState& state, double aspect);
/// Waits for the results of the committed document and takes them (stills, tests, startup).
void settle(AppState& state);
/// Applies `edit` to the draft's path plan and rebuilds the path from it, then queues the commit.
/// When the edit throws or the new plan does not build (a zero-length line, collinear arc points,
/// a centre arc whose ends leave its plane), the path stays as it was, the status line says why
/// (prefixed with `what`, e.g. "P2"), and the result is false. False too for a bare robot.
bool editPath(AppState& state, const std::string& what, const std::function<void(PathPlan&)>& edit,
              bool continuing = false);
/// Appends a waypoint at `point` (a 5 s quintic line from the last): the tool's position and
/// orientation when `tool` is given (the jogged or IK pose), else the last orientation held.
bool addWaypoint(AppState& state, const Eigen::Vector3d& point, const std::optional<Eigen::Matrix3d>& tool);
/// Moves waypoint `index`; the segments that meet there keep their kinds and shapes (a
/// three-point arc keeps its middle point, a centre arc its angle).
bool moveWaypoint(AppState& state, std::size_t index, const Eigen::Vector3d& point, bool continuing = false);

/// The arm's configuration shown now (the results must be there).
Eigen::VectorXd shownConfiguration(const AppState& state);
/// Starts jogging from the configuration shown (playback stops).
void startJogging(AppState& state);

}  // namespace kinelab
