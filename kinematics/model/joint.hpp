// A joint of a serial chain: its name, kind and limits (SI units: rad or m).
#pragma once

#include <numbers>
#include <string>

#include "name_table.hpp"

namespace kinelab {

enum class JointType { Revolute, Prismatic };

inline constexpr NameTable<JointType, 2> kJointTypeNames{
    {{{JointType::Revolute, "revolute"}, {JointType::Prismatic, "prismatic"}}}};
inline const char* jointTypeName(JointType type) { return kJointTypeNames.name(type); }

/// One joint. `lower` <= `upper`, both finite, in rad (revolute) or m (prismatic).
struct Joint {
  std::string name;
  JointType type = JointType::Revolute;
  double lower = 0.0;
  double upper = 0.0;
  /// A revolute joint without limits (URDF's `continuous`): it turns freely and wraps when jogged.
  /// Its lower and upper are -pi and pi, the one turn that sliders and samplers span.
  bool continuous = false;

  /// A continuous joint named `name`.
  static Joint unlimited(std::string name) {
    return {std::move(name), JointType::Revolute, -std::numbers::pi, std::numbers::pi, true};
  }

  bool isRevolute() const { return type == JointType::Revolute; }
  bool withinLimits(double q, double tolerance = 1e-12) const {
    return continuous || (q >= lower - tolerance && q <= upper + tolerance);
  }
  const char* unit() const { return isRevolute() ? "rad" : "m"; }
};

}  // namespace kinelab
