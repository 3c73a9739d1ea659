// Where "new path at the tool" starts and where its first step goes. At a singular configuration
// (a UR5 at q = 0: arm stretched, wrist axes aligned) the tracked rows of the Jacobian lose rank
// and CLIK's first steps are a jump, so the start moves to a regular configuration nearby. The
// first waypoint is chosen among a few short steps from the tool by what CLIK makes of each: one
// it tracks, far from the joint limits.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "clik.hpp"
#include "jacobian.hpp"
#include "path_plan.hpp"
#include "robot.hpp"

namespace kinelab {

/// The rows of J that `task` tracks, in the order x, y, z, rx, ry, rz.
Eigen::MatrixXd taskRows(const Matrix6Xd& J, const TaskSelection& task);

/// Below this ratio of the tracked rows' smallest to largest singular value, a start is singular.
inline constexpr double kSingularStart = 0.02;

struct PathStart {
  Eigen::VectorXd q;
  bool moved = false;
  std::string note;  ///< why it moved ("moved off a singular start ..."), or why it could not; empty: q is regular
};

/// q, when the `task` rows of the Jacobian are regular there; else the smallest of a few moves of
/// every joint (0.2 to 0.6 rad, alternating in sign; a tenth of a slide's range), kept within the
/// limits, that is regular. When none is, q with a note that says so.
PathStart regularStart(const Robot& robot, const Eigen::VectorXd& q, const TaskSelection& task);

struct FirstStep {
  Eigen::Vector3d to = Eigen::Vector3d::Zero();
  std::string note;  ///< empty when CLIK tracks the step within the limits; else what it could not do
};

/// The first waypoint from the tool at q for a path of `plan` (P0 and its orientation set):
/// sideways about the base, back, out, in, up or down (in the arm's plane for a planar arm), a
/// full or a half step (a fifth of the distance from the base, 0.02 to 0.2 m). Each is run with
/// `options` on a 5 s line; the first that tracks to 1 mm and keeps every joint a tenth of its
/// range from its limits wins, else the one that tracks with the widest margin.
FirstStep firstStep(const Robot& robot, const Eigen::VectorXd& q, const PathPlan& plan, const ClikOptions& options);

}  // namespace kinelab
