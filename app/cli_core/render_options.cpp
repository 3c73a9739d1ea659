// Parsing `kinelab render`'s options and checking them before anything is loaded.
#include "render_options.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <tuple>

#include "robot_argument.hpp"

namespace kinelab {
namespace {

/// A comma list of at most `most` finite numbers; their ranges are checked once their units are known.
std::vector<double> numberList(const CommandLine& line, const std::string& name, std::size_t most) {
  std::vector<double> values;
  for (const std::string& item : splitList(line.textOption(name))) {
    if (values.size() == most) throw UsageError("--" + name + ": more than " + std::to_string(most) + " values");
    values.push_back(finiteNumber(item, "--" + name));
  }
  return values;
}

std::optional<double> numberIfGiven(const CommandLine& line, const std::string& name, const NumberRange& range) {
  if (!line.options.count(name)) return std::nullopt;
  return line.numberOption(name, 0.0, range);
}

/// An angle option in degrees, checked as the angle it is (kAngle, in radians).
std::optional<double> degreesIfGiven(const CommandLine& line, const std::string& name) {
  if (!line.options.count(name)) return std::nullopt;
  return radToDeg(checkedNumber(line.textOption(name), "--" + name, ranges::kAngle, degToRad(1.0)));
}

/// A comma list of view items.
std::vector<ViewItem> viewItems(const CommandLine& line, const std::string& option) {
  std::vector<ViewItem> items;
  if (!line.options.count(option)) return items;
  for (const std::string& name : splitList(line.textOption(option))) {
    if (const std::string problem = viewItemProblem(name); !problem.empty()) throw UsageError(problem);
    items.push_back(*kViewItemNames.parse(name));
  }
  return items;
}

}  // namespace

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ',')) items.push_back(item);
  return items;
}

std::pair<int, int> imageSize(const std::string& size) {
  const auto x = size.find('x');
  if (x == std::string::npos) throw UsageError("--size: " + quote(size) + " is not WIDTHxHEIGHT, e.g. 1280x720");
  const double width = finiteNumber(size.substr(0, x), "--size width");
  const double height = finiteNumber(size.substr(x + 1), "--size height");
  checkImageSize(width, height, "--size");
  return {static_cast<int>(width), static_cast<int>(height)};
}

void checkImageSize(double width, double height, const std::string& what) {
  requireInRange(what + " width", ranges::kImageSide, width);
  requireInRange(what + " height", ranges::kImageSide, height);
  if (width * height > ranges::kImagePixels.highest)
    throw UsageError(what + " " + std::to_string(static_cast<int>(width)) + "x" +
                     std::to_string(static_cast<int>(height)) + " is " + countText(width * height) +
                     " pixels; at most " + countText(ranges::kImagePixels.highest) + " (3840x2160)");
}

void checkWritableFolder(const std::string& output) {
  std::error_code error;
  const std::filesystem::path folder = std::filesystem::absolute(output, error).parent_path();
  if (!std::filesystem::is_directory(folder, error))
    throw std::runtime_error("cannot write " + output + ": no folder " + folder.string());
}

const std::vector<std::string>& renderValuedOptions() {
  static const std::vector<std::string> names = withUrdfOptions(
      {"output",   "size",       "time",   "camera",        "projection", "azimuth",       "elevation",
       "distance", "target",     "q",      "show",          "hide",       "cloud-colour",  "cloud-style",
       "samples",  "point-size", "frames", "bench",         "msaa",       "ui-scale",      "edit",
       "video",    "fps",        "speed",  "cloud-opacity", "caption",    "caption-corner"});
  return names;
}

/// --video FILE.mp4 with --fps and --speed: the frame count and pixels checked before any work
/// (the run's duration is checked against them once the scene is loaded: videoFrames).
void parseVideo(const CommandLine& line, RenderRequest& r) {
  r.video = line.textOption("video");
  const bool tuned = line.options.count("fps") || line.options.count("speed");
  if (r.video.empty()) {
    if (tuned) throw UsageError("--fps and --speed go with --video FILE.mp4");
    return;
  }
  if (!r.video.ends_with(".mp4")) throw UsageError("--video: the output must be a .mp4 file");
  if (r.ui || r.frames > 1 || r.bench > 0 || !r.output.empty())
    throw UsageError("--video writes the 3-D view's frames: not with -o, --ui, --frames or --bench");
  r.fps = static_cast<int>(line.countOption("fps", 30, ranges::kVideoFps));
  r.speed = line.numberOption("speed", 1.0, ranges::kVideoSpeed);
  if (r.width % 2 || r.height % 2)
    throw UsageError("--size " + std::to_string(r.width) + "x" + std::to_string(r.height) +
                     ": a video's sides must be even (H.264 4:2:0)");
}

const std::vector<std::string>& viewOptions() {
  static const std::vector<std::string> names{
      "time",       "q",         "deg",      "target",        "camera", "projection", "cloud-colour", "cloud-style",
      "azimuth",    "elevation", "distance", "show",          "hide",   "samples",    "point-size",   "cloud-opacity",
      "fullscreen", "dark",      "caption",  "caption-corner"};
  return names;
}

void parseViewChoices(const CommandLine& line, RenderRequest& r) {
  r.time = numberIfGiven(line, "time", ranges::kTime);
  r.degrees = line.flag("deg");
  if (line.options.count("q")) r.q = numberList(line, "q", kMaxJoints);
  if (line.options.count("target")) {
    const std::vector<double> t = numberList(line, "target", 3);
    if (t.size() != 3) throw UsageError("--target: expected x,y,z in m");
    for (const double v : t) requireInRange("--target", ranges::kLength, v);
    r.target = Eigen::Vector3d(t[0], t[1], t[2]);
  }
  r.camera = choiceIfGiven(line, "camera", kViewKindNames);
  r.projection = choiceIfGiven(line, "projection", kProjectionNames);
  r.cloud_colour = choiceIfGiven(line, "cloud-colour", kCloudColouringNames);
  r.cloud_style = choiceIfGiven(line, "cloud-style", kCloudStyleNames);
  r.azimuth_deg = degreesIfGiven(line, "azimuth");
  r.elevation_deg = degreesIfGiven(line, "elevation");
  r.distance = numberIfGiven(line, "distance", ranges::kViewDistance);
  r.show = viewItems(line, "show");
  r.hide = viewItems(line, "hide");
  if (line.options.count("samples")) r.workspace_samples = line.countOption("samples", 1, ranges::kViewSamples);
  if (line.options.count("point-size"))
    r.point_size = static_cast<float>(line.numberOption("point-size", 2.0, ranges::kPointSize));
  if (line.options.count("cloud-opacity"))
    r.cloud_opacity = static_cast<float>(line.numberOption("cloud-opacity", 1.0, ranges::kCloudOpacity));
  r.presentation = line.flag("fullscreen");
  r.dark = line.flag("dark");
  r.caption = choiceIfGiven(line, "caption", kCaptionStyleNames);
  r.caption_corner = choiceIfGiven(line, "caption-corner", kCaptionCornerNames);
}

namespace {
/// `kinelab help render`, kept beside the options it describes (a CLI test checks it names every one).
constexpr const char* kRenderHelp =
    R"(kinelab render SCENE|ROBOT -o out.png|--video out.mp4 [--size 1280x720] [--time T] [--camera orbit|top|side|front]
               [--projection perspective|orthographic] [--azimuth DEG] [--elevation DEG] [--distance M] [--target x,y,z]
               [--q q1,q2,..] [--deg] [--show ITEMS] [--hide ITEMS] [--cloud-colour C] [--cloud-style S]
               [--samples N] [--point-size PX] [--cloud-opacity A] [--frames N] [--bench N] [--msaa 1|2|4]
  Renders the scene through EGL with no display or window system (Mesa's surfaceless platform).
  A scene shows its CLIK run at --time (default: the scene's display time): the arm, the desired
  path (infeasible stretches in orange), the actual tool trace up to that time, waypoints, obstacles.
  A ROBOT shows the arm at --q (default: 0 within the limits).
  --camera    orbit (perspective, --azimuth/--elevation/--distance/--target) or the fixed views top (XY),
              side (XZ), front (YZ), orthographic unless --projection says otherwise.
  --show/--hide  comma lists of: link-frames, base-frame, tool-frame, labels, grid, axes, meshes,
              workspace, path, waypoints, trace, obstacles, ellipsoid.
  --cloud-colour height | manipulability | nearest-limit;  --cloud-style points | boundary | surface;
  --samples N workspace samples (default 100000).  --cloud-opacity A  0.05 to 1: the arm shows through.
  --caption   full (the default of a still: name and time, joints, description) | compact (name and time:
              the app's default) | off;  --caption-corner top-left | top-right | bottom-left | bottom-right.
  --size      each side 16 to 3840 px, at most 3840x2160 pixels in all.
  --frames N  an image sequence out_0000.png .. over the whole run (e.g. for ffmpeg or a GIF).
  --video FILE.mp4 [--fps 30] [--speed 1]  the run as an H.264 video instead (libx264): frame k
              shows t = k x speed / fps; progress on stderr; even --size sides.
  --bench N   render N frames and print mean, median and worst frame time instead of writing images.
              Frames and bench frames: at most 500, and 150,000,000 pixels over all of them.
  --ui        the interactive app's whole frame, panels and plots included (--ui-scale S,
              --fullscreen for presentation mode); --dark the dark theme; with
              --bench N the app's frame times, and --edit dh|gain changes a D-H length or the gain
              every frame (each frame then re-runs FK, the workspace and the whole CLIK run).
  --timing    print when the run, EGL and shaders were ready and the frame drawn (stderr).
  --tip LINK  a URDF ROBOT's chain ends at LINK;  --package-path DIR[:DIR]  where to find its package:// meshes.
  Example: kinelab render seed-inverse -o seed.png --camera top --show workspace
)";
}  // namespace

RenderRequest parseRenderRequest(const CommandLine& line) {
  std::vector<std::string> allowed = renderValuedOptions();
  allowed.insert(allowed.end(), {"deg", "timing", "ui", "fullscreen", "dark"});
  line.allowOnly(allowed);
  if (line.positional.size() != 1) throw UsageError("'render' takes one SCENE or ROBOT");
  RenderRequest r;
  r.subject = line.positional[0];
  r.urdf = urdfOptions(line);
  r.output = line.textOption("output");
  r.bench = static_cast<int>(line.countOption("bench", 0, ranges::kFrames));
  if (r.output.empty() && r.bench == 0 && !line.options.count("video"))
    throw UsageError("'render' needs -o FILE.png (or --video FILE.mp4, or --bench N)");
  if (!r.output.empty() && !r.output.ends_with(".png"))
    throw UsageError("-o " + r.output + ": the output must be a .png file");
  if (line.options.count("size")) std::tie(r.width, r.height) = imageSize(line.textOption("size"));
  const std::string msaa = line.textOption("msaa", "4");
  if (msaa != "1" && msaa != "2" && msaa != "4")
    throw UsageError("--msaa: expected 1, 2 or 4 samples, got " + quote(msaa));
  r.msaa = msaa[0] - '0';
  parseViewChoices(line, r);
  r.frames = static_cast<int>(line.countOption("frames", 1, ranges::kFrames));
  r.ui = line.flag("ui");
  if (line.options.count("ui-scale"))
    r.ui_scale = static_cast<float>(line.numberOption("ui-scale", 1.0, ranges::kUiScale));
  if (r.presentation && !r.ui) throw UsageError("--fullscreen (presentation mode) goes with --ui");
  if (r.ui && r.frames > 1) throw UsageError("--ui renders one still or a --bench, not --frames");
  r.edit = line.textOption("edit");
  if (!r.edit.empty() && !(r.ui && r.bench > 0)) throw UsageError("--edit goes with --ui --bench N");
  parseVideo(line, r);
  // Frames, benchmark frames and size together bound the command's time (each pixel costs about the same).
  const int frames = std::max(r.frames, r.bench);
  const double pixels = static_cast<double>(frames) * r.width * r.height;
  if (pixels > ranges::kFramePixels.highest)
    throw UsageError(std::string(r.bench > 0 ? "--bench " : "--frames ") + std::to_string(frames) + " at " +
                     std::to_string(r.width) + "x" + std::to_string(r.height) + " is " + countText(pixels) +
                     " pixels; at most " + countText(ranges::kFramePixels.highest) + " (" +
                     countText(std::floor(ranges::kFramePixels.highest / (static_cast<double>(r.width) * r.height))) +
                     " frames at this size)");
  return r;
}

int videoFrames(const RenderRequest& r, double duration) {
  if (duration <= 0.0) throw UsageError("--video: " + r.subject + " has no run to film (a bare robot): pick a scene");
  const double frames = std::floor(duration / r.speed * r.fps + 1e-9) + 1.0;
  const double pixels = frames * r.width * r.height;
  if (frames > ranges::kVideoFrames.highest || pixels > ranges::kVideoPixels.highest)
    throw UsageError("--video: " + countText(frames) + " frames of " + std::to_string(r.width) + "x" +
                     std::to_string(r.height) + " (a " + countText(duration) + " s run at --speed " +
                     countText(r.speed) + " and --fps " + std::to_string(r.fps) + "); at most " +
                     countText(ranges::kVideoFrames.highest) + " frames and " +
                     countText(ranges::kVideoPixels.highest) + " pixels: raise --speed or lower --fps or --size");
  return static_cast<int>(frames);
}

const char* renderCommandHelp(const std::string& command) {
  if (command == "render") return kRenderHelp;
  return nullptr;
}

}  // namespace kinelab
