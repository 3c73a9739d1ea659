// The window's place on the screens: its monitor, its size clamped to that work area, its position on it.
#include "window_placement.hpp"

#include <algorithm>

namespace kinelab {
namespace {

long overlap(const ScreenRect& a, const ScreenRect& b) {
  const long w = std::min(a.x + a.width, b.x + b.width) - std::max(a.x, b.x);
  const long h = std::min(a.y + a.height, b.y + b.height) - std::max(a.y, b.y);
  return w > 0 && h > 0 ? w * h : 0;
}

/// True when the window with its decorations at `place` lies wholly inside `area`.
bool fitsIn(const ScreenRect& place, const WindowFrame& frame, const ScreenRect& area) {
  return place.x - frame.left >= area.x && place.y - frame.top >= area.y &&
         place.x + place.width + frame.right <= area.x + area.width &&
         place.y + place.height + frame.bottom <= area.y + area.height;
}

}  // namespace

ScreenRect placeWindow(const RememberedWindow& remembered, const std::vector<MonitorArea>& monitors,
                       const WindowFrame& frame) {
  if (monitors.empty()) return {0, 0, remembered.width, remembered.height};
  const auto named = std::find_if(monitors.begin(), monitors.end(),
                                  [&](const MonitorArea& m) { return m.name == remembered.monitor; });
  const ScreenRect& area =
      (remembered.monitor.empty() || named == monitors.end() ? monitors.front() : *named).work_area;
  ScreenRect place;
  place.width = std::clamp(remembered.width, 1, std::max(area.width - frame.left - frame.right, 1));
  place.height = std::clamp(remembered.height, 1, std::max(area.height - frame.top - frame.bottom, 1));
  if (remembered.x && remembered.y) {
    place.x = *remembered.x;
    place.y = *remembered.y;
    if (fitsIn(place, frame, area)) return place;
  }
  // Centred in the work area, decorations included.
  const int outer_width = place.width + frame.left + frame.right;
  const int outer_height = place.height + frame.top + frame.bottom;
  place.x = area.x + std::max(area.width - outer_width, 0) / 2 + frame.left;
  place.y = area.y + std::max(area.height - outer_height, 0) / 2 + frame.top;
  return place;
}

int monitorUnder(const ScreenRect& window, const std::vector<MonitorArea>& monitors) {
  int best = -1;
  long most = 0;
  for (std::size_t i = 0; i < monitors.size(); ++i) {
    const long shared = overlap(window, monitors[i].work_area);
    if (shared > most) {
      most = shared;
      best = static_cast<int>(i);
    }
  }
  return best;
}

}  // namespace kinelab
