// A scene's run read from its keys (path, initial, clik, obstacles): a scene file's own, or a
// lesson step's over the run of the scene it shows.
#include "scene_file.hpp"

#include <cmath>
#include <sstream>

#include "angles.hpp"
#include "forward_kinematics.hpp"
#include "path_feasibility.hpp"
#include "rigid_transform.hpp"
#include "scara_ik.hpp"
#include "spherical_wrist_ik.hpp"
#include "yaml_fields.hpp"

namespace kinelab {
namespace {

int componentIndex(const Field& f) {
  const std::string name = f.choice({"x", "y", "z", "rx", "ry", "rz"});
  for (int k = 0; k < 6; ++k)
    if (name == taskComponentName(k)) return k;
  return 0;
}

/// Tool rotation with heading 0 for a SCARA-shaped robot (its home rotation turned back about z).
Eigen::Matrix3d headingZeroRotation(const Robot& robot) {
  const Eigen::Matrix3d home = forwardKinematics(robot, Eigen::VectorXd::Zero(robot.dof())).linear();
  return Eigen::AngleAxisd(-toolHeading(home), Eigen::Vector3d::UnitZ()).toRotationMatrix() * home;
}

/// A full circle's centre and turns, each rule checked where the file states it: the start in the
/// circle's plane (at `centre`), the next waypoint where the circle ends (at that waypoint).
void readCircle(const Field& s, const Field& waypoint_list, const std::vector<Eigen::Vector3d>& waypoints,
                std::size_t i, const Units& units, SegmentPlan& circle) {
  const Field centre = s.child("centre");
  circle.centre = readPoint(centre, units.length);
  if (s.has("turns")) circle.turns = s.child("turns").number(ranges::kCircleTurns);
  const PathSegment geometry = buildAt(centre, [&] {
    return makeCircle(waypoints[i], circle.centre, circle.axis, circle.turns, circle.duration, circle.law);
  });
  if ((geometry.end - waypoints[i + 1]).norm() > 1e-6) {
    std::ostringstream out;
    out << "segment " << i + 1 << " is a circle of " << numberText(circle.turns) << " turns from P" << i
        << ", so it ends at (" << geometry.end.transpose() << "): this waypoint must be there"
        << (std::abs(circle.turns - std::round(circle.turns)) < 1e-12 ? " (whole turns return to the start)" : "");
    waypoint_list.element(i + 1).fail(out.str());
  }
}

/// The waypoints' orientations, when the path gives them: `tool_angle` (a SCARA's heading per
/// waypoint) or `rpy` (roll, pitch, yaw per waypoint).
void readOrientations(const Field& f, const Robot& robot, const Units& units, PathPlan& plan) {
  const std::size_t count = plan.waypoints.size();
  if (f.has("tool_angle") && f.has("rpy")) f.fail("give 'tool_angle' or 'rpy' for the orientation, not both");
  if (f.has("tool_angle")) {
    const Field ta = f.child("tool_angle");
    const std::vector<double> values = ta.numbers(count, ranges::kAngle, units.angle);
    std::string why;
    if (!ScaraGeometry::fromRobot(robot, &why))
      ta.fail("a tool angle needs a SCARA-shaped robot (" + why + "); use rpy");
    const Eigen::Matrix3d zero = headingZeroRotation(robot);
    for (double v : values) {
      plan.tool_angles.push_back(v);
      plan.rotations.push_back(Eigen::AngleAxisd(v, Eigen::Vector3d::UnitZ()).toRotationMatrix() * zero);
    }
  } else if (f.has("rpy")) {
    const Field rpy = f.child("rpy");
    if (rpy.sequenceSize(count) != count) rpy.fail("needs one [roll, pitch, yaw] per waypoint");
    for (std::size_t i = 0; i < count; ++i) {
      const std::vector<double> a = rpy.element(i).numbers(3, ranges::kAngle, units.angle);
      plan.rotations.push_back(rotationFromRpy(a[0], a[1], a[2]));
    }
  }
}

/// A centre arc: the file gives the centre (what a reader checks against a drawing); the plan
/// keeps the angle, from which the centre follows once the ends are known: the two must agree.
void readCentreArc(const Field& s, const std::vector<Eigen::Vector3d>& waypoints, std::size_t i, const Units& units,
                   SegmentPlan& segment) {
  segment.angle = s.child("angle").number(ranges::kAngle, units.angle);
  const Eigen::Vector3d centre = readPoint(s.child("centre"), units.length);
  const PathSegment from_centre = buildAt(s, [&] {
    return makeCentreArc(waypoints[i], centre, segment.axis, segment.angle, segment.duration, segment.law);
  });
  if ((from_centre.end - waypoints[i + 1]).norm() > 1e-6) {
    std::ostringstream out;
    out << "the centre arc ends at (" << from_centre.end.transpose() << "), not at waypoint " << i + 2 << " ("
        << waypoints[i + 1].transpose() << ")";
    s.fail(out.str());
  }
}

/// Segment i (from waypoint i to i + 1): its kind, duration, timing law and shape.
SegmentPlan readSegment(const Field& s, const Field& wp, const std::vector<Eigen::Vector3d>& waypoints, std::size_t i,
                        const Units& units) {
  s.expectMap({"type", "duration", "timing", "accel_fraction", "axis", "direction", "via", "centre", "angle", "turns"});
  SegmentPlan segment;
  segment.kind = s.child("type").choice(kSegmentKindNames);
  segment.duration = s.child("duration").number(ranges::kPathDuration);
  segment.law = s.has("timing") ? s.child("timing").choice(kTimingLawNames) : TimingLaw::Linear;
  if (s.has("axis")) segment.axis = readPoint(s.child("axis"), 1.0);
  if (s.has("accel_fraction")) segment.accel_fraction = s.child("accel_fraction").number(ranges::kAccelFraction);
  if (segment.kind == SegmentKind::Semicircle) {
    segment.counterclockwise = s.child("direction").choice({"counterclockwise", "clockwise"}) == "counterclockwise";
  } else if (segment.kind == SegmentKind::ThreePointArc) {
    segment.via = readPoint(s.child("via"), units.length);
  } else if (segment.kind == SegmentKind::CentreArc) {
    readCentreArc(s, waypoints, i, units, segment);
  } else if (segment.kind == SegmentKind::Circle) {
    readCircle(s, wp, waypoints, i, units, segment);
  }
  return segment;
}

PathPlan readPath(const Field& f, const Robot& robot, const Units& units) {
  PathPlan plan;
  f.expectMap({"waypoints", "segments", "tool_angle", "rpy"});
  const Field wp = f.child("waypoints");
  const std::size_t count = wp.sequenceSize(static_cast<std::size_t>(ranges::kWaypoints.highest));
  if (count < 2) wp.fail("a path needs at least 2 waypoints");
  for (std::size_t i = 0; i < count; ++i) plan.waypoints.push_back(readPoint(wp.element(i), units.length));
  const Field segments = f.child("segments");
  if (segments.sequenceSize(count) != count - 1)
    segments.fail("has " + std::to_string(segments.sequenceSize()) + " segments for " + std::to_string(count) +
                  " waypoints (segment i joins waypoint i to waypoint i+1)");
  readOrientations(f, robot, units, plan);
  for (std::size_t i = 0; i + 1 < count; ++i) {
    const Field s = segments.element(i);
    plan.segments.push_back(readSegment(s, wp, plan.waypoints, i, units));
    buildAt(s, [&] { return buildSegment(plan, i); });
  }
  return plan;
}

/// The task components (`task`) and those relaxed of them (`relax`): lists of x, y, z, rx, ry, rz.
/// A task given relaxes nothing but what `relax` names: none of what was relaxed before it.
void readTask(const Field& f, ClikOptions& o) {
  if (f.has("task")) {
    const Field task = f.child("task");
    o.task.fill(false);
    o.relaxed.fill(false);
    for (std::size_t i = 0; i < task.sequenceSize(6); ++i) o.task[componentIndex(task.element(i))] = true;
  }
  if (f.has("relax")) {
    const Field relax = f.child("relax");
    o.relaxed.fill(false);
    for (std::size_t i = 0; i < relax.sequenceSize(6); ++i) {
      const int k = componentIndex(relax.element(i));
      if (!o.task[k])
        relax.element(i).fail(std::string("'") + taskComponentName(k) +
                              "' is not in the task, so it cannot be relaxed");
      o.relaxed[k] = true;
    }
  }
}

/// One gain for every component, or a map of the components given.
void readGain(const Field& gain, ClikOptions& o) {
  if (gain.isScalar()) return o.gain.fill(gain.number(ranges::kGain));
  gain.expectMap({"x", "y", "z", "rx", "ry", "rz"});
  for (int k = 0; k < 6; ++k)
    if (gain.has(taskComponentName(k))) o.gain[k] = gain.child(taskComponentName(k)).number(ranges::kGain);
}

/// `joint_rate_limit` (one per joint) and `rate_override` (a joint named, driven at a rate), each in
/// the file's unit for its joint's kind.
void readJointRates(const Field& f, const Robot& robot, const Units& units, ClikOptions& o) {
  const auto unit = [&](int i) { return robot.joints()[i].isRevolute() ? units.angle : units.length; };
  if (f.has("joint_rate_limit")) {
    const Field limit = f.child("joint_rate_limit");
    limit.expectNumberCount(robot.dof());
    Eigen::VectorXd rates(robot.dof());
    for (int i = 0; i < robot.dof(); ++i) rates[i] = limit.element(i).number(ranges::kJointRateLimit, unit(i));
    o.joint_rate_limit = rates;
  }
  if (f.has("rate_override")) {
    const Field r = f.child("rate_override");
    r.expectMap({"joint", "rate"});
    const std::string name = r.child("joint").text();
    int index = -1;
    for (int i = 0; i < robot.dof(); ++i)
      if (robot.joints()[i].name == name) index = i;
    if (index < 0) r.child("joint").fail("no joint named " + quote(name));
    o.joint_rate_override = std::make_pair(index, r.child("rate").number(ranges::kJointRateOverride, unit(index)));
  }
}

/// `clik:` over `o`: the keys given change their settings, the rest stay.
void readClik(const Field& f, const Robot& robot, const Path& path, const Units& units, ClikOptions& o) {
  f.expectMap({"method", "dt", "gain", "task", "relax", "damping", "secondary", "joint_rate_limit", "rate_override",
               "divergence_bound", "settle_time"});
  if (f.has("method")) o.method = f.child("method").choice(kClikMethodNames);
  if (f.has("dt")) o.dt = f.child("dt").number(ranges::kDt);
  readTask(f, o);
  if (f.has("gain")) readGain(f.child("gain"), o);
  if (f.has("damping")) o.damping = f.child("damping").number(ranges::kDamping, units.length);
  if (f.has("secondary")) {
    const Field s = f.child("secondary");
    s.expectMap({"objective", "k0"});
    o.secondary = s.child("objective").choice(kSecondaryObjectiveNames);
    if (s.has("k0")) o.k0 = s.child("k0").number(ranges::kK0);
  }
  readJointRates(f, robot, units, o);
  if (f.has("divergence_bound"))
    o.divergence_bound = f.child("divergence_bound").number(ranges::kDivergenceBound, units.length);
  if (f.has("settle_time")) {
    const Field settle = f.child("settle_time");
    o.settle_time = settle.number();
    if (const std::string problem = path.momentProblem(*o.settle_time); !problem.empty()) settle.fail(problem);
  }
  if (const std::string problem = clikStabilityProblem(o); !problem.empty()) f.fail(problem);
}

/// The closed-form branch at the path start: the one `branch` names, else the one within the limits
/// nearest the middle of the joint ranges.
Eigen::VectorXd wristBranchAtStart(const Field& f, const Robot& robot, const SphericalWristGeometry& wrist,
                                   const Path& path, std::string& note) {
  const PathSample start = path.sample(0.0);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = start.position;
  pose.linear() = start.rotation;
  const WristIkResult ik = solveSphericalWristIk(robot, wrist, pose);
  const Eigen::VectorXd middle = robot.midConfiguration();
  const WristIkSolution* chosen = nullptr;
  std::string names;
  for (int k = 0; k < ik.count; ++k) {
    const WristIkSolution& s = ik.solutions[k];
    names += (names.empty() ? "" : "; ") + s.name() + (s.within_limits ? "" : " (outside limits)");
    if (f.has("branch") ? s.name() == f.child("branch").text()
                        : s.within_limits && (!chosen || (s.q - middle).norm() < (chosen->q - middle).norm()))
      chosen = &s;
  }
  if (f.has("branch") && !chosen)
    f.child("branch").fail("no branch " + quote(f.child("branch").text()) + " at the path start (branches: " + names +
                           ")");
  if (f.has("branch") && !chosen->within_limits)
    f.child("branch").fail("branch " + quote(chosen->name()) + " breaks a joint limit at the path start");
  if (!chosen)
    f.fail("no IK solution within the joint limits at the path start: " + (ik.reason.empty() ? names : ik.reason));
  note = "closed-form IK at the path start, " + chosen->name();
  return chosen->q;
}

Eigen::VectorXd readInitial(const Field& f, const Robot& robot, const Path& path, const Units& units,
                            std::string& note) {
  f.expectMap({"q", "from", "elbow", "branch"});
  if (f.has("q")) {
    if (f.has("from")) f.fail("give either 'q' or 'from', not both");
    const Field qf = f.child("q");
    qf.expectNumberCount(robot.dof());
    Eigen::VectorXd q(robot.dof());
    for (int i = 0; i < robot.dof(); ++i) {
      const bool revolute = robot.joints()[i].isRevolute();
      q[i] = qf.element(i).number(revolute ? ranges::kAngle : ranges::kLength, revolute ? units.angle : units.length);
    }
    note = "as given";
    return q;
  }
  f.child("from").choice({"path-start"});
  if (const auto wrist = SphericalWristGeometry::fromRobot(robot); wrist && path.hasOrientation())
    return wristBranchAtStart(f, robot, *wrist, path, note);
  if (f.has("branch"))
    f.child("branch").fail(
        "'branch' applies to arms with a spherical wrist (puma560, stanford) on a path with an orientation");
  const auto scara = ScaraGeometry::fromRobot(robot);
  std::optional<Elbow> elbow;
  if (f.has("elbow")) {
    if (!scara) f.child("elbow").fail("'elbow' applies to SCARA-shaped robots only");
    elbow = f.child("elbow").choice({"negative", "positive"}) == "positive" ? Elbow::Positive : Elbow::Negative;
  } else if (scara) {
    elbow = Elbow::Negative;
  }
  const PathPointIk ik = solvePathPoint(robot, scara, path.sample(0.0), robot.midConfiguration(), elbow);
  if (!ik.solved) {
    f.fail(std::string(scara ? "no IK solution within the joint limits at the path start on the requested elbow"
                             : "no IK solution at the path start") +
           (ik.reason.empty() ? "" : ": " + ik.reason));
  }
  if (scara)
    note = std::string("closed-form IK at the path start, elbow q2 ") + (*elbow == Elbow::Negative ? "< 0" : ">= 0");
  else
    note = "numerical IK at the path start";
  return ik.q;
}

std::vector<SphereObstacle> readObstacles(const Field& f, const Units& units) {
  std::vector<SphereObstacle> spheres;
  for (std::size_t i = 0; i < f.sequenceSize(static_cast<std::size_t>(ranges::kObstacles.highest)); ++i) {
    const Field o = f.element(i);
    o.expectMap({"centre", "radius"});
    spheres.push_back(
        {readPoint(o.child("centre"), units.length), o.child("radius").number(ranges::kObstacleRadius, units.length)});
  }
  return spheres;
}

/// The run's parts checked together, at the first of `keys` that `root` gives (a lesson step's
/// problem lies in what it changed of its subject's run), else at `root`.
Field firstGiven(const Field& root, std::initializer_list<const char*> keys) {
  for (const char* key : keys)
    if (root.has(key)) return root.child(key);
  return root;
}

void checkRun(const Field& root, const Robot& robot, const SceneMotion& motion) {
  const ClikOptions& clik = motion.clik;
  if (const std::string problem = clikSizeProblem(robot, motion.path, clik); !problem.empty()) {
    const Field where = firstGiven(root, {"clik", "path", "obstacles"});  // obstacles add the clearance's column
    (where.has("dt") ? where.child("dt") : where).fail(problem);
  }
  if (clik.secondary == SecondaryObjective::Obstacle && clik.obstacles.empty())
    firstGiven(root, {"obstacles", "clik"}).fail("the obstacle objective needs an 'obstacles' list");
  for (int k = 3; k < 6; ++k)
    if (clik.task[k] && !motion.path.hasOrientation())
      firstGiven(root, {"clik", "path"})
          .fail(std::string("task component ") + taskComponentName(k) +
                " needs a path orientation (tool_angle or rpy)");
  if (clik.settle_time)  // a subject's, on the step's own path
    if (const std::string problem = motion.path.momentProblem(*clik.settle_time); !problem.empty())
      firstGiven(root, {"path"}).fail("CLIK's settle_time: " + problem);
}

}  // namespace

SceneMotion readMotion(const Field& root, const Robot& robot, const SceneMotion* base, const Units& units) {
  SceneMotion motion = base ? *base : SceneMotion{};
  if (!base || root.has("path")) {
    const Field path = root.child("path");
    motion.plan = readPath(path, robot, units);
    motion.path = buildAt(path, [&] { return buildPath(motion.plan); });
  }
  if (root.has("clik")) readClik(root.child("clik"), robot, motion.path, units, motion.clik);
  if (root.has("obstacles")) motion.clik.obstacles = readObstacles(root.child("obstacles"), units);
  checkRun(root, robot, motion);
  if (root.has("initial")) {
    motion.initial_q = readInitial(root.child("initial"), robot, motion.path, units, motion.initial_note);
  } else if (!base) {
    motion.initial_q = robot.midConfiguration();
    motion.initial_note = "the middle of the joint ranges";
  } else if (root.has("path")) {
    motion.initial_note = "the scene's start, not solved again on this path";
  }
  return motion;
}

SceneMotion changedMotion(const std::string& text, const std::string& source, const Robot& robot,
                          const SceneMotion* base) {
  const Field root = parseYaml(text, source, YamlText::Generated);  // the caller wrote no file: no lines
  root.expectMap({"clik", "initial", "path", "obstacles"});
  return readMotion(root, robot, base, Units{});
}

}  // namespace kinelab
