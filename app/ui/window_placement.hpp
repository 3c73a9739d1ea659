// Where the app's window opens: on the monitor it was last on when that monitor is there (else
// the primary), never larger than that monitor's work area (the screen less its task bars), and
// wholly on it, decorations included. A window remembered at 1920x1080 opens within a 1280x720
// projector. Plain arithmetic over the monitors GLFW reports, testable without a display.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace kinelab {

/// A rectangle in the desktop's screen coordinates (GLFW's: y down, the primary monitor at 0, 0).
struct ScreenRect {
  int x = 0, y = 0, width = 0, height = 0;
  bool operator==(const ScreenRect&) const = default;
};

struct MonitorArea {
  std::string name;
  ScreenRect work_area;
};

/// The window decorations' sizes around its content, px (GLFW's window frame size).
struct WindowFrame {
  int left = 0, top = 0, right = 0, bottom = 0;
};

/// What the settings remember of the window: its content size, and where it was.
struct RememberedWindow {
  int width = 1600, height = 900;
  std::optional<int> x, y;  ///< the content's top-left corner, when known
  std::string monitor;      ///< the monitor it was mostly on (empty: not known)
};

/// The content rectangle to open the window at. `monitors` lists the connected ones, the primary
/// first; with none (a display without monitor information), the remembered size at no place.
ScreenRect placeWindow(const RememberedWindow& remembered, const std::vector<MonitorArea>& monitors,
                       const WindowFrame& frame);

/// The monitor the window's content mostly lies on (the largest overlap), or -1 when on none.
int monitorUnder(const ScreenRect& window, const std::vector<MonitorArea>& monitors);

}  // namespace kinelab
