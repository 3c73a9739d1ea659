// The built-in robot presets (assets/robots/*.yaml) and lookup of a robot by preset name or path.
#pragma once

#include <string>
#include <vector>

#include "robot.hpp"
#include "urdf_file.hpp"

namespace kinelab {

/// The asset folder: $KINELAB_ASSETS when set, else the source tree's assets/ this build knows.
std::string assetDirectory();

/// Names of the YAML files in the asset folder `folder` (e.g. "robots", "scenes"), without the
/// extension, sorted.
std::vector<std::string> assetNames(const std::string& folder);

/// The file for `name_or_path`: an existing file as it is, else `folder`/NAME.yaml among the assets.
/// Throws std::invalid_argument "no WHAT named 'x' (LIST_NAME: a, b, ...)" when neither exists.
std::string resolveAsset(const std::string& folder, const std::string& name_or_path, const std::string& what,
                         const std::string& list_name);

/// True when `name` is a file's name (a path, or a name ending .yaml, .yml or .urdf), not a
/// built-in's.
bool namesFilePath(const std::string& name);

/// True when `name_or_path` names a built-in of the asset folder `folder`, or a YAML file whose top
/// level is a map with `key` (how scenes and lessons are told apart from robot files). Reads the
/// file; false when it cannot.
bool namesAssetOfKind(const std::string& folder, const std::string& name_or_path, const char* key);

/// Names of the presets, sorted (e.g. "panda", "planar-2r", "puma560", "seed-scara", "stanford").
std::vector<std::string> presetNames();

/// The robot named `name_or_path`: an existing file path is read as a robot file (a URDF file by
/// `urdf`); otherwise a preset of that name. Throws FileError for a bad file, std::invalid_argument
/// naming the presets when neither exists.
Robot loadRobot(const std::string& name_or_path, const UrdfOptions& urdf = {});

/// The name of the default robot, the seed report's SCARA.
inline constexpr const char* kDefaultRobot = "seed-scara";

}  // namespace kinelab
