// The page's entry point: the app's frame on the page's canvas, one frame per browser animation
// frame, opened on what the URL names (page_request.hpp).
#include <emscripten.h>
#include <emscripten/html5.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

#include "app_start.hpp"
#include "atomic_file.hpp"
#include "frame_gate.hpp"
#include "gl_api.hpp"
#include "glfw_platform.hpp"
#include "lesson_player.hpp"
#include "page_request.hpp"
#include "plain_mesh_reader.hpp"
#include "render_options.hpp"
#include "scene_file.hpp"
#include "self_check.hpp"
#include "settings.hpp"
#include "quantile.hpp"
#include "state_dump.hpp"
#include "usage_error.hpp"

/// web/gl_state_cache.js: prints whether the GL state it keeps is WebGL's.
extern "C" void kinelab_check_gl_state();

namespace kinelab {
namespace {

/// location.search as the browser decodes it, in order.
std::vector<std::pair<std::string, std::string>> urlQuery() {
  // The unit separator cannot come from a URL's text by accident (it would be %1F).
  const std::string joined = emscripten_run_script_string(
      "Array.from(new URLSearchParams(location.search)).map(([k, v]) => k + '\\x1f' + v).join('\\x1f')");
  std::vector<std::string> words;
  for (std::size_t start = 0; !joined.empty() && start <= joined.size();) {
    const std::size_t end = std::min(joined.find('\x1f', start), joined.size());
    words.push_back(joined.substr(start, end - start));
    start = end + 1;
  }
  std::vector<std::pair<std::string, std::string>> pairs;
  for (std::size_t k = 0; k + 1 < words.size(); k += 2) pairs.emplace_back(words[k], words[k + 1]);
  return pairs;
}

/// The page's app: what the window's loop holds, for the browser to call back each frame.
struct Page {
  AppState state;
  GlfwPlatform platform;
  AppFrame frame;
  double last_ms;
  bool first_frame_said = false;
  long bench_frames = 0;         ///< frames still to time (?bench=N)
  std::vector<double> frame_ms;  ///< those timed so far
  /// Their part before glFinish: the app's own work in WebAssembly and the GL calls' issue, without
  /// the wait for the GPU process to draw them.
  std::vector<double> issue_ms;
  /// When each of them began (ms): their spacing is the page's throughput, compositor included,
  /// where a browser runs frames unthrottled (--disable-frame-rate-limit --disable-gpu-vsync).
  std::vector<double> start_ms;
  bool check_gl_state = false;  ///< ?selftest: the kept GL state compared with WebGL's after the first frame
  bool report = false;          ///< ?report: the state dump and places after each frame that changed them
  std::string last_report;
  std::string lesson_url;  ///< the lesson and step the address bar shows (?lesson=NAME&step=K)
  /// The export folder's files handed to the browser as downloads, with the modification time (ms)
  /// and size they had then (a file written again is offered again).
  std::map<std::string, std::pair<long long, long long>> offered;
  FrameGate gate;       ///< the page draws nothing while nothing changes, as the window does
  int events_seen = 0;  ///< index.html's count of the user's events, at the last frame
  long frames_drawn = 0;
  bool idle_said = true;              ///< ?report: the idle page said so since its last frame
  std::string kept_settings;          ///< the settings' text as last written
  double settings_changed_at = -1.0;  ///< ms, when they first differed from it (-1: they do not)

  Page(int width, int height)
      : platform(width, height, "Kinelab"),
        frame(platform, platform.window(), state.settings),
        last_ms(emscripten_get_now()) {}
};

/// Opens the scene, time and view `request` names; else opens the default scene and returns why.
std::string openRequested(Page& page, const PageRequest& request) {
  std::string problem;
  if (!request.lesson.empty()) {  // presented (framed for presentation mode's view), at its step
    page.state.presentation = true;
    loadInto(page.frame, page.state, request.lesson);
    if (page.state.lesson) {
      if (request.lesson_step) goToStep(page.state, static_cast<std::size_t>(*request.lesson_step - 1));
      return {};
    }
    page.state.presentation = false;
    problem = page.state.status.empty() ? "no lesson named " + request.lesson : page.state.status;
  }
  try {
    request.view.allowOnly(viewOptions());
    RenderRequest view;
    view.subject = request.view.positional.empty() ? std::string(kDefaultScene) : request.view.positional[0];
    parseViewChoices(request.view, view);
    loadInto(page.frame, page.state, view.subject);
    if (page.state.open.document) {
      applyRequest(view, page.state);
      return {};
    }
    problem = page.state.status;
  } catch (const std::exception& e) {
    problem = e.what();
  }
  loadInto(page.frame, page.state, kDefaultScene);
  return problem;
}

/// The differences of consecutive times (one fewer); one 0 for fewer than two.
std::vector<double> spacings(const std::vector<double>& times) {
  std::vector<double> out;
  for (std::size_t k = 1; k < times.size(); ++k) out.push_back(times[k] - times[k - 1]);
  if (out.empty()) out.push_back(0.0);
  return out;
}

/// ?bench=N's line, as `kinelab render SCENE --ui --bench N` prints the native figures.
void sayBench(const Page& page) {
  const FramebufferSize size = page.platform.framebufferSize();
  char line[260];
  std::snprintf(line, sizeof line,
                "bench: %zu page frames at %dx%d: median %.2f ms, 95th percentile %.2f ms, worst %.2f ms; "
                "before glFinish: median %.2f ms; frames began every %.2f ms (median)",
                page.frame_ms.size(), size.width, size.height, quantile(page.frame_ms, 0.5),
                quantile(page.frame_ms, 0.95), *std::max_element(page.frame_ms.begin(), page.frame_ms.end()),
                quantile(page.issue_ms, 0.5), quantile(spacings(page.start_ms), 0.5));
  std::cout << line << std::endl;
}

/// Files the app wrote into its export folder since the last frame, offered as downloads (the
/// page's file system is its own: this is how a saved robot, scene, picture or log leaves it).
void offerNewExports(Page& page) {
  std::error_code error;
  for (const std::filesystem::directory_entry& entry :
       std::filesystem::directory_iterator(page.state.panels.exports.folder, error)) {
    if (!entry.is_regular_file(error) ||
        entry.path().filename().string().find(kTemporaryFileMarker) != std::string::npos)
      continue;
    struct stat info {};
    if (stat(entry.path().c_str(), &info) != 0) continue;
    const std::pair<long long, long long> stamp{info.st_mtim.tv_sec * 1000LL + info.st_mtim.tv_nsec / 1'000'000,
                                                info.st_size};
    auto [seen, fresh] = page.offered.try_emplace(entry.path().string(), stamp);
    if (!fresh && seen->second == stamp) continue;
    seen->second = stamp;
    EM_ASM({ kinelabDownload(UTF8ToString($0)); }, entry.path().c_str());
  }
}

/// The address bar follows a lesson's step, so that a slide or a post can link to it (no reload:
/// history.replaceState).
void followLessonInUrl(Page& page) {
  const std::optional<LessonRun>& run = page.state.lesson;
  const std::string url = run ? run->name + " " + std::to_string(run->step + 1) : "";
  if (url == page.lesson_url) return;
  page.lesson_url = url;
  // The other keys (?report, ?exercise) stay; a lesson left takes its keys out.
  EM_ASM(
      {
        const query = new URLSearchParams(location.search);
        if ($2) {
          query.set('lesson', UTF8ToString($0));
          query.set('step', $1);
        } else {
          query.delete('lesson');
          query.delete('step');
        }
        history.replaceState(null, "", "?" + query.toString());
      },
      run ? run->name.c_str() : "", run ? static_cast<int>(run->step + 1) : 0, run ? 1 : 0);
  if (page.report) std::cout << "url: " << emscripten_run_script_string("location.search") << std::endl;
}

/// ?report: the state dump when it changed, and the items' places when they moved, to the console.
void report(Page& page, const std::map<std::string, std::array<float, 4>>& places_before) {
  std::ostringstream dump;
  writeStateDump(page.state, dump);
  if (dump.str() != page.last_report) std::cout << "state: " << (page.last_report = dump.str()) << std::flush;
  if (page.state.hooks.places == places_before) return;
  std::ostringstream places;
  writePlaces(page.state, places);
  std::istringstream lines(places.str());
  for (std::string line; std::getline(lines, line);) std::cout << "place: " << line << '\n';
  std::cout << "places end" << std::endl;
}

/// The settings (UI scale, theme, panes, caption) kept across reloads: written a quarter second
/// after they change into the settings folder, which index.html keeps in the browser's IndexedDB.
void keepSettings(Page& page, double now) {
  const std::string text = settingsText(page.state.settings);
  if (text == page.kept_settings) {
    page.settings_changed_at = -1.0;
    return;
  }
  if (page.settings_changed_at < 0.0) page.settings_changed_at = now;
  if (now - page.settings_changed_at < 250.0) return;  // a splitter dragged: not every frame
  std::string problem;
  if (saveSettings(page.state.settings, settingsPath(), problem))
    EM_ASM({ kinelabKeepSettings(); });
  else
    page.state.say(problem, Severity::Warning);
  page.kept_settings = text;
  page.settings_changed_at = -1.0;
}

/// The canvas's size in device pixels: the browser window's inner size (in CSS pixels, which the
/// page's CSS gives the canvas) times the device pixel ratio, so that a HiDPI screen or a zoomed
/// page shows every pixel drawn, none stretched. ImGuiLayer takes the same ratio as its content
/// scale. At least 1x1: GLFW opens no window of size 0.
FramebufferSize canvasSizeWanted() {
  const double ratio = emscripten_get_device_pixel_ratio();
  return {std::max(1, static_cast<int>(std::lround(EM_ASM_DOUBLE(return window.innerWidth) * ratio))),
          std::max(1, static_cast<int>(std::lround(EM_ASM_DOUBLE(return window.innerHeight) * ratio)))};
}

/// Follows the browser window and its pixel ratio, which a zoom or a move to another screen
/// changes, sometimes without a resize event: checked every animation frame.
void fitCanvas(Page& page) {
  const FramebufferSize wanted = canvasSizeWanted(), now = page.platform.framebufferSize();
  if (wanted.width == now.width && wanted.height == now.height) return;
  // Not glfwSetWindowSize: emscripten 3.1.6's takes a size equal to the screen's (in CSS pixels)
  // for a fullscreen request, which fails outside a click. The canvas's resize listeners tell GLFW
  // at once, so its framebuffer size is the canvas's.
  EM_ASM({ Module.setCanvasSize($0, $1); }, wanted.width, wanted.height);
  page.gate.woke();
}

/// Whether this animation frame may be skipped: no event since the last frame drawn, no frame due
/// after one, nothing changing, nothing timed.
bool idle(Page& page, double now) {
  if (const int events = EM_ASM_INT(return Module.kinelabEvents); events != page.events_seen) {
    page.events_seen = events;
    page.gate.woke();
  }
  return !page.gate.due() && page.bench_frames == 0 &&
         (now - page.last_ms) / 1000.0 < page.frame.secondsUntilChange(page.state);
}

void frameOnce(void* argument) {
  Page& page = *static_cast<Page*>(argument);
  const double now = emscripten_get_now();
  fitCanvas(page);
  keepSettings(page, now);
  if (idle(page, now)) {  // the canvas keeps the last picture
    if (page.report && !page.idle_said) std::cout << "idle after " << page.frames_drawn << " frames drawn" << std::endl;
    page.idle_said = true;
    return;
  }
  ++page.frames_drawn;
  page.idle_said = false;
  glfwPollEvents();
  const auto places_before = std::move(page.state.hooks.places);  // items not drawn this frame drop out
  page.state.hooks.places.clear();
  page.frame.frame(page.state, (now - page.last_ms) / 1000.0);
  page.last_ms = now;
  page.gate.drew(page.frame.secondsUntilChange(page.state));
  if (page.bench_frames > 0 && page.first_frame_said) {  // the first frame compiles the shaders: left out, as natively
    page.start_ms.push_back(now);
    page.issue_ms.push_back(emscripten_get_now() - now);
    // As the native bench waits; but Chromium's WebGL finish returns before the GPU process has
    // drawn the frame, so frames' spacing (start_ms) is the figure to compare (web/README.md).
    glFinish();
    page.frame_ms.push_back(emscripten_get_now() - now);
    if (--page.bench_frames == 0) sayBench(page);
  }
  page.platform.endFrame();
  if (!page.first_frame_said) {  // performance.now() counts from the page's navigation
    std::cout << "Kinelab: first frame drawn " << static_cast<long>(emscripten_get_now())
              << " ms after the page was opened" << std::endl;
    page.first_frame_said = true;
    if (page.check_gl_state) kinelab_check_gl_state();
  }
  // No threads in the page (web/README.md): the results of this frame's edits are computed now,
  // after the frame that shows the edit and before the next.
  page.state.open.worker.runPending();
  page.state.open.derivations.runPending();
  offerNewExports(page);
  followLessonInUrl(page);
  if (page.report) report(page, places_before);
}

}  // namespace
}  // namespace kinelab

/// Called by the page's script once the files picked or dropped are in the page's file system:
/// `paths` a line each. The robot, scene or URDF among them is opened as a dropped file would be
/// on the desktop; meshes dropped with a URDF just wait beside it.
extern "C" EMSCRIPTEN_KEEPALIVE void kinelab_open_files(void* page_pointer, const char* paths) {
  auto* page = static_cast<kinelab::Page*>(page_pointer);
  std::vector<std::string> subjects;
  std::istringstream lines(paths);
  for (std::string path; std::getline(lines, path);)
    if (!path.empty() && !kinelab::isPlainMeshFile(path)) subjects.push_back(path);
  if (subjects.empty())
    page->state.say("only meshes were given: open the robot file or URDF with them", kinelab::Severity::Warning);
  kinelab::queueDroppedFiles(page->state, subjects);
  page->gate.woke();
}

/// Called by the page's script once a student's file picked for the check is in the page's file
/// system: the Robot panel checks it against the robot shown.
extern "C" EMSCRIPTEN_KEEPALIVE void kinelab_check_student(void* page_pointer, const char* path) {
  auto* page = static_cast<kinelab::Page*>(page_pointer);
  page->state.panels.student_file = path;
  page->state.panels.student_check_asked = true;
  page->gate.woke();
}

int main() {
  using namespace kinelab;
  try {
    std::string problem;
    PageRequest request;
    try {
      request = parsePageRequest(urlQuery());
    } catch (const std::exception& e) {
      problem = e.what();
    }
    if (request.self_check) runSelfCheck("/selftest-commands.txt", std::cout);
    // Lives as long as the page: main returns, the browser keeps calling frameOnce.
    const FramebufferSize canvas = canvasSizeWanted();
    auto* page = new Page(canvas.width, canvas.height);
    // The settings kept by the last visit (index.html has read them back from IndexedDB).
    std::vector<std::string> setting_problems;
    page->state.settings = loadSettings(settingsPath(), setting_problems);
    page->state.panels.exercise.on = request.exercise;  // before the load, which hides the robot's answer
    if (problem.empty())
      problem = openRequested(*page, request);
    else
      loadInto(page->frame, page->state, kDefaultScene);
    page->bench_frames = request.bench_frames;
    page->check_gl_state = request.self_check;
    // Exports go to a folder of their own, which offerNewExports watches; files come in by the
    // browser's picker and drops (index.html writes them under /uploads).
    page->state.panels.exports.folder = "/downloads";
    std::filesystem::create_directories(page->state.panels.exports.folder);
    page->state.panels.open_file_dialog = [] { EM_ASM({ document.getElementById('file-input').click(); }); };
    page->state.panels.pick_student_file = [] { EM_ASM({ document.getElementById('student-input').click(); }); };
    EM_ASM({ Module.kinelabPage = $0; }, page);
    page->report = request.report;
    page->state.hooks.record_places = request.report;
    settle(page->state);  // the first frame shows the scene, not an empty view
    // What the URL set (a caption style for a figure's link) is this visit's, not kept for the next.
    page->kept_settings = settingsText(page->state.settings);
    // Said after the scene's results, whose summary would replace it in the status line.
    if (!problem.empty())
      page->state.say("URL: " + problem + "; showing " + kDefaultScene, Severity::Error);
    else if (!setting_problems.empty())
      page->state.say(setting_problems.front(), Severity::Warning);
    emscripten_set_main_loop_arg(frameOnce, page, 0, EM_FALSE);
  } catch (const std::exception& e) {
    std::cerr << "kinelab: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
