// Segments from their plan, and the plan's edits.
#include "path_plan.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "angles.hpp"

namespace kinelab {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument(what); }

/// A unit vector in the plane normal to `axis`, perpendicular to the chord a -> b (to its left,
/// looking down the axis); any perpendicular to the axis when the chord runs along it.
Eigen::Vector3d chordNormal(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& axis) {
  const Eigen::Vector3d n = axis.normalized();
  const Eigen::Vector3d chord = (b - a) - n * n.dot(b - a);
  if (chord.norm() > 1e-12) return n.cross(chord).normalized();
  const Eigen::Vector3d other = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return n.cross(other).normalized();
}

void checkIndex(std::size_t i, std::size_t limit, const char* what) {
  if (i >= limit) throw std::out_of_range(std::string(what) + " " + std::to_string(i) + " is not in the path");
}

/// The circle segment from a, which must end at b (1e-6 m, as a file's typed points allow).
PathSegment circleTo(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const SegmentPlan& s) {
  PathSegment circle = makeCircle(a, s.centre, s.axis, s.turns, s.duration, s.law);
  if ((circle.end - b).norm() > 1e-6) {
    std::ostringstream out;
    out << "a circle of " << s.turns << " turns ends at (" << circle.end.transpose()
        << "), so the next waypoint must be there, not at (" << b.transpose() << ")";
    fail(out.str());
  }
  circle.end = b;  // exactly: the next segment starts where the file says
  return circle;
}

/// Removes waypoint i with its orientation entries (the segments are the caller's).
void eraseWaypointEntries(PathPlan& plan, std::size_t i) {
  const auto at = static_cast<long>(i);
  plan.waypoints.erase(plan.waypoints.begin() + at);
  if (!plan.rotations.empty()) plan.rotations.erase(plan.rotations.begin() + at);
  if (!plan.tool_angles.empty()) plan.tool_angles.erase(plan.tool_angles.begin() + at);
}

void checkShape(const PathPlan& plan) {
  if (plan.segments.size() + 1 != plan.waypoints.size())
    fail("a path plan needs one segment per pair of waypoints: " + std::to_string(plan.segments.size()) +
         " segments for " + std::to_string(plan.waypoints.size()) + " waypoints");
}

}  // namespace

Eigen::Vector3d centreArcCentre(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& axis,
                                double angle) {
  if (!axis.allFinite() || axis.norm() < 1e-12) fail("the arc's axis must be a non-zero vector");
  if (!std::isfinite(angle) || angle == 0.0 || std::abs(angle) >= 2.0 * kPi - 1e-9)
    fail("a centre arc's angle must be non-zero and less than a full turn");
  const Eigen::Vector3d n = axis.normalized();
  const double along = n.dot(b - a);
  if (std::abs(along) > 1e-9) {
    std::ostringstream out;
    out << "a centre arc's ends must lie in one plane normal to its axis; they differ by " << along << " m along it";
    fail(out.str());
  }
  const double chord = (b - a).norm();
  if (chord < 1e-9) fail("a centre arc's ends coincide: its radius is undefined");
  // Rotating a by `angle` about the centre reaches b: the centre lies on the chord's bisector, at
  // (chord / 2) / tan(angle / 2) from its middle, to the left for angles in (0, pi).
  return 0.5 * (a + b) + chordNormal(a, b, n) * (0.5 * chord / std::tan(0.5 * angle));
}

PathSegment buildSegment(const PathPlan& plan, std::size_t i) {
  checkIndex(i, std::min(plan.segments.size(), plan.waypoints.size() - 1), "segment");
  const SegmentPlan& s = plan.segments[i];
  const Eigen::Vector3d& a = plan.waypoints[i];
  const Eigen::Vector3d& b = plan.waypoints[i + 1];
  PathSegment segment;
  switch (s.kind) {
    case SegmentKind::Line: segment = makeLine(a, b, s.duration, s.law); break;
    case SegmentKind::Semicircle: segment = makeSemicircle(a, b, s.axis, s.counterclockwise, s.duration, s.law); break;
    case SegmentKind::ThreePointArc: segment = makeArcThroughPoints(a, s.via, b, s.duration, s.law); break;
    case SegmentKind::CentreArc:
      segment = makeCentreArc(a, centreArcCentre(a, b, s.axis, s.angle), s.axis, s.angle, s.duration, s.law);
      break;
    case SegmentKind::Circle: segment = circleTo(a, b, s); break;
  }
  if (!(s.accel_fraction > 0.0 && s.accel_fraction <= 0.5))
    fail("the trapezoidal law's acceleration fraction must be in (0, 0.5]");
  segment.accel_fraction = s.accel_fraction;
  if (!plan.rotations.empty()) {
    const std::size_t count = plan.waypoints.size();
    if (plan.rotations.size() != count || (!plan.tool_angles.empty() && plan.tool_angles.size() != count))
      fail("the path's orientations need one entry per waypoint");
    segment.has_orientation = true;
    segment.rotation_start = plan.rotations[i];
    if (!plan.tool_angles.empty()) {  // a tool angle may turn by more than half a turn: keep it as given
      segment.rotation_axis = Eigen::Vector3d::UnitZ();
      segment.rotation_angle = plan.tool_angles[i + 1] - plan.tool_angles[i];
    } else {
      const Eigen::AngleAxisd step(plan.rotations[i + 1] * plan.rotations[i].transpose());
      segment.rotation_axis = step.axis();
      segment.rotation_angle = step.angle();
    }
  }
  return segment;
}

Path buildPath(const PathPlan& plan) {
  if (plan.waypoints.size() < 2) fail("a path needs at least 2 waypoints");
  checkShape(plan);
  std::vector<PathSegment> segments;
  for (std::size_t i = 0; i < plan.segments.size(); ++i) {
    try {
      segments.push_back(buildSegment(plan, i));
    } catch (const std::invalid_argument& e) {
      fail("segment " + std::to_string(i + 1) + " (P" + std::to_string(i) + "-P" + std::to_string(i + 1) +
           "): " + e.what());
    }
  }
  return Path(segments);
}

SegmentPlan defaultShape(SegmentKind kind, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const SegmentPlan& timing) {
  SegmentPlan s;
  s.kind = kind;
  s.duration = timing.duration;
  s.law = timing.law;
  s.accel_fraction = timing.accel_fraction;
  s.axis = Eigen::Vector3d::UnitZ();
  s.counterclockwise = true;
  s.angle = 0.5 * kPi;
  s.via = 0.5 * (a + b) + 0.25 * (b - a).norm() * chordNormal(a, b, Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d chord = (b - a) - s.axis * s.axis.dot(b - a);
  s.centre = a + (chord.norm() > 1e-6 ? Eigen::Vector3d(0.5 * chord) : Eigen::Vector3d(0.05, 0, 0));
  s.turns = 1.0;
  return s;
}

Eigen::Vector3d circleEnd(const Eigen::Vector3d& start, const SegmentPlan& circle) {
  const Eigen::Vector3d n = circle.axis.normalized();
  const Eigen::Vector3d centre = circle.centre + n * n.dot(start - circle.centre);
  return centre + Eigen::AngleAxisd(2.0 * kPi * circle.turns, n) * (start - centre);
}

void setSegmentKind(PathPlan& plan, std::size_t i, SegmentKind kind) {
  checkShape(plan);
  checkIndex(i, plan.segments.size(), "segment");
  const SegmentKind old = plan.segments[i].kind;
  if (kind == old) return;
  const auto at = static_cast<long>(i) + 1;
  if (kind == SegmentKind::Circle) {  // the circle closes on a copy of its start; the old segment follows
    const SegmentPlan circle = defaultShape(kind, plan.waypoints[i], plan.waypoints[i + 1], plan.segments[i]);
    plan.segments.insert(plan.segments.begin() + static_cast<long>(i), circle);
    plan.waypoints.insert(plan.waypoints.begin() + at, circleEnd(plan.waypoints[i], circle));
    if (!plan.rotations.empty()) plan.rotations.insert(plan.rotations.begin() + at, plan.rotations[i]);
    if (!plan.tool_angles.empty()) plan.tool_angles.insert(plan.tool_angles.begin() + at, plan.tool_angles[i]);
    return;
  }
  if (old == SegmentKind::Circle) {
    if (i + 1 < plan.segments.size()) {  // the circle goes; the segment after it starts at its start
      plan.segments.erase(plan.segments.begin() + static_cast<long>(i));
      eraseWaypointEntries(plan, i + 1);
      return;
    }
    const SegmentPlan& circle = plan.segments[i];  // the last segment: it ends across the circle
    const Eigen::Vector3d n = circle.axis.normalized();
    const Eigen::Vector3d radial = plan.waypoints[i] - circle.centre;
    plan.waypoints[i + 1] = plan.waypoints[i] - 2.0 * (radial - n * n.dot(radial));
  }
  plan.segments[i] = defaultShape(kind, plan.waypoints[i], plan.waypoints[i + 1], plan.segments[i]);
}

void moveWaypoint(PathPlan& plan, std::size_t i, const Eigen::Vector3d& point) {
  checkShape(plan);
  checkIndex(i, plan.waypoints.size(), "waypoint");
  // A circle's end is its start's copy: moving it moves the circle's start, and the circle with it.
  if (i > 0 && plan.segments[i - 1].kind == SegmentKind::Circle) --i;
  const Eigen::Vector3d step = point - plan.waypoints[i];
  plan.waypoints[i] += step;
  if (i < plan.segments.size() && plan.segments[i].kind == SegmentKind::Circle)
    setCircleShape(plan, i, plan.segments[i].centre + step, plan.segments[i].turns);
}

void setCircleShape(PathPlan& plan, std::size_t i, const Eigen::Vector3d& centre, double turns) {
  checkIndex(i, plan.segments.size(), "segment");
  plan.segments[i].centre = centre;
  plan.segments[i].turns = turns;
  plan.waypoints.at(i + 1) = circleEnd(plan.waypoints[i], plan.segments[i]);
}

void swapWaypoints(PathPlan& plan, std::size_t i) {
  checkIndex(i + 1, plan.waypoints.size(), "waypoint");
  std::swap(plan.waypoints[i], plan.waypoints[i + 1]);
  if (!plan.rotations.empty()) std::swap(plan.rotations[i], plan.rotations[i + 1]);
  if (!plan.tool_angles.empty()) std::swap(plan.tool_angles[i], plan.tool_angles[i + 1]);
}

void removeWaypoint(PathPlan& plan, std::size_t i) {
  checkShape(plan);
  checkIndex(i, plan.waypoints.size(), "waypoint");
  if (plan.waypoints.size() < 3) throw std::out_of_range("a path keeps at least 2 waypoints");
  if (i == 0 || i + 1 == plan.waypoints.size()) {  // an end: its one segment goes
    plan.segments.erase(plan.segments.begin() + (i == 0 ? 0 : static_cast<long>(i) - 1));
  } else if (plan.segments[i - 1].kind == SegmentKind::Circle) {
    plan.segments.erase(plan.segments.begin() + static_cast<long>(i) - 1);
  } else {
    plan.segments[i - 1].duration += plan.segments[i].duration;
    plan.segments.erase(plan.segments.begin() + static_cast<long>(i));
  }
  eraseWaypointEntries(plan, i);
}

void insertWaypointAfter(PathPlan& plan, std::size_t i, double extension_duration) {
  checkShape(plan);
  checkIndex(i, plan.waypoints.size(), "waypoint");
  const auto at = static_cast<long>(i) + 1;
  if (i + 1 == plan.waypoints.size()) {  // past the end, continuing the last segment's direction
    const PathSegment last = buildSegment(plan, plan.segments.size() - 1);
    const Eigen::Vector3d tangent = segmentPoint(last, 1.0).dp;
    const Eigen::Vector3d direction =
        tangent.norm() > 1e-9 ? Eigen::Vector3d(0.2 * tangent.normalized()) : Eigen::Vector3d(0.1, 0, 0);
    SegmentPlan line;
    line.duration = extension_duration;
    line.law = TimingLaw::Quintic;
    plan.waypoints.push_back(plan.waypoints.back() + direction);
    plan.segments.push_back(line);
    if (!plan.rotations.empty()) plan.rotations.push_back(plan.rotations.back());
    if (!plan.tool_angles.empty()) plan.tool_angles.push_back(plan.tool_angles.back());
    return;
  }
  // Split segment i at its middle. A line splits into lines; an arc into two arcs through its
  // quarter points, the same circle, unless it rises along its axis (the seed's semicircle): a
  // three-point arc lies in a plane, so its halves become lines.
  const PathSegment whole = buildSegment(plan, i);
  const Eigen::Vector3d middle = segmentPoint(whole, 0.5).p;
  SegmentPlan first = plan.segments[i];
  first.duration *= 0.5;
  SegmentPlan second = first;
  if (first.kind == SegmentKind::Circle) {
    first.turns = second.turns = 0.5 * first.turns;
  } else if (first.kind != SegmentKind::Line) {
    const bool planar = std::abs(whole.rise) < 1e-12;
    first.kind = second.kind = planar ? SegmentKind::ThreePointArc : SegmentKind::Line;
    first.via = segmentPoint(whole, 0.25).p;
    second.via = segmentPoint(whole, 0.75).p;
  }
  plan.segments[i] = first;
  plan.segments.insert(plan.segments.begin() + at, second);
  plan.waypoints.insert(plan.waypoints.begin() + at, middle);
  if (!plan.rotations.empty()) {
    const Eigen::Quaterniond q0(plan.rotations[i]), q1(plan.rotations[i + 1]);
    plan.rotations.insert(plan.rotations.begin() + at, q0.slerp(0.5, q1).toRotationMatrix());
  }
  if (!plan.tool_angles.empty()) {
    const double heading = 0.5 * (plan.tool_angles[i] + plan.tool_angles[i + 1]);
    plan.tool_angles.insert(plan.tool_angles.begin() + at, heading);
    const Eigen::AngleAxisd turn(heading - plan.tool_angles[i], Eigen::Vector3d::UnitZ());
    plan.rotations[i + 1] = turn.toRotationMatrix() * plan.rotations[i];  // not the slerp: it may be over half a turn
  }
}

}  // namespace kinelab
