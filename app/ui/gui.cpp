#include "ui/gui.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <iostream>

#include "atomic_file.hpp"
#include "gl_api.hpp"
#include "glfw_platform.hpp"
#include "json_writer.hpp"
#include "ui/app_frame.hpp"

namespace kinelab {
namespace {

/// A Platform over a single-sampled offscreen target in the current context: the app's frame
/// resolves its multisampled 3-D view into it and draws the panels on top, whatever the sampling
/// of the headless context's own target.
class TargetPlatform : public Platform {
 public:
  TargetPlatform(int width, int height) : target_(width, height, 1) {}
  FramebufferSize framebufferSize() const override { return {target_.width(), target_.height()}; }
  unsigned framebufferObject() const override { return target_.framebuffer(); }
  void beginFrame() override { target_.bind(); }
  void endFrame() override {}

 private:
  OffscreenTarget target_;
};

void writeStateDump(const AppState& state, std::ostream& out) {
  const PreparedScene& p = *state.prepared;
  const Eigen::VectorXd q = shownConfiguration(state);
  out.precision(10);
  out << "{\"subject\":\"" << state.subject << "\",\"time\":" << state.time << ",\"playing\":" << (state.playing ? "true" : "false")
      << ",\"jogging\":" << (state.jogging ? "true" : "false") << ",\"q\":[";
  for (int i = 0; i < q.size(); ++i) out << (i ? "," : "") << q[i];
  out << "]";
  if (p.robot.dh()) {
    out << ",\"dh\":[";
    for (std::size_t i = 0; i < p.robot.dh()->rows.size(); ++i) {
      const DhRow& r = p.robot.dh()->rows[i];
      out << (i ? "," : "") << "[" << r.a << "," << r.alpha << "," << r.d << "," << r.theta << "]";
    }
    out << "]";
  }
  if (p.scene) {
    out << ",\"waypoints\":[";
    for (std::size_t i = 0; i < p.scene->plan.waypoints.size(); ++i) {
      const Eigen::Vector3d& w = p.scene->plan.waypoints[i];
      out << (i ? "," : "") << "[" << w.x() << "," << w.y() << "," << w.z() << "]";
    }
    out << "]";
  }
  if (p.scene) out << ",\"gain\":" << p.scene->clik.gain[0] << ",\"rms_error\":" << (p.run ? p.run->rms_error_after_settling : -1.0);
  out << ",\"camera\":\"" << viewKindName(state.camera.view) << "\",\"status\":\"";
  for (char c : state.status) out << (c == '"' || c == '\\' ? ' ' : c);
  out << "\"}\n";
}

}  // namespace

GuiRequest parseGuiRequest(const CommandLine& line) {
  line.allowOnly({"frames", "state", "screenshot", "ui-scale"});
  if (line.positional.size() > 1) throw UsageError("'gui' takes at most one SCENE or ROBOT");
  GuiRequest request;
  if (!line.positional.empty()) request.subject = line.positional[0];
  if (line.options.count("ui-scale")) request.ui_scale = static_cast<float>(line.numberOption("ui-scale", 1.0, ranges::kUiScale));
  request.max_frames = line.countOption("frames", 0, ranges::kWindowFrames);
  request.state = line.textOption("state");
  request.screenshot = line.textOption("screenshot");
  return request;
}

int runGui(const CommandLine& line, std::ostream& out) {
  const GuiRequest request = parseGuiRequest(line);
  const std::string& subject = request.subject;
  const long max_frames = request.max_frames;
  std::vector<std::string> problems;
  const std::string settings_file = settingsPath();
  AppState state;
  state.settings = loadSettings(settings_file, problems);
  if (request.ui_scale) state.settings.ui_scale = *request.ui_scale;
  GlfwPlatform platform(state.settings.window_width, state.settings.window_height, "Kinelab - " + subject);
  AppFrame frame(platform, platform.window(), state.settings);
  loadSubject(state, subject, AppFrame::viewportAspect(platform.framebufferSize(), state.settings.ui_scale));
  if (!state.prepared) throw std::runtime_error(state.status);
  if (!problems.empty()) state.say(problems.front() + (problems.size() > 1 ? " (and more)" : ""), true);

  auto last = std::chrono::steady_clock::now();
  std::vector<double> frame_ms;
  for (long frames = 0; !platform.shouldClose() && !state.quit && (max_frames == 0 || frames < max_frames); ++frames) {
    glfwPollEvents();
    const auto now = std::chrono::steady_clock::now();
    const double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    frame.frame(state, dt);
    if (max_frames && frames + 1 == max_frames && !request.screenshot.empty()) writePng(frame.capture(), request.screenshot);
    platform.endFrame();
    if (max_frames) frame_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - now).count());
  }
  if (max_frames && frame_ms.size() > 1) {  // the first frame compiles shaders: left out
    std::vector<double> sorted(frame_ms.begin() + 1, frame_ms.end());
    std::sort(sorted.begin(), sorted.end());
    char text[160];
    std::snprintf(text, sizeof text, "%zu window frames (swap included): median %.2f ms, worst %.2f ms\n", sorted.size(),
                  sorted[sorted.size() / 2], sorted.back());
    out << text;
  }
  if (!request.state.empty()) writeFileAtomically(request.state, [&](std::ostream& dump) { writeStateDump(state, dump); });
  const FramebufferSize window = platform.windowSize();
  // Kept within what the next start reads back (a window shrunk to nothing or spread over screens).
  const auto side = [](int pixels) {
    return std::clamp(pixels, static_cast<int>(ranges::kWindowSide.lowest), static_cast<int>(ranges::kWindowSide.highest));
  };
  state.settings.window_width = side(window.width);
  state.settings.window_height = side(window.height);
  std::string problem;
  if (!saveSettings(state.settings, settings_file, problem)) std::cerr << "kinelab: " << problem << '\n';
  return 0;
}

int benchUi(const RenderRequest& request, const std::string& edit, std::ostream& out) {
  if (!edit.empty() && edit != "dh" && edit != "gain") throw UsageError("--edit: expected dh or gain");
  HeadlessPlatform headless(request.width, request.height, 1);
  AppState state;
  state.show_timings = false;
  TargetPlatform platform(request.width, request.height);
  AppFrame frame(platform, nullptr, state.settings);
  loadSubject(state, request.subject, AppFrame::viewportAspect(platform.framebufferSize(), 1.0f));
  if (!state.prepared) throw std::runtime_error(state.status);
  applyRequest(request, *state.prepared, state.view);  // the request's view items and density
  state.queue(ActionKind::Resample);
  std::vector<double> times, updates;
  for (int i = 0; i <= request.bench; ++i) {
    // What a drag does each frame: a new value, the action queued, applied in the frame.
    if (edit == "dh" && state.draft.table) {
      state.draft.table->rows[0].a = 0.5 + 0.001 * (i % 50);
      state.queue(ActionKind::RebuildRobot);
    } else if (edit == "gain" && state.prepared->scene) {
      state.prepared->scene->clik.gain.fill(400.0 + (i % 50) * 4.0);
      state.queue(ActionKind::Rerun);
    }
    const auto start = std::chrono::steady_clock::now();
    frame.frame(state, 1.0 / 30.0);
    glFinish();
    times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    updates.push_back(state.last_update_ms);
    state.last_update_ms = 0.0;
  }
  times.erase(times.begin());  // the first frame compiles shaders and uploads the font and meshes
  updates.erase(updates.begin());
  auto quantile = [](std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
  };
  // The 95th percentile next to the worst: on a shared machine one frame in a hundred may be
  // descheduled; a stall the user would see shows in both.
  char line[256];
  std::snprintf(line, sizeof line,
                "%d app frames at %dx%d%s: median %.2f ms, 95th percentile %.2f ms, worst %.2f ms; recompute in the frame: "
                "median %.2f ms\n",
                request.bench, request.width, request.height, edit.empty() ? "" : (" editing " + edit).c_str(), quantile(times, 0.5),
                quantile(times, 0.95), *std::max_element(times.begin(), times.end()), quantile(updates, 0.5));
  out << line;
  return 0;
}

Image renderUiStill(const RenderRequest& request, HeadlessPlatform& headless, float ui_scale) {
  AppState state;
  state.settings.ui_scale = ui_scale;
  state.show_timings = false;
  TargetPlatform platform(headless.framebufferSize().width, headless.framebufferSize().height);
  AppFrame frame(platform, nullptr, state.settings);
  const double aspect = AppFrame::viewportAspect(platform.framebufferSize(), ui_scale);
  loadSubject(state, request.subject, aspect);
  if (!state.prepared) throw std::runtime_error(state.status);
  applyRequest(request, *state.prepared, state.view);  // the request's time, camera and view items
  state.time = state.view.time;
  state.jogging = state.prepared->pose_given;
  if (request.camera || request.azimuth_deg || request.elevation_deg || request.distance || request.target)
    state.camera = cameraFor(*state.prepared, state.view, aspect);
  if (state.view.options.workspace) state.queue(ActionKind::Resample);
  // The first frame lays the panels out and uploads the font; the second is the picture.
  frame.frame(state, 0.0);
  frame.frame(state, 0.0);
  return frame.capture();
}

}  // namespace kinelab
