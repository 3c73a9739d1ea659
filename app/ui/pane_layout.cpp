// The panes' boxes from the splitters' fractions, with the 3-D view's share kept.
#include "pane_layout.hpp"

#include <algorithm>

namespace kinelab {
namespace {

constexpr float kMinViewShare = 0.5f;  // of the window's width, and of its height above the status line
// The smallest panes, in lines of text: a side panel's width, the plot pane's height with a run
// (two of them controls), and presentation mode's plot strip. With the default fractions they
// leave the 3-D view 40 % of a 1920x1080 screen at UI scale 1.5 (caption excluded) and 30 % of a
// 1280x720 one (tests/test_classroom_layout.cpp measures it).
constexpr float kPanelLines = 8.0f;
constexpr float kPlotLines = 7.5f;
constexpr float kPresentationPlotLines = 5.0f;
constexpr float kPresentationStrip = 0.22f;  // of the height: the plot strip in presentation mode
// The Derivation pane's share of the view's width: the seed SCARA's T_0^2 needs about half of a
// 1920 px window's view at UI scale 1.5, and 60 % of the window in presentation mode, where its
// text is kPresentationTextScale larger; the arm keeps the rest.
constexpr float kDerivationShare = 0.5f;
constexpr float kPresentationDerivationShare = 0.6f;

}  // namespace

float splitterWidth(float line) { return std::max(4.0f, 0.3f * line); }

PaneLayout layoutPanes(const PaneFractions& f, const PaneRequest& r) {
  PaneLayout p;
  const float W = std::max(r.width, 1.0f), H = std::max(r.height, 1.0f);
  const float gap = r.presentation ? 0.0f : splitterWidth(r.line);
  const float status = r.line;
  const float above_status = std::max(H - status, 1.0f);
  // The plot pane: one line without a run; else between kPlotLines and half of what is above the status line.
  float plots = r.shown.plots ? 1.5f * r.line : 0.0f;  // one line of text and the window's padding
  const float plots_gap = r.shown.plots ? gap : 0.0f;
  if (r.has_run && r.shown.plots) {
    const float wanted = r.presentation ? kPresentationStrip * H : f.plots * H;
    const float most = std::max((1.0f - kMinViewShare) * above_status - plots_gap, 0.0f);
    const float fewest = (r.presentation ? kPresentationPlotLines : kPlotLines) * r.line;
    plots = std::clamp(wanted, std::min(fewest, most), most);
  }
  const float middle = std::max(above_status - plots - plots_gap, 1.0f);
  // Side panels: each at least kPanelLines wide, together at most half the width (less the splitters).
  const bool show_left = r.shown.left && !r.presentation, show_right = r.shown.right && !r.presentation;
  const float left_gap = show_left ? gap : 0.0f, right_gap = show_right ? gap : 0.0f;
  float left = 0.0f, right = 0.0f;
  const float room = std::max((1.0f - kMinViewShare) * W - left_gap - right_gap, 0.0f);
  const float panels = static_cast<float>(show_left) + static_cast<float>(show_right);
  if (show_left) left = std::max(f.left * W, std::min(kPanelLines * r.line, room / panels));
  if (show_right) right = std::max(f.right * W, std::min(kPanelLines * r.line, room / panels));
  if (left + right > room) {
    const float shrink = room / (left + right);
    left *= shrink;
    right *= shrink;
  }
  p.left = {0.0f, 0.0f, left, middle};
  p.right = {W - right, 0.0f, right, middle};
  p.view = {left + left_gap, 0.0f, std::max(W - left - right - left_gap - right_gap, 1.0f), middle};
  p.plots = {0.0f, middle + plots_gap, W, plots};
  p.status = {0.0f, H - status, W, status};
  if (show_left) p.left_splitter = {left, 0.0f, gap, middle};
  if (show_right) p.right_splitter = {W - right - gap, 0.0f, gap, middle};
  if (r.shown.plots && !r.presentation) p.plots_splitter = {0.0f, middle, W, gap};
  if (r.shown.derivation) {
    const float share = r.presentation ? kPresentationDerivationShare : kDerivationShare;
    const float width = std::min(std::max(share * p.view.width, kPanelLines * r.line), 0.7f * p.view.width);
    p.derivation = {p.view.x + p.view.width - width, 0.0f, width, middle};
    p.view.width = std::max(p.view.width - width - gap, 1.0f);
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
