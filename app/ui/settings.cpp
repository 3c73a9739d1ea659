// Reading and writing the app's settings file, skipping what it cannot use.
#include "settings.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "atomic_file.hpp"
#include "number_range.hpp"

namespace kinelab {
namespace {

/// A settings file holds a few lines; anything this large is not one.
constexpr std::uintmax_t kMaxSettingsBytes = 64 * 1024;

/// The splitter fraction a settings key names, or null.
float* paneFraction(PaneFractions& panes, const std::string& key) {
  if (key == "left_panel") return &panes.left;
  if (key == "right_panel") return &panes.right;
  if (key == "plot_pane") return &panes.plots;
  return nullptr;
}

/// The shown-or-hidden flag a settings key names, or null.
bool* paneShown(PanesShown& shown, const std::string& key) {
  if (key == "left_panel_shown") return &shown.left;
  if (key == "right_panel_shown") return &shown.right;
  if (key == "plot_pane_shown") return &shown.plots;
  if (key == "derivation_shown") return &shown.derivation;
  return nullptr;
}

/// The window's side or corner a settings key names, with its range, or null.
int* windowNumber(RememberedWindow& window, const std::string& key, const NumberRange*& range) {
  range = &ranges::kWindowSide;
  if (key == "window_width") return &window.width;
  if (key == "window_height") return &window.height;
  range = &ranges::kWindowPosition;
  if (key == "window_x") return &window.x.emplace();
  if (key == "window_y") return &window.y.emplace();
  return nullptr;
}

/// A monitor name as GLFW gives it: short, printable (the file is one key per line).
bool plausibleMonitorName(const std::string& name) {
  return !name.empty() && name.size() <= 128 &&
         std::all_of(name.begin(), name.end(), [](unsigned char c) { return c >= 0x20 && c != 0x7f; });
}

const char* text(bool value) { return value ? "true" : "false"; }

/// Sets what `key` names to `value`; false (nothing changed) when either is not one this app knows.
bool applySetting(UiSettings& settings, const std::string& key, const std::string& value) {
  const std::optional<double> number = parseNumber(value);
  const bool is_bool = value == "true" || value == "false";
  const NumberRange* range = nullptr;
  RememberedWindow window = settings.window;  // windowNumber marks x or y as given: only a good value lands
  if (int* side = windowNumber(window, key, range)) {
    if (!number || !rangeProblem(*range, *number).empty()) return false;
    *side = static_cast<int>(*number);
    settings.window = window;
  } else if (float* pane = paneFraction(settings.panes, key)) {
    if (!number || *number < 0.0 || *number > 1.0) return false;
    *pane = static_cast<float>(*number);
  } else if (bool* shown = paneShown(settings.shown, key)) {
    if (!is_bool) return false;
    *shown = value == "true";
  } else if (key == "light_theme" && is_bool) {
    settings.light_theme = value == "true";
  } else if (key == "caption" && kCaptionStyleNames.parse(value)) {
    settings.caption = *kCaptionStyleNames.parse(value);
  } else if (key == "caption_corner" && kCaptionCornerNames.parse(value)) {
    settings.caption_corner = *kCaptionCornerNames.parse(value);
  } else if (key == "monitor" && plausibleMonitorName(value)) {
    settings.window.monitor = value;
  } else if (key == "ui_scale" && number && rangeProblem(ranges::kUiScale, *number).empty()) {
    settings.ui_scale = static_cast<float>(*number);
  } else {
    return false;
  }
  return true;
}

}  // namespace

std::string settingsPath() {
  if (const char* explicit_path = std::getenv("KINELAB_SETTINGS"); explicit_path && *explicit_path)
    return explicit_path;
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) return std::string(xdg) + "/kinelab/settings.ini";
  if (const char* home = std::getenv("HOME"); home && *home) return std::string(home) + "/.config/kinelab/settings.ini";
  return "kinelab-settings.ini";
}

UiSettings loadSettings(const std::string& path, std::vector<std::string>& problems) {
  UiSettings settings;
  std::error_code error;
  if (std::filesystem::file_size(path, error) > kMaxSettingsBytes && !error) {
    problems.push_back(path + ": larger than " + std::to_string(kMaxSettingsBytes / 1024) +
                       " kB, not a settings file; ignored");
    return settings;
  }
  std::ifstream in(path);
  if (!in) return settings;  // first run
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    const auto eq = line.find('=');
    auto trim = [](std::string s) {
      s.erase(0, s.find_first_not_of(" \t\r"));
      s.erase(s.find_last_not_of(" \t\r") + 1);
      return s;
    };
    const std::string where = path + ":" + std::to_string(number) + ": ";
    if (eq == std::string::npos) {
      problems.push_back(where + "expected key = value, ignored");
      continue;
    }
    const std::string key = trim(line.substr(0, eq)), value = trim(line.substr(eq + 1));
    if (!applySetting(settings, key, value))
      problems.push_back(where + key + " = '" + value + "' is not a setting this app knows, ignored");
  }
  // A place needs both coordinates of the window's corner.
  if (!settings.window.x || !settings.window.y) settings.window.x = settings.window.y = std::nullopt;
  return settings;
}

std::string settingsText(const UiSettings& settings) {
  std::ostringstream out;
  const RememberedWindow& w = settings.window;
  out << "# Kinelab settings\n"
      << "window_width = " << w.width << "\nwindow_height = " << w.height << '\n';
  if (w.x && w.y) out << "window_x = " << *w.x << "\nwindow_y = " << *w.y << '\n';
  if (plausibleMonitorName(w.monitor)) out << "monitor = " << w.monitor << '\n';
  out << "ui_scale = " << settings.ui_scale << "\nlight_theme = " << text(settings.light_theme)
      << "\nleft_panel = " << settings.panes.left << "\nright_panel = " << settings.panes.right
      << "\nplot_pane = " << settings.panes.plots << "\nleft_panel_shown = " << text(settings.shown.left)
      << "\nright_panel_shown = " << text(settings.shown.right) << "\nplot_pane_shown = " << text(settings.shown.plots)
      << "\nderivation_shown = " << text(settings.shown.derivation)
      << "\ncaption = " << kCaptionStyleNames.name(settings.caption)
      << "\ncaption_corner = " << kCaptionCornerNames.name(settings.caption_corner) << '\n';
  return out.str();
}

bool saveSettings(const UiSettings& settings, const std::string& path, std::string& problem) {
  std::error_code error;
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (!folder.empty()) std::filesystem::create_directories(folder, error);
  try {
    writeFileAtomically(path, [&](std::ostream& out) { out << settingsText(settings); });
  } catch (const std::exception& e) {
    problem = std::string("settings not saved: ") + e.what();
    return false;
  }
  return true;
}

}  // namespace kinelab
