// The interactive app's two entry points: a GLFW window (`kinelab` with a display, or
// `kinelab gui`), and the same frame code headless for `kinelab render --ui`.
#pragma once

#include <optional>
#include <ostream>
#include <string>

#include "headless_platform.hpp"
#include "render_request.hpp"
#include "scene_file.hpp"

namespace kinelab {

/// What `kinelab gui [SCENE|ROBOT] [--frames N] [--state FILE] [--screenshot FILE] [--ui-scale S]`
/// asks for (parsed and checked in cli/gui_command.hpp).
struct GuiRequest {
  std::string subject = kDefaultScene;
  UrdfOptions urdf;               ///< how URDF files are read, the first and every later one
  std::optional<float> ui_scale;  ///< over the saved settings
  long max_frames = 0;            ///< stop after this many frames (for tests); 0: when closed
  std::string state;              ///< write what the app shows on exit (JSON) here
  std::string screenshot;         ///< the last frame as PNG here
  bool fullscreen = false;        ///< start in presentation mode, filling the monitor
  bool exercise = false;          ///< start in an exercise: the robot's D-H table hidden, for the student to write
  std::string places;             ///< keep the items' places here, a line each (TestHooks::places)
};
/// Opens the window. Returns the exit status.
int runGui(const GuiRequest& request, std::ostream& out);

/// `kinelab render SCENE --ui --bench N [--edit dh|gain]`: N app frames at the request's size,
/// headless; with --edit every frame also changes a D-H length or the CLIK gain, as a user dragging
/// it would, so the worker recomputes FK, the workspace and the whole CLIK run meanwhile. Prints the
/// frame times and how many results the frames showed.
int benchUi(const RenderRequest& request, const std::string& edit, std::ostream& out);

/// The app's frame (panels and all) for `request`, headless, in the context of `headless`.
Image renderUiStill(const RenderRequest& request, HeadlessPlatform& headless, float ui_scale);

}  // namespace kinelab
