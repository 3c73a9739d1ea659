// `kinelab gui`'s options.
#include "gui_command.hpp"

#include "robot_argument.hpp"

namespace kinelab {

const std::vector<std::string>& guiValuedOptions() {
  static const std::vector<std::string> names = withUrdfOptions({"frames", "state", "screenshot", "places", "ui-scale"});
  return names;
}

GuiRequest parseGuiRequest(const CommandLine& line) {
  std::vector<std::string> allowed = guiValuedOptions();
  allowed.push_back("fullscreen");
  line.allowOnly(allowed);
  if (line.positional.size() > 1) throw UsageError("'gui' takes at most one SCENE or ROBOT");
  GuiRequest request;
  if (!line.positional.empty()) request.subject = line.positional[0];
  request.urdf = urdfOptions(line);
  if (line.options.count("ui-scale")) request.ui_scale = static_cast<float>(line.numberOption("ui-scale", 1.0, ranges::kUiScale));
  request.max_frames = line.countOption("frames", 0, ranges::kWindowFrames);
  request.state = line.textOption("state");
  request.screenshot = line.textOption("screenshot");
  request.places = line.textOption("places");
  request.fullscreen = line.flag("fullscreen");
  return request;
}

int runGuiCommand(const CommandLine& line, std::ostream& out) { return runGui(parseGuiRequest(line), out); }

}  // namespace kinelab
