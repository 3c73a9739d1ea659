// The interactive app's two entry points: a GLFW window (`kinelab` with a display, or
// `kinelab gui`), and the same frame code headless for `kinelab render --ui`.
#pragma once

#include <optional>
#include <ostream>
#include <string>

#include "command_line.hpp"
#include "headless_platform.hpp"
#include "render_request.hpp"
#include "scene_file.hpp"

namespace kinelab {

/// kinelab gui [SCENE|ROBOT] [--frames N] [--state FILE] [--screenshot FILE] [--ui-scale S], checked.
struct GuiRequest {
  std::string subject = kDefaultScene;
  std::optional<float> ui_scale;  ///< over the saved settings
  long max_frames = 0;            ///< stop after this many frames (for tests); 0: when closed
  std::string state;              ///< write what the app shows on exit (JSON) here
  std::string screenshot;         ///< the last frame as PNG here
};
GuiRequest parseGuiRequest(const CommandLine& line);
/// Opens the window for `kinelab gui ...`. Returns the exit status.
int runGui(const CommandLine& line, std::ostream& out);

/// `kinelab render SCENE --ui --bench N [--edit dh|gain]`: N app frames at the request's size,
/// headless; with --edit every frame also changes a D-H length or the CLIK gain, as a user dragging
/// it would, so each frame re-runs FK, the workspace and the whole CLIK run. Prints the frame times.
int benchUi(const RenderRequest& request, const std::string& edit, std::ostream& out);

/// The app's frame (panels and all) for `request`, headless, in the context of `headless`.
Image renderUiStill(const RenderRequest& request, HeadlessPlatform& headless, float ui_scale);

}  // namespace kinelab
