// The workspace made drawable: colourings, the boundary shell and the occupancy surface.
#include <gtest/gtest.h>

#include <map>

#include "colour_map.hpp"
#include "robot_library.hpp"
#include "test_support.hpp"
#include "workspace_display.hpp"

namespace kinelab::test {
namespace {

WorkspaceCloud cubeCloud(int n) {
  WorkspaceCloud cloud;
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y)
      for (int z = 0; z < n; ++z)
        cloud.points.emplace_back(float(x) / float(n - 1), float(y) / float(n - 1), float(z) / float(n - 1));
  cloud.box_min = Eigen::Vector3d::Zero();
  cloud.box_max = Eigen::Vector3d::Ones();
  return cloud;
}

TEST(WorkspaceDisplay, HeightColouringRunsAlongTheRamp) {
  const WorkspaceCloud cloud = cubeCloud(5);
  const auto coloured = colourCloud(cloud, CloudColouring::Height);
  ASSERT_EQ(coloured->colours.size(), cloud.points.size());
  for (std::size_t i = 0; i < cloud.points.size(); ++i)
    EXPECT_EQ(coloured->colours[i], toBytes(rampColour(cloud.points[i].z()))) << i;
}

TEST(WorkspaceDisplay, ColouringsNeedTheirDataAndSayWhich) {
  const WorkspaceCloud cloud = cubeCloud(3);
  try {
    colourCloud(cloud, CloudColouring::Manipulability);
    FAIL() << "coloured by manipulability without it";
  } catch (const std::invalid_argument& e) {
    EXPECT_CONTAINS(e.what(), "sampled with manipulability");
  }
  EXPECT_THROW(colourCloud(cloud, CloudColouring::NearestLimit), std::invalid_argument);
  WorkspaceOptions options;
  options.samples = 2000;
  options.nearest_limit = true;
  const WorkspaceCloud sampled = sampleWorkspace(loadRobot("seed-scara"), options);
  const auto coloured = colourCloud(sampled, CloudColouring::NearestLimit);
  std::map<std::array<std::uint8_t, 4>, int> colours;
  for (const auto& c : coloured->colours) ++colours[c];
  EXPECT_EQ(colours.size(), 3u);  // q1, q2, d3 (q4 only turns the tool)
}

TEST(WorkspaceDisplay, BoundaryKeepsTheShellOfASolidCloud) {
  const WorkspaceCloud cloud = cubeCloud(20);
  const auto coloured = colourCloud(cloud, CloudColouring::Height);
  const auto shell = boundaryPoints(cloud, *coloured, 10);
  EXPECT_LT(shell->positions.size(), cloud.points.size());
  for (const Eigen::Vector3f& p : shell->positions) {
    const float inset = std::min({p.x(), p.y(), p.z(), 1 - p.x(), 1 - p.y(), 1 - p.z()});
    EXPECT_LE(inset, 0.1f + 1e-5f) << p.transpose() << " is inside the cube, not on its shell";
  }
}

TEST(WorkspaceDisplay, SurfaceOfOneCellIsAClosedCube) {
  WorkspaceCloud cloud;
  cloud.points = {Eigen::Vector3f(0.05f, 0.05f, 0.05f)};
  cloud.box_min = Eigen::Vector3d::Zero();
  cloud.box_max = Eigen::Vector3d::Constant(1.0);
  const auto surface = occupancySurface(cloud, 10);
  EXPECT_EQ(surface->triangleCount(), 12u);
  // Closed and outward: the face normals' signed area vectors cancel, and each points away from the cell centre.
  Eigen::Vector3f total = Eigen::Vector3f::Zero();
  const Eigen::Vector3f centre(0.05f, 0.05f, 0.05f);
  for (std::size_t t = 0; t < surface->indices.size(); t += 3) {
    const Eigen::Vector3f& a = surface->positions[surface->indices[t]];
    const Eigen::Vector3f& b = surface->positions[surface->indices[t + 1]];
    const Eigen::Vector3f& c = surface->positions[surface->indices[t + 2]];
    const Eigen::Vector3f n = (b - a).cross(c - a);
    total += n;
    EXPECT_GT(n.dot((a + b + c) / 3 - centre), 0.0f) << "triangle " << t / 3 << " faces inwards";
  }
  EXPECT_LT(total.norm(), 1e-6f);
  EXPECT_THROW(occupancySurface(cloud, 1), std::invalid_argument);
}

}  // namespace
}  // namespace kinelab::test
