// One robot in another description, with the same tool pose at every q: a D-H table derived from
// any chain by the common-normal construction, and the elementary transforms or screw axes of any
// robot as its primary description. Meshes are re-expressed in the new link frames, so the
// picture stays the same.
#pragma once

#include <string>
#include <vector>

#include "name_table.hpp"
#include "robot.hpp"

namespace kinelab {

/// A derived description and the free choices made on the way, one sentence each ("row 2: axes 2
/// and 3 are parallel: ..."), for a written file's comments.
struct DerivedRobot {
  Robot robot;
  std::vector<std::string> choices;
};

/// Which way each x_i points along its common normal (a free sign): away from axis i towards axis
/// i+1, so that every a >= 0 (the textbook's rule; a turned x shows as a 180 deg theta offset), or
/// the way that keeps theta_i's offset at 0 where the zero pose allows, a then negative where it
/// must be (the rule of UR's published table and of many datasheets).
enum class DhSignRule { PositiveA, ZeroOffsets };
inline constexpr NameTable<DhSignRule, 2> kDhSignRuleNames{
    {{{DhSignRule::PositiveA, "positive-a"}, {DhSignRule::ZeroOffsets, "zero-offsets"}}}};

/// `robot` described by a D-H table in `convention`, built from its joint axes at q = 0 (Siciliano
/// sec. 2.8.2): frame i-1 on axis i, x_i along the common normal from axis i to axis i+1, O_i where
/// it meets axis i+1. Where that leaves a choice, it is made and reported:
/// - frame 0: its origin is the point of axis 1 nearest the robot's frame 0, its x the robot's
///   frame-0 x made perpendicular to axis 1 (the base takes the rest);
/// - axes that meet: x_i = z_{i-1} x z_i; parallel axes: the common normal through O_{i-1}
///   (d_i = 0); coincident axes: x_i = x_{i-1};
/// - frame n: z_n along axis n, its origin at the flange, x_n away from axis n (or the flange's x
///   when the flange sits on the axis); the tool takes the rest.
/// Joint offsets (theta for revolute, d for prismatic joints) make q = 0 the same pose.
/// A modified table is the standard one moved by withOtherDhConvention.
DerivedRobot derivedDhRobot(const Robot& robot, DhConvention convention, DhSignRule rule = DhSignRule::PositiveA);

/// `robot` with `kind` as its primary description (its own derived elementary transforms or
/// screw axes; for kind DenavitHartenberg, its own table when it has one in `convention`, else a
/// derived one by `rule`).
DerivedRobot withPrimaryDescription(const Robot& robot, DescriptionKind kind,
                                    DhConvention convention = DhConvention::Standard,
                                    DhSignRule rule = DhSignRule::PositiveA);

}  // namespace kinelab
