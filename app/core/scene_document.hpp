// What the user authored: an AuthoredScene (io/scene_file.hpp: robot, path plan, CLIK options with
// obstacles, display settings; or a bare robot) with a stamp per part. A plain value: the app
// copies it for undo and hands it, frozen, to the worker that computes its results.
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
/// Every part a fresh stamp: a document whose results are all computed anew.
DocumentStamps freshStamps();

/// The authored scene as the app holds it: every part stamped. The robot lives here and nowhere else.
struct SceneDocument : AuthoredScene {
  DocumentStamps stamps;
};

/// Loads `name_or_path` (a built-in scene, a scene file, a preset, a robot file or a URDF file read
/// by `urdf`), every part freshly stamped. Throws FileError / std::invalid_argument with the reason.
SceneDocument loadDocument(const std::string& name_or_path, const UrdfOptions& urdf = {});

/// The time the path covers (0 for a bare robot).
double documentDuration(const SceneDocument& document);

/// The description an edited document gets in place of its file's (which may no longer be true):
/// what its run now is, e.g. "edited: transpose CLIK with K = 200/s, dt = 1 ms".
std::string editedDescription(const SceneDocument& document);
/// The CLIK a run uses, e.g. "transpose CLIK with K = 200/s, dt = 1 ms".
std::string clikSummary(const ClikOptions& clik);

/// The arm before anything moves it: the scene's initial q, or q = 0 held to the limits.
Eigen::VectorXd restConfiguration(const SceneDocument& document);

}  // namespace kinelab
