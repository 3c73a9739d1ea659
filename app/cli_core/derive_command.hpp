// `kinelab derive`: a robot's kinematics multiplied out symbolically (the tool pose, each joint's
// A_i and T_0^i, the geometric Jacobian column by column and its determinant), as text, LaTeX or
// JSON with SymPy-readable entries.
#pragma once

#include <cstdint>
#include <ostream>

#include "command_line.hpp"
#include "derivation.hpp"

namespace kinelab {

enum class DeriveWhat : std::uint8_t { Pose, Frames, Jacobian, Analytical, Ik, All };
inline constexpr NameTable<DeriveWhat, 6> kDeriveWhatNames{{{{DeriveWhat::Pose, "fk"},
                                                             {DeriveWhat::Frames, "frames"},
                                                             {DeriveWhat::Jacobian, "jacobian"},
                                                             {DeriveWhat::Analytical, "analytical"},
                                                             {DeriveWhat::Ik, "ik"},
                                                             {DeriveWhat::All, "all"}}}};

enum class DeriveFormat : std::uint8_t { Text, Latex, Json };
inline constexpr NameTable<DeriveFormat, 3> kDeriveFormatNames{
    {{{DeriveFormat::Text, "text"}, {DeriveFormat::Latex, "latex"}, {DeriveFormat::Json, "json"}}}};

struct DeriveRequest {
  explicit DeriveRequest(Robot robot_) : robot(std::move(robot_)) {}
  Robot robot;
  DeriveWhat what = DeriveWhat::Pose;
  DeriveFormat format = DeriveFormat::Text;
  symbolic::DerivationRequest keep;
  bool abbreviate = false;  ///< c12 for cos(q1+q2) (text and LaTeX)
  bool standalone = false;  ///< LaTeX: a whole document, not fragments
};
DeriveRequest parseDeriveRequest(const CommandLine& line);
int runDerive(const CommandLine& line, std::ostream& out);

/// The help text of derive (`kinelab help derive`), or null for another command.
const char* deriveCommandHelp(const std::string& command);

}  // namespace kinelab
