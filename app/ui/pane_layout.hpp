// Where the app's panes sit in the window: the Robot panel on the left, the CLIK panel on the
// right, the plot pane under both, the status line at the bottom and the 3-D view in the middle.
// The user drags the splitters (remembered as fractions of the window); the layout keeps the 3-D
// view at least half the window's width and half its height above the status line, shrinks the
// plot pane to one line without a run, and in presentation mode hides the panels and leaves a
// thin plot strip. The Derivation pane, when shown (in presentation mode too), takes part of the
// view's width: the formulas beside the arm they speak of. A pane the user hides (F2, F3, F4) gives its room to the 3-D
// view. Plain arithmetic, testable without a window.
#pragma once

namespace kinelab {

/// The splitters' places as fractions of the window (left and right panels of its width, the
/// plot pane of its height): what settings.ini remembers.
struct PaneFractions {
  float left = 0.22f, right = 0.18f, plots = 0.25f;
  bool operator==(const PaneFractions&) const = default;
};

/// Presentation mode's text in the 3-D view (caption, labels) over its size in the windowed app.
inline constexpr float kPresentationTextScale = 1.6f;

/// Which panes are shown; "reset layout" shows the panels and plots again, and hides the
/// derivation (which is asked for: F5).
struct PanesShown {
  bool left = true, right = true, plots = true;
  bool derivation = false;  ///< the Derivation pane, between the 3-D view and the right panel
  bool operator==(const PanesShown&) const = default;
};

struct PaneRequest {
  float width = 0.0f, height = 0.0f;  ///< the window, px
  float line = 20.0f;                 ///< one line of text with its frame, px (the UI scale is in it)
  bool has_run = true;                ///< without one the plot pane is a line of text
  bool presentation = false;
  PanesShown shown;
};

/// Every pane's box, px from the window's top-left corner.
struct PaneBox {
  float x = 0.0f, y = 0.0f, width = 0.0f, height = 0.0f;
};
struct PaneLayout {
  PaneBox left, right, plots, status, view;
  PaneBox derivation;  ///< empty unless shown: its share of the room the view had, on the view's right
  PaneBox left_splitter, right_splitter, plots_splitter;  ///< empty in presentation mode
};

/// The splitters' width, px, for text lines of `line` px.
float splitterWidth(float line);

PaneLayout layoutPanes(const PaneFractions& fractions, const PaneRequest& request);

/// The fractions a splitter dragged to `x` (left or right splitter) or `y` (plot splitter)
/// leaves, in a window of this size; layoutPanes clamps them.
PaneFractions movedSplitter(PaneFractions fractions, int splitter, float position, const PaneRequest& request);

}  // namespace kinelab
