// Plots of CLIK runs: what each log column means (units, factors), one axis per unit with limit
// bands, refusals that name what the run has, and the note of a diverged run.
#include <gtest/gtest.h>

#include "angles.hpp"
#include "clik_figures.hpp"
#include "scene_document.hpp"

namespace kinelab {
namespace {

struct SeedRun {
  SceneDocument document = loadDocument("seed-inverse");
  ClikResult run = runClik(document.robot, document.motion->path, document.motion->initial_q, document.motion->clik);
};

const SeedRun& seedRun() {
  static const SeedRun run;
  return run;
}

TEST(ClikFigures, ColumnsMeanTheirQuantityInTheUnitAClassReads) {
  const Robot& robot = seedRun().document.robot;
  EXPECT_EQ(columnMeaning("q1", robot)->unit, "deg");
  EXPECT_DOUBLE_EQ(columnMeaning("q1", robot)->factor, kDegreesPerRadian);
  EXPECT_EQ(columnMeaning("d3", robot)->unit, "m");  // the prismatic column stays in m
  EXPECT_EQ(columnMeaning("d3_dot", robot)->unit, "m/s");
  EXPECT_EQ(columnMeaning("q2_dot", robot)->unit, "deg/s");
  EXPECT_EQ(columnMeaning("err_rx", robot)->unit, "deg");  // orientation errors are logged in rad, plotted in deg
  EXPECT_DOUBLE_EQ(columnMeaning("err_rz", robot)->factor, kDegreesPerRadian);
  EXPECT_EQ(columnMeaning("err_norm", robot)->quantity, "position error");
  EXPECT_FALSE(columnMeaning("t", robot));
  EXPECT_FALSE(columnMeaning("q9", robot));
}

TEST(ClikFigures, RevoluteAndPrismaticJointsGetTheirOwnAxesAndLimitBands) {
  const SeedRun& s = seedRun();
  const plot::Figure figure = clikFigure(s.run.log, s.document.robot, {"q1", "q2", "d3", "q4"});
  ASSERT_EQ(figure.axes.size(), 2u);
  EXPECT_EQ(figure.axes[0].unit, "deg");
  EXPECT_EQ(figure.axes[1].unit, "m");
  EXPECT_EQ(figure.series[2].axis, 1);
  ASSERT_EQ(figure.bands.size(), 4u);
  EXPECT_DOUBLE_EQ(figure.bands[1].hi, 45.0);  // q2's upper limit, in deg
  EXPECT_DOUBLE_EQ(figure.bands[2].lo, 0.25);  // d3's lower limit, in m
  // The values are the log's, scaled: q1 at the last row, in deg.
  const int last = s.run.log.rows - 1;
  EXPECT_DOUBLE_EQ(figure.series[0].y->back(), s.run.log.joint(last, 0) * kDegreesPerRadian);
  EXPECT_EQ(figure.series[0].x->size(), static_cast<std::size_t>(s.run.log.rows));
}

TEST(ClikFigures, RefusesAThirdUnitAndNamesTheSeriesARunHas) {
  const SeedRun& s = seedRun();
  try {
    clikFigure(s.run.log, s.document.robot, {"q1", "d3", "q1_dot"});
    ADD_FAILURE() << "three units in one plot";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at most two units"), std::string::npos) << e.what();
  }
  try {
    clikFigure(s.run.log, s.document.robot, {"err_nrom"});
    ADD_FAILURE() << "a misspelt series";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("err_norm"), std::string::npos) << e.what();
  }
}

TEST(ClikFigures, ARunThatDivergesSaysSoNextToThePlot) {
  SceneDocument d = loadDocument("seed-inverse-ik-start");
  d.motion->clik.gain.fill(2500.0);  // K dt = 2.5: Euler integration is unstable
  const ClikResult run = runClik(d.robot, d.motion->path, d.motion->initial_q, d.motion->clik);
  ASSERT_TRUE(run.diverged);
  EXPECT_NE(runNote(run).find("diverged"), std::string::npos) << runNote(run);
  EXPECT_EQ(runNote(runClik(d.robot, d.motion->path, d.motion->initial_q,
                            loadDocument("seed-inverse-ik-start").motion->clik)),
            "");
}

TEST(ClikFigures, AKeptRunIsComparedOnEveryTabWhereBothRunsLoggedTheSeries) {
  const SeedRun& s = seedRun();
  SceneDocument transpose = loadDocument("seed-inverse");
  transpose.motion->clik.method = ClikMethod::Transpose;
  const ClikResult kept =
      runClik(transpose.robot, transpose.motion->path, transpose.motion->initial_q, transpose.motion->clik);
  plot::Figure joints =
      clikFigure(s.run.log, s.document.robot, tabColumns(PlotTab::Joints, s.run.log, s.document.robot));
  addComparisonRun(joints, kept.log, s.document.robot, "transpose");
  ASSERT_EQ(joints.series.size(), 8u);  // four joints, each with its kept copy
  for (std::size_t k = 0; k < 4; ++k) {
    const plot::Series &own = joints.series[k], &copy = joints.series[k + 4];
    EXPECT_EQ(copy.name, own.name + " (transpose)");
    EXPECT_EQ(copy.axis, own.axis);  // d3 on the metre axis with its own run
    EXPECT_EQ(copy.colour.r, own.colour.r);
    EXPECT_LT(copy.colour.a, own.colour.a);
    EXPECT_EQ(copy.y->back(),
              kept.log.joint(kept.log.rows - 1, static_cast<int>(k)) * (k == 2 ? 1.0 : kDegreesPerRadian));
  }
  EXPECT_EQ(joints.bands.size(), 4u);  // the kept run adds no limit bands of its own
  // A series the kept run did not log gets no copy (q1, renamed away in the kept log).
  plot::Figure error = clikFigure(s.run.log, s.document.robot, {"err_norm", "q1"});
  ClikLog without_q1 = kept.log;
  without_q1.columns[static_cast<std::size_t>(without_q1.column("q1"))] = "renamed";
  addComparisonRun(error, without_q1, s.document.robot, "kept");
  ASSERT_EQ(error.series.size(), 3u);
  EXPECT_EQ(error.series[2].name, "err_norm (kept)");
}

TEST(ClikFigures, ARunThatRanAwayIsMarkedWhereThePathLeftTheReachAndWhereItRanAway) {
  ClikResult run = seedRun().run;
  plot::Figure clean = clikFigure(run.log, seedRun().document.robot, {"err_norm"});
  markRun(clean, run, nullptr);
  EXPECT_TRUE(clean.markers.empty());
  run.runaway_time = 2.47;
  run.runaway_end = run.log.time(run.log.rows - 1);  // whirling to the end
  run.violations.clear();
  PathFeasibility feasibility;
  feasibility.first_infeasible_time = 2.5;
  feasibility.problem = ReachProblem{2.5, 0, 1, "P1 is 0.8602 m from joint 1's axis; the arm reaches 0.8 m"};
  plot::Figure figure = clikFigure(run.log, seedRun().document.robot, {"err_norm"});
  markRun(figure, run, &feasibility);
  ASSERT_EQ(figure.markers.size(), 2u);
  EXPECT_DOUBLE_EQ(figure.markers[0].x, 2.5);
  EXPECT_EQ(figure.markers[0].label, "out of reach 2.5 s");
  EXPECT_DOUBLE_EQ(figure.markers[1].x, 2.47);
  EXPECT_EQ(figure.markers[1].label, "ran away 2.47 s");
  EXPECT_EQ(figure.note, "ran away at t = 2.47 s: from there the arm whirls instead of following the path");
  // A run that comes back to the path says when, in the note and with a third marker.
  run.runaway_end = 37.0;
  plot::Figure back = clikFigure(run.log, seedRun().document.robot, {"err_norm"});
  markRun(back, run, &feasibility);
  ASSERT_EQ(back.markers.size(), 3u);
  EXPECT_EQ(back.markers[2].label, "tracks again 37 s");
  EXPECT_EQ(back.note, "ran away at t = 2.47 s: the arm whirls instead of following the path until 37 s");
}

TEST(ClikFigures, TabsListOnlyWhatTheRunLogged) {
  const SeedRun& s = seedRun();
  EXPECT_EQ(tabColumns(PlotTab::Rates, s.run.log, s.document.robot),
            (std::vector<std::string>{"q1_dot", "q2_dot", "d3_dot", "q4_dot"}));
  EXPECT_TRUE(tabColumns(PlotTab::Clearance, s.run.log, s.document.robot).empty());  // no obstacles
}

}  // namespace
}  // namespace kinelab
