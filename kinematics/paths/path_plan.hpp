// A path as its author describes it: waypoints and, per segment between two of them, its kind,
// shape, duration and timing law. Scene files read into it and the app edits it; the segments'
// geometry (path.hpp) is rebuilt from it, so moving, reordering, inserting or deleting a waypoint,
// or changing a segment's kind, keeps every segment joined to its neighbours.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "angles.hpp"
#include "path.hpp"

namespace kinelab {

/// How the segment from waypoint i to waypoint i + 1 gets from one to the other.
struct SegmentPlan {
  SegmentKind kind = SegmentKind::Line;
  double duration = 1.0;  ///< s
  TimingLaw law = TimingLaw::Linear;
  double accel_fraction = 0.25;  ///< trapezoidal law only, in (0, 0.5]
  /// Arcs: the circle's normal (semicircle, centre arc; the three-point arc finds its own).
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  bool counterclockwise = true;                   ///< semicircle: turning +pi or -pi about the axis
  Eigen::Vector3d via = Eigen::Vector3d::Zero();  ///< three-point arc: the point it passes between its ends
  double angle = kPi / 2;                         ///< centre arc: rad about the axis (the centre follows from the ends)
  /// Full circle: its centre (the radius follows from the start) and turns; the next waypoint is
  /// where it ends, so after whole turns it equals the start.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double turns = 1.0;
};

struct PathPlan {
  std::vector<Eigen::Vector3d> waypoints;  ///< m, base frame
  std::vector<SegmentPlan> segments;       ///< waypoints.size() - 1
  /// Optional tool orientation at each waypoint (empty: position only). With tool_angles (a
  /// SCARA's heading, rad, one per waypoint) the rotation turns about z by their difference, so a
  /// segment may turn by more than half a turn.
  std::vector<Eigen::Matrix3d> rotations;
  std::vector<double> tool_angles;
};

/// The centre of the arc about `axis` by `angle` rad from a to b; throws std::invalid_argument when
/// a and b differ along the axis, coincide, or the angle is not in (-2 pi, 2 pi) \ {0}.
Eigen::Vector3d centreArcCentre(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& axis,
                                double angle);

/// Segment i's geometry; throws std::invalid_argument with the builder's reason (path.hpp).
PathSegment buildSegment(const PathPlan& plan, std::size_t i);
/// The whole path; throws std::invalid_argument("segment k (Pi-Pj): reason"), k from 1.
Path buildPath(const PathPlan& plan);

/// A segment plan of `kind` between a and b with the shape a reader would draw: a semicircle
/// counterclockwise about z, a three-point arc bulging by a quarter of the chord, a quarter
/// circle about z, a full turn about z through a with b's side of the chord as its diameter.
/// Duration and timing are the caller's.
SegmentPlan defaultShape(SegmentKind kind, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const SegmentPlan& timing);

/// Where a full circle segment ends: its start turned by `turns` about the axis through the centre
/// (the start itself after whole turns).
Eigen::Vector3d circleEnd(const Eigen::Vector3d& start, const SegmentPlan& circle);

// Edits. Each leaves the plan consistent (one segment fewer than waypoints, orientations kept per
// waypoint) but does not check that the geometry builds: callers build and keep the old plan on
// failure. Indices out of range throw std::out_of_range.
/// Gives segment i another kind with defaultShape. A full circle needs its end at the next
/// waypoint, so making one inserts it: the circle from waypoint i back to a copy of it, then the old
/// segment to where it went. Leaving a circle removes that copy (or, for the last segment, puts the
/// end across the circle from the start).
void setSegmentKind(PathPlan& plan, std::size_t i, SegmentKind kind);
/// Moves waypoint i to `point`. A full circle that starts or ends there moves with it, whole (its
/// centre and its other end by the same step), so it stays closed.
void moveWaypoint(PathPlan& plan, std::size_t i, const Eigen::Vector3d& point);
/// Gives full circle i a new centre and turns; the next waypoint moves to where it now ends.
void setCircleShape(PathPlan& plan, std::size_t i, const Eigen::Vector3d& centre, double turns);
/// Swaps waypoints i and i + 1 (with their orientations); the segments keep their places.
void swapWaypoints(PathPlan& plan, std::size_t i);
/// Removes waypoint i (at least three must exist): the segments on either side merge into one
/// with the earlier one's kind (the later one's at the first waypoint) and their summed duration.
/// The end of a full circle takes the circle with it: the later segment keeps its kind and time.
void removeWaypoint(PathPlan& plan, std::size_t i);
/// Inserts a waypoint after waypoint i: in the middle of the segment that leaves it (which splits
/// into two halves of the same shape and half the duration each; a full circle into two of half
/// the turns), or past the last one, along the
/// path's final direction, with a new line segment of `extension_duration` s.
void insertWaypointAfter(PathPlan& plan, std::size_t i, double extension_duration = 5.0);

}  // namespace kinelab
