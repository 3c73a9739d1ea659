// Plots of a CLIK run: what each log column means on a plot (quantity, unit, the factor from the
// log's SI value), figures of chosen columns with one axis per unit (at most two), joint limits as
// bands, and the note a diverged or stopped run gets. The app's tabs and `kinelab plot` share them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "clik.hpp"
#include "path_feasibility.hpp"
#include "name_table.hpp"
#include "plot_figure.hpp"
#include "robot.hpp"
#include "view_vocabulary.hpp"

namespace kinelab {

/// s: how finely the commands (clik, plot) and the Python module sample a path to check that it is within reach.
inline constexpr double kCommandFeasibilityStep = 0.1;

struct ColumnMeaning {
  std::string quantity;  ///< "joint position"
  std::string unit;      ///< "deg"
  double factor = 1.0;   ///< shown value = logged value x factor
};

/// The meaning of log column `column` of a run of `robot`; none for "t" (the x axis) and unknown names.
std::optional<ColumnMeaning> columnMeaning(const std::string& column, const Robot& robot);

/// A figure of the columns of `log` (a run of `robot`): one y axis per unit, in the columns'
/// order; revolute joints in deg, prismatic in m; a joint's limits as a band in its colour.
/// `log_scale` makes every axis logarithmic. Throws std::invalid_argument naming a column the log
/// does not have (with the ones it has), or a third unit.
plot::Figure clikFigure(const ClikLog& log, const Robot& robot, const std::vector<std::string>& columns,
                        bool log_scale = false);

/// Adds a kept run's `log` to `figure`: for each of the figure's series that `log` has too, a
/// faint copy (the series' colour, half opaque) named "NAME (label)" on the same axis, so that
/// every tab compares the two runs where both logged the series.
void addComparisonRun(plot::Figure& figure, const ClikLog& log, const Robot& robot, const std::string& label);

/// What the plot should say about a run that diverged, stopped early, ran away or left its joint
/// limits (empty for a clean run), e.g. "diverged: the position error 5.2 m exceeds ... at t = 0.42 s".
std::string runNote(const ClikResult& run);

/// The figure's note (runNote) and its markers: where the path first leaves the reach (when
/// `feasibility`, which may be null, says it does) and where the run ran away.
void markRun(plot::Figure& figure, const ClikResult& run, const PathFeasibility* feasibility);

/// The figure `kinelab plot` draws of a run of `robot` along `path`: clikFigure's, marked
/// (markRun) with where the path, sampled each kCommandFeasibilityStep, first leaves the reach.
/// Throws clikFigure's std::invalid_argument.
plot::Figure markedRunFigure(const ClikResult& run, const Robot& robot, const Path& path,
                             const std::vector<std::string>& columns, bool log_scale);

/// The columns tab `tab` plots for this run (empty when the log has none, e.g. no clearance
/// without obstacles).
std::vector<std::string> tabColumns(PlotTab tab, const ClikLog& log, const Robot& robot);

}  // namespace kinelab
