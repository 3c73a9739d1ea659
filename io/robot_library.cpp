// The built-in robot presets and lookup by name or path.
#include "robot_library.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "robot_file.hpp"
#include "urdf_file.hpp"
#include "yaml_fields.hpp"

namespace kinelab {

std::string assetDirectory() {
  if (const char* env = std::getenv("KINELAB_ASSETS"); env && *env) return env;
  return KINELAB_ASSET_DIR;
}

std::vector<std::string> assetNames(const std::string& folder) {
  std::vector<std::string> names;
  const std::filesystem::path dir = std::filesystem::path(assetDirectory()) / folder;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string resolveAsset(const std::string& folder, const std::string& name_or_path, const std::string& what,
                         const std::string& list_name) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(name_or_path, ec)) return name_or_path;
  const std::filesystem::path builtin = std::filesystem::path(assetDirectory()) / folder / (name_or_path + ".yaml");
  if (name_or_path.find('/') == std::string::npos && std::filesystem::is_regular_file(builtin, ec))
    return builtin.string();
  std::string list;
  for (const std::string& name : assetNames(folder)) list += (list.empty() ? "" : ", ") + name;
  throw std::invalid_argument("no " + what + " named '" + name_or_path + "' (" + list_name + ": " +
                              (list.empty() ? "none found in " + assetDirectory() + "/" + folder : list) + ")");
}

bool namesFilePath(const std::string& name) {
  return name.find('/') != std::string::npos || name.ends_with(".yaml") || name.ends_with(".yml") || isUrdfPath(name);
}

bool namesAssetOfKind(const std::string& folder, const std::string& name_or_path, const char* key) {
  const std::vector<std::string> names = assetNames(folder);
  if (std::find(names.begin(), names.end(), name_or_path) != names.end()) return true;
  try {
    const Field root = parseYaml(readTextFile(name_or_path), name_or_path);
    return root.isMap() && root.has(key);
  } catch (const std::exception&) {
    return false;
  }
}

std::vector<std::string> presetNames() { return assetNames("robots"); }

Robot loadRobot(const std::string& name_or_path, const UrdfOptions& urdf) {
  const std::string file = resolveAsset("robots", name_or_path, "robot file or preset", "presets");
  return isUrdfPath(file) ? loadUrdfFile(file, urdf) : loadRobotFile(file);
}

}  // namespace kinelab
