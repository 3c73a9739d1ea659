// What the user authored: a scene file's content (robot, path plan, CLIK options with obstacles,
// display settings) or a bare robot. A plain value: the app copies it for undo and hands it, frozen,
// to the worker that computes its results. The robot lives here and nowhere else.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "camera.hpp"
#include "clik.hpp"
#include "path_plan.hpp"
#include "robot.hpp"
#include "scene_builder.hpp"
#include "scene_file.hpp"
#include "urdf_file.hpp"
#include "workspace_display.hpp"

namespace kinelab {

/// How the camera is chosen: a kind and projection, framed on the content unless an angle,
/// distance or target is given.
struct CameraChoice {
  ViewKind view = ViewKind::Orbit;
  Projection projection = Projection::Perspective;
  std::optional<double> azimuth, elevation, distance;  ///< rad, rad, m: override the framing
  std::optional<Eigen::Vector3d> target;               ///< m
};

/// The scene file's `display:` section, typed, with the command line's choices on top.
struct DisplaySettings {
  ViewOptions options;
  CameraChoice camera;
  CloudColouring cloud_colouring = CloudColouring::Height;
  /// Samples for the views: each point costs ~0.45 us per frame on llvmpipe at 1280x720, so 20k
  /// keep the default scene near 20 ms a frame (100k: ~65 ms). Export takes any count.
  long workspace_samples = 20000;
  double time = 0.0;  ///< s, the moment shown first
};

/// The path part of a scene: where CLIK starts, the path as planned and as built, its options.
struct SceneMotion {
  Eigen::VectorXd initial_q;
  std::string initial_note;  ///< how initial_q was chosen
  PathPlan plan;             ///< waypoints and segment kinds; `path` is built from it
  Path path;
  ClikOptions clik;  ///< with the obstacles
};

/// Which parts of a document an edit changed: results that depend only on unchanged parts are kept.
/// Each part carries a stamp that is unique to its content (a fresh one per committed edit), so
/// equal stamps mean equal parts, across undo and redo too.
struct DocumentStamps {
  std::uint64_t robot = 0, path = 0, clik = 0, workspace = 0;
  std::uint64_t loaded = 0;  ///< the load this document descends from (the meshes depend on it alone)
  bool operator==(const DocumentStamps&) const = default;
};
/// A stamp no part has had before (thread-safe).
std::uint64_t freshStamp();

struct SceneDocument {
  std::string title;
  std::string description;
  Robot robot;
  /// How a saved scene names the robot: a preset name or an absolute robot file path, as loaded;
  /// empty once the robot is edited (a saved scene then holds it inline).
  std::string robot_reference;
  std::string robot_tip;  ///< for a URDF reference: the tip it was read to (empty: the only leaf)
  std::optional<SceneMotion> motion;  ///< none for a bare robot
  DisplaySettings display;
  DocumentStamps stamps;
};

/// Loads `name_or_path` (a built-in scene, a scene file, a preset, a robot file or a URDF file read
/// by `urdf`), every part freshly stamped. Throws FileError / std::invalid_argument with the reason.
SceneDocument loadDocument(const std::string& name_or_path, const UrdfOptions& urdf = {});

/// The document as a scene file's content, for saving; throws std::invalid_argument for a bare
/// robot (a scene needs a path). The display section lists every view item shown and hidden.
SceneFile sceneFileOf(const SceneDocument& document);

/// The time the path covers (0 for a bare robot).
double documentDuration(const SceneDocument& document);

/// The description an edited document gets in place of its file's (which may no longer be true):
/// what its run now is, e.g. "edited: transpose CLIK with K = 200/s, dt = 1 ms".
std::string editedDescription(const SceneDocument& document);

/// The arm before anything moves it: the scene's initial q, or q = 0 held to the limits.
Eigen::VectorXd restConfiguration(const SceneDocument& document);

}  // namespace kinelab
