// The app's panels: each draws into the current ImGui window and edits AppState, queueing the
// actions that recompute. None throws: problems go to the status line or next to the field.
#pragma once

#include "app_state.hpp"
#include "dh_check.hpp"
#include "pane_layout.hpp"

namespace kinelab {

void robotPanel(AppState& state);
/// The D-H construction, step by step in the 3-D view, under the Robot panel's table.
void constructionSection(AppState& state);
/// The construction shown from its first row in the robot's own convention, or hidden (the
/// checkbox, or D); a row `by` rows on, within the table (the arrows, PageDown and PageUp); the
/// next of standard, modified and both side by side (M).
void showConstruction(AppState& state, bool on);
void stepConstruction(AppState& state, int by);
void switchConstructionConvention(AppState& state);
/// A student's table checked against the robot: typed into a copy of the D-H table or given as a
/// file; the exercise that hides the robot's own until "show the answer" (student_check.cpp).
void studentSection(AppState& state);
/// The table typed into the student's copy as a student's file would give it: the robot's joints
/// (names, limits) with the types typed, no base and no tool (the robot's frame 0 and flange).
StudentTable typedStudentTable(const AppState& state);
/// The verdict an exercise gives while its answer is hidden: right or wrong and where, never the
/// robot's numbers (the checker's own message quotes them: a student could copy them one check at
/// a time).
std::string exerciseVerdict(const DhCheckResult& r);
/// The exercise begun (the robot's table, construction and derivation hidden; a D-H robot's frames
/// too, since they are its table drawn) or ended.
void setExercise(AppState& state, bool on);
void jogPanel(AppState& state);
void posePanel(AppState& state);
void clikPanel(AppState& state);
void pathPanel(AppState& state);
void workspacePanel(AppState& state);
/// Play/pause, speed and the time scrubber, then the plots on the same time axis.
void transportAndPlots(AppState& state);
/// The plot shown (its tab, zoom and hidden series) written to `path` for a PlotSvg or PlotCsv
/// action; says what was written, or why not, in the status line, and returns whether it was
/// written. Needs the panels' ImGui context (an SVG's text is laid out with their font).
bool writePlotExport(AppState& state, ActionKind kind, const std::string& path);
/// The Derivation pane: the robot's derivation typeset, step by step (derivation_panel.cpp).
void derivationPanel(AppState& state);
/// The step the Derivation pane shows written to `path` for a FormulaPng or FormulaSvg action, as
/// typeset there; says what was written, or why not, in the status line, and returns whether it was.
bool writeFormulaExport(AppState& state, ActionKind kind, const std::string& path);
/// The lesson presented (lesson_bar.cpp): its bar along the bottom of the 3-D view's box (the step,
/// previous and next, reset, the steps to go to, the caption), the blank screen (B) over the whole
/// window, and the Lesson panel's steps to go to and presenter notes, with "edit a copy". Each
/// draws nothing without a lesson. "Make a lesson" (lesson_authoring.hpp): the view added as a
/// step, the steps moved and deleted, the lesson saved and presented.
void lessonBar(AppState& state, const PaneBox& view);
void blankScreen(AppState& state);
void lessonSection(AppState& state);
void makeLessonSection(AppState& state);
/// The step's task under the caption (lesson_task_line.cpp): its prompt, the answer's fields and
/// "check", and the verdict (a reach task's live as the arm is jogged).
void lessonTaskLine(AppState& state);
/// The keys and the mouse (F1 or ?), over the 3-D view's box, with "reset layout".
void keysOverlay(AppState& state, const PaneBox& view);

}  // namespace kinelab
