// The same arm's D-H tables in the standard and the modified convention side by side, and what
// differs between them said row by row: where each frame sits, a and alpha one row down, d and
// theta in their rows, and what the ends (base, tool) take up.
#pragma once

#include <string>
#include <vector>

#include "description_conversion.hpp"

namespace kinelab {

struct ConventionComparison {
  Robot standard;  ///< the robot's tables, as the construction shows them (withPrimaryDescription)
  Robot modified;
  std::vector<std::string> differences;  ///< sentences, general first, then the rows that break the pattern
};

/// The robot's table in both conventions (its own where it has one, else moved or derived by
/// `rule`), and their differences. Throws as withPrimaryDescription where no table derives.
ConventionComparison compareConventions(const Robot& robot, DhSignRule rule = DhSignRule::PositiveA);

/// What differs between a standard and a modified table of the same arm (the same joints), as
/// compareConventions says it. Throws std::invalid_argument for tables of other conventions or sizes.
std::vector<std::string> conventionDifferences(const Robot& standard, const Robot& modified);

}  // namespace kinelab
