// A joint of a serial chain: its name, kind and limits (SI units: rad or m).
#pragma once

#include <string>

#include "name_table.hpp"

namespace kinelab {

enum class JointType { Revolute, Prismatic };

inline constexpr NameTable<JointType, 2> kJointTypeNames{{{{JointType::Revolute, "revolute"}, {JointType::Prismatic, "prismatic"}}}};
inline const char* jointTypeName(JointType type) { return kJointTypeNames.name(type); }

/// One joint. `lower` <= `upper`, both finite, in rad (revolute) or m (prismatic).
struct Joint {
  std::string name;
  JointType type = JointType::Revolute;
  double lower = 0.0;
  double upper = 0.0;

  bool isRevolute() const { return type == JointType::Revolute; }
  bool withinLimits(double q, double tolerance = 1e-12) const {
    return q >= lower - tolerance && q <= upper + tolerance;
  }
  const char* unit() const { return isRevolute() ? "rad" : "m"; }
};

}  // namespace kinelab
