// A scene as a scene file (YAML, the format of assets/scenes/README.md): what the app's "save
// scene" writes. Degrees and metres with every digit kept, so the file reads back as the same
// scene (the same robot, start, path, CLIK settings, obstacles and display).
#pragma once

#include <string>

#include "scene_file.hpp"

namespace kinelab {

/// The file's text. The robot is named by scene.robot_reference (a preset, or a robot file written
/// relative to `folder`, the scene file's folder) or, without one, written inline. The start is
/// written as its q.
/// Throws std::invalid_argument for a scene without motion (a bare robot: a scene needs a path).
std::string sceneFileText(const AuthoredScene& scene, const std::string& folder);
/// Writes it to `path` all or nothing; throws std::runtime_error naming the file when it cannot.
void saveSceneFile(const AuthoredScene& scene, const std::string& path);

}  // namespace kinelab
