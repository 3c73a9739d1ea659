// Workspace point clouds to files: binary PLY (read by common point-cloud viewers) or CSV.
#pragma once

#include <string>

#include "workspace.hpp"

namespace kinelab {

/// Throws std::invalid_argument unless `path` ends in .ply or .csv (check before sampling).
void checkCloudFileName(const std::string& path);
/// Writes by extension (.ply or .csv), all or nothing; throws std::runtime_error naming the file
/// and the reason when it cannot.
void writeCloud(const WorkspaceCloud& cloud, const std::string& path);

}  // namespace kinelab
