// URDF robot descriptions (ROS): the serial chain from the root link to the tip link, read with
// tinyxml2 (which keeps line numbers). Joint origins become elementary transforms, so the robot runs
// through the same fast chain as any other. Errors name the file, the line and the element.
#pragma once

#include <string>
#include <vector>

#include "file_error.hpp"
#include "robot.hpp"

namespace kinelab {

/// How a URDF is read: where its chain ends and where its package:// meshes are found.
struct UrdfOptions {
  std::string tip;                         ///< the chain's last link; empty: the only leaf
  std::vector<std::string> package_paths;  ///< searched for package://NAME/... before $ROS_PACKAGE_PATH
};

/// Reads `path`: revolute and prismatic joints with their <limit>, continuous joints (unlimited),
/// fixed joints folded into the chain; <inertial>, <collision>, <transmission>, <gazebo> and unknown
/// elements are skipped. The chain ends at `options.tip`, or else at the only leaf link. Each
/// link's <visual> elements (meshes and box, cylinder and sphere primitives, with origin, scale and
/// material colour) are drawn on the body that carries the link; links off the chain hang from
/// the chain link they branch from, their own joints at zero.
/// Throws FileError ("arm.urdf:14: joint 'elbow': ...") for malformed XML, a missing parent or
/// child, two roots, a loop, several leaves (listed) without a tip, an unknown tip, a mimic,
/// floating or planar joint, an unknown joint type, a zero axis, reversed limits, a non-number
/// (NaN too) in an origin, or a mesh that cannot be found (with the places searched).
Robot loadUrdfFile(const std::string& path, const UrdfOptions& options = {});
Robot parseUrdf(const std::string& text, const std::string& file, const UrdfOptions& options = {});

/// True for a path that names a URDF file (by its extension, .urdf).
bool isUrdfPath(const std::string& path);

}  // namespace kinelab
