// The command-line front end's kinematics commands: fk, ik, jacobian, presets and the default demo.
#pragma once

#include <ostream>

#include "command_line.hpp"
#include "numerical_ik.hpp"
#include "robot.hpp"
#include "scara_ik.hpp"
#include "spherical_wrist_ik.hpp"

namespace kinelab {

/// `kinelab ik ROBOT x y z [orientation] ...` read and checked, not yet solved.
struct IkRequest {
  explicit IkRequest(Robot robot_) : robot(std::move(robot_)) {}
  Robot robot;
  std::optional<ScaraGeometry> scara;  ///< the closed form's geometry, for SCARA-shaped robots
  std::string not_scara;               ///< why not, otherwise
  std::optional<SphericalWristGeometry>
      wrist;  ///< the closed form's geometry, for spherical-wrist arms (puma560, stanford)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< m, base frame
  std::vector<double> orientation;  ///< rad: the tool angle (SCARA) or roll, pitch, yaw; may be empty
  int max_iterations = NumericalIkOptions{}.max_iterations;
  bool numerical = false;  ///< the numerical solver (asked for, or no closed form for this target)
  bool json = false;
};
IkRequest parseIkRequest(const CommandLine& line);

/// Each returns the process exit status: 0 done, 1 no solution (ik), 2 usage error (thrown).
int runFk(const CommandLine& line, std::ostream& out);
int runIk(const CommandLine& line, std::ostream& out, std::ostream& err);
int runJacobian(const CommandLine& line, std::ostream& out);
int runPresets(const CommandLine& line, std::ostream& out);
/// `kinelab demo`: pose, Jacobian and IK of the default robot at a default q, as text.
int runDemo(const CommandLine& line, std::ostream& out);

/// The help text of fk, jacobian, ik, presets, demo (`kinelab help COMMAND`), or null for another command.
const char* kinematicsCommandHelp(const std::string& command);

}  // namespace kinelab
