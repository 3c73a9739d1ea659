// The workspace cloud as the views draw it: coloured points, boundary points, an occupancy surface.
#include "workspace_display.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "colour_map.hpp"

namespace kinelab {

namespace {

float heightFraction(const WorkspaceCloud& cloud, float z) {
  const double span = cloud.box_max.z() - cloud.box_min.z();
  return span > 1e-9 ? static_cast<float>((z - cloud.box_min.z()) / span) : 0.5f;
}

}  // namespace

std::shared_ptr<const PointCloudData> colourCloud(const WorkspaceCloud& cloud, CloudColouring colouring) {
  auto data = std::make_shared<PointCloudData>();
  data->positions = cloud.points;
  data->colours.resize(cloud.points.size());
  const std::size_t n = cloud.points.size();
  switch (colouring) {
    case CloudColouring::Height:
      for (std::size_t i = 0; i < n; ++i)
        data->colours[i] = toBytes(rampColour(heightFraction(cloud, cloud.points[i].z())));
      break;
    case CloudColouring::Manipulability: {
      if (cloud.manipulability.size() != n)
        throw std::invalid_argument("colouring by manipulability needs a cloud sampled with manipulability");
      const float top = *std::max_element(cloud.manipulability.begin(), cloud.manipulability.end());
      for (std::size_t i = 0; i < n; ++i)
        data->colours[i] = toBytes(rampColour(top > 0.0f ? cloud.manipulability[i] / top : 0.0f));
      break;
    }
    case CloudColouring::NearestLimit:
      if (cloud.nearest_limit.size() != n)
        throw std::invalid_argument("colouring by nearest limit needs a cloud sampled with nearest_limit");
      for (std::size_t i = 0; i < n; ++i) data->colours[i] = toBytes(categoryColour(cloud.nearest_limit[i]));
      break;
  }
  return data;
}

bool OccupancyGrid::at(int x, int y, int z) const {
  if (x < 0 || y < 0 || z < 0 || x >= size.x() || y >= size.y() || z >= size.z()) return false;
  return occupied[(static_cast<std::size_t>(z) * size.y() + y) * size.x() + x] != 0;
}

Eigen::Vector3i OccupancyGrid::cellOf(const Eigen::Vector3f& p) const {
  Eigen::Vector3i c;
  for (int k = 0; k < 3; ++k) c[k] = std::clamp(static_cast<int>((p[k] - origin[k]) / cell), 0, size[k] - 1);
  return c;
}

OccupancyGrid occupancyGrid(const WorkspaceCloud& cloud, int cells) {
  if (cells < 2 || cells > 512)
    throw std::invalid_argument("occupancy grid cells must lie in [2, 512], got " + std::to_string(cells));
  OccupancyGrid grid;
  const Eigen::Vector3f lo = cloud.box_min.cast<float>(), hi = cloud.box_max.cast<float>();
  const float longest = std::max((hi - lo).maxCoeff(), 1e-6f);
  grid.cell = longest / static_cast<float>(cells);
  grid.origin = lo;
  for (int k = 0; k < 3; ++k) grid.size[k] = std::max(1, static_cast<int>(std::ceil((hi[k] - lo[k]) / grid.cell)) + 1);
  grid.occupied.assign(static_cast<std::size_t>(grid.size.prod()), 0);
  for (const Eigen::Vector3f& p : cloud.points) {
    const Eigen::Vector3i c = grid.cellOf(p);
    grid.occupied[(static_cast<std::size_t>(c.z()) * grid.size.y() + c.y()) * grid.size.x() + c.x()] = 1;
  }
  // A random cloud leaves some cells of the reachable volume empty by chance; an empty cell with
  // occupied cells on four or more of its six sides is such a hole, not the outside: fill it.
  const OccupancyGrid sampled = grid;
  for (int z = 0; z < grid.size.z(); ++z) {
    for (int y = 0; y < grid.size.y(); ++y) {
      for (int x = 0; x < grid.size.x(); ++x) {
        if (sampled.at(x, y, z)) continue;
        const int sides = int(sampled.at(x - 1, y, z)) + int(sampled.at(x + 1, y, z)) + int(sampled.at(x, y - 1, z)) +
                          int(sampled.at(x, y + 1, z)) + int(sampled.at(x, y, z - 1)) + int(sampled.at(x, y, z + 1));
        if (sides >= 4) grid.occupied[(static_cast<std::size_t>(z) * grid.size.y() + y) * grid.size.x() + x] = 1;
      }
    }
  }
  return grid;
}

namespace {

bool onShell(const OccupancyGrid& grid, const Eigen::Vector3i& c) {
  return !grid.at(c.x() - 1, c.y(), c.z()) || !grid.at(c.x() + 1, c.y(), c.z()) || !grid.at(c.x(), c.y() - 1, c.z()) ||
         !grid.at(c.x(), c.y() + 1, c.z()) || !grid.at(c.x(), c.y(), c.z() - 1) || !grid.at(c.x(), c.y(), c.z() + 1);
}

}  // namespace

std::shared_ptr<const PointCloudData> boundaryPoints(const WorkspaceCloud& cloud, const PointCloudData& coloured,
                                                     int cells) {
  const OccupancyGrid grid = occupancyGrid(cloud, cells);
  auto shell = std::make_shared<PointCloudData>();
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (!onShell(grid, grid.cellOf(cloud.points[i]))) continue;
    shell->positions.push_back(coloured.positions[i]);
    shell->colours.push_back(coloured.colours[i]);
  }
  return shell;
}

std::shared_ptr<const TriangleMesh> occupancySurface(const WorkspaceCloud& cloud, int cells) {
  const OccupancyGrid grid = occupancyGrid(cloud, cells);
  auto mesh = std::make_shared<TriangleMesh>();
  for (int z = 0; z < grid.size.z(); ++z) {
    for (int y = 0; y < grid.size.y(); ++y) {
      for (int x = 0; x < grid.size.x(); ++x) {
        if (!grid.at(x, y, z)) continue;
        const Eigen::Vector3i c(x, y, z);
        for (int axis = 0; axis < 3; ++axis) {
          for (int side : {-1, 1}) {
            Eigen::Vector3i n = c;
            n[axis] += side;
            if (grid.at(n.x(), n.y(), n.z())) continue;
            // The face between c and n: a square in the two other axes, facing n.
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            Eigen::Vector3f corner = grid.origin + grid.cell * c.cast<float>();
            if (side > 0) corner[axis] += grid.cell;
            Eigen::Vector3f du = Eigen::Vector3f::Zero(), dv = Eigen::Vector3f::Zero();
            du[u] = grid.cell;
            dv[v] = grid.cell;
            Eigen::Vector3f normal = Eigen::Vector3f::Zero();
            normal[axis] = static_cast<float>(side);
            const auto first = static_cast<std::uint32_t>(mesh->positions.size());
            for (const Eigen::Vector3f& p : {corner, Eigen::Vector3f(corner + du), Eigen::Vector3f(corner + du + dv),
                                             Eigen::Vector3f(corner + dv)}) {
              mesh->positions.push_back(p);
              mesh->normals.push_back(normal);
              mesh->colours.push_back(toBytes(rampColour(heightFraction(cloud, p.z()))));
            }
            // (u, v, axis) is right-handed: counter-clockwise in u-v faces +axis.
            if (side > 0)
              mesh->indices.insert(mesh->indices.end(), {first, first + 1, first + 2, first, first + 2, first + 3});
            else
              mesh->indices.insert(mesh->indices.end(), {first, first + 2, first + 1, first, first + 3, first + 2});
          }
        }
      }
    }
  }
  return mesh;
}

}  // namespace kinelab
