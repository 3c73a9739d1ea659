// Workspace point clouds to files: binary PLY (read by common point-cloud viewers) or CSV.
#pragma once

#include <string>

#include "workspace.hpp"

namespace kinelab {

/// Throws std::invalid_argument unless `path` ends in .ply or .csv (check before sampling).
void checkCloudFileName(const std::string& path);
/// Empty when `points` fit the file `path` names; else why not (a CSV takes at most
/// ranges::kWorkspaceCsvPoints: more would be gigabytes).
std::string cloudSizeProblem(const std::string& path, double points);
/// Writes by extension (.ply or .csv), all or nothing; throws std::runtime_error naming the file
/// and the reason when it cannot.
void writeCloud(const WorkspaceCloud& cloud, const std::string& path);

}  // namespace kinelab
