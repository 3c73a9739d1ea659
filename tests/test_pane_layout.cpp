// The app's pane layout: the 3-D view keeps half the window's width and height, the plot pane is
// a line without a run, presentation mode hides the panels, splitters land where dragged.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "keys_overlay.hpp"
#include "pane_layout.hpp"

namespace kinelab {
namespace {

void expectViewKeepsHalf(const PaneLayout& p, const PaneRequest& r) {
  EXPECT_GE(p.view.width, 0.5f * r.width - 1e-3f);
  EXPECT_GE(p.view.height, 0.5f * (r.height - r.line) - 1e-3f);
  // The panes tile the window: left | splitter | view | splitter | right, plots under them.
  EXPECT_NEAR(p.left.width + p.left_splitter.width + p.view.width + p.right_splitter.width + p.right.width, r.width,
              1e-3f);
  EXPECT_NEAR(p.view.height + p.plots_splitter.height + p.plots.height + p.status.height, r.height, 1e-3f);
  EXPECT_NEAR(p.plots.y, p.view.y + p.view.height + p.plots_splitter.height, 1e-3f);
}

TEST(PaneLayout, TheViewKeepsHalfTheWindowAtEveryClassroomSize) {
  for (const auto& [w, h, scale] : {std::tuple{1280.0f, 720.0f, 1.0f},
                                    {1920.0f, 1080.0f, 1.5f},
                                    {1920.0f, 1080.0f, 1.75f},
                                    {1280.0f, 720.0f, 2.5f}}) {
    const PaneRequest request{w, h, 22.0f * scale, true, false, {}};
    expectViewKeepsHalf(layoutPanes(PaneFractions{}, request), request);
    // Splitters dragged far into the view cannot take it below half either.
    expectViewKeepsHalf(layoutPanes(PaneFractions{0.45f, 0.45f, 0.8f}, request), request);
  }
}

TEST(PaneLayout, WithoutARunThePlotPaneIsOneLine) {
  const PaneRequest request{1920.0f, 1080.0f, 33.0f, false, false, {}};
  const PaneLayout p = layoutPanes(PaneFractions{}, request);
  EXPECT_FLOAT_EQ(p.plots.height, 1.5f * 33.0f);
  EXPECT_GT(p.view.height, 0.85f * 1080.0f);  // the bare robot's view had a quarter of the window
}

TEST(PaneLayout, PresentationModeHidesThePanelsAndLeavesAThinPlotStrip) {
  const PaneRequest request{1920.0f, 1080.0f, 22.0f, true, true, {}};
  const PaneLayout p = layoutPanes(PaneFractions{}, request);
  EXPECT_FLOAT_EQ(p.left.width, 0.0f);
  EXPECT_FLOAT_EQ(p.right.width, 0.0f);
  EXPECT_FLOAT_EQ(p.view.width, 1920.0f);
  EXPECT_LT(p.plots.height, 0.25f * 1080.0f);
  EXPECT_FLOAT_EQ(p.left_splitter.width, 0.0f);
}

TEST(PaneLayout, TheDerivationPaneTakesItsShareOfTheViewOnTheViewsRight) {
  for (const bool presentation : {false, true}) {
    PanesShown shown;
    const PaneRequest without{1920.0f, 1080.0f, 33.0f, true, presentation, shown};
    shown.derivation = true;
    const PaneRequest with{1920.0f, 1080.0f, 33.0f, true, presentation, shown};
    const PaneLayout before = layoutPanes(PaneFractions{}, without), p = layoutPanes(PaneFractions{}, with);
    EXPECT_FLOAT_EQ(before.derivation.width, 0.0f);
    EXPECT_FLOAT_EQ(p.derivation.width, (presentation ? 0.6f : 0.5f) * before.view.width);
    EXPECT_FLOAT_EQ(p.view.x, before.view.x);
    EXPECT_FLOAT_EQ(p.derivation.x + p.derivation.width, before.view.x + before.view.width) << "against the right pane";
    EXPECT_GE(p.derivation.x, p.view.x + p.view.width) << "beside the view, not over it";
    EXPECT_FLOAT_EQ(p.derivation.height, p.view.height);
  }
}

TEST(PaneLayout, AHiddenPaneGivesItsRoomToTheViewAtEveryClassroomSize) {
  for (const auto& [w, h] : {std::pair{1280.0f, 720.0f}, {1920.0f, 1080.0f}}) {
    for (const float scale : {1.0f, 1.5f, 1.75f, 2.0f}) {
      for (int hidden = 0; hidden < 8; ++hidden) {
        const PanesShown shown{!(hidden & 1), !(hidden & 2), !(hidden & 4)};
        const PaneRequest request{w, h, 22.0f * scale, true, false, shown};
        const PaneLayout p = layoutPanes(PaneFractions{}, request);
        SCOPED_TRACE(::testing::Message() << w << "x" << h << " x" << scale << " hidden " << hidden);
        expectViewKeepsHalf(p, request);
        EXPECT_EQ(p.left.width == 0.0f, !shown.left);
        EXPECT_EQ(p.right.width == 0.0f, !shown.right);
        EXPECT_EQ(p.plots.height == 0.0f, !shown.plots);
        EXPECT_EQ(p.left_splitter.width == 0.0f, !shown.left) << "no splitter beside a hidden panel";
        if (!shown.left) {
          EXPECT_FLOAT_EQ(p.view.x, 0.0f);
        }
        if (!shown.left && !shown.right) {
          EXPECT_FLOAT_EQ(p.view.width, w);
        }
        if (!shown.plots) {
          EXPECT_FLOAT_EQ(p.view.height + p.status.height, h);
        }
      }
    }
  }
}

TEST(KeysOverlay, TheReadmeListsEveryKeyTheOverlayDoes) {
  std::ifstream in(KINELAB_README);
  std::stringstream readme;
  readme << in.rdbuf();
  for (const KeyHelp& key : kKeyHelp)
    EXPECT_NE(readme.str().find(std::string("| ") + key.keys + " | " + key.what + " |"), std::string::npos)
        << "README has no line | " << key.keys << " | " << key.what << " |";
}

TEST(PaneLayout, ASplitterLandsWhereItIsDragged) {
  const PaneRequest request{1600.0f, 900.0f, 22.0f, true, false, {}};
  const PaneFractions moved = movedSplitter(PaneFractions{}, 0, 300.0f, request);
  EXPECT_NEAR(layoutPanes(moved, request).left_splitter.x, 300.0f, 1e-3f);
  const PaneFractions right = movedSplitter(PaneFractions{}, 1, 1250.0f, request);
  EXPECT_NEAR(layoutPanes(right, request).right_splitter.x, 1250.0f, 1e-3f);
  const PaneFractions plots = movedSplitter(PaneFractions{}, 2, 500.0f, request);
  EXPECT_NEAR(layoutPanes(plots, request).plots_splitter.y, 500.0f, 1e-3f);
}

}  // namespace
}  // namespace kinelab
