// `kinelab gui`'s options.
#include "gui_command.hpp"

#include "robot_argument.hpp"

namespace kinelab {

const std::vector<std::string>& guiValuedOptions() {
  static const std::vector<std::string> names =
      withUrdfOptions({"frames", "state", "screenshot", "places", "ui-scale"});
  return names;
}

namespace {
/// `kinelab help gui`, kept beside the options it describes (a CLI test checks it names every one).
constexpr const char* kGuiHelp =
    R"(kinelab gui [SCENE|ROBOT|LESSON] [--ui-scale S] [--fullscreen] [--exercise] [--frames N] [--state FILE]
                         [--screenshot FILE] [--places FILE]
  The interactive app in a window (needs a display): Robot (presets, the D-H table live), Jog
  (sliders, Cartesian IK with its branches), Pose & Jacobian, CLIK (method, gains, tasks, null
  space, obstacles; re-runs on every change), Path, Workspace & view, and the plots with the time
  scrubber. Mouse: left drag orbits, right drag pans, wheel zooms; on a plot the wheel zooms time
  (Shift: y), right drag pans, Ctrl+drag zooms to a box, double-click fits, a legend entry hides
  its series. Keys: 1-4 views (3-D, top, side, front), space play/pause, P screenshot, F11
  presentation mode (Esc leaves it). The splitters between the panes drag; window size, UI scale
  and the splitters are remembered in ~/.config/kinelab/settings.ini (KINELAB_SETTINGS overrides).
  A LESSON (a built-in lesson's name, or a lesson file: assets/lessons/README.md) opens in
  presentation mode at its first step: PageDown and PageUp (a clicker) and the arrows step it, B
  blanks the screen, and each step stays live to jog, edit and play.
  --fullscreen  start in presentation mode: no panels, a large caption, a plot strip.
  --exercise  start in an exercise: the robot's D-H table, construction and derivation hidden until
              "show the answer"; the student types a table (or gives a file) and "check" answers.
  --frames N  quit after N frames; --state FILE  write what it shows on exit (JSON, for tests);
  --screenshot FILE  the last frame as PNG; --places FILE  keep where each driven item was drawn.
  --tip LINK  a URDF ROBOT's chain ends at LINK;  --package-path DIR[:DIR]  where to find its package:// meshes.
)";
}  // namespace

GuiRequest parseGuiRequest(const CommandLine& line) {
  std::vector<std::string> allowed = guiValuedOptions();
  allowed.push_back("fullscreen");
  allowed.push_back("exercise");
  line.allowOnly(allowed);
  if (line.positional.size() > 1) throw UsageError("'gui' takes at most one SCENE, ROBOT or LESSON");
  GuiRequest request;
  if (!line.positional.empty()) request.subject = line.positional[0];
  request.urdf = urdfOptions(line);
  if (line.options.count("ui-scale"))
    request.ui_scale = static_cast<float>(line.numberOption("ui-scale", 1.0, ranges::kUiScale));
  request.max_frames = line.countOption("frames", 0, ranges::kWindowFrames);
  request.state = line.textOption("state");
  request.screenshot = line.textOption("screenshot");
  request.places = line.textOption("places");
  request.fullscreen = line.flag("fullscreen");
  request.exercise = line.flag("exercise");
  return request;
}

int runGuiCommand(const CommandLine& line, std::ostream& out) { return runGui(parseGuiRequest(line), out); }

const char* guiCommandHelp(const std::string& command) {
  if (command == "gui") return kGuiHelp;
  return nullptr;
}

}  // namespace kinelab
