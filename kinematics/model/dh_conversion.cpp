// Converting a D-H table between the standard and modified conventions.
#include "dh_conversion.hpp"

#include <stdexcept>

#include "rigid_transform.hpp"

namespace kinelab {
namespace {

/// Tx(a) Rx(alpha) = Rx(alpha) Tx(a): the part of a link both conventions share.
Eigen::Isometry3d alongX(double a, double alpha) {
  Eigen::Isometry3d T = rotX(alpha);
  T.translation() = Eigen::Vector3d(a, 0.0, 0.0);
  return T;
}

}  // namespace

Robot withOtherDhConvention(const Robot& robot) {
  if (!robot.dh()) throw std::invalid_argument(robot.name() + " is not described by a D-H table");
  const DhTable& from = *robot.dh();
  const std::size_t n = from.rows.size();
  const bool to_modified = from.convention == DhConvention::Standard;
  DhTable to{to_modified ? DhConvention::Modified : DhConvention::Standard, from.rows};
  Robot::Info info{robot.name(), robot.source(), robot.base(), robot.tool(), robot.visuals()};
  // frame_standard(i) = frame_modified(i) * link_part[i], i = 1..n (index 0: the base frame).
  std::vector<Eigen::Isometry3d> link_part(n + 1, Eigen::Isometry3d::Identity());
  if (to_modified) {
    for (std::size_t i = n; i-- > 0;) {
      link_part[i + 1] = alongX(from.rows[i].a, from.rows[i].alpha);
      to.rows[i].a = i == 0 ? 0.0 : from.rows[i - 1].a;
      to.rows[i].alpha = i == 0 ? 0.0 : from.rows[i - 1].alpha;
    }
    info.tool = link_part[n] * robot.tool();
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      to.rows[i].a = i + 1 < n ? from.rows[i + 1].a : 0.0;
      to.rows[i].alpha = i + 1 < n ? from.rows[i + 1].alpha : 0.0;
      link_part[i + 1] = alongX(to.rows[i].a, to.rows[i].alpha);
    }
    link_part[0] = alongX(from.rows[0].a, from.rows[0].alpha);  // the new base frame, seen from the old
    info.base = robot.base() * link_part[0];
  }
  for (LinkVisual& visual : info.visuals) {
    const Eigen::Isometry3d& part = link_part[static_cast<std::size_t>(visual.link)];
    // A mesh placed by `origin` in the old frame: old = new * part (to modified) or new = old * part.
    visual.origin = to_modified ? part * visual.origin : part.inverse() * visual.origin;
  }
  return Robot::fromDh(std::move(info), robot.joints(), std::move(to));
}

}  // namespace kinelab
