// Resolving URDF mesh URIs to files on this machine.
#include "package_path.hpp"

#include <cstdlib>
#include <filesystem>

namespace kinelab {
namespace {

namespace fs = std::filesystem;

bool isFile(const fs::path& path) {
  std::error_code error;  // a name too long for the system is "no such file" too
  return fs::is_regular_file(path, error);
}

std::optional<std::string> found(const fs::path& path) {
  if (!isFile(path)) return std::nullopt;
  return path.lexically_normal().string();
}

/// package://NAME/REST under the search folders, then beside the URDF and its ancestors.
std::optional<std::string> resolvePackage(const std::string& name, const fs::path& rest, const fs::path& urdf_folder,
                                          const std::vector<std::string>& search) {
  for (const std::string& dir : search) {
    if (auto file = found(fs::path(dir) / name / rest)) return file;
    if (fs::path(dir).lexically_normal().filename() == name)
      if (auto file = found(fs::path(dir) / rest)) return file;
  }
  constexpr int kAncestors = 4;  // arm.urdf sits at most a few folders below its package's root
  fs::path folder = fs::absolute(urdf_folder).lexically_normal();
  for (int level = 0; level <= kAncestors; ++level) {
    if (auto file = found(folder / rest)) return file;
    if (auto file = found(folder / name / rest)) return file;
    if (!folder.has_parent_path() || folder.parent_path() == folder) break;
    folder = folder.parent_path();
  }
  return std::nullopt;
}

}  // namespace

std::vector<std::string> splitColonList(const std::string& colon_list) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= colon_list.size()) {
    const std::size_t end = std::min(colon_list.find(':', start), colon_list.size());
    if (end > start) parts.push_back(colon_list.substr(start, end - start));
    start = end + 1;
  }
  return parts;
}

std::vector<std::string> packageSearchPath(const std::vector<std::string>& given) {
  std::vector<std::string> search = given;
  if (const char* ros = std::getenv("ROS_PACKAGE_PATH"))
    for (const std::string& dir : splitColonList(ros)) search.push_back(dir);
  return search;
}

std::optional<std::string> resolveMeshUri(const std::string& uri, const std::string& urdf_file,
                                          const std::vector<std::string>& search) {
  // "arm.urdf" has no parent in its name: its folder is the working directory.
  const fs::path urdf_folder =
      fs::path(urdf_file).has_parent_path() ? fs::path(urdf_file).parent_path() : fs::path(".");
  constexpr std::string_view kPackage = "package://", kFile = "file://";
  if (uri.starts_with(kPackage)) {
    const std::string reference = uri.substr(kPackage.size());
    const std::size_t slash = reference.find('/');
    if (slash == std::string::npos || slash == 0) return std::nullopt;
    return resolvePackage(reference.substr(0, slash), fs::path(reference.substr(slash + 1)), urdf_folder, search);
  }
  const fs::path path = uri.starts_with(kFile) ? fs::path(uri.substr(kFile.size())) : fs::path(uri);
  return found(path.is_relative() ? urdf_folder / path : path);
}

}  // namespace kinelab
