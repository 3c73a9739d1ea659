// CLIK log columns as plot series: meanings, axes by unit, limit bands, comparison runs, notes.
#include "clik_figures.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "angles.hpp"

namespace kinelab {
namespace {

/// The joint named `name`, or -1.
int jointNamed(const Robot& robot, const std::string& name) {
  for (int i = 0; i < robot.dof(); ++i)
    if (robot.joints()[i].name == name) return i;
  return -1;
}

std::shared_ptr<const std::vector<double>> columnValues(const ClikLog& log, int column, double factor) {
  auto values = std::make_shared<std::vector<double>>(static_cast<std::size_t>(log.rows));
  for (int r = 0; r < log.rows; ++r) (*values)[static_cast<std::size_t>(r)] = log.at(r, column) * factor;
  return values;
}

std::string knownColumns(const ClikLog& log) {
  std::string names;
  for (std::size_t c = 1; c < log.columns.size(); ++c) names += (names.empty() ? "" : ", ") + log.columns[c];
  return names;
}

/// The figure's axis for `meaning`, added when new; throws for a third unit.
int axisFor(plot::Figure& figure, const ColumnMeaning& meaning, bool log_scale, const std::string& column) {
  for (std::size_t k = 0; k < figure.axes.size(); ++k) {
    plot::YAxis& axis = figure.axes[k];
    if (axis.unit != meaning.unit) continue;
    if (axis.quantity.find(meaning.quantity) == std::string::npos) axis.quantity += ", " + meaning.quantity;
    return static_cast<int>(k);
  }
  if (figure.axes.size() == 2)
    throw std::invalid_argument("a plot has at most two units: '" + column + "' in " +
                                (meaning.unit.empty() ? "no unit" : meaning.unit) + " comes after " +
                                figure.axes[0].unit + " and " + figure.axes[1].unit);
  figure.axes.push_back({meaning.quantity, meaning.unit, log_scale});
  return static_cast<int>(figure.axes.size()) - 1;
}

}  // namespace

std::optional<ColumnMeaning> columnMeaning(const std::string& column, const Robot& robot) {
  const bool rate = column.ends_with("_dot");
  const int joint = jointNamed(robot, rate ? column.substr(0, column.size() - 4) : column);
  if (joint >= 0) {
    const bool revolute = robot.joints()[joint].isRevolute();
    const double factor = revolute ? kDegreesPerRadian : 1.0;
    if (rate) return ColumnMeaning{"joint rate", revolute ? "deg/s" : "m/s", factor};
    return ColumnMeaning{"joint position", revolute ? "deg" : "m", factor};
  }
  if (column == "err_norm") return ColumnMeaning{"position error", "m"};
  if (column == "err_x" || column == "err_y" || column == "err_z") return ColumnMeaning{"position error", "m"};
  if (column == "err_rx" || column == "err_ry" || column == "err_rz")
    return ColumnMeaning{"orientation error", "deg", kDegreesPerRadian};
  for (const char* p : {"x", "y", "z", "x_d", "y_d", "z_d"})
    if (column == p) return ColumnMeaning{"tool position", "m"};
  for (const char* p : {"roll", "pitch", "yaw", "roll_d", "pitch_d", "yaw_d"})
    if (column == p) return ColumnMeaning{"tool orientation", "deg", kDegreesPerRadian};
  if (column == "manipulability") return ColumnMeaning{"manipulability", ""};
  if (column == "clearance") return ColumnMeaning{"clearance", "m"};
  return std::nullopt;
}

plot::Figure clikFigure(const ClikLog& log, const Robot& robot, const std::vector<std::string>& columns,
                        bool log_scale) {
  plot::Figure figure;
  const auto time = columnValues(log, 0, 1.0);
  for (std::size_t k = 0; k < columns.size(); ++k) {
    const std::string& name = columns[k];
    const int column = log.column(name);
    const std::optional<ColumnMeaning> meaning = columnMeaning(name, robot);
    if (column <= 0 || !meaning)
      throw std::invalid_argument("this run has no series '" + name + "'; it has " + knownColumns(log));
    const int axis = axisFor(figure, *meaning, log_scale, name);
    const plot::Rgba colour = plot::seriesColour(static_cast<int>(k));
    figure.series.push_back({name, colour, time, columnValues(log, column, meaning->factor), axis, true});
    const int joint = jointNamed(robot, name);
    if (joint >= 0) {
      const Joint& j = robot.joints()[joint];
      if (!j.continuous && j.upper - j.lower < 1e3)
        figure.bands.push_back({j.lower * meaning->factor, j.upper * meaning->factor, axis, colour, name});
    }
  }
  return figure;
}

void addComparisonRun(plot::Figure& figure, const ClikLog& log, const Robot& robot, const std::string& label) {
  const std::size_t own = figure.series.size();
  const auto time = columnValues(log, 0, 1.0);
  figure.series.reserve(2 * own);
  for (std::size_t k = 0; k < own; ++k) {
    const plot::Series& s = figure.series[k];
    const int index = log.column(s.name);
    const std::optional<ColumnMeaning> meaning = columnMeaning(s.name, robot);
    if (index <= 0 || !meaning) continue;
    plot::Rgba faint = s.colour;
    faint.a = 128;
    figure.series.push_back(
        {s.name + " (" + label + ")", faint, time, columnValues(log, index, meaning->factor), s.axis, true});
  }
}

std::string runNote(const ClikResult& run) {
  if (!run.stop_reason.empty()) return run.stop_reason;  // "diverged: position error ... at t = ... s; run stopped"
  if (run.diverged) return "diverged";
  if (run.runaway_time >= 0.0) {
    char text[160];
    if (run.tracksAgainAfterRunaway())
      std::snprintf(text, sizeof text,
                    "ran away at t = %.3g s: the arm whirls instead of following the path until %.3g s",
                    run.runaway_time, run.runaway_end);
    else
      std::snprintf(text, sizeof text,
                    "ran away at t = %.3g s: from there the arm whirls instead of following the path",
                    run.runaway_time);
    return text;
  }
  if (!run.violations.empty()) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "%zu joint(s) left their limits (first at t = %.3g s): CLIK does not clamp, the arm shows it",
                  run.violations.size(), run.violations.front().first_time);
    return text;
  }
  return {};
}

void markRun(plot::Figure& figure, const ClikResult& run, const PathFeasibility* feasibility) {
  figure.note = runNote(run);
  char label[64];
  if (feasibility && feasibility->problem) {
    std::snprintf(label, sizeof label, "out of reach %.3g s", feasibility->problem->time);
    figure.markers.push_back({feasibility->problem->time, label});
  }
  if (run.runaway_time >= 0.0) {
    std::snprintf(label, sizeof label, "ran away %.3g s", run.runaway_time);
    figure.markers.push_back({run.runaway_time, label});
    if (run.tracksAgainAfterRunaway()) {
      std::snprintf(label, sizeof label, "tracks again %.3g s", run.runaway_end);
      figure.markers.push_back({run.runaway_end, label});
    }
  }
}

plot::Figure markedRunFigure(const ClikResult& run, const Robot& robot, const Path& path,
                             const std::vector<std::string>& columns, bool log_scale) {
  plot::Figure figure = clikFigure(run.log, robot, columns, log_scale);
  const PathFeasibility feasibility = checkPathFeasibility(robot, path, kCommandFeasibilityStep);
  markRun(figure, run, &feasibility);
  return figure;
}

std::vector<std::string> tabColumns(PlotTab tab, const ClikLog& log, const Robot& robot) {
  std::vector<std::string> columns;
  auto addIfLogged = [&](const std::string& name) {
    if (log.column(name) > 0) columns.push_back(name);
  };
  switch (tab) {
    case PlotTab::Error: addIfLogged("err_norm"); break;
    case PlotTab::ErrorComponents:
      for (const char* c : {"err_x", "err_y", "err_z", "err_rx", "err_ry", "err_rz"})
        addIfLogged(c);  // m left, deg right
      break;
    case PlotTab::Joints:
      for (const Joint& j : robot.joints()) addIfLogged(j.name);
      break;
    case PlotTab::Rates:
      for (const Joint& j : robot.joints()) addIfLogged(j.name + "_dot");
      break;
    case PlotTab::Manipulability: addIfLogged("manipulability"); break;
    case PlotTab::Clearance: addIfLogged("clearance"); break;
  }
  return columns;
}

}  // namespace kinelab
