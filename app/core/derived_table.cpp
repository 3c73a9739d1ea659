// Deriving the Robot panel's D-H table for a robot described otherwise.
#include "derived_table.hpp"

#include <stdexcept>

namespace kinelab {

std::optional<DerivedTable> deriveTable(const Robot& robot) {
  if (robot.dh()) return std::nullopt;
  DerivedTable table;
  table.origin = robot.source().starts_with("URDF ")          ? "derived from URDF"
                 : robot.primary() == DescriptionKind::Screws ? "derived from the screw axes"
                                                              : "derived from the elementary transforms";
  try {
    table.derived = derivedDhRobot(robot, DhConvention::Standard);
    table.difference = largestFkDifference(robot, table.derived->robot);
  } catch (const std::invalid_argument& e) {  // a derived number outside its range (a far common normal)
    table.derived.reset();
    table.error = e.what();
  }
  return table;
}

}  // namespace kinelab
