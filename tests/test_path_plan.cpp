// Path plans: segments rebuilt from waypoints keep their kinds and shapes, and the edits (swap,
// insert, delete, change of kind) keep the path joined, its geometry where it should stay, and
// its orientation per waypoint.
#include <gtest/gtest.h>

#include <cmath>

#include "angles.hpp"
#include "path_plan.hpp"
#include "scene_file.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

PathPlan twoLines() {
  PathPlan plan;
  plan.waypoints = {{0.6, 0.0, 0.5}, {0.6, 0.4, 0.5}, {0.2, 0.4, 0.5}};
  plan.segments.resize(2);
  plan.segments[0].duration = 4.0;
  plan.segments[1].duration = 2.0;
  return plan;
}

TEST(PathPlan, CentreArcCentreTurnsOneEndOntoTheOther) {
  const Eigen::Vector3d a(0.7, 0.1, 0.3), b(0.4, 0.5, 0.3);
  for (const double angle : {0.5 * kPi, -0.5 * kPi, 1.5 * kPi, -1.2 * kPi, 0.1}) {
    const Eigen::Vector3d centre = centreArcCentre(a, b, Eigen::Vector3d::UnitZ(), angle);
    EXPECT_NEAR((a - centre).norm(), (b - centre).norm(), 1e-12) << angle;  // on one circle
    const PathSegment arc = makeCentreArc(a, centre, Eigen::Vector3d::UnitZ(), angle, 1.0, TimingLaw::Linear);
    EXPECT_TRUE(matricesNear(arc.end, b, 1e-12)) << angle;
  }
  EXPECT_NEAR((a - centreArcCentre(a, b, Eigen::Vector3d::UnitZ(), kPi)).norm(), 0.25,
              1e-12);  // half turn: radius chord / 2
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ(), higher(0.4, 0.5, 0.4);
  EXPECT_CONTAINS(invalidArgumentMessage([&] { centreArcCentre(a, higher, z, 1.0); }), "differ by 0.1 m along it");
  EXPECT_CONTAINS(invalidArgumentMessage([&] { centreArcCentre(a, a, z, 1.0); }), "coincide");
  EXPECT_CONTAINS(invalidArgumentMessage([&] { centreArcCentre(a, b, z, 0.0); }), "non-zero");
  EXPECT_CONTAINS(invalidArgumentMessage([&] { centreArcCentre(a, b, z, 2.0 * kPi); }), "full turn");
}

TEST(PathPlan, EveryKindBuildsBetweenTheWaypointsAndKeepsItsShapeWhenOneMoves) {
  PathPlan plan = twoLines();
  for (const SegmentKind kind :
       {SegmentKind::ThreePointArc, SegmentKind::CentreArc, SegmentKind::Semicircle, SegmentKind::Line}) {
    plan.segments[0] = defaultShape(kind, plan.waypoints[0], plan.waypoints[1], plan.segments[0]);
    EXPECT_DOUBLE_EQ(plan.segments[0].duration, 4.0);  // the timing stays
    Path path = buildPath(plan);
    EXPECT_EQ(path.segments()[0].kind, kind);
    EXPECT_TRUE(matricesNear(path.sample(4.0).position, plan.waypoints[1], 1e-12)) << segmentKindName(kind);
    PathPlan moved = plan;
    moved.waypoints[1] = {0.5, 0.5, 0.5};
    path = buildPath(moved);
    EXPECT_EQ(path.segments()[0].kind, kind);
    EXPECT_TRUE(matricesNear(path.sample(4.0).position, moved.waypoints[1], 1e-12)) << segmentKindName(kind);
  }
  // The default arcs bulge by a quarter of the chord: the three-point arc passes through `via`.
  plan.segments[0] = defaultShape(SegmentKind::ThreePointArc, plan.waypoints[0], plan.waypoints[1], plan.segments[0]);
  EXPECT_NEAR((plan.segments[0].via - Eigen::Vector3d(0.6, 0.2, 0.5)).norm(), 0.1, 1e-12);
  // A centre arc cannot join waypoints at different heights: the reason names the segment.
  PathPlan climbing = twoLines();
  climbing.waypoints[1].z() = 0.7;
  climbing.segments[0] =
      defaultShape(SegmentKind::CentreArc, climbing.waypoints[0], climbing.waypoints[1], climbing.segments[0]);
  EXPECT_CONTAINS(invalidArgumentMessage([&] { buildPath(climbing); }),
                  "segment 1 (P0-P1): a centre arc's ends must lie in one plane");
}

TEST(PathPlan, SwapInsertAndRemoveKeepThePathJoined) {
  PathPlan plan = twoLines();
  swapWaypoints(plan, 0);
  EXPECT_TRUE(matricesNear(buildPath(plan).sample(0.0).position, Eigen::Vector3d(0.6, 0.4, 0.5), 0.0));
  swapWaypoints(plan, 0);
  EXPECT_THROW(swapWaypoints(plan, 2), std::out_of_range);

  // Splitting a line with the linear law leaves the motion as it was.
  const Path whole = buildPath(plan);
  insertWaypointAfter(plan, 0);
  ASSERT_EQ(plan.waypoints.size(), 4u);
  EXPECT_TRUE(matricesNear(plan.waypoints[1], Eigen::Vector3d(0.6, 0.2, 0.5), 1e-12));
  const Path split = buildPath(plan);
  for (double t = 0.0; t <= 6.0; t += 0.25)
    EXPECT_TRUE(matricesNear(split.sample(t).position, whole.sample(t).position, 1e-12)) << t;

  removeWaypoint(plan, 1);  // merges back: one segment of 4 s
  EXPECT_DOUBLE_EQ(plan.segments[0].duration, 4.0);
  removeWaypoint(plan, 2);  // the end goes with its segment
  EXPECT_EQ(plan.segments.size(), 1u);
  EXPECT_THROW(removeWaypoint(plan, 0), std::out_of_range);  // two waypoints stay
}

TEST(PathPlan, SplittingAnArcKeepsItsCircleAndTheSeedSemicircleBecomesLines) {
  PathPlan plan = twoLines();
  plan.segments[0] = defaultShape(SegmentKind::Semicircle, plan.waypoints[0], plan.waypoints[1], plan.segments[0]);
  const PathSegment semicircle = buildSegment(plan, 0);
  insertWaypointAfter(plan, 0);
  EXPECT_EQ(plan.segments[0].kind, SegmentKind::ThreePointArc);
  const Path split = buildPath(plan);
  for (double t = 0.0; t <= 4.0; t += 0.2)
    EXPECT_NEAR((split.sample(t).position - semicircle.centre).norm(), 0.2, 1e-12) << t;  // on the same circle

  AuthoredScene seed = loadScene("seed-inverse");  // its semicircle rises along z: its halves are lines
  insertWaypointAfter(seed.motion->plan, 3);
  EXPECT_EQ(seed.motion->plan.segments[3].kind, SegmentKind::Line);
  EXPECT_EQ(seed.motion->plan.segments[4].kind, SegmentKind::Line);
  EXPECT_NO_THROW(buildPath(seed.motion->plan));
}

TEST(PathPlan, OrientationsFollowTheirWaypoints) {
  AuthoredScene scene = loadScene("seed-relax-phi");  // tool angle 0 -> 360 deg over the path
  ASSERT_FALSE(scene.motion->plan.tool_angles.empty());
  auto totalTurn = [](const Path& path) {
    double turn = 0.0;
    for (const PathSegment& s : path.segments()) turn += s.rotation_angle;
    return turn;
  };
  const double before = totalTurn(scene.motion->path);
  insertWaypointAfter(scene.motion->plan, 1);
  EXPECT_NEAR(totalTurn(buildPath(scene.motion->plan)), before, 1e-12);  // the whole turn survives a split
  removeWaypoint(scene.motion->plan, 2);
  EXPECT_NEAR(totalTurn(buildPath(scene.motion->plan)), before, 1e-12);
  EXPECT_EQ(scene.motion->plan.tool_angles.size(), scene.motion->plan.waypoints.size());
  swapWaypoints(scene.motion->plan, 0);  // the first segment now turns back
  EXPECT_NEAR(buildPath(scene.motion->plan).segments()[0].rotation_angle,
              -scene.motion->path.segments()[0].rotation_angle, 1e-12);
}

TEST(PathPlan, MakingASegmentACircleInsertsItClosedAndKeepsTheRestOfThePath) {
  PathPlan plan = twoLines();
  const Path before = buildPath(plan);
  setSegmentKind(plan, 0, SegmentKind::Circle);
  ASSERT_EQ(plan.waypoints.size(), 4u);
  EXPECT_EQ(plan.waypoints[1], plan.waypoints[0]);      // the circle closes on a copy of its start
  EXPECT_EQ(plan.segments[1].kind, SegmentKind::Line);  // then the old segment, as it was
  const Path path = buildPath(plan);
  EXPECT_NEAR((path.sample(2.0).position - plan.segments[0].centre).norm(), 0.2, 1e-12);  // radius: half the chord
  EXPECT_TRUE(matricesNear(path.sample(path.duration()).position, before.sample(before.duration()).position, 1e-15));
  // Moving the circle's start (or its end, the same point) carries the whole circle along.
  moveWaypoint(plan, 1, Eigen::Vector3d(0.7, 0.0, 0.5));
  EXPECT_EQ(plan.waypoints[0], Eigen::Vector3d(0.7, 0.0, 0.5));
  EXPECT_TRUE(matricesNear(plan.waypoints[1], plan.waypoints[0], 1e-12));
  EXPECT_TRUE(matricesNear(plan.segments[0].centre, Eigen::Vector3d(0.7, 0.2, 0.5), 1e-12));
  EXPECT_NO_THROW(buildPath(plan));
  // Inserting in a circle splits it into two half circles about the same centre.
  PathPlan split = plan;
  insertWaypointAfter(split, 0);
  EXPECT_EQ(split.segments[0].kind, SegmentKind::Circle);
  EXPECT_DOUBLE_EQ(split.segments[0].turns + split.segments[1].turns, 1.0);
  EXPECT_TRUE(matricesNear(split.waypoints[1], Eigen::Vector3d(0.7, 0.4, 0.5), 1e-12));  // across the centre
  EXPECT_NO_THROW(buildPath(split));
  // Back to a line: the circle goes, the path is the two lines again.
  setSegmentKind(plan, 0, SegmentKind::Line);
  EXPECT_EQ(plan.waypoints.size(), 3u);
  EXPECT_NO_THROW(buildPath(plan));
  // Deleting a circle's end takes the circle with it.
  setSegmentKind(plan, 0, SegmentKind::Circle);
  removeWaypoint(plan, 1);
  EXPECT_EQ(plan.waypoints.size(), 3u);
  EXPECT_EQ(plan.segments[0].kind, SegmentKind::Line);
  EXPECT_DOUBLE_EQ(plan.segments[0].duration, 4.0);
}

TEST(PathPlan, ACircleEndingElsewhereThanTheNextWaypointIsRefused) {
  PathPlan plan = twoLines();
  plan.segments[0].kind = SegmentKind::Circle;
  plan.segments[0].centre = {0.6, 0.2, 0.5};
  EXPECT_CONTAINS(invalidArgumentMessage([&] { buildPath(plan); }),
                  "a circle of 1 turns ends at (0.6   0 0.5), so the next waypoint must be there");
  plan.segments[0].turns =
      0.5;  // half a turn from (0.6, 0, 0.5) about (0.6, 0.2) reaches (0.6, 0.4): the next waypoint
  EXPECT_NO_THROW(buildPath(plan));
}

}  // namespace
}  // namespace kinelab::test
