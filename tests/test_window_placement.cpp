// Where the window opens: within the work area of the monitor it was last on (else the
// primary), decorations included, at its old place when that still fits, else centred.
#include <gtest/gtest.h>

#include "window_placement.hpp"

namespace kinelab {
namespace {

const WindowFrame kFrame{2, 30, 2, 2};  // a title bar and thin borders

/// True when the content with its decorations lies inside `area`.
bool inside(const ScreenRect& place, const ScreenRect& area) {
  return place.x - kFrame.left >= area.x && place.y - kFrame.top >= area.y &&
         place.x + place.width + kFrame.right <= area.x + area.width &&
         place.y + place.height + kFrame.bottom <= area.y + area.height;
}

TEST(WindowPlacement, AWindowRememberedAt1920x1080OpensWithinA1280x720Projector) {
  const std::vector<MonitorArea> projector{{"VGA-1", {0, 0, 1280, 720}}};
  for (const RememberedWindow& remembered :
       {RememberedWindow{1920, 1080, 0, 0, "eDP-1"}, RememberedWindow{1920, 1080, std::nullopt, std::nullopt, ""},
        RememberedWindow{1600, 900, 300, 200, "VGA-1"}}) {
    const ScreenRect place = placeWindow(remembered, projector, kFrame);
    EXPECT_TRUE(inside(place, projector[0].work_area))
        << place.x << ", " << place.y << " " << place.width << "x" << place.height;
    EXPECT_EQ(place.width, 1280 - 4);
    EXPECT_EQ(place.height, 720 - 32);
  }
}

TEST(WindowPlacement, ItReopensOnTheMonitorItWasOnWhenThatMonitorIsThere) {
  // The primary (a laptop) at the origin, a projector to its right, with a task bar at its top.
  const std::vector<MonitorArea> two{{"eDP-1", {0, 0, 1920, 1080}}, {"HDMI-1", {1920, 32, 1280, 688}}};
  const ScreenRect there = placeWindow({1000, 600, 2000, 100, "HDMI-1"}, two, kFrame);
  EXPECT_EQ(there, (ScreenRect{2000, 100, 1000, 600})) << "it fits where it was: it stays";
  EXPECT_EQ(monitorUnder(there, two), 1);
  const ScreenRect moved = placeWindow({1000, 600, 3100, 600, "HDMI-1"}, two, kFrame);
  EXPECT_TRUE(inside(moved, two[1].work_area)) << "hanging off the projector: centred on it";
  const ScreenRect gone = placeWindow({1000, 600, 2000, 100, "DP-3"}, two, kFrame);
  EXPECT_TRUE(inside(gone, two[0].work_area)) << "its monitor is gone: on the primary";
  EXPECT_EQ(gone.x, (1920 - 1004) / 2 + 2);
}

TEST(WindowPlacement, WithoutMonitorsTheRememberedSizeStands) {
  EXPECT_EQ(placeWindow({1600, 900, 10, 10, "x"}, {}, kFrame), (ScreenRect{0, 0, 1600, 900}));
  EXPECT_EQ(monitorUnder({5000, 5000, 10, 10}, {{"a", {0, 0, 100, 100}}}), -1);
}

}  // namespace
}  // namespace kinelab
