// The app's remembered settings (window size, UI scale, theme) in a small key = value file. A
// missing or corrupt file never stops the app: unknown or bad lines are skipped and reported.
#pragma once

#include <string>

#include "pane_layout.hpp"
#include <vector>

namespace kinelab {

struct UiSettings {
  int window_width = 1600;
  int window_height = 900;
  float ui_scale = 1.0f;    ///< font and widget scale, 0.5 .. 3
  bool light_theme = true;  ///< for projectors
  PaneFractions panes;      ///< where the splitters were left
};

/// $KINELAB_SETTINGS, else $XDG_CONFIG_HOME/kinelab/settings.ini, else ~/.config/kinelab/settings.ini.
std::string settingsPath();

/// Reads `path`; `problems` gets one line per skipped line ("settings.ini:3: ui_scale 'x' is not a number").
UiSettings loadSettings(const std::string& path, std::vector<std::string>& problems);
/// Writes `path` (creating its folder); returns false with `problem` set when it cannot.
bool saveSettings(const UiSettings& settings, const std::string& path, std::string& problem);

}  // namespace kinelab
