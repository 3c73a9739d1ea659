// `kinelab render`: stills, image sequences and frame-time benchmarks, headless through EGL.
#include "render_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <future>
#include <numeric>

#include "elapsed.hpp"
#include "frame_scene.hpp"
#include "gui.hpp"
#include "quantile.hpp"
#include "scene_still.hpp"
#include "video_writer.hpp"

namespace kinelab {
namespace {

using Clock = std::chrono::steady_clock;

std::string sequenceName(const std::string& output, int frame) {
  char number[16];
  std::snprintf(number, sizeof number, "_%04d", frame);
  return output.substr(0, output.size() - 4) + number + ".png";
}

int runBench(const SceneResults& results, const ViewState& view, int frames, HeadlessPlatform& platform,
             Renderer& renderer, std::ostream& out) {
  std::vector<double> times;
  double building = 0.0;
  for (int i = 0; i <= frames; ++i) {
    const Clock::time_point start = Clock::now();
    platform.beginFrame();
    const FramebufferSize size = platform.framebufferSize();
    const Scene scene = frameScene(results, view);
    if (i > 0) building += millisecondsSince(start);
    renderer.draw(scene, size.width, size.height);
    platform.endFrame();
    times.push_back(millisecondsSince(start));
  }
  // The first frame uploads the meshes and the cloud; the GUI pays that once, so it is reported apart.
  const double first = times.front();
  times.erase(times.begin());
  const double mean = std::accumulate(times.begin(), times.end(), 0.0) / static_cast<double>(times.size());
  const std::size_t points = results.workspace_points && results.document->display.options[ViewItem::Workspace]
                                 ? results.workspace_points->positions.size()
                                 : 0;
  char line[320];
  std::snprintf(
      line, sizeof line,
      "%d frames at %dx%d (%s, %zu workspace points): mean %.2f ms, median %.2f ms, worst %.2f ms; first frame "
      "%.2f ms (uploads); building the Scene %.2f ms of each frame\n",
      frames, platform.framebufferSize().width, platform.framebufferSize().height,
      platform.context().renderer().c_str(), points, mean, quantile(times, 0.5), quantile(times, 1.0), first,
      building / frames);
  out << line;
  return 0;
}

/// The run filmed in `frames` frames (videoFrames): frame k at t = k x speed / fps, encoded as it
/// is drawn; progress on stderr every tenth for runs of more than a few seconds' work.
int writeVideo(const RenderRequest& request, int frames, const SceneResults& results, ViewState view,
               HeadlessPlatform& platform, Renderer& renderer, std::ostream& out) {
  const Clock::time_point start = Clock::now();
  const double duration = documentDuration(*results.document);
  VideoWriter video(request.video, request.width, request.height, request.fps);
  int said = 0;
  for (int k = 0; k < frames; ++k) {
    view.time = std::min(duration, k * request.speed / request.fps);
    video.write(drawFrame(results, view, platform, renderer));
    if (frames >= 100 && (k + 1) * 10 / frames > said) {
      said = (k + 1) * 10 / frames;
      std::fprintf(stderr, "video: %d of %d frames (%d %%), %.1f s\n", k + 1, frames, 10 * said,
                   millisecondsSince(start) / 1e3);
    }
  }
  const long written = video.finish();
  char text[256];
  std::snprintf(text, sizeof text, "Wrote %s (%ld frames, %dx%d at %d fps, %s, the run at %gx) in %.1f s\n",
                request.video.c_str(), written, request.width, request.height, request.fps, video.encoderName().c_str(),
                request.speed, millisecondsSince(start) / 1e3);
  out << text;
  return 0;
}

}  // namespace

int runRender(const CommandLine& line, std::ostream& out) {
  const Clock::time_point start = Clock::now();
  const RenderRequest request = parseRenderRequest(line);
  const bool timing = line.flag("timing");
  if (!request.output.empty()) checkWritableFolder(request.output);
  if (!request.video.empty()) checkWritableFolder(request.video);
  if (request.ui && request.bench > 0) return benchUi(request, request.edit, out);
  if (request.ui) {
    HeadlessPlatform platform(request.width, request.height, 1);  // the app multisamples its 3-D view itself
    writePng(renderUiStill(request, platform, request.ui_scale), request.output);
    out << "Wrote " << request.output << " (" << request.width << "x" << request.height << ", the app's frame) in "
        << static_cast<int>(millisecondsSince(start)) << " ms\n";
    return 0;
  }
  auto [document, requested_view] = requestedScene(request);
  const int video_frames =
      request.video.empty() ? 0 : videoFrames(request, documentDuration(*document));  // refused before any work
  // The CLIK run, feasibility and workspace go on the second core while EGL and the shaders start.
  std::future<SceneResults> computing =
      std::async(std::launch::async, [document = document] { return computeResults(document, nullptr); });
  HeadlessPlatform platform(request.width, request.height, request.msaa);
  Renderer renderer(shaderDirectory());
  const SceneResults results = computing.get();
  if (timing) std::fprintf(stderr, "prepared, EGL and shaders ready at %.1f ms\n", millisecondsSince(start));
  ViewState view = framedView(results, requested_view, request.width, request.height);
  if (request.bench > 0) return runBench(results, view, request.bench, platform, renderer, out);

  if (!request.video.empty()) return writeVideo(request, video_frames, results, view, platform, renderer, out);
  if (request.frames == 1) {
    const Image image = drawFrame(results, view, platform, renderer);
    if (timing) std::fprintf(stderr, "drawn at %.1f ms\n", millisecondsSince(start));
    writePng(image, request.output);
    char text[160];
    std::snprintf(text, sizeof text, "Wrote %s (%dx%d, t = %.3g s) in %.0f ms\n", request.output.c_str(), request.width,
                  request.height, view.time, millisecondsSince(start));
    out << text;
    return 0;
  }
  const double duration = documentDuration(*document);
  for (int k = 0; k < request.frames; ++k) {
    view.time = duration * k / (request.frames - 1);
    writePng(drawFrame(results, view, platform, renderer), sequenceName(request.output, k));
  }
  out << "Wrote " << request.frames << " frames " << sequenceName(request.output, 0) << " .. "
      << sequenceName(request.output, request.frames - 1) << " over 0 .. " << duration << " s\n";
  return 0;
}

int runDefaultScreenshot(std::ostream& out) {
  const std::string output = std::string("kinelab-") + kDefaultScene + ".png";
  const char* argv[] = {"kinelab", "render", kDefaultScene, "-o", output.c_str()};
  const int status = runRender(parseCommandLine(5, argv, renderValuedOptions()), out);
  out << "(the seed SCARA on its path, CLIK at t = 20 s; 'kinelab --help' lists the commands)\n";
  return status;
}

}  // namespace kinelab
