// The authored scene, the one type a scene file reads into, the app edits and a scene file is
// written from: a robot, where CLIK starts, a path, CLIK settings with obstacles, and how it is
// shown. Scene files are YAML (assets/scenes/; the format is assets/scenes/README.md).
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "clik.hpp"
#include "path_plan.hpp"
#include "robot.hpp"
#include "display_settings.hpp"
#include "file_error.hpp"

namespace kinelab {

/// The path part of a scene: where CLIK starts, the path as planned and as built, its options.
struct SceneMotion {
  Eigen::VectorXd initial_q;
  std::string initial_note;  ///< how initial_q was chosen, e.g. "IK at the path start, elbow q2 < 0"
  PathPlan plan;             ///< the path as written: waypoints and segment kinds; `path` is built from it
  Path path;
  ClikOptions clik;  ///< with the obstacles
};

struct AuthoredScene {
  std::string name;
  std::string description;
  Robot robot;
  /// How a saved scene names the robot: a preset name or an absolute robot file path, as loaded;
  /// empty when the robot is written inline (`robot:` holding a robot file's map) or was edited since.
  std::string robot_reference;
  std::string robot_tip;              ///< for a URDF robot_reference: the chain's tip (empty: the only leaf)
  std::optional<SceneMotion> motion;  ///< always there in a scene file; none for a bare robot in the app
  DisplaySettings display;
};

class Field;
struct Units;
/// A `display:` section (a scene's, or a lesson step's over its scene's) over `display`; a fixed view
/// is orthographic unless it says otherwise. `path` is the run's, for its time; none for a bare robot.
DisplaySettings readDisplay(const Field& field, DisplaySettings display, const Path* path, const Units& units);

/// A run from the `path:`, `initial:`, `clik:` and `obstacles:` keys of `root` (a scene file's
/// root, or a lesson step) over `base` (a lesson step's subject's run; none for a scene file, which
/// needs `path`). A path or obstacles given replace the base's, `clik:` changes the settings it
/// names (a `task` relaxes only what its `relax` names), and a run without `initial:` starts where
/// the base does, else at the middle of the joint ranges. Throws FileError at the key at fault.
SceneMotion readMotion(const Field& root, const Robot& robot, const SceneMotion* base, const Units& units);

/// `base` (a scene's run; none for a bare robot, when `text` must give a path) changed by `text`,
/// a YAML map of a scene file's `clik:`, `initial:`, `path:` and `obstacles:` keys in SI units
/// (rad, m), read as a lesson step's are (readMotion); `source` names the text in messages, which
/// name no line (the text is a program's). Throws FileError at the key at fault, or naming a key
/// that is none of those.
SceneMotion changedMotion(const std::string& text, const std::string& source, const Robot& robot,
                          const SceneMotion* base);

/// Reads a scene file. Throws FileError naming file, line and key for any problem (including a
/// path that cannot be built, e.g. a zero-length segment, or a robot file error).
AuthoredScene loadSceneFile(const std::string& path);
AuthoredScene parseSceneFile(const std::string& text, const std::string& file);

/// Names of the built-in scenes (assets/scenes/*.yaml), sorted.
std::vector<std::string> sceneNames();
/// A scene by built-in name or file path; throws std::invalid_argument naming the scenes otherwise.
AuthoredScene loadScene(const std::string& name_or_path);
inline constexpr const char* kDefaultScene = "seed-inverse-ik-start";
/// True when `name_or_path` is a built-in scene's name or a YAML file with a top-level `path` key
/// (a scene, not a robot file). Reads the file; false when it cannot.
bool namesScene(const std::string& name_or_path);

}  // namespace kinelab
