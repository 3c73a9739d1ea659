#include "render_request.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

namespace kinelab {
namespace {

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ',')) items.push_back(item);
  return items;
}

std::vector<double> numberList(const CommandLine& line, const std::string& name) {
  std::vector<double> values;
  for (const std::string& item : splitList(line.textOption(name))) {
    const std::optional<double> v = parseWholeNumber(item);
    if (!v || !std::isfinite(*v)) throw UsageError("--" + name + ": '" + item + "' is not a finite number");
    values.push_back(*v);
  }
  return values;
}

std::optional<double> numberIfGiven(const CommandLine& line, const std::string& name) {
  if (!line.options.count(name)) return std::nullopt;
  return line.numberOption(name, 0.0);
}

std::optional<std::string> textIfGiven(const CommandLine& line, const std::string& name) {
  if (!line.options.count(name)) return std::nullopt;
  return line.textOption(name);
}

void checkChoice(const std::optional<std::string>& value, const std::string& option, std::initializer_list<const char*> choices) {
  if (!value) return;
  std::string names;
  for (const char* c : choices) {
    if (*value == c) return;
    names += (names.empty() ? "" : ", ") + std::string(c);
  }
  throw UsageError("--" + option + ": '" + *value + "' is not one of " + names);
}

}  // namespace

const std::vector<std::string>& renderValuedOptions() {
  static const std::vector<std::string> names{"output", "size", "time", "camera", "projection", "azimuth", "elevation",
                                              "distance", "target", "q", "show", "hide", "cloud-colour", "cloud-style", "samples",
                                              "point-size", "frames", "bench", "msaa", "ui-scale", "edit"};
  return names;
}

RenderRequest parseRenderRequest(const CommandLine& line) {
  std::vector<std::string> allowed = renderValuedOptions();
  allowed.insert(allowed.end(), {"deg", "timing", "ui"});
  line.allowOnly(allowed);
  if (line.positional.size() != 1) throw UsageError("'render' takes one SCENE or ROBOT");
  RenderRequest r;
  r.subject = line.positional[0];
  r.output = line.textOption("output");
  r.bench = line.options.count("bench") ? line.integerOption("bench", 1) : 0;
  if (r.output.empty() && r.bench == 0) throw UsageError("'render' needs -o FILE.png (or --bench N)");
  if (!r.output.empty() && !r.output.ends_with(".png")) throw UsageError("-o " + r.output + ": the output must be a .png file");
  if (line.options.count("size")) {
    const std::string size = line.textOption("size");
    const auto x = size.find('x');
    const std::optional<int> w = x == std::string::npos ? std::nullopt : parseWholeInteger(size.substr(0, x));
    const std::optional<int> h = x == std::string::npos ? std::nullopt : parseWholeInteger(size.substr(x + 1));
    if (!w || !h || *w < 16 || *h < 16 || *w > 8192 || *h > 8192)
      throw UsageError("--size: '" + size + "' is not WIDTHxHEIGHT with each from 16 to 8192, e.g. 1280x720");
    r.width = *w;
    r.height = *h;
  }
  r.msaa = line.options.count("msaa") ? line.integerOption("msaa", 4) : 4;
  if (r.msaa != 1 && r.msaa != 2 && r.msaa != 4) throw UsageError("--msaa: expected 1, 2 or 4 samples");
  r.time = numberIfGiven(line, "time");
  r.degrees = line.flag("deg");
  if (line.options.count("q")) r.q = numberList(line, "q");
  if (line.options.count("target")) {
    const std::vector<double> t = numberList(line, "target");
    if (t.size() != 3) throw UsageError("--target: expected x,y,z in m");
    r.target = Eigen::Vector3d(t[0], t[1], t[2]);
  }
  r.camera = textIfGiven(line, "camera");
  checkChoice(r.camera, "camera", {"orbit", "top", "side", "front"});
  r.projection = textIfGiven(line, "projection");
  checkChoice(r.projection, "projection", {"perspective", "orthographic"});
  r.cloud_colour = textIfGiven(line, "cloud-colour");
  checkChoice(r.cloud_colour, "cloud-colour", {"height", "manipulability", "nearest-limit"});
  r.cloud_style = textIfGiven(line, "cloud-style");
  checkChoice(r.cloud_style, "cloud-style", {"points", "boundary", "surface"});
  r.azimuth_deg = numberIfGiven(line, "azimuth");
  r.elevation_deg = numberIfGiven(line, "elevation");
  r.distance = numberIfGiven(line, "distance");
  if (r.distance && !(*r.distance > 0.0)) throw UsageError("--distance must be positive");
  if (line.options.count("show")) r.show = splitList(line.textOption("show"));
  if (line.options.count("hide")) r.hide = splitList(line.textOption("hide"));
  for (const auto* items : {&r.show, &r.hide})
    for (const std::string& item : *items)
      if (const std::string problem = unknownViewItem(item); !problem.empty()) throw UsageError(problem);
  if (line.options.count("samples")) r.workspace_samples = line.integerOption("samples", 1);
  if (line.options.count("point-size")) {
    const double size = line.numberOption("point-size", 2.0);
    if (size < 1.0 || size > 32.0) throw UsageError("--point-size: expected 1 to 32 pixels");
    r.point_size = static_cast<float>(size);
  }
  r.frames = line.options.count("frames") ? line.integerOption("frames", 1) : 1;
  r.ui = line.flag("ui");
  if (line.options.count("ui-scale")) {
    const double scale = line.numberOption("ui-scale", 1.0);
    if (scale < 0.5 || scale > 3.0) throw UsageError("--ui-scale: expected 0.5 to 3");
    r.ui_scale = static_cast<float>(scale);
  }
  if (r.ui && r.frames > 1) throw UsageError("--ui renders one still or a --bench, not --frames");
  r.edit = line.textOption("edit");
  if (!r.edit.empty() && !(r.ui && r.bench > 0)) throw UsageError("--edit goes with --ui --bench N");
  if (r.frames > 10000) throw UsageError("--frames: at most 10000");
  return r;
}

PreparedScene loadRequested(const RenderRequest& r, ViewChoice& view) {
  PreparedScene prepared = loadPreparedScene(r.subject, view);
  applyRequest(r, prepared, view);
  return prepared;
}

void applyRequest(const RenderRequest& r, PreparedScene& prepared, ViewChoice& view) {
  const double deg = std::numbers::pi / 180.0;
  if (r.camera) {
    view.view = *parseViewKind(*r.camera);
    if (!r.projection) view.projection = view.view == ViewKind::Orbit ? Projection::Perspective : Projection::Orthographic;
  }
  if (r.projection) view.projection = *r.projection == "orthographic" ? Projection::Orthographic : Projection::Perspective;
  if (r.azimuth_deg) view.azimuth = *r.azimuth_deg * deg;
  if (r.elevation_deg) view.elevation = *r.elevation_deg * deg;
  if (r.distance) view.distance = r.distance;
  if (r.target) view.target = r.target;
  for (const std::string& item : r.show) setViewItem(view.options, item, true);
  for (const std::string& item : r.hide) setViewItem(view.options, item, false);
  if (r.cloud_colour) view.cloud_colouring = *parseCloudColouring(*r.cloud_colour);
  if (r.cloud_style) view.options.cloud_style = *parseCloudStyle(*r.cloud_style);
  if (r.workspace_samples) view.workspace_samples = *r.workspace_samples;
  if (r.point_size) view.options.point_size = *r.point_size;
  if (r.time) {
    const double duration = sceneDuration(prepared);
    if (*r.time < 0.0 || *r.time > duration) {
      std::ostringstream message;
      message << "--time " << *r.time << " s is outside the run [0, " << duration << "] s";
      throw UsageError(message.str());
    }
    view.time = *r.time;
  }
  if (r.q) {
    const Robot& robot = prepared.robot;
    if (static_cast<int>(r.q->size()) != robot.dof())
      throw UsageError("--q: " + robot.name() + " has " + std::to_string(robot.dof()) + " joints, " +
                       std::to_string(r.q->size()) + " values given");
    Eigen::VectorXd q(robot.dof());
    for (int i = 0; i < robot.dof(); ++i) q[i] = (*r.q)[i] * (r.degrees && robot.joints()[i].isRevolute() ? deg : 1.0);
    prepared.pose = q;
    prepared.pose_given = true;
  }
}

}  // namespace kinelab
