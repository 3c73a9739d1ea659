// The plot module against hand-worked cases: nice steps, decades, tick labels, zoom and pan
// maths, fitting, per-column decimation that keeps spikes, the legend's hit boxes, SVG escaping.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <initializer_list>

#include "axis_ticks.hpp"
#include "plot_layout.hpp"
#include "svg_writer.hpp"

namespace kinelab::plot {
namespace {

TEST(AxisTicks, NiceStepsAreOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(niceStep(1.0, 5), 0.2);
  EXPECT_DOUBLE_EQ(niceStep(37.0, 5), 10.0);
  EXPECT_DOUBLE_EQ(niceStep(40.0, 8), 5.0);
  EXPECT_DOUBLE_EQ(niceStep(180.0, 4), 50.0);
  EXPECT_DOUBLE_EQ(niceStep(3e-6, 6), 5e-7);
  EXPECT_THROW(niceStep(0.0, 5), std::invalid_argument);
  EXPECT_THROW(niceStep(std::nan(""), 5), std::invalid_argument);
}

TEST(AxisTicks, LinearTicksCoverTheRangeOnMultiplesOfTheStep) {
  EXPECT_EQ(linearTicks(0.0, 40.0, 8), (std::vector<double>{0, 5, 10, 15, 20, 25, 30, 35, 40}));
  // A joint of [-90, 90] deg with padding.
  EXPECT_EQ(linearTicks(-93.0, 93.0, 10), (std::vector<double>{-80, -60, -40, -20, 0, 20, 40, 60, 80}));
  EXPECT_EQ(linearTicks(-93.0, 93.0, 6), (std::vector<double>{-50, 0, 50}));
  EXPECT_TRUE(linearTicks(1.0, 1.0, 5).empty());
}

TEST(AxisTicks, DecadesAreWholePowersThinnedToFit) {
  // The error plot's 1e-10 .. 1e0.3 had only its ends, as "1e-10.2" and "1e0.3".
  EXPECT_EQ(decadeTicks(-10.2, 0.3, 12), (std::vector<int>{-10, -9, -8, -7, -6, -5, -4, -3, -2, -1, 0}));
  EXPECT_EQ(decadeTicks(-10.2, 0.3, 6), (std::vector<int>{-10, -8, -6, -4, -2, 0}));
  EXPECT_EQ(decadeLabel(-9), "1e-9");
  EXPECT_EQ(decadeLabel(0), "1e0");
}

TEST(AxisTicks, LabelsCarryTheDecimalsTheStepNeeds) {
  EXPECT_EQ(tickLabel(1.5, 0.5), "1.5");
  EXPECT_EQ(tickLabel(-90.0, 10.0), "-90");
  EXPECT_EQ(tickLabel(0.25, 0.05), "0.25");
  EXPECT_EQ(tickLabel(1e-17, 0.1), "0");  // a rounding residue is zero, not "1e-17"
  EXPECT_EQ(tickLabel(2e-5, 1e-5), "2e-05");
}

TEST(AxisTicks, SmallLengthsReadInMillimetresMicrometresOrNanometres) {
  EXPECT_EQ(shownUnit("m", 0.0065).unit, "mm");
  EXPECT_DOUBLE_EQ(shownUnit("m", 0.0065).factor, 1e3);
  EXPECT_EQ(shownUnit("m", 1.1e-5).unit, "\u00B5m") << "an error of 11 um, not 1.1e-05 mm";
  EXPECT_DOUBLE_EQ(shownUnit("m", 1.1e-5).factor, 1e6);
  EXPECT_EQ(shownUnit("m", 3e-9).unit, "nm");
  EXPECT_EQ(shownUnit("m/s", 2e-5).unit, "\u00B5m/s");
  EXPECT_EQ(shownUnit("m", 0.64).unit, "m");
  EXPECT_EQ(shownUnit("deg", 0.01).unit, "deg");
}

TEST(AxisRange, ZoomKeepsThePointUnderTheMouseAndPanMovesBySpans) {
  const AxisRange time{0.0, 40.0, false};
  const AxisRange zoomed = zoomAbout(time, 0.5, 0.25);  // the mouse over t = 10 s
  EXPECT_DOUBLE_EQ(zoomed.lo, 5.0);
  EXPECT_DOUBLE_EQ(zoomed.hi, 25.0);
  EXPECT_DOUBLE_EQ(zoomed.fromUnit(0.25), 10.0);
  const AxisRange panned = panBy(zoomed, -0.25);
  EXPECT_DOUBLE_EQ(panned.lo, 0.0);
  EXPECT_DOUBLE_EQ(panned.hi, 20.0);
  EXPECT_NEAR(zoomAbout(zoomAbout(time, 0.8, 0.3), 1.25, 0.3).lo, time.lo, 1e-12);  // zooming back undoes it
  EXPECT_THROW(zoomAbout(time, 0.0, 0.5), std::invalid_argument);
}

TEST(AxisRange, LogAxesMapDecadesEvenlyAndZoomInDecades) {
  const AxisRange error{1e-10, 1e0, true};
  EXPECT_DOUBLE_EQ(error.toUnit(1e-5), 0.5);
  EXPECT_TRUE(std::isnan(error.toUnit(0.0)));
  EXPECT_TRUE(std::isnan(error.toUnit(-1.0)));
  const AxisRange zoomed = zoomAbout(error, 0.5, 0.5);
  EXPECT_NEAR(std::log10(zoomed.lo), -7.5, 1e-12);
  EXPECT_NEAR(std::log10(zoomed.hi), -2.5, 1e-12);
}

TEST(AxisRange, BoxZoomTakesEitherOrderAndNeverAnEmptyAxis) {
  const AxisRange r{0.0, 10.0, false};
  EXPECT_EQ(between(r, 0.6, 0.2), (AxisRange{2.0, 6.0, false}));
  const AxisRange click = between(r, 0.5, 0.5);
  EXPECT_GT(click.hi, click.lo);
}

AxisRange fitted(std::initializer_list<double> values, bool log, double pad) {
  Extent extent(log);
  for (const double v : values) extent.add(v);
  return extent.range(pad);
}

TEST(AxisRange, FittingSkipsWhatTheAxisCannotShow) {
  const AxisRange log = fitted({1e-9, std::nan(""), 1e-3, 0.0, -1.0, INFINITY}, true, 0.0);
  EXPECT_NEAR(log.lo, 1e-9, 1e-21);
  EXPECT_NEAR(log.hi, 1e-3, 1e-15);
  const AxisRange flat = fitted({2.0, 2.0}, false, 0.05);
  EXPECT_LT(flat.lo, 2.0);
  EXPECT_GT(flat.hi, 2.0);
  EXPECT_EQ(fitted({}, false, 0.05), (AxisRange{-0.5, 0.5, false}));
  EXPECT_EQ(fitted({}, true, 0.05), (AxisRange{1e-1, 1e1, true}));
  // The pad spares a share of the span on each side (in decades on a log axis).
  const AxisRange padded = fitted({10.0, 1000.0}, true, 0.5);
  EXPECT_NEAR(padded.lo, 1.0, 1e-12);
  EXPECT_NEAR(padded.hi, 1e4, 1e-8);
}

/// A run like the seed's singular start: a 1.2e4 spike at t = 0.002 s, small values after.
Figure spikyFigure() {
  auto time = std::make_shared<std::vector<double>>();
  std::vector<double> rate;
  for (int i = 0; i <= 40000; ++i) {
    time->push_back(i * 1e-3);
    rate.push_back(i == 2 ? 1.2e4 : std::sin(i * 1e-3));
  }
  Figure f;
  f.axes = {{"joint rate", "deg/s", false}};
  f.series = {{"q1_dot", seriesColour(0), time, std::make_shared<const std::vector<double>>(rate), 0, true}};
  return f;
}

TextMetrics fixedMetrics() {
  return {[](const std::string& s) { return 8.0f * static_cast<float>(s.size()); }, 16.0f};
}

TEST(PlotLayout, DecimationKeepsTheSpikeAndDrawsFewPointsPerColumn) {
  const Figure f = spikyFigure();
  const Picture p = layoutPlot(f, fitView(f), 800.0f, 300.0f, fixedMetrics(), Theme::light());
  std::size_t points = 0;
  float highest = 1e9f;
  for (const Polyline& l : p.lines)
    if (l.clipped)
      points += l.points.size(),
          highest = std::min(
              highest, std::min_element(l.points.begin(), l.points.end(), [](auto a, auto b) { return a.y < b.y; })->y);
  EXPECT_LT(points, 4u * 800u);                          // not 40,001
  EXPECT_NEAR(highest, p.data_area.y0, 0.06f * 300.0f);  // the spike reaches the top of the fitted view
}

TEST(PlotLayout, FitAfterTheTransientLeavesTheSpikeOut) {
  const Figure f = spikyFigure();
  const View view = fitView(f, 0.05);
  EXPECT_LT(view.y[0].hi, 1.2);  // sin only: the spike at 0.002 s is before the fit's start
  EXPECT_DOUBLE_EQ(view.x.lo, 0.05);
}

TEST(PlotLayout, TheLegendHasAHitBoxPerSeriesAndAHiddenSeriesIsNotDrawn) {
  Figure f = spikyFigure();
  f.series.push_back(f.series[0]);
  f.series[1].name = "q2_dot";
  f.series[1].visible = false;
  const Picture p = layoutPlot(f, fitView(f), 800.0f, 300.0f, fixedMetrics(), Theme::light());
  ASSERT_EQ(p.legend_entries.size(), 2u);
  EXPECT_LT(p.legend_entries[0].y1, p.legend_entries[1].y1);
  int drawn_series = 0;
  for (const Polyline& l : p.lines) drawn_series += l.clipped;
  EXPECT_EQ(drawn_series, 1);
  bool titled = false;
  for (const Text& t : p.texts) titled |= t.text == "joint rate (deg/s)" || t.text == "time (s)";
  EXPECT_TRUE(titled);
}

/// A figure of one series y(t) for t in [0, 10] s.
Figure figureOf(double (*y)(double)) {
  auto time = std::make_shared<std::vector<double>>();
  auto values = std::make_shared<std::vector<double>>();
  for (int i = 0; i <= 2000; ++i) {
    time->push_back(i * 5e-3);
    values->push_back(y(time->back()));
  }
  Figure f;
  f.axes = {{"position error", "m", false}};
  f.series = {{"err_norm", seriesColour(0), time, values, 0, true},
              {"err_norm (kept)", seriesColour(1), time, values, 0, true}};
  return f;
}

/// The box round the legend's entries.
Box legendOf(const Picture& p) {
  Box box = p.legend_entries.front();
  for (const Box& e : p.legend_entries)
    box = {std::min(box.x0, e.x0), std::min(box.y0, e.y0), std::max(box.x1, e.x1), std::max(box.y1, e.y1)};
  return box;
}

/// Whether a series' line passes through `box`, checked every half pixel along each segment.
bool dataUnder(const Picture& p, const Box& box) {
  for (const Polyline& l : p.lines) {
    if (!l.clipped) continue;
    for (std::size_t i = 0; i + 1 < l.points.size(); ++i) {
      const Point a = l.points[i], b = l.points[i + 1];
      const int steps = 1 + static_cast<int>(2.0f * std::hypot(b.x - a.x, b.y - a.y));
      for (int k = 0; k <= steps; ++k) {
        const float u = static_cast<float>(k) / static_cast<float>(steps);
        if (box.contains(a.x + u * (b.x - a.x), a.y + u * (b.y - a.y))) return true;
      }
    }
  }
  return false;
}

TEST(PlotLayout, TheLegendGoesToACornerWithoutDataOrBesideThePlot) {
  // Rising to the top right: the usual corner is taken, another is free.
  const Figure rising = figureOf([](double t) { return t * t; });
  const Picture p = layoutPlot(rising, fitView(rising), 800.0f, 300.0f, fixedMetrics(), Theme::light());
  const Box legend = legendOf(p);
  EXPECT_FALSE(dataUnder(p, legend)) << "the legend sits on the data at x " << legend.x0 << ".." << legend.x1;
  EXPECT_LT(legend.x1, (p.data_area.x0 + p.data_area.x1) / 2.0f) << "rising data leaves the top left free";
  // Dense oscillation fills every corner: the legend moves out, to a row above the data area.
  Figure filled = figureOf([](double t) { return std::sin(400.0 * t); });
  const Picture q = layoutPlot(filled, fitView(filled), 800.0f, 300.0f, fixedMetrics(), Theme::light());
  EXPECT_LE(legendOf(q).y1, q.data_area.y0);
  // A row too long for the top margin: a column beside the data area.
  for (int k = 0; k < 4; ++k) filled.series.push_back(filled.series[0]);
  for (std::size_t k = 0; k < filled.series.size(); ++k)
    filled.series[k].name = "q" + std::to_string(k + 1) + " (pseudo-inverse, K = 500/s)";
  const Picture beside = layoutPlot(filled, fitView(filled), 800.0f, 300.0f, fixedMetrics(), Theme::light());
  EXPECT_GE(legendOf(beside).x0, beside.data_area.x1);
  EXPECT_GT(beside.data_area.x1 - beside.data_area.x0, 400.0f) << "the data keeps half the width";
  // A plot too narrow for any of these keeps the legend at the top right, inside.
  const Picture narrow = layoutPlot(filled, fitView(filled), 400.0f, 300.0f, fixedMetrics(), Theme::light());
  EXPECT_LE(legendOf(narrow).x1, narrow.data_area.x1);
  EXPECT_GE(legendOf(narrow).y0, narrow.data_area.y0);
}

TEST(PlotLayout, AMarkerIsALineAcrossTheDataWithItsLabelAndTheLegendKeepsClear) {
  Figure f = figureOf([](double t) { return t < 5.0 ? 0.0 : 1.0; });
  f.markers = {{2.5, "out of reach 2.5 s"}, {2.6, "ran away 2.6 s"}};
  const Picture p = layoutPlot(f, fitView(f), 800.0f, 300.0f, fixedMetrics(), Theme::light());
  const float x = p.data_area.x0 + 0.25f * (p.data_area.x1 - p.data_area.x0);
  int lines = 0;
  for (const Polyline& l : p.lines)
    lines += l.points.size() == 2 && std::abs(l.points[0].x - x) < 0.5f && std::abs(l.points[1].x - x) < 0.5f &&
             l.colour == Theme::light().note;
  EXPECT_EQ(lines, 1);
  std::vector<const Text*> labels;
  for (const Text& t : p.texts)
    if (t.text == "out of reach 2.5 s" || t.text == "ran away 2.6 s") labels.push_back(&t);
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_GE(std::abs(labels[0]->top_left.y - labels[1]->top_left.y), 16.0f) << "close markers stack their labels";
  const Box legend = legendOf(p);
  EXPECT_FALSE(legend.x0 < x + 1.0f && x - 1.0f < legend.x1 && legend.y0 < p.data_area.y1 && p.data_area.y0 < legend.y1)
      << "the legend does not sit on the marker";
}

/// Boxes filled with a band's pale colour (alpha 28) in the picture.
int bandFills(const Picture& p) {
  return static_cast<int>(
      std::count_if(p.boxes.begin(), p.boxes.end(), [](const FilledBox& b) { return b.colour.a == 28; }));
}

TEST(PlotLayout, OneLimitBandIsFilledAtATimeAndAHiddenSeriesTakesItsBandAlong) {
  Figure f = spikyFigure();
  f.series.push_back(f.series[0]);
  f.series[1].name = "q2_dot";
  f.bands = {{-2.0, 2.0, 0, seriesColour(0), "q1_dot"}, {-5e4, 5e4, 0, seriesColour(1), "q2_dot"}};
  EXPECT_EQ(bandFills(layoutPlot(f, fitView(f), 800.0f, 300.0f, fixedMetrics(), Theme::light())), 0)
      << "two bands overlap: edges only";
  f.highlighted = "q2_dot";  // its legend entry hovered
  EXPECT_EQ(bandFills(layoutPlot(f, fitView(f), 800.0f, 300.0f, fixedMetrics(), Theme::light())), 1);
  EXPECT_GE(fitView(f).y[0].hi, 5e4) << "q2_dot's band is fitted while it is shown";
  f.series[1].visible = false;
  f.highlighted.clear();
  const View fitted = fitView(f);
  EXPECT_LT(fitted.y[0].hi, 2e4) << "the hidden series' band leaves the fit (the spike is 1.2e4)";
  EXPECT_EQ(bandFills(layoutPlot(f, fitted, 800.0f, 300.0f, fixedMetrics(), Theme::light())), 1)
      << "the one band left is filled";
}

TEST(PlotLayout, TickLabelsNeverTouchInAShortOrLargeTextPlot) {
  // What UI scale 2.5 in a 1080p window leaves the error plot: 130 px for 40 px lines.
  const Figure f = spikyFigure();
  const TextMetrics big{[](const std::string& s) { return 20.0f * static_cast<float>(s.size()); }, 40.0f};
  for (const auto& [width, height] : {std::pair{1800.0f, 130.0f}, {400.0f, 300.0f}, {1800.0f, 600.0f}}) {
    const Picture p = layoutPlot(f, fitView(f), width, height, big, Theme::light());
    for (std::size_t i = 0; i < p.texts.size(); ++i)
      for (std::size_t j = 0; j < i; ++j) {
        const Text& a = p.texts[i];
        const Text& b = p.texts[j];
        const bool apart =
            a.top_left.x + big.width(a.text) <= b.top_left.x || b.top_left.x + big.width(b.text) <= a.top_left.x ||
            a.top_left.y + big.line_height <= b.top_left.y || b.top_left.y + big.line_height <= a.top_left.y;
        EXPECT_TRUE(apart) << "'" << a.text << "' and '" << b.text << "' touch in a " << width << "x" << height
                           << " plot";
      }
  }
}

TEST(PlotLayout, RefusesAViewThatDoesNotMatchTheAxes) {
  const Figure f = spikyFigure();
  View view = fitView(f);
  view.y.push_back(view.y[0]);
  EXPECT_THROW(layoutPlot(f, view, 800.0f, 300.0f, fixedMetrics(), Theme::light()), std::invalid_argument);
}

TEST(SvgWriter, EscapesTextAndClipsTheSeries) {
  Picture p;
  p.width = 100;
  p.height = 50;
  p.data_area = {10, 5, 90, 40};
  p.texts.push_back({{1, 2}, "err < 1e-6 & \"q\"", {0, 0, 0, 255}});
  p.lines.push_back({{{10, 10}, {20, 20}}, {255, 0, 0, 255}, 1.5f, true});
  const std::string svg = toSvg(p, 16.0f);
  EXPECT_NE(svg.find("err &lt; 1e-6 &amp; &quot;q&quot;"), std::string::npos) << svg;
  EXPECT_NE(svg.find("clip-path=\"url(#data)\""), std::string::npos);
  EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100\" height=\"50\""), std::string::npos);
  EXPECT_EQ(svg.find('\x01'), std::string::npos);
}

}  // namespace
}  // namespace kinelab::plot
