// The app's frame headless (EGL, Mesa): the actions it writes itself, which need its pixels or its
// font (the plot shown as SVG and CSV), through the same frame the window runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "app_frame.hpp"
#include "app_start.hpp"
#include "headless_platform.hpp"

namespace kinelab::test {
namespace {

#define EXPECT_HAS(haystack, needle) EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << (haystack)

std::string fileText(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(AppFrameExports, ThePlotShownIsWrittenAsSvgAndCsvByTheFrame) {
  HeadlessPlatform platform(1280, 720, 1);
  AppState state;
  state.hooks.show_timings = false;
  AppFrame frame(platform, nullptr, state.settings);
  loadInto(frame, state, "seed-inverse");
  settle(state);
  frame.frame(state, 0.0);  // lays the panels out: the plot gets its size
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "kinelab-frame-exports";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  state.queue(ActionKind::PlotSvg, (folder / "error.svg").string());
  frame.frame(state, 0.0);
  EXPECT_HAS(state.status, "wrote");
  const std::string svg = fileText(folder / "error.svg");
  EXPECT_HAS(svg, "<svg");
  EXPECT_HAS(svg, "</svg>");
  state.queue(ActionKind::PlotCsv, (folder / "error.csv").string());
  frame.frame(state, 0.0);
  const std::string csv = fileText(folder / "error.csv");
  EXPECT_EQ(csv.rfind("t,", 0), 0u) << csv.substr(0, 80);
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 1000) << "the run's rows over the shown time";
  EXPECT_TRUE(state.pending.empty()) << "the frame took both actions";
  // Where the file cannot be written, the status line says so in red and nothing throws.
  state.queue(ActionKind::PlotSvg, (folder / "no" / "such" / "folder.svg").string());
  frame.frame(state, 0.0);
  EXPECT_EQ(state.status_severity, Severity::Error) << state.status;
}

}  // namespace
}  // namespace kinelab::test
