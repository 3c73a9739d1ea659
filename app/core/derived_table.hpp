// The D-H table the Robot panel shows beside the elementary transforms of a robot that has none
// (a URDF, an ETS or a screw description): derived by common normals, with the free choices made
// and the largest FK difference from the robot itself, so that a class sees how close it is.
#pragma once

#include <optional>
#include <string>

#include "description_conversion.hpp"
#include "fk_comparison.hpp"
#include "robot.hpp"

namespace kinelab {

struct DerivedTable {
  std::optional<DerivedRobot> derived;  ///< none when the derivation failed (`error` says why)
  FkDifference difference;
  std::string error;
  /// "derived from URDF" (or from the elementary transforms, the screw axes).
  std::string origin;
};

/// The table for `robot` (standard convention), or none for a robot with a table of its own.
/// Derivation and 1000 FK comparisons take about a millisecond: part of the results, off the frame.
std::optional<DerivedTable> deriveTable(const Robot& robot);

}  // namespace kinelab
