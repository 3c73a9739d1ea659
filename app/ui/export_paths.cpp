// Export paths: absolute, stem-prefixed, numbered for screenshots.
#include "export_paths.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace kinelab {
namespace {

std::filesystem::path folderOf(const ExportPlace& place) {
  std::error_code error;
  const std::filesystem::path folder =
      place.folder.empty() ? std::filesystem::current_path(error) : std::filesystem::path(place.folder);
  return std::filesystem::absolute(folder, error).lexically_normal();
}

}  // namespace

std::string exportPath(const ExportPlace& place, const std::string& what, const std::string& extension) {
  return (folderOf(place) / (place.stem + "-" + what + extension)).string();
}

std::string numberedExportPath(const ExportPlace& place, const std::string& what, const std::string& extension) {
  for (int n = 1; n <= 9999; ++n) {
    char number[8];
    std::snprintf(number, sizeof number, "-%03d", n);
    const std::filesystem::path path = folderOf(place) / (place.stem + "-" + what + number + extension);
    std::error_code error;
    if (!std::filesystem::exists(path, error)) return path.string();
  }
  throw std::runtime_error("every name from " + exportPath(place, what + "-001", extension) + " to -9999 is taken");
}

std::string exportFolderProblem(const ExportPlace& place) {
  std::error_code error;
  const std::filesystem::path folder = folderOf(place);
  if (!std::filesystem::is_directory(folder, error))
    return "no folder " + folder.string() + ": exports need an existing folder";
  if (place.stem.empty() || place.stem.find('/') != std::string::npos)
    return "the file stem '" + place.stem + "' must be a name without '/'";
  return {};
}

}  // namespace kinelab
