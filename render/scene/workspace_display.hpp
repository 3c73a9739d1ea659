// The workspace cloud made drawable: points coloured by height, manipulability or nearest-limit
// joint; and two views that read better with many points — only the points on the cloud's
// boundary, or a lit surface over an occupancy grid of the cloud.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "scene.hpp"
#include "view_vocabulary.hpp"
#include "workspace.hpp"

namespace kinelab {

/// Every sample as a coloured point. Throws std::invalid_argument when the colouring needs data the
/// cloud was not sampled with (manipulability, nearest_limit: see WorkspaceOptions).
std::shared_ptr<const PointCloudData> colourCloud(const WorkspaceCloud& cloud, CloudColouring colouring);

/// Cells of a regular grid over the cloud's box, `cells` along its longest side.
struct OccupancyGrid {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  float cell = 1.0f;  ///< m
  Eigen::Vector3i size = Eigen::Vector3i::Zero();
  std::vector<std::uint8_t> occupied;  ///< x fastest
  bool at(int x, int y, int z) const;  ///< false outside the grid
  Eigen::Vector3i cellOf(const Eigen::Vector3f& p) const;
};
/// Marks the cells that hold a sample, and fills chance holes (empty cells with four or more
/// occupied sides). Throws std::invalid_argument for cells < 2 or > 512.
OccupancyGrid occupancyGrid(const WorkspaceCloud& cloud, int cells);

/// The points of `coloured` whose cell touches an empty cell (6-neighbourhood): the cloud's shell.
std::shared_ptr<const PointCloudData> boundaryPoints(const WorkspaceCloud& cloud, const PointCloudData& coloured,
                                                     int cells);
/// Faces of occupied cells that face empty ones, coloured by height: a closed surface of the
/// reachable volume (blocky at the grid's resolution).
std::shared_ptr<const TriangleMesh> occupancySurface(const WorkspaceCloud& cloud, int cells);

}  // namespace kinelab
