// The app's remembered settings (the window's size, place and monitor, UI scale, theme, the panes)
// in a small key = value file. A
// missing or corrupt file never stops the app: unknown or bad lines are skipped and reported.
#pragma once

#include <string>

#include <vector>

#include "pane_layout.hpp"
#include "view_vocabulary.hpp"
#include "window_placement.hpp"

namespace kinelab {

struct UiSettings {
  RememberedWindow window;                       ///< placed on the screens there are at the next start (placeWindow)
  float ui_scale = 1.0f;                         ///< font and widget scale, 0.5 .. 3
  bool light_theme = true;                       ///< for projectors
  PaneFractions panes;                           ///< where the splitters were left
  PanesShown shown;                              ///< which panes are shown (F2, F3, F4)
  CaptionStyle caption = CaptionStyle::Compact;  ///< the 3-D view's caption: one line, all of it, or none
  CaptionCorner caption_corner = CaptionCorner::TopLeft;
};

/// "Reset layout": the splitters where they start, every pane shown.
inline void resetLayout(UiSettings& settings) {
  settings.panes = PaneFractions{};
  settings.shown = PanesShown{};
}

/// $KINELAB_SETTINGS, else $XDG_CONFIG_HOME/kinelab/settings.ini, else ~/.config/kinelab/settings.ini.
std::string settingsPath();

/// Reads `path`; `problems` gets one line per skipped line ("settings.ini:3: ui_scale 'x' is not a number").
UiSettings loadSettings(const std::string& path, std::vector<std::string>& problems);
/// The file's text for `settings` (what saveSettings writes; equal texts, equal settings).
std::string settingsText(const UiSettings& settings);
/// Writes `path` (creating its folder); returns false with `problem` set when it cannot.
bool saveSettings(const UiSettings& settings, const std::string& path, std::string& problem);

}  // namespace kinelab
