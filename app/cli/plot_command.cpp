// `kinelab plot`: load the scene, run CLIK, build the figure, draw it headless or write its SVG.
#include "plot_command.hpp"

#include <chrono>
#include <cstdio>

#include "atomic_file.hpp"
#include "clik_figures.hpp"
#include "elapsed.hpp"
#include "number_range.hpp"
#include "plot_still.hpp"
#include "plot_svg.hpp"
#include "render_options.hpp"
#include "scene_document.hpp"
#include "usage_error.hpp"

namespace kinelab {

namespace {
/// `kinelab help plot`, kept beside the options it describes (a CLI test checks it names every one).
constexpr const char* kPlotHelp =
    R"(kinelab plot SCENE -o plot.png|plot.svg [--series a,b,..] [--size 1280x480] [--log] [--from T]
             [--ui-scale S] [--dark]
  Runs the scene's CLIK and draws the same plot as the app's plot pane, headless: PNG through EGL,
  SVG directly (no GL needed). Ticks on 1-2-5 steps or log decades, axis titles with units (small
  lengths in mm, um or nm, revolute joints in deg), a legend, joint limits as bands (one filled at
  a time), and the reason when the run diverged, stopped or left its limits.
  --series  log columns (default err_norm): joints (q1 ..), rates (q1_dot ..), err_x, err_y, err_z,
            err_norm, x, y, z (and x_d ..), roll, pitch, yaw, manipulability, clearance; at most two
            units in one plot (one axis left, one right).
  --log     logarithmic y axes.   --from T  fit the axes to the data after T s (the start-up transient).
  Example: kinelab plot seed-inverse --series q1,q2,d3,q4 -o joints.png
)";
}  // namespace

PlotRequest parsePlotRequest(const CommandLine& line) {
  std::vector<std::string> allowed = plotValuedOptions();
  allowed.insert(allowed.end(), {"log", "dark"});
  line.allowOnly(allowed);
  if (line.positional.size() != 1) throw UsageError("'plot' takes one SCENE");
  PlotRequest r;
  r.subject = line.positional[0];
  r.output = line.textOption("output");
  if (!r.output.ends_with(".png") && !r.output.ends_with(".svg"))
    throw UsageError("'plot' needs -o FILE.png or -o FILE.svg");
  if (line.options.count("series")) r.series = splitList(line.textOption("series"));
  if (r.series.empty()) throw UsageError("--series: name at least one, e.g. err_norm,q1");
  r.still.width = 1280;
  r.still.height = 480;
  if (line.options.count("size")) std::tie(r.still.width, r.still.height) = imageSize(line.textOption("size"));
  if (line.options.count("ui-scale"))
    r.still.ui_scale = static_cast<float>(line.numberOption("ui-scale", 1.0, ranges::kUiScale));
  if (line.options.count("from")) r.from = line.numberOption("from", 0.0, ranges::kTime);
  r.log = line.flag("log");
  r.still.light = !line.flag("dark");
  return r;
}

const std::vector<std::string>& plotValuedOptions() {
  static const std::vector<std::string> names{"output", "series", "size", "from", "ui-scale"};
  return names;
}

int runPlot(const CommandLine& line, std::ostream& out) {
  const auto start = std::chrono::steady_clock::now();
  const PlotRequest request = parsePlotRequest(line);
  checkWritableFolder(request.output);
  const SceneDocument document = loadDocument(request.subject);
  if (!document.motion)
    throw std::runtime_error(request.subject +
                             " is a bare robot: it has no path to run, so nothing to plot; pick a scene");
  const SceneMotion& motion = *document.motion;
  const ClikResult run = runClik(document.robot, motion.path, motion.initial_q, motion.clik);
  plot::Figure figure;
  try {
    figure = markedRunFigure(run, document.robot, motion.path, request.series, request.log);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--series: ") + e.what());
  }
  const plot::View view = plot::fitView(figure, request.from);
  if (request.output.ends_with(".svg")) {
    const std::string svg = plotSvg(figure, view, request.still);
    writeFileAtomically(request.output, [&](std::ostream& file) { file << svg; });
  } else {
    writePng(renderPlotPng(figure, view, request.still), request.output);
  }
  char text[256];
  std::snprintf(text, sizeof text, "Wrote %s (%dx%d, %zu series) in %.0f ms\n", request.output.c_str(),
                request.still.width, request.still.height, figure.series.size(), millisecondsSince(start));
  out << text;
  return 0;
}

const char* plotCommandHelp(const std::string& command) {
  if (command == "plot") return kPlotHelp;
  return nullptr;
}

}  // namespace kinelab
