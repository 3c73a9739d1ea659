// The panes' boxes from the splitters' fractions, with the 3-D view's share kept.
#include "pane_layout.hpp"

#include <algorithm>

namespace kinelab {
namespace {

constexpr float kMinViewShare = 0.5f;        // of the window's width, and of its height above the status line
constexpr float kPanelLines = 9.0f;          // a side panel is at least this many lines wide...
constexpr float kPlotLines = 9.0f;           // ...and the plot pane, with a run, this many lines high (two of controls)
constexpr float kPresentationStrip = 0.22f;  // of the height: the plot strip in presentation mode

}  // namespace

float splitterWidth(float line) { return std::max(4.0f, 0.3f * line); }

PaneLayout layoutPanes(const PaneFractions& f, const PaneRequest& r) {
  PaneLayout p;
  const float W = std::max(r.width, 1.0f), H = std::max(r.height, 1.0f);
  const float gap = r.presentation ? 0.0f : splitterWidth(r.line);
  const float status = r.line;
  const float above_status = std::max(H - status, 1.0f);
  // The plot pane: one line without a run; else between kPlotLines and half of what is above the status line.
  float plots = 1.5f * r.line;  // one line of text and the window's padding
  if (r.has_run) {
    const float wanted = r.presentation ? kPresentationStrip * H : f.plots * H;
    const float most = std::max((1.0f - kMinViewShare) * above_status - gap, 0.0f);
    plots = std::clamp(wanted, std::min(kPlotLines * r.line, most), most);
  }
  const float middle = std::max(above_status - plots - gap, 1.0f);
  // Side panels: each at least kPanelLines wide, together at most half the width (less the splitters).
  float left = 0.0f, right = 0.0f;
  if (!r.presentation) {
    const float room = std::max((1.0f - kMinViewShare) * W - 2.0f * gap, 0.0f);
    left = std::max(f.left * W, std::min(kPanelLines * r.line, room / 2.0f));
    right = std::max(f.right * W, std::min(kPanelLines * r.line, room / 2.0f));
    if (left + right > room) {
      const float shrink = room / (left + right);
      left *= shrink;
      right *= shrink;
    }
  }
  p.left = {0.0f, 0.0f, left, middle};
  p.right = {W - right, 0.0f, right, middle};
  p.view = {left + gap, 0.0f, std::max(W - left - right - 2.0f * gap, 1.0f), middle};
  p.plots = {0.0f, middle + gap, W, plots};
  p.status = {0.0f, H - status, W, status};
  if (!r.presentation) {
    p.left_splitter = {left, 0.0f, gap, middle};
    p.right_splitter = {W - right - gap, 0.0f, gap, middle};
    p.plots_splitter = {0.0f, middle, W, gap};
  }
  return p;
}

PaneFractions movedSplitter(PaneFractions f, int splitter, float position, const PaneRequest& r) {
  const float W = std::max(r.width, 1.0f), H = std::max(r.height, 1.0f);
  const float gap = splitterWidth(r.line);
  if (splitter == 0) f.left = std::clamp(position / W, 0.0f, 1.0f);
  if (splitter == 1) f.right = std::clamp((W - position - gap) / W, 0.0f, 1.0f);
  if (splitter == 2) f.plots = std::clamp((H - r.line - position - gap) / H, 0.0f, 1.0f);
  return f;
}

}  // namespace kinelab
