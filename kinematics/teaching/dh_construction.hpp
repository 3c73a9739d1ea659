// The D-H construction of a table's frames, one row at a time, as a class would draw it: the two
// z axes the row joins, how they lie (skew, meeting, parallel, coinciding), their common normal,
// the new origin and x axis, and the four parameters as lengths along the normal and the axis and
// turns about them, with one sentence saying what was done and why.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "dh_table.hpp"
#include "name_table.hpp"
#include "robot.hpp"

namespace kinelab {

/// How z_(k-1) and z_k lie: their common normal unique (skew: a != 0; meeting: a = 0), not unique
/// (parallel), or any line across them (coinciding).
enum class AxisLie { Skew, Meeting, Parallel, Coinciding };
inline constexpr NameTable<AxisLie, 4> kAxisLieNames{{{{AxisLie::Skew, "skew"},
                                                       {AxisLie::Meeting, "meeting"},
                                                       {AxisLie::Parallel, "parallel"},
                                                       {AxisLie::Coinciding, "coinciding"}}}};

struct DhConstructionStep {
  int row = 1;  ///< 1..n
  AxisLie lie = AxisLie::Skew;
  Eigen::Isometry3d before = Eigen::Isometry3d::Identity();  ///< frame k-1, base frame
  Eigen::Isometry3d after = Eigen::Isometry3d::Identity();   ///< frame k
  /// The common normal's ends (a runs along it, along x_k standard or x_(k-1) modified), and d's
  /// run along its z axis (z_(k-1) standard, z_k modified); each pair equal where the length is 0.
  Eigen::Vector3d normal_from, normal_to, d_from, d_to;
  DhRow values;  ///< the row at the q it was built for: theta includes a revolute joint's q, d a prismatic one's
  std::string sentence;
};

/// The steps of `robot`'s D-H table (it must have one) at q, in the base frame: row k joins frame
/// k-1 and frame k. Throws std::invalid_argument without a table or for a q of the wrong size.
std::vector<DhConstructionStep> dhConstruction(const Robot& robot, const Eigen::VectorXd& q);

}  // namespace kinelab
