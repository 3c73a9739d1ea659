// The LaTeX commands the typesetter reads, in one table: each command's atom kind and what it
// shows (a Greek letter, a function's name, an operator's sign, a space's width).
#pragma once

#include <optional>
#include <string_view>

#include "math_node.hpp"

namespace kinelab::typeset {

struct MathCommand {
  std::string_view name;  ///< without the backslash: "theta", "cos", "times", ","
  NodeKind kind;          ///< Symbol, Function, Operator, Punct or Space
  std::string_view text;  ///< UTF-8 shown (a space's is empty)
  float width_em = 0.0f;  ///< a space's width
};

/// The command called `name`, if it is one of the atoms (not a construction such as \frac).
std::optional<MathCommand> mathCommand(std::string_view name);

}  // namespace kinelab::typeset
