// Transport (play, speed, time scrubber) and the plots, drawn with ImGui's draw lists on one time
// axis: error norm (log scale on demand) and per component, joint positions with their limits,
// joint rates, manipulability, clearance; a hover read-out, and a kept run underneath to compare.
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "angles.hpp"
#include "panels.hpp"
#include "widgets.hpp"

namespace kinelab {
namespace {

struct Series {
  const ClikLog* log;
  int column;
  ImU32 colour;
  std::string label;
  double scale = 1.0;  ///< shown value = logged value * scale (deg for revolute joints)
};

ImU32 seriesColour(int k, int alpha = 255) {
  static const ImU32 colours[] = {IM_COL32(31, 119, 180, 255), IM_COL32(255, 127, 14, 255), IM_COL32(44, 160, 44, 255),
                                  IM_COL32(214, 39, 40, 255),  IM_COL32(148, 103, 189, 255), IM_COL32(140, 86, 75, 255),
                                  IM_COL32(227, 119, 194, 255)};
  const ImU32 c = colours[k % 7];
  return (c & 0x00FFFFFFu) | (static_cast<ImU32>(alpha) << 24);
}

/// One plot over the run's duration in a box `size` big. Click or drag sets the shown time.
void plot(AppState& state, const char* id, const std::vector<Series>& series, bool log_scale, ImVec2 size,
          const std::vector<std::pair<double, ImU32>>& guides = {}) {
  const double duration = std::max(documentDuration(*state.results->document), 1e-9);
  ImGui::InvisibleButton(id, size);
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(lo, hi, IM_COL32(255, 255, 255, 255));
  draw->AddRect(lo, hi, IM_COL32(160, 160, 160, 255));
  auto value = [&](double v) { return log_scale ? std::log10(std::max(std::abs(v), 1e-12)) : v; };
  // Range over all series (and guides), ignoring non-finite values.
  double y_min = std::numeric_limits<double>::infinity(), y_max = -y_min;
  for (const Series& s : series)
    for (int r = 0; r < s.log->rows; r += std::max(1, s.log->rows / 2000)) {
      const double v = value(s.log->at(r, s.column) * s.scale);
      if (std::isfinite(v)) y_min = std::min(y_min, v), y_max = std::max(y_max, v);
    }
  for (const auto& [g, colour] : guides) y_min = std::min(y_min, value(g)), y_max = std::max(y_max, value(g));
  if (!std::isfinite(y_min)) return;
  if (y_max - y_min < 1e-12) y_min -= 1.0, y_max += 1.0;
  const double pad = 0.05 * (y_max - y_min);
  y_min -= pad;
  y_max += pad;
  const float width = hi.x - lo.x, height = hi.y - lo.y;
  auto x_of = [&](double t) { return lo.x + static_cast<float>(t / duration) * width; };
  auto y_of = [&](double v) { return hi.y - static_cast<float>((value(v) - y_min) / (y_max - y_min)) * height; };
  for (const auto& [g, colour] : guides) draw->AddLine(ImVec2(lo.x, y_of(g)), ImVec2(hi.x, y_of(g)), colour, 1.0f);
  // One vertex per pixel column: the log has 40,001 rows, the plot a few hundred pixels.
  std::vector<ImVec2> points;
  for (const Series& s : series) {
    points.clear();
    const int columns = std::max(2, static_cast<int>(width));
    for (int c = 0; c < columns; ++c) {
      const int row = std::min(s.log->rows - 1, static_cast<int>(static_cast<double>(c) / (columns - 1) * (s.log->rows - 1)));
      const double v = s.log->at(row, s.column) * s.scale;
      if (std::isfinite(v)) points.emplace_back(x_of(s.log->time(row)), y_of(v));
    }
    draw->AddPolyline(points.data(), static_cast<int>(points.size()), s.colour, 0, 1.5f);
  }
  const float cursor = x_of(state.view.time);
  draw->AddLine(ImVec2(cursor, lo.y), ImVec2(cursor, hi.y), IM_COL32(0, 0, 0, 160), 1.0f);
  char text[64];
  std::snprintf(text, sizeof text, log_scale ? "1e%.1f" : "%.3g", y_max);
  draw->AddText(ImVec2(lo.x + 3, lo.y + 1), IM_COL32(90, 90, 90, 255), text);
  std::snprintf(text, sizeof text, log_scale ? "1e%.1f" : "%.3g", y_min);
  draw->AddText(ImVec2(lo.x + 3, hi.y - ImGui::GetTextLineHeight() - 1), IM_COL32(90, 90, 90, 255), text);
  if (ImGui::IsItemActive()) {
    state.view.time = std::clamp((ImGui::GetIO().MousePos.x - lo.x) / width * duration, 0.0, duration);
    state.view.playing = false;
    state.view.jogging = false;
  }
  if (ImGui::IsItemHovered()) {
    const double t = std::clamp((ImGui::GetIO().MousePos.x - lo.x) / width * duration, 0.0, duration);
    ImGui::BeginTooltip();
    ImGui::Text("t = %.3f s", t);
    for (const Series& s : series) {
      const ClikLog& log = *s.log;
      const int row = std::clamp(static_cast<int>(std::lround(t / std::max(log.time(std::min(1, log.rows - 1)), 1e-12))), 0, log.rows - 1);
      ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(s.colour), "%s = %.6g", s.label.c_str(), log.at(row, s.column) * s.scale);
    }
    ImGui::EndTooltip();
  }
}

std::vector<Series> columnsNamed(const ClikLog& log, const std::vector<std::string>& names, int alpha, const std::string& suffix,
                                 const std::vector<double>& scales = {}) {
  std::vector<Series> series;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const int column = log.column(names[k]);
    if (column >= 0)
      series.push_back({&log, column, seriesColour(static_cast<int>(k), alpha), names[k] + suffix, scales.empty() ? 1.0 : scales[k]});
  }
  return series;
}

}  // namespace

void transportAndPlots(AppState& state) {
  const SceneResults& results = *state.results;
  const double duration = documentDuration(*results.document);
  if (!results.run) {
    ImGui::TextWrapped("Pick a scene in the Robot panel to run CLIK along its path and see the plots here.");
    return;
  }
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
  if (ImGui::SliderFloat("speed", &speed, 0.1f, 10.0f, "%.1fx", ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp)) state.view.speed = speed;
  ImGui::SameLine();
  float t = static_cast<float>(state.view.time);
  ImGui::SetNextItemWidth(-1);
  if (ImGui::SliderFloat("##time", &t, 0.0f, static_cast<float>(duration), "t = %.2f s", ImGuiSliderFlags_AlwaysClamp)) {
    state.view.time = t;
    state.view.playing = false;
    state.view.jogging = false;
  }
  const ClikLog& log = results.run->log;
  const Robot& robot = results.document->robot;
  std::vector<std::string> joints, rates;
  std::vector<double> scales;
  for (const Joint& j : robot.joints()) {
    joints.push_back(j.name);
    rates.push_back(j.name + "_dot");
    scales.push_back(j.isRevolute() ? kDegreesPerRadian : 1.0);
  }
  const float plot_height = std::max(60.0f, ImGui::GetContentRegionAvail().y - ImGui::GetFrameHeightWithSpacing() - 4.0f);
  const ImVec2 size(ImGui::GetContentRegionAvail().x, plot_height);
  if (!ImGui::BeginTabBar("plots")) return;
  if (ImGui::BeginTabItem("error")) {
    ImGui::SameLine();
    ImGui::Checkbox("log scale", &state.plot_log_scale);
    std::vector<Series> series;
    if (state.comparison) {
      const int column = state.comparison->column("err_norm");
      if (column >= 0) series.push_back({&*state.comparison, column, IM_COL32(150, 150, 150, 255), "err_norm (" + state.comparison_label + ")"});
    }
    series.push_back({&log, log.column("err_norm"), IM_COL32(214, 39, 40, 255), "err_norm m"});
    plot(state, "##err", series, state.plot_log_scale, size);
    ImGui::EndTabItem();
  }
  if (ImGui::BeginTabItem("error x y z")) {
    plot(state, "##errxyz", columnsNamed(log, {"err_x", "err_y", "err_z"}, 255, " m"), false, size);
    ImGui::EndTabItem();
  }
  if (ImGui::BeginTabItem("joints")) {
    std::vector<std::pair<double, ImU32>> limits;
    std::vector<Series> series = columnsNamed(log, joints, 255, "", scales);
    for (std::size_t k = 0; k < series.size(); ++k) {
      const Joint& j = robot.joints()[k];
      if (j.upper - j.lower < 1e3) {  // a limit drawn in its joint's colour, faint
        limits.push_back({j.lower * scales[k], seriesColour(static_cast<int>(k), 90)});
        limits.push_back({j.upper * scales[k], seriesColour(static_cast<int>(k), 90)});
      }
    }
    plot(state, "##joints", series, false, size, limits);
    ImGui::EndTabItem();
  }
  if (ImGui::BeginTabItem("joint rates")) {
    plot(state, "##rates", columnsNamed(log, rates, 255, "", scales), false, size);
    ImGui::EndTabItem();
  }
  if (ImGui::BeginTabItem("manipulability")) {
    plot(state, "##manip", columnsNamed(log, {"manipulability"}, 255, ""), false, size);
    ImGui::EndTabItem();
  }
  if (log.column("clearance") >= 0 && ImGui::BeginTabItem("clearance")) {
    plot(state, "##clearance", columnsNamed(log, {"clearance"}, 255, " m"), false, size, {{0.0, IM_COL32(200, 0, 0, 120)}});
    ImGui::EndTabItem();
  }
  ImGui::EndTabBar();
}

}  // namespace kinelab
