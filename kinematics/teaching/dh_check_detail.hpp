// What the checker's two halves share: the sampled configurations, the pose comparison and the
// frames of a D-H table.
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <string>
#include <vector>

#include "dh_check.hpp"
#include "value_text.hpp"

namespace kinelab::dh_check {

inline constexpr double kPoseTolerance = 1e-9;  // m, and the rotation's entries

using Configurations = std::vector<Eigen::VectorXd>;
/// A change of the joint values (a joint turned the other way) applied before the pose is taken.
using QMap = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

/// 1000 configurations within the robot's limits, the same every run.
Configurations samples(const Robot& robot);
/// Whether `mine` at map(q) has `robot`'s tool pose at q for every q.
bool samePoses(const Robot& mine, const Robot& robot, const Configurations& qs, const QMap& map = nullptr);
double difference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);

/// Frames 0 (the base) to n (the flange) of a D-H robot at q.
std::vector<Eigen::Isometry3d> dhFrames(const Robot& robot, const Eigen::VectorXd& q);

/// `out` marked wrong at `row` for `parameter`.
DhCheckResult wrong(DhCheckResult out, int row, DhCheckParameter parameter, std::string message);

/// The frame-by-frame half: the first frame of `mine` that is no valid frame of `reference`, and
/// the parameter of its row.
DhCheckResult firstWrongFrame(DhCheckResult out, const Robot& mine, const Robot& reference, const Configurations& qs);

}  // namespace kinelab::dh_check
