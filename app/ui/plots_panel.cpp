// Transport (play, speed, time scrubber) and the plot tabs: each a figure of the run's log (the
// plot module lays it out, plot_widget paints it and takes the mouse), with its zoom and hidden
// series kept per tab, the kept comparison run in every tab, and SVG and CSV exports.
#include <imgui.h>

#include <algorithm>

#include "atomic_file.hpp"
#include "panels.hpp"
#include "plot_still.hpp"
#include "plot_widget.hpp"
#include "svg_writer.hpp"
#include "widgets.hpp"

namespace kinelab {
namespace {

/// The end of the start-up transient that "fit after start-up" leaves out: the run's settle time.
double transientEnd(const SceneResults& results) { return results.run ? results.run->settle_time : 0.0; }

/// The tab's figure of the shown results, made when the results, the comparison or the log
/// scale changed; the time cursor set to the view's time.
plot::Figure tabFigure(AppState& state, PlotTab tab) {
  PanelState::PlotFigures& cache = state.panels.plot_figures;
  const SceneResults& results = *state.open.results;
  if (cache.results != results.stamp || cache.log_scale != state.panels.plot_log_scale) {
    cache.figures.clear();
    cache.results = results.stamp;
    cache.log_scale = state.panels.plot_log_scale;
  }
  auto found = cache.figures.find(tab);
  if (found == cache.figures.end()) {
    const Robot& robot = results.document->robot;
    const ClikLog& log = results.run->log;
    plot::Figure figure =
        clikFigure(log, robot, tabColumns(tab, log, robot), tab == PlotTab::Error && state.panels.plot_log_scale);
    if (state.panels.comparison) addComparisonRun(figure, *state.panels.comparison, robot, "kept");
    if (tab == PlotTab::Clearance) figure.bands.push_back({-1e3, 0.0, 0, {200, 0, 0, 255}, ""});  // inside an obstacle
    markRun(figure, *results.run, results.feasibility.get());
    found = cache.figures.emplace(tab, std::move(figure)).first;
  }
  plot::Figure figure = found->second;  // shares the columns: cheap
  figure.cursor = state.view.time;
  return figure;
}

std::string plotExportPath(const AppState& state, PlotTab tab, const char* extension) {
  std::string name = kPlotTabNames.name(tab);
  std::replace(name.begin(), name.end(), ' ', '-');
  return exportPath(state.panels.exports, "plot-" + name, extension);
}

/// The visible series over the shown time range, a column each after t.
void writeCsv(const plot::Figure& figure, const plot::View& view, std::ostream& out) {
  std::vector<const plot::Series*> shown;
  for (const plot::Series& s : figure.series)
    if (s.visible && s.x == figure.series.front().x) shown.push_back(&s);  // the comparison run has its own rows
  out << "t";
  for (const plot::Series* s : shown) out << ',' << s->name;
  out << '\n';
  out.precision(10);
  const std::vector<double>& t = *figure.series.front().x;
  for (std::size_t r = 0; r < t.size(); ++r) {
    if (t[r] < view.x.lo || t[r] > view.x.hi) continue;
    out << t[r];
    for (const plot::Series* s : shown) out << ',' << (*s->y)[r];
    out << '\n';
  }
}

/// The width plotToolbar takes, so that the time slider before it leaves it room.
float toolbarWidth(PlotTab tab) {
  const float spacing = ImGui::GetStyle().ItemSpacing.x;
  float width = buttonWidth("fit") + buttonWidth("fit after start-up") + buttonWidth("PNG") + buttonWidth("SVG") +
                buttonWidth("CSV") + 5.0f * spacing;
  if (tab == PlotTab::Error) width += checkboxWidth("log scale") + spacing;
  return width;
}

/// The shown tab's tools after the transport: the error tab's log scale, fitting, exports.
void plotToolbar(AppState& state, PlotTab tab, const plot::Figure& figure) {
  PlotInteraction& interaction = state.panels.plot_views[tab];
  if (tab == PlotTab::Error) {
    ImGui::Checkbox("log scale", &state.panels.plot_log_scale);
    ImGui::SameLine();
  }
  if (ImGui::Button("fit")) interaction.zoom.reset();
  ImGui::SameLine();
  if (ImGui::Button("fit after start-up"))
    interaction.zoom = plot::fitView(withHiddenSeries(figure, interaction), transientEnd(*state.open.results));
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("fit the data after t = %.3g s, the start-up transient", transientEnd(*state.open.results));
  ImGui::SameLine();
  if (ImGui::Button("PNG")) state.queue(ActionKind::PlotPng, plotExportPath(state, tab, ".png"));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("save this plot as %s", plotExportPath(state, tab, ".png").c_str());
  ImGui::SameLine();
  if (ImGui::Button("SVG")) state.queue(ActionKind::PlotSvg, plotExportPath(state, tab, ".svg"));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("save this plot as %s", plotExportPath(state, tab, ".svg").c_str());
  ImGui::SameLine();
  if (ImGui::Button("CSV")) state.queue(ActionKind::PlotCsv, plotExportPath(state, tab, ".csv"));
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("save the shown series over the shown time as %s", plotExportPath(state, tab, ".csv").c_str());
}

/// The narrowest the transport row can be: the play button, the speed slider, a short time slider.
float transportMinimumWidth() {
  const float spacing = ImGui::GetStyle().ItemSpacing.x;
  return buttonWidth("pause (space)") + 8.0f * ImGui::GetFontSize() + ImGui::GetStyle().ItemInnerSpacing.x +
         ImGui::CalcTextSize("speed").x + 6.0f * ImGui::GetFontSize() + 2.0f * spacing;
}

void transport(AppState& state, double duration, float room_after) {
  const bool play = ImGui::Button(state.view.playing ? "pause (space)" : "play (space)");
  markItem(state, "play");
  if (play) {
    state.view.playing = !state.view.playing;
    state.view.jogging = false;
    if (state.view.playing && state.view.time >= duration) state.view.time = 0.0;
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(8.0f * ImGui::GetFontSize());
  float speed = static_cast<float>(state.view.speed);
  if (ImGui::SliderFloat("speed", &speed, 0.1f, 10.0f, "%.1fx",
                         ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp))
    state.view.speed = speed;
  ImGui::SameLine();
  float t = static_cast<float>(state.view.time);
  ImGui::SetNextItemWidth(std::max(ImGui::GetContentRegionAvail().x - room_after, 6.0f * ImGui::GetFontSize()));
  if (ImGui::SliderFloat("##time", &t, 0.0f, static_cast<float>(duration), "t = %.2f s",
                         ImGuiSliderFlags_AlwaysClamp)) {
    state.view.time = t;
    state.view.playing = false;
    state.view.jogging = false;
  }
}

}  // namespace

void transportAndPlots(AppState& state) {
  const SceneResults& results = *state.open.results;
  if (!results.run) {
    ImGui::TextWrapped(
        "Start a path (\"new path at the tool\" in the CLIK or Path panel) or pick a scene to run CLIK and see the "
        "plots here.");
    return;
  }
  const double duration = documentDuration(*results.document);
  // One row: the transport, then the tools of the tab shown (last frame's choice of tab); two rows
  // when the pane is too narrow for both (a large UI scale), so that nothing is cut off.
  if (tabColumns(state.panels.plot_tab, results.run->log, results.document->robot).empty())
    state.panels.plot_tab = PlotTab::Error;
  const float tools = toolbarWidth(state.panels.plot_tab) + ImGui::GetStyle().ItemSpacing.x;
  const bool one_row = ImGui::GetContentRegionAvail().x >= transportMinimumWidth() + tools;
  transport(state, duration, one_row ? tools : 0.0f);
  if (one_row) ImGui::SameLine();
  plotToolbar(state, state.panels.plot_tab, tabFigure(state, state.panels.plot_tab));
  if (!ImGui::BeginTabBar("plots")) return;
  for (const auto& [tab, name] : kPlotTabNames.entries) {
    if (tabColumns(tab, results.run->log, results.document->robot).empty()) continue;
    const bool shown = ImGui::BeginTabItem(name);
    markItem(state, std::string("tab ") + name);
    if (!shown) continue;
    state.panels.plot_tab = tab;
    const plot::Figure figure = tabFigure(state, tab);
    const ImVec2 size(ImGui::GetContentRegionAvail().x,
                      std::max(4.0f * ImGui::GetFontSize(), ImGui::GetContentRegionAvail().y));
    state.panels.plot_views[tab].size = {size.x, size.y};
    const std::optional<double> time =
        plotWidget(name, figure, state.panels.plot_views[tab], size, state.settings.light_theme);
    markItem(state, std::string("plot ") + name);
    if (state.hooks.record_places)
      for (const auto& [series, box] : state.panels.plot_views[tab].legend)
        state.hooks.places["legend " + series] = {box.x0, box.y0, box.x1, box.y1};
    if (time) {
      state.view.time = std::clamp(*time, 0.0, duration);
      state.view.playing = false;
      state.view.jogging = false;
    }
    ImGui::EndTabItem();
  }
  ImGui::EndTabBar();
}

bool writePlotExport(AppState& state, ActionKind kind, const std::string& path) {
  if (!state.open.results || !state.open.results->run)
    return state.refuse("no run to plot yet: nothing written to " + path);
  const PlotTab tab = state.panels.plot_tab;
  const PlotInteraction& interaction = state.panels.plot_views[tab];
  plot::Figure figure = withHiddenSeries(tabFigure(state, tab), interaction);
  if (!state.panels.figure.cursor) figure.cursor = -1.0;
  const plot::View view = shownView(figure, interaction);
  const PlotStillRequest still{state.panels.figure.width, state.panels.figure.height, state.settings.ui_scale,
                               state.settings.light_theme};
  try {
    if (kind == ActionKind::PlotPng) {
      writePng(drawPlotOffscreen(figure, view, still), path);
    } else {
      writeFileAtomically(path, [&](std::ostream& out) {
        if (kind == ActionKind::PlotCsv) return writeCsv(figure, view, out);
        out << plotSvg(figure, view, still);
      });
    }
    state.say("wrote " + path +
              (kind == ActionKind::PlotCsv
                   ? ""
                   : " (" + std::to_string(still.width) + "x" + std::to_string(still.height) + ")"));
    return true;
  } catch (const std::exception& e) {
    return state.refuse(e.what());
  }
}

}  // namespace kinelab
