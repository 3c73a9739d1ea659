// Small widgets the panels share: a table cell editing a value shown in other units, a pose
// (translation and roll-pitch-yaw) editor, a point editor, a 4x4 or m x n matrix display.
#pragma once

#include <imgui.h>

#include <Eigen/Geometry>

#include "name_table.hpp"
#include "app_state.hpp"

namespace kinelab {

/// A table cell editing `value` (SI) shown times `scale` (e.g. degrees), with six significant
/// digits. The value follows the typing; true once the typing ends (Enter, Tab or a click
/// elsewhere) with a value other than the one it began with, so that a half-typed number ("1" of
/// "100") never becomes the robot and Esc (which puts the value back) commits nothing.
bool cell(const char* id, double& value, double scale);

/// The text colour of a status of this severity on the light or the dark theme (info: the text colour).
ImVec4 severityColour(Severity severity, bool light_theme);

/// Queues a numbered screenshot (the window, or with ViewScreenshot the 3-D view alone) in the
/// export folder; says why not when there is no free name.
void queueScreenshot(AppState& state, ActionKind kind);

/// A hint in the disabled colour, wrapped to the panel (never cut off).
void hint(const char* text);

/// Widths of a checkbox or radio button and of a button with this label, px.
float checkboxWidth(const char* label);
float buttonWidth(const char* label);
/// Puts the next item, `next_width` px wide, on the line of the last one when it fits the
/// window, else starts a new line: rows of checkboxes and buttons wrap instead of clipping.
void sameLineIfFits(float next_width);

/// Records where the last item was drawn under `name` (see TestHooks::places); free when not asked.
void markItem(AppState& state, const std::string& name);
/// Translation (m) and roll-pitch-yaw (deg) of `pose`; true once an edit of them ends.
bool poseEditor(const char* label, Eigen::Isometry3d& pose);
/// `count` numbers side by side that take typing on a click (their text selected, Enter keeps it)
/// and change by `speed` per pixel when dragged (the cursor shows the drag), held to
/// [lowest, highest] when given. Then the label, as ImGui's own fields have it. True when one changed.
bool numberFields(const char* label, double* values, int count, float speed, const char* format,
                  const double* lowest = nullptr, const double* highest = nullptr);
/// A point (m) typed or dragged, held to the documented range of lengths. True when it changed.
bool pointEditor(const char* id, Eigen::Vector3d& point, float speed);
/// A drop-down of the values in `table`, shown by their names (the words scene files and the
/// command line use). True when the user picked another value.
template <class Enum, std::size_t N>
bool enumCombo(const char* label, Enum& value, const NameTable<Enum, N>& table) {
  bool picked = false;
  if (ImGui::BeginCombo(label, table.name(value))) {
    for (const auto& [entry, name] : table.entries) {
      if (ImGui::Selectable(name, entry == value) && entry != value) {
        value = entry;
        picked = true;
      }
    }
    ImGui::EndCombo();
  }
  return picked;
}
/// True in the later frames of a mouse drag on the active widget: their edits extend the undo
/// step of the drag's first frame.
bool dragContinues();
/// A D-H table's row that the construction shows: its magenta, pale.
inline constexpr ImU32 kConstructionRowColour = IM_COL32(240, 190, 235, 255);
/// A D-H table's rows to read (a, alpha, d, theta in m and deg, the joint variables named qi with
/// their offsets), row `lit` (1..n) lit in the construction's colour; 0 for none.
void dhRowsTable(const char* id, const Robot& robot, int lit);
/// A matrix as a table of numbers with `decimals` places.
void matrixTable(const char* id, const Eigen::MatrixXd& M, int decimals);

}  // namespace kinelab
