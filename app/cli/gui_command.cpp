// `kinelab gui`'s options.
#include "gui_command.hpp"

namespace kinelab {

GuiRequest parseGuiRequest(const CommandLine& line) {
  line.allowOnly({"frames", "state", "screenshot", "ui-scale"});
  if (line.positional.size() > 1) throw UsageError("'gui' takes at most one SCENE or ROBOT");
  GuiRequest request;
  if (!line.positional.empty()) request.subject = line.positional[0];
  if (line.options.count("ui-scale")) request.ui_scale = static_cast<float>(line.numberOption("ui-scale", 1.0, ranges::kUiScale));
  request.max_frames = line.countOption("frames", 0, ranges::kWindowFrames);
  request.state = line.textOption("state");
  request.screenshot = line.textOption("screenshot");
  return request;
}

int runGuiCommand(const CommandLine& line, std::ostream& out) { return runGui(parseGuiRequest(line), out); }

}  // namespace kinelab
