// The app's keys and mouse, in one table: the keys overlay (F1 or ?) lists it, and the README
// lists the same lines (a test keeps them in step).
#pragma once

#include <array>

namespace kinelab {

struct KeyHelp {
  const char* keys;
  const char* what;
};

inline constexpr std::array<KeyHelp, 24> kKeyHelp{{
    {"F1 or ?", "show or hide this list of keys"},
    {"F2", "hide or show the left panel (robot, jog, pose)"},
    {"F3", "hide or show the right panel (CLIK, path, view)"},
    {"F4", "hide or show the plots"},
    {"F5", "show or hide the derivation beside the 3-D view"},
    {"F11", "presentation mode: no panels, large text (Esc leaves it)"},
    {"1 2 3 4", "orbit, top, side and front view"},
    {"Space", "play or pause the run"},
    {"P", "screenshot of the window"},
    {"C", "the caption: one line, or all of it"},
    {"D", "the D-H construction in the 3-D view, on or off"},
    {"PageDown, PageUp", "a lesson's next and previous step, else the construction's row (a clicker; the arrows too)"},
    {"B", "a lesson: the screen blank, or back (Esc too)"},
    {"M", "the construction: standard, modified, or both side by side"},
    {"Ctrl+Z, Ctrl+Shift+Z", "undo, redo an edit of the robot, the path or CLIK"},
    {"Ctrl+Q", "quit"},
    {"left drag", "orbit the camera (a fixed view: move a waypoint)"},
    {"right or middle drag", "pan the camera"},
    {"wheel", "zoom the camera"},
    {"Shift+click", "add a waypoint (top, side and front view)"},
    {"click a joint", "its transform A_i in the derivation (F5)"},
    {"click a number", "type a value (Enter keeps it, Esc leaves it)"},
    {"drag a slider", "change a joint or a setting continuously"},
    {"double-click a plot", "fit its axes to the data"},
}};

}  // namespace kinelab
