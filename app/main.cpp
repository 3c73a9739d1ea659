// kinelab: the command-line front end. Every error ends as one line on stderr and a non-zero exit.
#include <exception>
#include <iostream>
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
  kinelab gui [SCENE|ROBOT|LESSON] the app in a window (a lesson: presented, PageDown steps it)
  kinelab demo                     pose, Jacobian and IK of the seed SCARA as text
  kinelab fk ROBOT q...            forward kinematics: tool pose and its orientations
  kinelab ik ROBOT x y z [orient]  inverse kinematics of a tool position (and orientation)
  kinelab jacobian ROBOT q...      geometric and analytical Jacobians, singular values, manipulability
  kinelab presets                  the built-in robots and their sources
  kinelab clik SCENE [-o log.csv]  closed-loop IK along a scene's path; summary and a CSV log
  kinelab workspace ROBOT|SCENE -o cloud.ply|cloud.csv   sample the reachable workspace
  kinelab scenes                   the built-in scenes
  kinelab lessons                  the built-in lessons
  kinelab lesson LESSON [--html F]  a lesson file checked, its steps listed; as one HTML file, or --slides DIR
  kinelab render SCENE|ROBOT -o out.png   a headless screenshot (EGL, no display needed)
  kinelab plot SCENE -o plot.png|plot.svg  the CLIK run's plots alone, for handouts
  kinelab convert ROBOT -o out.yaml|out.urdf  the robot as a D-H table (derived), ETS, screws or URDF
  kinelab check-dh STUDENT --against ROBOT   a student's D-H table checked: correct, or what is wrong
  kinelab help COMMAND             help on one command (also: kinelab COMMAND --help)
  kinelab help ranges              the range of every number Kinelab takes (files, options, the app)

ROBOT is a preset name (seed-scara, planar-2r, puma560, stanford, panda), a robot file path or a
URDF file (*.urdf; --tip LINK ends its chain, --package-path DIR[:DIR] finds package:// meshes).
Joint values are SI (rad, m) unless --deg is given (then revolute joints in degrees).
--json prints one JSON object for scripts (SI units, matrices as arrays of rows).
)";

int printHelp(const std::string& command) {
  if (command.empty()) {
    std::cout << kUsage;
    return 0;
  }
  if (command == "ranges") {
    std::cout << kinelab::rangesTable();
    return 0;
  }
  const char* help = kinelab::commandHelp(command);
  if (!help) {
    std::cerr << "kinelab: no command '" << command << "' (try kinelab --help)\n";
    return 2;
  }
  std::cout << help;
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
    std::cerr << "kinelab: " << escapedControls(e.what()) << " (see kinelab "
              << (commandHelp(line.command) ? line.command + " " : "") << "--help)\n";
  } catch (const FileError& e) {
    std::cerr << "kinelab: " << escapedControls(e.what()) << '\n';
  } catch (const std::exception& e) {
    std::cerr << "kinelab: " << escapedControls((line.command.empty() ? "" : line.command + ": ") + e.what()) << '\n';
  }
  return 2;
}
