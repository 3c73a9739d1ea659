// Where a CLIK run stops being a motion along its path. Euler's step q += dt q' treats the
// Jacobian as constant over the step, so a revolute joint turning more than kRunawayStep in one
// step is a jump, not tracking. One jump can be honest: the start-up transient from a singular or
// far-off start, a flip of q1 as the path crosses joint 1's axis. Jumps that recur within
// kRunawayRecurrence are the arm whirling at a singularity it cannot leave (the path out of
// reach): the run ran away at the first of them. The view's trace ends there and the plots mark it.
#pragma once

#include "clik.hpp"

namespace kinelab {

inline constexpr double kRunawayStep = 0.5;        ///< rad in one step (about 29 deg)
inline constexpr double kRunawayRecurrence = 0.1;  ///< s from one jump to the next

struct Runaway {
  double time = -1.0;  ///< s: the start of the first jump's step; -1 when no step ran away
  double end = -1.0;   ///< s: the end of the last jump's step, after which none recurs (or the run's end)
  int joint = -1;
  double step = 0.0;  ///< rad: how far the joint turned in the first jump
};

/// The first stretch of recurring jumps of a run of `robot` logged in `log`, after `settle_time`
/// (the start-up transient): from the first jump that another follows within kRunawayRecurrence
/// to the last jump that follows its predecessor within it. The run may track the path again after.
Runaway findRunaway(const ClikLog& log, const Robot& robot, double settle_time);

}  // namespace kinelab
