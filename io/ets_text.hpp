// The text form of one elementary transform in a robot file: "Rz(q1)", "tx(0.5)", "Rx(180)",
// "Rz(q1 + 90)". A small hand-written scanner: linear in the length, no recursion, no regex.
#pragma once

#include <optional>
#include <string>

#include "elementary_transform.hpp"

namespace kinelab {

/// One factor as written, before joint names and units are resolved.
struct EtsFactorText {
  bool rotation = false;  ///< R (rotation) or t (translation)
  Axis axis = Axis::Z;
  std::string joint;   ///< the joint variable's name; empty for a constant factor
  double value = 0.0;  ///< the constant, or the offset added to the joint (file units)
};

/// Either the factor or why the text is not one ("expected ')' at character 9"); never throws.
struct EtsParse {
  std::optional<EtsFactorText> factor;
  std::string problem;
};

/// Grammar, with spaces allowed between the parts:
///   factor := ("R" | "r" | "T" | "t") ("x" | "y" | "z") "(" argument ")"
///   argument := number | name [("+" | "-") number]       name := [A-Za-z_][A-Za-z0-9_]*
/// Numbers are decimal (1, -0.5, 2.5e-3) and must be finite.
EtsParse parseEtsFactor(const std::string& text);

}  // namespace kinelab
