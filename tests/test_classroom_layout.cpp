// How much of the screen the 3-D view keeps for the arm at the sizes a class uses: the view's
// area less the caption's panel (the only box drawn over it unless the keys are asked for), as a
// share of the screen, measured with the real pane layout, caption text, font and caption layout.
#include <gtest/gtest.h>
#include <imgui.h>

#include <cstdio>

#include "app_state.hpp"
#include "caption_layout.hpp"
#include "font_file.hpp"
#include "frame_scene.hpp"
#include "imgui_layer.hpp"
#include "pane_layout.hpp"

namespace kinelab::test {
namespace {

struct Classroom {
  float width, height, ui_scale;
  bool presentation;
  double goal;  ///< the uncovered share of the screen asked for
};

/// One line of the panels' text with its frame at this UI scale, as the app lays out its panes.
float lineHeight(float ui_scale) {
  ImGuiStyle style;
  style.ScaleAllSizes(ui_scale);
  return uiFontPixels(ui_scale) + 2.0f * style.FramePadding.y;
}

TEST(ClassroomLayout, TheViewLeftUncoveredMeetsTheGoalAtClassroomSizes) {
  const std::optional<std::string> font_file = findFontFile();
  if (!font_file) GTEST_SKIP() << "no DejaVu Sans (fonts-dejavu-core): the caption cannot be measured";
  AppState state;
  loadSubject(state, "seed-inverse-ik-start", 1.5);
  settle(state);
  ASSERT_TRUE(state.ready()) << state.status;
  for (const Classroom& room : {Classroom{1920, 1080, 1.5f, false, 0.40}, Classroom{1280, 720, 1.5f, false, 0.30},
                                Classroom{1920, 1080, 1.75f, false, 0.35}, Classroom{1920, 1080, 1.5f, true, 0.60},
                                Classroom{1280, 720, 1.5f, true, 0.60}}) {
    const PaneRequest request{room.width, room.height, lineHeight(room.ui_scale), true, room.presentation, {}};
    const PaneBox view = layoutPanes(PaneFractions{}, request).view;
    ViewState look = state.view;
    look.caption = UiSettings{}.caption;  // the app's default
    look.text_scale = room.ui_scale * (room.presentation ? kPresentationTextScale : 1.0f);
    const Scene scene = frameScene(*state.open.results, look);
    const Eigen::Vector2f viewport(view.width, view.height);
    const GlyphAtlas font =
        GlyphAtlas::fromFontFile(*font_file, captionPixels(scene.caption_px, scene.caption.size(), view.height));
    const CaptionLayout caption = layoutCaption(scene.caption, font, viewport, scene.caption_corner);
    const double covered = (caption.hi - caption.lo).prod();
    const double uncovered = (view.width * view.height - covered) / (room.width * room.height);
    std::printf("%gx%g x%g%s: the view %gx%g px, the caption %gx%g px; uncovered %.1f %% of the screen\n", room.width,
                room.height, room.ui_scale, room.presentation ? " presentation" : "", view.width, view.height,
                caption.hi.x() - caption.lo.x(), caption.hi.y() - caption.lo.y(), 100.0 * uncovered);
    EXPECT_GE(uncovered, room.goal) << room.width << "x" << room.height << " x" << room.ui_scale;
    EXPECT_EQ(caption.lines.size(), 1u) << "the compact caption fits on one line";
  }
}

}  // namespace
}  // namespace kinelab::test
