// The first recurring jump of a logged run after its start-up transient.
#include "clik_runaway.hpp"

#include <cmath>

namespace kinelab {
namespace {

/// The largest revolute turn from `row` to the next, and its joint (-1 when none is revolute).
std::pair<double, int> largestTurn(const ClikLog& log, const Robot& robot, int row) {
  std::pair<double, int> largest{0.0, -1};
  for (int j = 0; j < robot.dof(); ++j) {
    if (!robot.joints()[j].isRevolute()) continue;  // a slide's jump has no angle to measure it by
    const double turn = std::abs(log.joint(row + 1, j) - log.joint(row, j));
    if (turn > largest.first) largest = {turn, j};
  }
  return largest;
}

}  // namespace

Runaway findRunaway(const ClikLog& log, const Robot& robot, double settle_time) {
  Runaway runaway, previous;  // the stretch found so far, and the last jump seen
  for (int row = 0; row + 1 < log.rows; ++row) {
    const double t = log.time(row);
    if (t < settle_time) continue;
    if (runaway.time >= 0.0 && t - runaway.end > kRunawayRecurrence) break;  // no jump recurred: it is over
    const auto [turn, joint] = largestTurn(log, robot, row);
    if (turn <= kRunawayStep) continue;
    if (runaway.time >= 0.0)
      runaway.end = log.time(row + 1);
    else if (previous.time >= 0.0 && t - previous.time <= kRunawayRecurrence)
      runaway = {previous.time, log.time(row + 1), previous.joint, previous.step};
    previous = {t, log.time(row + 1), joint, turn};
  }
  if (runaway.time >= 0.0 && log.rows > 0 && log.time(log.rows - 1) - runaway.end <= kRunawayRecurrence)
    runaway.end = log.time(log.rows - 1);  // still whirling at the end
  return runaway;
}

}  // namespace kinelab
