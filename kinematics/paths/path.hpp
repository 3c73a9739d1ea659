// Paths for the tool: straight lines and circular arcs through waypoints, each segment with its own
// duration and timing law, and optionally an orientation interpolated alongside.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "name_table.hpp"
#include "timing_law.hpp"

namespace kinelab {

enum class SegmentKind { Line, CentreArc, ThreePointArc, Semicircle, Circle };
/// In the order scene files list them.
inline constexpr NameTable<SegmentKind, 5> kSegmentKindNames{{{{SegmentKind::Line, "line"},
                                                               {SegmentKind::Semicircle, "semicircle"},
                                                               {SegmentKind::ThreePointArc, "arc-through"},
                                                               {SegmentKind::CentreArc, "centre-arc"},
                                                               {SegmentKind::Circle, "circle"}}}};
inline const char* segmentKindName(SegmentKind kind) { return kSegmentKindNames.name(kind); }

/// One segment. Geometry in the base frame, m. Arcs (every kind but Line) are
/// p(u) = centre + cos(u angle) radial + sin(u angle) (axis x radial) + u rise axis, u in [0, 1]:
/// a circle of radius |radial| in the plane normal to `axis`, turning `angle` rad about it (right
/// hand), with an optional linear rise along the axis (the seed's semicircle climbs in z).
struct PathSegment {
  SegmentKind kind = SegmentKind::Line;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  Eigen::Vector3d end = Eigen::Vector3d::Zero();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d radial = Eigen::Vector3d::Zero();
  double angle = 0.0;
  double rise = 0.0;
  double duration = 1.0;  ///< s
  TimingLaw law = TimingLaw::Linear;
  double accel_fraction = 0.25;  ///< trapezoidal law only
  /// Optional orientation: R(u) = Rot(rotation_axis, u rotation_angle) rotation_start, so a tool
  /// angle can make whole turns (the seed's q4 turns 2 pi over the path).
  bool has_orientation = false;
  Eigen::Matrix3d rotation_start = Eigen::Matrix3d::Identity();
  Eigen::Vector3d rotation_axis = Eigen::Vector3d::UnitZ();
  double rotation_angle = 0.0;
};

/// Builders. Each throws std::invalid_argument for degenerate input, with the reason: zero-length
/// line, zero duration, a zero axis, radius 0, collinear "three points", zero angle, non-finite values.
PathSegment makeLine(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double duration, TimingLaw law);
/// Arc from `from` about `axis` through `centre` by `angle` rad (the circle lies in the plane
/// through `from` normal to the axis).
PathSegment makeCentreArc(const Eigen::Vector3d& from, const Eigen::Vector3d& centre, const Eigen::Vector3d& axis,
                          double angle, double duration, TimingLaw law);
/// The arc from a through b to c on their circle.
PathSegment makeArcThroughPoints(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                 double duration, TimingLaw law);
/// A full circle of `turns` turns (any positive number, at most ranges::kCircleTurns) about `axis`
/// through `centre`, starting at `from`, which must lie in the plane through the centre normal to
/// the axis (within 1e-6 m: the message gives the distance). Whole turns end where they start.
PathSegment makeCircle(const Eigen::Vector3d& from, const Eigen::Vector3d& centre, const Eigen::Vector3d& axis,
                       double turns, double duration, TimingLaw law);
/// The seed's semicircle: centre at the midpoint of a and b projected on the plane normal to
/// `axis`, turning +pi (`counterclockwise` about the axis) or -pi, rising linearly along the axis
/// by (b - a) . axis.
PathSegment makeSemicircle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& axis,
                           bool counterclockwise, double duration, TimingLaw law);

/// Position, velocity and acceleration of the tool point, and the orientation (when the segment
/// has one) with its angular velocity and acceleration, all in the base frame.
struct PathSample {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  bool has_orientation = false;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero();
  int segment = 0;
};

/// Geometry at path parameter u in [0, 1]: position and its first two derivatives in u.
struct SegmentPoint {
  Eigen::Vector3d p, dp, ddp;
};
SegmentPoint segmentPoint(const PathSegment& segment, double u);

/// Segments joined end to start, run one after the other from t = 0.
class Path {
 public:
  Path() = default;
  /// Throws std::invalid_argument when a segment does not start where the previous one ended
  /// (1e-9 m), or when there are no segments.
  explicit Path(std::vector<PathSegment> segments);

  const std::vector<PathSegment>& segments() const { return segments_; }
  double duration() const { return duration_; }
  /// When segment k starts, s (0 for the first).
  double segmentStart(int k) const { return starts_.at(static_cast<std::size_t>(k)); }
  bool hasOrientation() const { return !segments_.empty() && segments_[0].has_orientation; }

  /// The sample at time t, clamped to [0, duration()].
  PathSample sample(double t) const;
  /// Empty when t lies in [0, duration()]; else "must lie within the path's duration [0, 40] s,
  /// got 50 s" (a settle time, a display time).
  std::string momentProblem(double t) const;

 private:
  std::vector<PathSegment> segments_;
  std::vector<double> starts_;
  double duration_ = 0.0;
};

}  // namespace kinelab
