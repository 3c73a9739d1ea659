// Scene files (YAML, assets/scenes/): a robot, its initial configuration, a path, CLIK settings,
// obstacles, and the display time for the views. See assets/scenes/README.md for the format.
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "clik.hpp"
#include "path_plan.hpp"
#include "robot.hpp"
#include "view_vocabulary.hpp"
#include "file_error.hpp"

namespace kinelab {

/// How the views show a scene: the `display:` section, typed.
struct SceneDisplay {
  double time = 0.0;                      ///< s, the moment the views show
  ViewKind camera = ViewKind::Orbit;
  std::optional<Projection> projection;   ///< none: defaultProjection(camera)
  std::optional<double> azimuth;          ///< rad, orbit camera
  std::optional<double> elevation;        ///< rad, orbit camera
  std::optional<double> distance;         ///< m from the framed centre
  std::vector<ViewItem> show;             ///< view items switched on
  std::vector<ViewItem> hide;             ///< and off
  CloudColouring cloud_colour = CloudColouring::Height;
  CloudStyle cloud_style = CloudStyle::Points;
  long workspace_samples = 0;             ///< 0: the views' default density
};

struct SceneFile {
  std::string name;
  std::string description;
  std::string file;  ///< where it was read from
  Robot robot;
  /// How the file names its robot: a preset name or an absolute robot file path; empty when the
  /// robot is written inline (`robot:` holding a robot file's map) or was edited since.
  std::string robot_reference;
  std::string robot_tip;  ///< for a URDF robot_reference: the chain's tip as the file gives it (empty: the only leaf)
  Eigen::VectorXd initial_q;
  std::string initial_note;  ///< how initial_q was chosen, e.g. "IK at the path start, elbow q2 < 0"
  PathPlan plan;  ///< the path as written: waypoints and segment kinds; `path` is built from it
  Path path;
  ClikOptions clik;
  SceneDisplay display;
};

/// Reads a scene file. Throws FileError naming file, line and key for any problem (including a
/// path that cannot be built, e.g. a zero-length segment, or a robot file error).
SceneFile loadSceneFile(const std::string& path);
SceneFile parseSceneFile(const std::string& text, const std::string& file);

/// Names of the built-in scenes (assets/scenes/*.yaml), sorted.
std::vector<std::string> sceneNames();
/// A scene by built-in name or file path; throws std::invalid_argument naming the scenes otherwise.
SceneFile loadScene(const std::string& name_or_path);
inline constexpr const char* kDefaultScene = "seed-inverse-ik-start";
/// True when `name_or_path` is a built-in scene's name or a YAML file with a top-level `path` key
/// (a scene, not a robot file). Reads the file; false when it cannot.
bool namesScene(const std::string& name_or_path);

}  // namespace kinelab
