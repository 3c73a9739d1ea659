// The app's frame headless (EGL, Mesa): the actions it writes itself, which need its pixels or its
// font (the plot shown as SVG and CSV), through the same frame the window runs.
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "app_frame.hpp"
#include "app_start.hpp"
#include "clik_figures.hpp"
#include "frame_gate.hpp"
#include "headless_platform.hpp"
#include "image_comparison.hpp"
#include "plot_still.hpp"

namespace kinelab::test {
namespace {

#define EXPECT_HAS(haystack, needle) EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << (haystack)

std::string fileText(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The window draws nothing while nothing changes: a settled frame waits for input; a run playing,
// an edit queued or computing, and a draft picture do not; the D-H construction playing waits
// until its next step.
TEST(AppFrameIdle, ASettledFrameWaitsAndAChangingOneDoesNot) {
  constexpr double kForever = std::numeric_limits<double>::infinity();
  HeadlessPlatform platform(1280, 720, 1);
  AppState state;
  AppFrame frame(platform, nullptr, state.settings);
  loadInto(frame, state, "seed-inverse");
  settle(state);
  for (int i = 0; i < 3; ++i) frame.frame(state, 0.0);
  EXPECT_EQ(frame.secondsUntilChange(state), kForever);

  state.view.playing = true;
  EXPECT_EQ(frame.secondsUntilChange(state), 0.0);
  state.view.playing = false;

  state.open.draft.motion->clik.gain.fill(450.0);
  state.queueChange(kClikPart, "CLIK options");
  EXPECT_EQ(frame.secondsUntilChange(state), 0.0) << "an edit waits to be applied";
  frame.frame(state, 0.0);  // applies it: the worker computes its results
  EXPECT_EQ(frame.secondsUntilChange(state), 0.0) << "its results are being computed, or wait to be shown";
  settle(state);
  for (int i = 0; i < 3; ++i) frame.frame(state, 0.0);  // shown as a draft, then antialiased
  EXPECT_EQ(frame.secondsUntilChange(state), kForever);

  state.panels.construction_play.playing = true;
  state.panels.construction_play.next_at = ImGui::GetTime() + 2.5;
  EXPECT_DOUBLE_EQ(frame.secondsUntilChange(state), 2.5);
}

// A character outside the font's ranges shows as '?': the status line names it and where it is,
// in a file's texts when it loads and as it is typed.
TEST(AppFrameNotices, ACharacterTheFontLacksIsNamedWhereItIs) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "kinelab-cyrillic-robot.yaml";
  std::ofstream(file)
      << "name: \xD1\x80\xD1\x83\xD0\xBA\xD0\xB0 \xE2\x88\x82\n"  // "рука ∂": Cyrillic, then a held sign
         "units: {angle: deg, length: m}\n"
         "joints:\n  - {name: q1, type: revolute, limits: [-90, 90]}\n"
         "dh:\n  convention: standard\n  rows:\n    - {a: 1, alpha: 0, d: 0}\n";
  HeadlessPlatform platform(1280, 720, 1);
  AppState state;
  AppFrame frame(platform, nullptr, state.settings);
  loadInto(frame, state, file.string());
  settle(state);
  frame.frame(state, 0.0);
  EXPECT_HAS(state.status, "in the robot's name, '\xD1\x80' (U+0440) is not among the font's characters");
  EXPECT_EQ(state.status_severity, Severity::Warning);

  // Typed with a text field active (as a click in one makes it); a key pressed for a shortcut is no text.
  auto type = [&](ImWchar c, bool into_a_field) {
    state.say("");
    ImGui::GetCurrentContext()->WantTextInputNextFrame = into_a_field ? 1 : 0;
    ImGui::GetIO().AddInputCharacter(c);
    frame.frame(state, 0.0);
  };
  type(0x0416, true);  // Ж
  EXPECT_HAS(state.status, "typed '\xD0\x96' (U+0416) is not among the font's characters");
  type(0x2202, true);  // ∂, which the font holds
  EXPECT_EQ(state.status.find("typed"), std::string::npos) << state.status;
  type(0x0416, false);  // a Cyrillic layout's key for a shortcut
  EXPECT_EQ(state.status.find("typed"), std::string::npos) << state.status;
  std::filesystem::remove(file);
}

TEST(FrameGate, AFewFramesFollowAnInputOrAChangeAndThenNone) {
  constexpr double kForever = std::numeric_limits<double>::infinity();
  FrameGate gate;
  EXPECT_TRUE(gate.due()) << "the first frames are drawn";
  for (int i = 0; i < 3; ++i) gate.drew(kForever);
  EXPECT_FALSE(gate.due());
  gate.woke();
  gate.drew(kForever);
  gate.drew(kForever);
  EXPECT_TRUE(gate.due()) << "a third frame after the input";
  gate.drew(0.0);  // the picture changed: three more
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(gate.due());
    gate.drew(1.0);
  }
  EXPECT_FALSE(gate.due()) << "a timed change waits for its time, not a frame";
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

// The Derivation pane (F5) typesets the robot's derivation off the frame; the step it shows is
// written as SVG and PNG by the frame, with the font it was laid out with.
TEST(AppFrameExports, TheDerivationPanesStepIsWrittenAsSvgAndPng) {
  HeadlessPlatform platform(1920, 1080, 1);
  AppState state;
  state.hooks.show_timings = false;
  state.settings.shown.derivation = true;
  AppFrame frame(platform, nullptr, state.settings);
  loadInto(frame, state, "seed-scara");
  settle(state);
  frame.frame(state, 0.0);  // asks for the derivation
  settle(state);
  frame.frame(state, 0.0);  // lays it out
  ASSERT_NE(state.open.derivations.latest(), nullptr);
  ASSERT_FALSE(state.panels.derivation.laid.pictures.empty());
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "kinelab-formula-exports";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  state.queue(ActionKind::FormulaSvg, (folder / "a1.svg").string());
  frame.frame(state, 0.0);
  EXPECT_HAS(state.status, "wrote");
  const std::string svg = fileText(folder / "a1.svg");
  EXPECT_HAS(svg, ">cos</text>");
  EXPECT_HAS(svg, "<polyline");  // the matrix's brackets
  state.queue(ActionKind::FormulaPng, (folder / "a1.png").string());
  frame.frame(state, 0.0);
  const Image png = readPng((folder / "a1.png").string());
  ASSERT_TRUE(state.panels.derivation.laid.pictures[0]) << "the step shown is laid out";
  const typeset::MathPicture& shown = *state.panels.derivation.laid.pictures[0];
  EXPECT_EQ(png.width, static_cast<int>(std::ceil(shown.width + 24.0f)));
  EXPECT_EQ(png.height, static_cast<int>(std::ceil(shown.height + 24.0f)));
  std::size_t ink = 0;
  for (std::size_t i = 0; i < png.rgba.size(); i += 4) ink += png.rgba[i] < 128;
  EXPECT_GT(ink, 200u) << "glyphs and brackets drawn";
  state.queue(ActionKind::FormulaSvg, (folder / "no" / "such" / "folder.svg").string());
  frame.frame(state, 0.0);
  EXPECT_EQ(state.status_severity, Severity::Error) << state.status;
}

TEST(AppFrameExports, ThePlotPngIsAFigureAsKinelabPlotDrawsItWithoutTheFramesTooltipOrCursor) {
  AppState state;
  state.hooks.show_timings = false;
  const std::filesystem::path png = std::filesystem::temp_directory_path() / "kinelab-frame-plot.png";
  std::filesystem::remove(png);
  {  // the app's frame, gone before kinelab plot's picture makes an ImGui context of its own
    HeadlessPlatform platform(1280, 720, 1);
    AppFrame frame(platform, nullptr, state.settings);
    loadInto(frame, state, "seed-inverse");
    settle(state);
    frame.frame(state, 0.0);
    state.panels.figure.width = 1000;
    state.panels.figure.height = 400;
    state.queue(ActionKind::PlotPng, png.string());
    frame.frame(state, 0.0);
  }
  EXPECT_HAS(state.status, "(1000x400)");
  const Image exported = readPng(png.string());
  ASSERT_EQ(exported.width, 1000);
  ASSERT_EQ(exported.height, 400);
  // kinelab plot's picture of the same figure: the same painter, pixel for pixel.
  const ClikLog& log = state.open.results->run->log;
  const Robot& robot = state.open.document->robot;
  plot::Figure figure = clikFigure(log, robot, tabColumns(PlotTab::Error, log, robot), true);
  markRun(figure, *state.open.results->run, state.open.results->feasibility.get());
  const Image reference = renderPlotPng(figure, plot::fitView(figure), {1000, 400, 1.0f, true});
  const ImageDifference difference = compareImages(exported, reference, 8);
  ASSERT_TRUE(difference.same_size);
  // The time cursor alone would be a few hundred pixels: none may differ.
  EXPECT_EQ(difference.failing_pixels, 0) << difference.failing_pixels << " pixels differ, worst " << difference.worst
                                          << " at " << difference.worst_x << ", " << difference.worst_y;
}

}  // namespace
}  // namespace kinelab::test
