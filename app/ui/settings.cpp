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
    const std::optional<double> number_value = parseNumber(value);
    if (key == "light_theme" && (value == "true" || value == "false")) {
      settings.light_theme = value == "true";
    } else if ((key == "window_width" || key == "window_height") && number_value &&
               rangeProblem(ranges::kWindowSide, *number_value).empty()) {
      (key == "window_width" ? settings.window_width : settings.window_height) = static_cast<int>(*number_value);
    } else if (key == "ui_scale" && number_value && rangeProblem(ranges::kUiScale, *number_value).empty()) {
      settings.ui_scale = static_cast<float>(*number_value);
    } else if (float* pane = paneFraction(settings.panes, key);
               pane && number_value && *number_value >= 0.0 && *number_value <= 1.0) {
      *pane = static_cast<float>(*number_value);
    } else {
      problems.push_back(where + key + " = '" + value + "' is not a setting this app knows, ignored");
    }
  }
  return settings;
}

bool saveSettings(const UiSettings& settings, const std::string& path, std::string& problem) {
  std::error_code error;
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (!folder.empty()) std::filesystem::create_directories(folder, error);
  try {
    writeFileAtomically(path, [&](std::ostream& out) {
      out << "# Kinelab settings, written on exit\n"
          << "window_width = " << settings.window_width << "\nwindow_height = " << settings.window_height
          << "\nui_scale = " << settings.ui_scale << "\nlight_theme = " << (settings.light_theme ? "true" : "false")
          << "\nleft_panel = " << settings.panes.left << "\nright_panel = " << settings.panes.right
          << "\nplot_pane = " << settings.panes.plots << "\n";
    });
  } catch (const std::exception& e) {
    problem = std::string("settings not saved: ") + e.what();
    return false;
  }
  return true;
}

}  // namespace kinelab
