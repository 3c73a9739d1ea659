// URDF robot descriptions (ROS): the serial chain from the root link to the tip link, read with
// tinyxml2 (which keeps line numbers). Joint origins become elementary transforms, so the robot runs
// through the same fast chain as any other. Errors name the file, the line and the element.
#pragma once

#include <string>

#include "file_error.hpp"
#include "robot.hpp"

namespace kinelab {

/// Reads `path`: revolute and prismatic joints with their <limit>, fixed joints folded into the
/// chain; <inertial>, <collision>, <transmission>, <gazebo> and unknown elements are skipped.
/// The chain ends at the only leaf link. Throws FileError ("arm.urdf:14: joint 'elbow': ...") for
/// malformed XML, a missing parent or child, two roots, a loop, several leaves (listed), a mimic,
/// floating, planar or continuous joint, an unknown joint type, a zero axis, reversed limits or a
/// non-number (NaN too) in an origin.
Robot loadUrdfFile(const std::string& path);
Robot parseUrdf(const std::string& text, const std::string& file);

/// True for a path that names a URDF file (by its extension, .urdf).
bool isUrdfPath(const std::string& path);

}  // namespace kinelab
