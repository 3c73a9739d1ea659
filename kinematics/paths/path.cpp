// Paths of lines and arcs with timing laws.
#include "path.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "angles.hpp"
#include "fast_trig.hpp"
#include "number_range.hpp"

namespace kinelab {
namespace {

constexpr double kLengthTolerance = 1e-9;  // m: shorter counts as zero

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument(what); }

void checkCoordinates(const Eigen::Vector3d& v, const char* what) {
  if (!v.allFinite()) fail(std::string(what) + " has a non-finite coordinate");
  for (int k = 0; k < 3; ++k) checkInRange(ranges::kLength, v[k], std::string(what) + " " + "xyz"[k]);
}

void checkDuration(double duration) { checkInRange(ranges::kPathDuration, duration, "segment duration"); }

Eigen::Vector3d unitAxis(const Eigen::Vector3d& axis) {
  checkCoordinates(axis, "arc axis");
  if (axis.norm() < 1e-12) fail("arc axis is the zero vector");
  return axis.normalized();
}

PathSegment arc(SegmentKind kind, const Eigen::Vector3d& from, const Eigen::Vector3d& centre_in_plane,
                const Eigen::Vector3d& axis, double angle, double rise, double duration, TimingLaw law) {
  PathSegment s;
  s.kind = kind;
  s.start = from;
  s.axis = axis;
  s.centre = centre_in_plane;
  s.radial = from - centre_in_plane;
  if (s.radial.norm() < kLengthTolerance) fail("arc radius is 0 (the start lies on the axis)");
  if (!std::isfinite(angle) || std::abs(angle) < 1e-12) fail("arc angle must be non-zero");
  s.angle = angle;
  s.rise = rise;
  s.duration = duration;
  s.law = law;
  s.end = segmentPoint(s, 1.0).p;
  return s;
}

}  // namespace

PathSegment makeLine(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double duration, TimingLaw law) {
  checkCoordinates(from, "line start");
  checkCoordinates(to, "line end");
  checkDuration(duration);
  if ((to - from).norm() < kLengthTolerance) fail("zero-length line segment (start and end coincide)");
  PathSegment s;
  s.kind = SegmentKind::Line;
  s.start = from;
  s.end = to;
  s.duration = duration;
  s.law = law;
  return s;
}

PathSegment makeCentreArc(const Eigen::Vector3d& from, const Eigen::Vector3d& centre, const Eigen::Vector3d& axis,
                          double angle, double duration, TimingLaw law) {
  checkCoordinates(from, "arc start");
  checkCoordinates(centre, "arc centre");
  checkDuration(duration);
  const Eigen::Vector3d n = unitAxis(axis);
  const Eigen::Vector3d in_plane = centre + n * n.dot(from - centre);  // the centre in the start's plane
  return arc(SegmentKind::CentreArc, from, in_plane, n, angle, 0.0, duration, law);
}

PathSegment makeArcThroughPoints(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                 double duration, TimingLaw law) {
  checkCoordinates(a, "arc point 1");
  checkCoordinates(b, "arc point 2");
  checkCoordinates(c, "arc point 3");
  checkDuration(duration);
  const Eigen::Vector3d ab = b - a, ac = c - a;
  const Eigen::Vector3d normal = ab.cross(ac);
  if (ab.norm() < kLengthTolerance || ac.norm() < kLengthTolerance || (c - b).norm() < kLengthTolerance ||
      normal.norm() < 1e-9 * ab.norm() * ac.norm())
    fail("the three arc points are collinear or coincide: no unique circle through them");
  // Circumcentre: a + (|ac|^2 (n x ab) + |ab|^2 (ac x n)) / (2 |n|^2).
  const Eigen::Vector3d centre =
      a + (ac.squaredNorm() * normal.cross(ab) + ab.squaredNorm() * ac.cross(normal)) / (2.0 * normal.squaredNorm());
  const Eigen::Vector3d n = normal.normalized();
  const Eigen::Vector3d ra = a - centre, rc = c - centre;
  double angle = std::atan2(n.dot(ra.cross(rc)), ra.dot(rc));  // a to c the short way about n...
  if (angle <= 0.0) angle += 2.0 * kPi;                        // ...n is chosen so that b lies on the way
  return arc(SegmentKind::ThreePointArc, a, centre, n, angle, 0.0, duration, law);
}

PathSegment makeCircle(const Eigen::Vector3d& from, const Eigen::Vector3d& centre, const Eigen::Vector3d& axis,
                       double turns, double duration, TimingLaw law) {
  checkCoordinates(from, "circle start");
  checkCoordinates(centre, "circle centre");
  checkDuration(duration);
  checkInRange(ranges::kCircleTurns, turns, "a circle's turns");
  const Eigen::Vector3d n = unitAxis(axis);
  // 1e-6 m: a file's points are typed decimals, and a micrometre is far below what a view shows.
  if (const double off_plane = n.dot(from - centre); std::abs(off_plane) > 1e-6) {
    std::ostringstream out;
    out << "the circle's start lies " << off_plane << " m off the plane through its centre normal to its axis";
    fail(out.str());
  }
  return arc(SegmentKind::Circle, from, centre + n * n.dot(from - centre), n, 2.0 * kPi * turns, 0.0, duration, law);
}

PathSegment makeSemicircle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& axis,
                           bool counterclockwise, double duration, TimingLaw law) {
  checkCoordinates(a, "semicircle start");
  checkCoordinates(b, "semicircle end");
  checkDuration(duration);
  const Eigen::Vector3d n = unitAxis(axis);
  const double rise = n.dot(b - a);
  const Eigen::Vector3d b_in_plane = b - rise * n;
  if ((b_in_plane - a).norm() < kLengthTolerance) fail("semicircle radius is 0 (its end points coincide in the plane)");
  const Eigen::Vector3d centre = 0.5 * (a + b_in_plane);
  return arc(SegmentKind::Semicircle, a, centre, n, counterclockwise ? kPi : -kPi, rise, duration, law);
}

SegmentPoint segmentPoint(const PathSegment& s, double u) {
  if (s.kind == SegmentKind::Line) {
    const Eigen::Vector3d d = s.end - s.start;
    return {s.start + u * d, d, Eigen::Vector3d::Zero()};
  }
  double c, sn;
  sinCos(u * s.angle, sn, c);
  const Eigen::Vector3d tangential = s.axis.cross(s.radial);
  SegmentPoint out;
  out.p = s.centre + c * s.radial + sn * tangential + u * s.rise * s.axis;
  out.dp = s.angle * (-sn * s.radial + c * tangential) + s.rise * s.axis;
  out.ddp = -s.angle * s.angle * (c * s.radial + sn * tangential);
  return out;
}

Path::Path(std::vector<PathSegment> segments) : segments_(std::move(segments)) {
  if (segments_.empty()) fail("a path needs at least one segment");
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    checkDuration(segments_[i].duration);
    if (i > 0 && (segments_[i].start - segments_[i - 1].end).norm() > kLengthTolerance) {
      std::ostringstream out;
      out << "segment " << i + 1 << " starts at (" << segments_[i].start.transpose() << ") but segment " << i
          << " ends at (" << segments_[i - 1].end.transpose() << ")";
      fail(out.str());
    }
    if (segments_[i].has_orientation != segments_[0].has_orientation)
      fail("either every segment has an orientation or none has");
    starts_.push_back(duration_);
    duration_ += segments_[i].duration;
  }
  checkInRange(ranges::kPathDuration, duration_, "the whole path's duration");
}

std::string Path::momentProblem(double t) const {
  if (t >= 0.0 && t <= duration_) return "";
  return "must lie within the path's duration [0, " + numberText(duration_) + "] s, got " + numberText(t) + " s";
}

PathSample Path::sample(double t) const {
  PathSample out;
  // The last segment starting at or before t (the first for t < 0): a binary search, since CLIK
  // samples every step and a path may have thousands of segments.
  const auto after = std::upper_bound(starts_.begin() + 1, starts_.end(), t);
  const int i = static_cast<int>(after - starts_.begin()) - 1;
  const PathSegment& s = segments_[i];
  const TimingSample timing = evaluateTiming(s.law, t - starts_[i], s.duration, s.accel_fraction);
  const SegmentPoint g = segmentPoint(s, timing.s);
  out.segment = i;
  out.position = g.p;
  out.velocity = g.dp * timing.s_dot;
  out.acceleration = g.ddp * timing.s_dot * timing.s_dot + g.dp * timing.s_ddot;
  if (s.has_orientation) {
    out.has_orientation = true;
    out.rotation =
        Eigen::AngleAxisd(timing.s * s.rotation_angle, s.rotation_axis).toRotationMatrix() * s.rotation_start;
    out.angular_velocity = s.rotation_axis * (s.rotation_angle * timing.s_dot);
    out.angular_acceleration = s.rotation_axis * (s.rotation_angle * timing.s_ddot);
  }
  return out;
}

}  // namespace kinelab
