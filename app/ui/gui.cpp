// The app's entry points: the window's loop, the headless app still and the app-frame benchmark.
#include "gui.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>

#include "app_frame.hpp"
#include "app_start.hpp"
#include "atomic_file.hpp"
#include "elapsed.hpp"
#include "frame_gate.hpp"
#include "gl_api.hpp"
#include "glfw_platform.hpp"
#include "lesson_file.hpp"
#include "number_range.hpp"
#include "quantile.hpp"
#include "state_dump.hpp"
#include "target_platform.hpp"
#include "usage_error.hpp"

namespace kinelab {
namespace {

void writePlaces(const AppState& state, const std::string& path) {
  writeFileAtomically(path, [&](std::ostream& out) { writePlaces(state, out); });
}

/// The loop sleeps while results or a derivation are computed: the workers wake it when done, as
/// long as the window lives (declared after it, this goes first, even when the start throws).
class WorkersWakeTheWindow {
 public:
  explicit WorkersWakeTheWindow(AppState& state) : state_(state) {
    set([] { glfwPostEmptyEvent(); });
  }
  ~WorkersWakeTheWindow() { set({}); }
  WorkersWakeTheWindow(const WorkersWakeTheWindow&) = delete;
  WorkersWakeTheWindow& operator=(const WorkersWakeTheWindow&) = delete;

 private:
  void set(const std::function<void()>& wake) {
    state_.open.worker.setOnDone(wake);
    state_.open.derivations.setOnDone(wake);
  }
  AppState& state_;
};

/// Sleeps until an event arrives or `seconds` pass (infinity: until an event).
void waitForChange(double seconds) {
  if (std::isinf(seconds))
    glfwWaitEvents();
  else
    glfwWaitEventsTimeout(seconds);
}

}  // namespace

int runGui(const GuiRequest& request, std::ostream& out) {
  const std::string& subject = request.subject;
  const long max_frames = request.max_frames;
  std::vector<std::string> problems;
  const std::string settings_file = settingsPath();
  AppState state;
  state.open.urdf = request.urdf;
  state.hooks.record_places = !request.places.empty();
  state.presentation = request.fullscreen || namesLesson(subject);  // a lesson is presented: framed so
  state.panels.exercise.on = request.exercise;  // set before the load, which hides the robot's answer
  state.settings = loadSettings(settings_file, problems);
  if (request.ui_scale) state.settings.ui_scale = *request.ui_scale;
  GlfwPlatform platform(state.settings.window, "Kinelab - " + subject);
  AppFrame frame(platform, platform.window(), state.settings);
  const WorkersWakeTheWindow wake(state);
  loadInto(frame, state, subject);
  if (!state.open.document) throw std::runtime_error(state.status);
  settle(state);  // the window opens on the scene, not on an empty view
  if (!problems.empty()) state.say(problems.front() + (problems.size() > 1 ? " (and more)" : ""), Severity::Warning);

  auto last = std::chrono::steady_clock::now();
  std::vector<double> frame_ms;
  FrameGate gate;
  for (long frames = 0; !platform.shouldClose() && !state.quit && (max_frames == 0 || frames < max_frames); ++frames) {
    // A run of --frames N draws every frame (tests and benchmarks count them).
    if (max_frames == 0 && !gate.due()) {
      waitForChange(frame.secondsUntilChange(state));
      gate.woke();
    } else {
      glfwPollEvents();
    }
    queueDroppedFiles(state, platform.takeDroppedPaths());
    const auto now = std::chrono::steady_clock::now();
    const double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    const bool last_frame = max_frames && frames + 1 == max_frames;
    if (last_frame) settle(state);                             // the picture a test keeps shows complete results
    const auto places_before = std::move(state.hooks.places);  // items not drawn this frame drop out
    state.hooks.places.clear();
    frame.frame(state, dt);
    if (state.hooks.record_places && state.hooks.places != places_before) writePlaces(state, request.places);
    if (last_frame && !request.screenshot.empty()) writePng(frame.capture(), request.screenshot);
    platform.endFrame();
    if (max_frames) frame_ms.push_back(millisecondsSince(now));
    gate.drew(frame.secondsUntilChange(state));
  }
  if (max_frames && frame_ms.size() > 1) {  // the first frame compiles shaders: left out
    frame_ms.erase(frame_ms.begin());
    char text[160];
    std::snprintf(text, sizeof text, "%zu window frames (swap included): median %.2f ms, worst %.2f ms\n",
                  frame_ms.size(), quantile(frame_ms, 0.5), *std::max_element(frame_ms.begin(), frame_ms.end()));
    out << text;
  }
  settle(state);  // the dump describes the results of the last edit
  if (!request.state.empty())
    writeFileAtomically(request.state, [&](std::ostream& dump) { writeStateDump(state, dump); });
  // Kept within what the next start reads back (a window shrunk to nothing or spread over screens).
  RememberedWindow& window = state.settings.window = platform.remembered();
  window.width = clampedToRange(window.width, ranges::kWindowSide);
  window.height = clampedToRange(window.height, ranges::kWindowSide);
  if (window.x) window.x = clampedToRange(*window.x, ranges::kWindowPosition);
  if (window.y) window.y = clampedToRange(*window.y, ranges::kWindowPosition);
  std::string problem;
  if (!saveSettings(state.settings, settings_file, problem)) std::cerr << "kinelab: " << problem << '\n';
  return 0;
}

namespace {

/// What a drag does each frame: a new value in the draft, its commit queued, applied in the frame.
void editForBench(AppState& state, const std::string& edit, int frame) {
  if ((edit == "dh" || edit == "derivation") && state.open.draft.robot.table) {
    state.open.draft.robot.table->rows[0].a = 0.5 + 0.001 * (frame % 50);
    state.queueChange(kRobotPart, "D-H table", frame > 1);
  } else if (edit == "gain" && state.open.draft.motion) {
    state.open.draft.motion->clik.gain.fill(400.0 + (frame % 50) * 4.0);
    state.queueChange(kClikPart, "CLIK options", frame > 1);
  }
}

}  // namespace

int benchUi(const RenderRequest& request, const std::string& edit, std::ostream& out) {
  if (!edit.empty() && edit != "dh" && edit != "gain" && edit != "derivation")
    throw UsageError("--edit: expected dh, gain or derivation (dh with the Derivation pane shown)");
  HeadlessPlatform headless(request.width, request.height, 1);
  AppState state;
  state.open.urdf = request.urdf;
  state.hooks.show_timings = false;
  TargetPlatform platform(request.width, request.height);
  AppFrame frame(platform, nullptr, state.settings);
  loadInto(frame, state, request.subject);
  if (!state.open.document) throw std::runtime_error(state.status);
  applyRequest(request, state);  // the request's view items and density
  state.settings.shown.derivation = edit == "derivation";
  settle(state);
  std::vector<double> times, computes, derivations;
  int adopted = 0;
  const DerivationSheet* sheet_shown = nullptr;
  for (int i = 0; i <= request.bench; ++i) {
    editForBench(state, edit, i);
    const auto start = std::chrono::steady_clock::now();
    const std::uint64_t shown = state.open.results->stamp;
    frame.frame(state, 1.0 / 30.0);
    glFinish();
    times.push_back(millisecondsSince(start));
    if (state.open.results->stamp != shown) {
      ++adopted;
      computes.push_back(state.open.worker.lastComputeMs());
    }
    if (const auto sheet = state.open.derivations.latest(); sheet && sheet.get() != sheet_shown) {
      sheet_shown = sheet.get();
      derivations.push_back(sheet->compute_ms);
    }
  }
  times.erase(times.begin());  // the first frame compiles shaders and uploads the font and meshes
  // The 95th percentile next to the worst: on a shared machine one frame in a hundred may be
  // descheduled; a stall the user would see shows in both.
  char line[320];
  std::snprintf(
      line, sizeof line,
      "%d app frames at %dx%d%s: median %.2f ms, 95th percentile %.2f ms, worst %.2f ms; results recomputed off the "
      "frame: %d shown, median %.2f ms each\n",
      request.bench, request.width, request.height, edit.empty() ? "" : (" editing " + edit).c_str(),
      quantile(times, 0.5), quantile(times, 0.95), *std::max_element(times.begin(), times.end()), adopted,
      computes.empty() ? 0.0 : quantile(computes, 0.5));
  out << line;
  if (!derivations.empty()) {
    std::snprintf(line, sizeof line, "derivations off the frame: %zu shown, median %.2f ms each\n", derivations.size(),
                  quantile(derivations, 0.5));
    out << line;
  }
  return 0;
}

Image renderUiStill(const RenderRequest& request, HeadlessPlatform& headless, float ui_scale) {
  AppState state;
  state.open.urdf = request.urdf;
  state.settings.ui_scale = ui_scale;
  state.settings.light_theme = !request.dark;
  // The panels show the export folder in full: a still of the app must not depend on where it ran.
  state.panels.exports.folder = "/tmp";
  state.hooks.show_timings = false;
  headless.beginFrame();  // its context is current: the still draws into a target of its own there
  TargetPlatform platform(request.width, request.height);  // at the request's size, whatever the context's target
  AppFrame frame(platform, nullptr, state.settings);
  loadInto(frame, state, request.subject);
  if (!state.open.document) throw std::runtime_error(state.status);
  applyRequest(request, state);  // the request's time, camera, view items and q
  settle(state);                 // a still never shows half a recompute
  // The first frame lays the panels out and uploads the font; the second is the picture.
  frame.frame(state, 0.0);
  frame.frame(state, 0.0);
  return frame.capture();
}

}  // namespace kinelab
