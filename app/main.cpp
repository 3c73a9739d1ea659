// kinelab: the command-line front end. Every error ends as one line on stderr and a non-zero exit.
#include <exception>
#include <iostream>
#include <map>
#include <string>

#include "atomic_file.hpp"
#include "command_line.hpp"
#include "commands.hpp"
#include "file_error.hpp"
#include "text_report.hpp"

namespace {

const char* const kUsage = R"(kinelab - robot-arm kinematics for teaching

Usage:
  kinelab                          the app on the default scene (seed SCARA, its path, CLIK) in a window;
                                   without a display, its screenshot kinelab-seed-inverse-ik-start.png
  kinelab gui [SCENE|ROBOT]        the app in a window
  kinelab demo                     pose, Jacobian and IK of the seed SCARA as text
  kinelab fk ROBOT q...            forward kinematics: tool pose and its orientations
  kinelab ik ROBOT x y z [orient]  inverse kinematics of a tool position (and orientation)
  kinelab jacobian ROBOT q...      geometric and analytical Jacobians, singular values, manipulability
  kinelab presets                  the built-in robots and their sources
  kinelab clik SCENE [-o log.csv]  closed-loop IK along a scene's path; summary and a CSV log
  kinelab workspace ROBOT|SCENE -o cloud.ply|cloud.csv   sample the reachable workspace
  kinelab scenes                   the built-in scenes
  kinelab render SCENE|ROBOT -o out.png   a headless screenshot (EGL, no display needed)
  kinelab plot SCENE -o plot.png|plot.svg  the CLIK run's plots alone, for handouts
  kinelab convert ROBOT -o out.yaml|out.urdf  the robot as a D-H table (derived), ETS, screws or URDF
  kinelab help COMMAND             help on one command (also: kinelab COMMAND --help)
  kinelab help ranges              the range of every number Kinelab takes (files, options, the app)

ROBOT is a preset name (seed-scara, planar-2r, puma560, stanford, panda), a robot file path or a
URDF file (*.urdf; --tip LINK ends its chain, --package-path DIR[:DIR] finds package:// meshes).
Joint values are SI (rad, m) unless --deg is given (then revolute joints in degrees).
--json prints one JSON object for scripts (SI units, matrices as arrays of rows).
)";

const std::map<std::string, std::string> kCommandHelp{
    {"fk", R"(kinelab fk ROBOT q1 ... qn [--deg] [--json] [--frames]
  Tool pose base_T_tool at the joint values: the 4x4 matrix, position, ZYZ Euler angles,
  roll-pitch-yaw, axis-angle and quaternion, each with its representation singularity explained.
  --frames  also every link frame (frame 0 = base).
  Example: kinelab fk seed-scara 0 0 0.5 0
)"},
    {"ik", R"(kinelab ik ROBOT x y z [orientation] [--deg] [--json] [--numerical] [--max-iter N]
  Joint values that put the tool at (x, y, z) m in the base frame.
  SCARA-shaped robots (R R P R, vertical axes): orientation is the tool angle phi about z; the
  closed form lists every solution (both elbows, each wrapping of the angles within the limits),
  each marked within or outside the joint limits. Other robots: orientation is roll pitch yaw
  (R = Rz(yaw) Ry(pitch) Rx(roll)); numerical damped least squares within the joint limits.
  Without an orientation only the position is solved.
  --numerical  use the numerical solver on a SCARA too.   --max-iter N  iteration cap (default 1000, 1 to 100000).
  Exits with status 1 and the reason when there is no solution within the joint limits.
  Example: kinelab ik seed-scara 0.6 0.5 0.5 --json
)"},
    {"jacobian", R"(kinelab jacobian ROBOT q1 ... qn [--deg] [--json]
  Geometric Jacobian in the base and the tool frame, analytical Jacobians for ZYZ and roll-pitch-yaw
  (or why they are undefined), singular values, rank, condition number, manipulability, and the
  velocity ellipsoid of the position part.
  Example: kinelab jacobian puma560 0 45 -90 0 30 0 --deg
)"},
    {"convert", R"(kinelab convert ROBOT -o OUT.yaml [--as dh|ets|screws] [--dh standard|modified] | -o OUT.urdf
               [--tip LINK] [--package-path DIR[:DIR]]
  Writes the robot in another description, with the same tool pose at every q and its meshes
  re-expressed so that the picture stays the same.
  OUT.yaml  a robot file. --as dh (the default) derives a D-H table from the joint axes by the
            common-normal construction when the robot has none (a URDF, ETS or screws); where
            parallel, meeting or coincident axes leave a choice, it is made and written as a
            comment. --dh picks the convention (default: the robot's own, else standard).
            --as ets or screws writes the elementary transforms or the screw axes.
  OUT.urdf  a URDF with one link per body and the joint origins at q = 0, which check_urdf accepts.
  The file is read back and the largest FK difference over 1000 random configurations printed.
  Example: kinelab convert tests/data/ur5-like.urdf -o ur5.yaml --dh modified
)"},
    {"presets", "kinelab presets [--json]\n  The built-in robots (assets/robots/*.yaml) and where their numbers come from.\n"},
    {"clik", R"(kinelab clik SCENE [-o log.csv] [--method M] [--gain K] [--dt S] [--k0 K0] [--json]
  Runs closed-loop inverse kinematics along the scene's path with Euler steps of dt and prints a
  summary: maximum and RMS position error after the initial transient, final error, joint-limit
  violations (time and joint), warnings (singular or far-off start), and the time taken.
  -o FILE   the log as CSV, one row per step: t, joint values and rates, desired and actual pose,
            err_x.., err_norm, manipulability (and clearance with obstacles).
  --method  pseudo-inverse | damped-least-squares | transpose | seed     --gain K  every component
  --dt S    Euler step; the run takes at most 1,000,000 steps, and K dt must stay below 2
  Exits with status 1 when the run diverged or stopped.
  Example: kinelab clik seed-inverse-ik-start -o log.csv
)"},
    {"workspace", R"(kinelab workspace ROBOT|SCENE [-n N | --grid a,b,..] -o FILE.ply|FILE.csv [--manipulability] [--nearest-limit] [--seed S]
  Samples the reachable workspace within the joint limits: N seeded random configurations (default
  100000, at most 50,000,000 and 350,000,000 joint evaluations: N x joints, x 8 with
  --manipulability) or a regular grid with one count per joint, and writes the tool points as
  binary PLY or CSV (at most 10,000,000 points). Joints that only turn the tool (their axis
  passes through the tool point) are held at the centre of their ranges: orientation does not
  change reach. Prints the bounding box and, for a SCARA, the radial range in the base plane.
  Example: kinelab workspace seed-scara --grid 100,100,20 -o scara.ply
)"},
    {"render", R"(kinelab render SCENE|ROBOT -o out.png|--video out.mp4 [--size 1280x720] [--time T] [--camera orbit|top|side|front]
               [--projection perspective|orthographic] [--azimuth DEG] [--elevation DEG] [--distance M] [--target x,y,z]
               [--q q1,q2,..] [--deg] [--show ITEMS] [--hide ITEMS] [--cloud-colour C] [--cloud-style S]
               [--samples N] [--point-size PX] [--cloud-opacity A] [--frames N] [--bench N] [--msaa 1|2|4]
  Renders the scene through EGL with no display or window system (Mesa's surfaceless platform).
  A scene shows its CLIK run at --time (default: the scene's display time): the arm, the desired
  path (infeasible stretches in orange), the actual tool trace up to that time, waypoints, obstacles.
  A ROBOT shows the arm at --q (default: 0 within the limits).
  --camera    orbit (perspective, --azimuth/--elevation/--distance/--target) or the fixed views top (XY),
              side (XZ), front (YZ), orthographic unless --projection says otherwise.
  --show/--hide  comma lists of: link-frames, base-frame, tool-frame, labels, grid, axes, meshes,
              workspace, path, waypoints, trace, obstacles, ellipsoid.
  --cloud-colour height | manipulability | nearest-limit;  --cloud-style points | boundary | surface;
  --samples N workspace samples (default 100000).  --cloud-opacity A  0.05 to 1: the arm shows through.
  --size      each side 16 to 3840 px, at most 3840x2160 pixels in all.
  --frames N  an image sequence out_0000.png .. over the whole run (e.g. for ffmpeg or a GIF).
  --video FILE.mp4 [--fps 30] [--speed 1]  the run as an H.264 video instead (libx264): frame k
              shows t = k x speed / fps; progress on stderr; even --size sides.
  --bench N   render N frames and print mean, median and worst frame time instead of writing images.
              Frames and bench frames: at most 500, and 150,000,000 pixels over all of them.
  --ui        the interactive app's whole frame, panels and plots included (--ui-scale S,
              --fullscreen for presentation mode); --dark the dark theme; with
              --bench N the app's frame times, and --edit dh|gain changes a D-H length or the gain
              every frame (each frame then re-runs FK, the workspace and the whole CLIK run).
  --timing    print when the run, EGL and shaders were ready and the frame drawn (stderr).
  Example: kinelab render seed-inverse -o seed.png --camera top --show workspace
)"},
    {"plot", R"(kinelab plot SCENE -o plot.png|plot.svg [--series a,b,..] [--size 1280x480] [--log] [--from T]
             [--ui-scale S] [--dark]
  Runs the scene's CLIK and draws the same plot as the app's plot pane, headless: PNG through EGL,
  SVG directly (no GL needed). Ticks on 1-2-5 steps or log decades, axis titles with units (lengths
  under 0.1 m in mm, revolute joints in deg), a legend, joint limits as bands, and the reason when
  the run diverged, stopped or left its limits.
  --series  log columns (default err_norm): joints (q1 ..), rates (q1_dot ..), err_x, err_y, err_z,
            err_norm, x, y, z (and x_d ..), roll, pitch, yaw, manipulability, clearance; at most two
            units in one plot (one axis left, one right).
  --log     logarithmic y axes.   --from T  fit the axes to the data after T s (the start-up transient).
  Example: kinelab plot seed-inverse --series q1,q2,d3,q4 -o joints.png
)"},
    {"gui", R"(kinelab gui [SCENE|ROBOT] [--ui-scale S] [--fullscreen] [--frames N] [--state FILE] [--screenshot FILE]
                         [--places FILE]
  The interactive app in a window (needs a display): Robot (presets, the D-H table live), Jog
  (sliders, Cartesian IK with its branches), Pose & Jacobian, CLIK (method, gains, tasks, null
  space, obstacles; re-runs on every change), Path, Workspace & view, and the plots with the time
  scrubber. Mouse: left drag orbits, right drag pans, wheel zooms; on a plot the wheel zooms time
  (Shift: y), right drag pans, Ctrl+drag zooms to a box, double-click fits, a legend entry hides
  its series. Keys: 1-4 views (3-D, top, side, front), space play/pause, P screenshot, F11
  presentation mode (Esc leaves it). The splitters between the panes drag; window size, UI scale
  and the splitters are remembered in ~/.config/kinelab/settings.ini (KINELAB_SETTINGS overrides).
  --fullscreen  start in presentation mode: no panels, a large caption, a plot strip.
  --frames N  quit after N frames; --state FILE  write what it shows on exit (JSON, for tests);
  --screenshot FILE  the last frame as PNG; --places FILE  keep where each driven item was drawn.
)"},
    {"scenes", "kinelab scenes\n  The built-in scenes (assets/scenes/*.yaml).\n"},
    {"demo", "kinelab demo\n  Pose, Jacobian and every IK solution of the seed SCARA at a default configuration.\n"},
};

int printHelp(const std::string& command) {
  if (command.empty()) {
    std::cout << kUsage;
    return 0;
  }
  if (command == "ranges") {
    std::cout << kinelab::rangesTable();
    return 0;
  }
  const auto it = kCommandHelp.find(command);
  if (it == kCommandHelp.end()) {
    std::cerr << "kinelab: no command '" << command << "' (try kinelab --help)\n";
    return 2;
  }
  std::cout << it->second;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace kinelab;
  reportFileSizeLimitAsAnError();
  CommandLine line;
  try {
    line = parseCommandLine(argc, argv, valuedOptions(argc > 1 ? argv[1] : ""));
    if (line.command == "help") return printHelp(line.positional.empty() ? "" : line.positional[0]);
    if (line.flag("help")) return printHelp(line.command);
    return runCommand(line, std::cout, std::cerr);
  } catch (const UsageError& e) {
    std::cerr << "kinelab: " << escapedControls(e.what()) << " (see kinelab " << (kCommandHelp.count(line.command) ? line.command + " " : "")
              << "--help)\n";
  } catch (const FileError& e) {
    std::cerr << "kinelab: " << escapedControls(e.what()) << '\n';
  } catch (const std::exception& e) {
    std::cerr << "kinelab: " << escapedControls((line.command.empty() ? "" : line.command + ": ") + e.what()) << '\n';
  }
  return 2;
}
