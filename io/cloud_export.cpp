// Workspace point clouds to files.
#include "cloud_export.hpp"

#include "decimal_text.hpp"

#include <charconv>
#include <stdexcept>

#include "atomic_file.hpp"
#include "number_range.hpp"

namespace kinelab {
namespace {

void writePly(const WorkspaceCloud& cloud, std::ostream& out) {
  out << "ply\nformat binary_little_endian 1.0\ncomment Kinelab reachable workspace, metres\n"
      << "element vertex " << cloud.points.size() << "\nproperty float x\nproperty float y\nproperty float z\n";
  if (!cloud.manipulability.empty()) out << "property float manipulability\n";
  if (!cloud.nearest_limit.empty()) out << "property uchar nearest_limit_joint\n";
  out << "end_header\n";
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    out.write(reinterpret_cast<const char*>(cloud.points[i].data()), 3 * sizeof(float));
    if (!cloud.manipulability.empty())
      out.write(reinterpret_cast<const char*>(&cloud.manipulability[i]), sizeof(float));
    if (!cloud.nearest_limit.empty()) out.write(reinterpret_cast<const char*>(&cloud.nearest_limit[i]), 1);
  }
}

void writeCsv(const WorkspaceCloud& cloud, std::ostream& out) {
  out << "x,y,z" << (cloud.manipulability.empty() ? "" : ",manipulability")
      << (cloud.nearest_limit.empty() ? "" : ",nearest_limit_joint") << '\n';
  // to_chars (formatDouble) into one buffer per row: fifty million rows by snprintf took half a minute.
  std::string line;
  char number[24];
  auto append = [&](float value) {
    // As a double: the same 7 digits of the same value (libc++ 14, the browser's, has no float overload).
    const auto end = formatDouble(number, number + sizeof number, static_cast<double>(value), 7);
    line.append(number, end.ptr);
  };
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    const auto& p = cloud.points[i];
    line.clear();
    append(p.x());
    line += ',';
    append(p.y());
    line += ',';
    append(p.z());
    if (!cloud.manipulability.empty()) {
      line += ',';
      append(cloud.manipulability[i]);
    }
    if (!cloud.nearest_limit.empty()) line += ',' + std::to_string(static_cast<int>(cloud.nearest_limit[i]) + 1);
    line += '\n';
    out << line;
  }
}

}  // namespace

void checkCloudFileName(const std::string& path) {
  if (!path.ends_with(".ply") && !path.ends_with(".csv"))
    throw std::invalid_argument("'" + path + "': the workspace file must end in .ply or .csv");
}

std::string cloudSizeProblem(const std::string& path, double points) {
  if (!path.ends_with(".csv") || points <= ranges::kWorkspaceCsvPoints.highest) return "";
  return "at most " + countText(ranges::kWorkspaceCsvPoints.highest) +
         " points go into a CSV file (it would be gigabytes): write .ply";
}

void writeCloud(const WorkspaceCloud& cloud, const std::string& path) {
  checkCloudFileName(path);
  const auto points = static_cast<double>(cloud.points.size());
  if (const std::string problem = cloudSizeProblem(path, points); !problem.empty())
    throw std::invalid_argument("'" + path + "': " + countText(points) + " points: " + problem);
  writeFileAtomically(path, [&](std::ostream& out) {
    if (path.ends_with(".ply"))
      writePly(cloud, out);
    else
      writeCsv(cloud, out);
  });
}

}  // namespace kinelab
