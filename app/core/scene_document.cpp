// Loading a document from a scene or robot file, and the display vocabulary of scene files.
#include "scene_document.hpp"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <sstream>

#include "robot_library.hpp"

namespace kinelab {

std::uint64_t freshStamp() {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}

namespace {

DocumentStamps freshStamps() {
  DocumentStamps stamps;
  for (std::uint64_t* stamp : {&stamps.robot, &stamps.path, &stamps.clik, &stamps.workspace, &stamps.loaded}) *stamp = freshStamp();
  return stamps;
}

/// q = 0 where the joint's range holds it, else the nearer limit.
Eigen::VectorXd zeroWithinLimits(const Robot& robot) {
  Eigen::VectorXd q(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) q[i] = std::clamp(0.0, robot.joints()[i].lower, robot.joints()[i].upper);
  return q;
}

/// The scene file's display section as settings.
DisplaySettings displayOf(const SceneDisplay& display) {
  DisplaySettings settings;
  settings.time = display.time;
  CameraChoice& camera = settings.camera;
  camera.view = display.camera;
  camera.projection = display.projection.value_or(defaultProjection(display.camera));
  camera.azimuth = display.azimuth;
  camera.elevation = display.elevation;
  camera.distance = display.distance;
  for (const ViewItem item : display.show) settings.options[item] = true;
  for (const ViewItem item : display.hide) settings.options[item] = false;
  settings.cloud_colouring = display.cloud_colour;
  settings.options.cloud_style = display.cloud_style;
  if (display.workspace_samples > 0) settings.workspace_samples = display.workspace_samples;
  return settings;
}

SceneDocument sceneDocument(SceneFile scene) {
  SceneDocument document{scene.name,   scene.description, std::move(scene.robot), std::move(scene.robot_reference),
                         scene.robot_tip, std::nullopt,      displayOf(scene.display), freshStamps()};
  document.motion = SceneMotion{std::move(scene.initial_q), std::move(scene.initial_note), std::move(scene.plan),
                                std::move(scene.path), std::move(scene.clik)};
  return document;
}

}  // namespace

SceneDocument loadDocument(const std::string& name_or_path, const UrdfOptions& urdf) {
  if (namesScene(name_or_path)) return sceneDocument(loadScene(name_or_path));
  std::optional<Robot> loaded;
  try {
    loaded = loadRobot(name_or_path, urdf);
  } catch (const std::invalid_argument& e) {
    std::string scenes;
    for (const std::string& name : sceneNames()) scenes += (scenes.empty() ? "" : ", ") + name;
    throw std::invalid_argument(std::string(e.what()) + "; nor a scene (scenes: " + scenes + ")");
  }
  const bool file = std::filesystem::is_regular_file(name_or_path);
  std::string reference = file ? std::filesystem::absolute(name_or_path).lexically_normal().string() : name_or_path;
  SceneDocument document{loaded->name(), "", std::move(*loaded), std::move(reference), urdf.tip, std::nullopt, {}, freshStamps()};
  document.display.options[ViewItem::Path] = document.display.options[ViewItem::Trace] = document.display.options[ViewItem::Waypoints] = false;
  return document;
}

namespace {

/// The display settings as a scene file's section: every item named, shown or hidden, so the file
/// reads back the same whatever the defaults become.
SceneDisplay sceneDisplayOf(const DisplaySettings& settings) {
  SceneDisplay display;
  display.time = settings.time;
  display.camera = settings.camera.view;
  display.projection = settings.camera.projection;
  display.azimuth = settings.camera.azimuth;
  display.elevation = settings.camera.elevation;
  display.distance = settings.camera.distance;
  for (const auto& [item, name] : kViewItemNames.entries) (settings.options[item] ? display.show : display.hide).push_back(item);
  display.cloud_colour = settings.cloud_colouring;
  display.cloud_style = settings.options.cloud_style;
  display.workspace_samples = settings.workspace_samples;
  return display;
}

}  // namespace

SceneFile sceneFileOf(const SceneDocument& document) {
  if (!document.motion) throw std::invalid_argument("a bare robot has no path to save as a scene: start a new path first");
  const SceneMotion& motion = *document.motion;
  return SceneFile{document.title,       document.description, "",          document.robot, document.robot_reference, document.robot_tip,
                   motion.initial_q,     motion.initial_note,  motion.plan, motion.path,    motion.clik,              sceneDisplayOf(document.display)};
}

double documentDuration(const SceneDocument& document) { return document.motion ? document.motion->path.duration() : 0.0; }

Eigen::VectorXd restConfiguration(const SceneDocument& document) {
  return document.motion ? document.motion->initial_q : zeroWithinLimits(document.robot);
}

std::string editedDescription(const SceneDocument& document) {
  if (!document.motion) return "edited robot";
  const ClikOptions& clik = document.motion->clik;
  std::ostringstream text;
  text.precision(4);
  text << "edited: " << clikMethodName(clik.method) << " CLIK";
  if (clik.method != ClikMethod::Seed) {
    const bool one_gain = std::all_of(clik.gain.begin(), clik.gain.end(), [&](double k) { return k == clik.gain[0]; });
    text << " with K = " << clik.gain[0] << "/s" << (one_gain ? "" : " (x; others differ)");
  }
  text << ", dt = " << clik.dt * 1e3 << " ms";
  return text.str();
}

}  // namespace kinelab
