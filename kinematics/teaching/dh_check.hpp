// A student's D-H table checked against the robot it describes. Correct means the same tool pose
// at every q, whatever free choices the table made; otherwise the first frame that no valid
// choice of the robot's would give is named, with the parameter of that row that is wrong and why.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "name_table.hpp"
#include "robot.hpp"

namespace kinelab {

/// What a wrong table got wrong: a row's a, alpha, d, theta (a constant of a prismatic row) or
/// offset (the joint variable's constant: theta of a revolute row, d of a prismatic one), a
/// joint's type or direction, the base or the tool.
enum class DhCheckParameter { A, Alpha, D, Theta, Offset, Type, Direction, Base, Tool };
inline constexpr NameTable<DhCheckParameter, 9> kDhCheckParameterNames{{{{DhCheckParameter::A, "a"},
                                                                         {DhCheckParameter::Alpha, "alpha"},
                                                                         {DhCheckParameter::D, "d"},
                                                                         {DhCheckParameter::Theta, "theta"},
                                                                         {DhCheckParameter::Offset, "offset"},
                                                                         {DhCheckParameter::Type, "type"},
                                                                         {DhCheckParameter::Direction, "direction"},
                                                                         {DhCheckParameter::Base, "base"},
                                                                         {DhCheckParameter::Tool, "tool"}}}};

/// A student's robot file: a D-H table, and whether it gave a base and a tool (a part it leaves
/// out is the robot's own frame 0 and flange).
struct StudentTable {
  Robot robot;
  bool has_base = false;
  bool has_tool = false;
};

struct DhCheckResult {
  bool correct = false;
  bool equivalent_but_different = false;  ///< correct, with other free choices than the robot's table
  std::optional<int> first_wrong_row;     ///< 0 the base, 1..n the rows, n+1 the tool; none when correct
  std::optional<DhCheckParameter> parameter;
  std::string message;    ///< the sentence the app shows
  std::string reference;  ///< which table of the robot's it was checked against
  /// The student's table as checked (the robot's frame 0 and tool where the file gives none), for
  /// drawing its frames over the robot's; none where the rows do not match the joints.
  std::shared_ptr<const Robot> checked;
};

/// Checks `student` against `robot` (any description: its own table in the student's convention,
/// else its table in the other convention moved over, else one derived by common normals). Poses
/// are compared at 1000 configurations within the robot's limits (seeded) to 1e-9.
/// Throws std::invalid_argument when the student's robot has no D-H table.
DhCheckResult checkDhTable(const StudentTable& student, const Robot& robot);

}  // namespace kinelab
