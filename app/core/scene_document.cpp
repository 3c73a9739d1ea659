// Loading a document from a scene or robot file; what a document says of itself.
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

DocumentStamps freshStamps() {
  DocumentStamps stamps;
  for (std::uint64_t* stamp : {&stamps.robot, &stamps.path, &stamps.clik, &stamps.workspace, &stamps.loaded})
    *stamp = freshStamp();
  return stamps;
}

namespace {

/// q = 0 where the joint's range holds it, else the nearer limit.
Eigen::VectorXd zeroWithinLimits(const Robot& robot) {
  Eigen::VectorXd q(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) q[i] = std::clamp(0.0, robot.joints()[i].lower, robot.joints()[i].upper);
  return q;
}

}  // namespace

SceneDocument loadDocument(const std::string& name_or_path, const UrdfOptions& urdf) {
  if (namesScene(name_or_path)) return SceneDocument{loadScene(name_or_path), freshStamps()};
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
  SceneDocument document{{loaded->name(), "", std::move(*loaded), std::move(reference), urdf.tip, std::nullopt, {}},
                         freshStamps()};
  document.display.options[ViewItem::Path] = document.display.options[ViewItem::Trace] =
      document.display.options[ViewItem::Waypoints] = false;
  return document;
}

double documentDuration(const SceneDocument& document) {
  return document.motion ? document.motion->path.duration() : 0.0;
}

Eigen::VectorXd restConfiguration(const SceneDocument& document) {
  return document.motion ? document.motion->initial_q : zeroWithinLimits(document.robot);
}

std::string editedDescription(const SceneDocument& document) {
  return document.motion ? "edited: " + clikSummary(document.motion->clik) : "edited robot";
}

std::string clikSummary(const ClikOptions& clik) {
  std::ostringstream text;
  text.precision(4);
  text << clikMethodName(clik.method) << " CLIK";
  if (clik.method != ClikMethod::Seed) {
    const bool one_gain = std::all_of(clik.gain.begin(), clik.gain.end(), [&](double k) { return k == clik.gain[0]; });
    text << " with K = " << clik.gain[0] << "/s" << (one_gain ? "" : " (x; others differ)");
  }
  text << ", dt = " << clik.dt * 1e3 << " ms";
  return text.str();
}

}  // namespace kinelab
