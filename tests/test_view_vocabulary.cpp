// The view vocabulary's name tables: every value named once, every name distinct, names read back
// to their values (case-sensitively), and every view item changes what the scene builder draws.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "link_meshes.hpp"
#include "robot_library.hpp"
#include "scene_builder.hpp"
#include "scene_file.hpp"
#include "view_vocabulary.hpp"
#include "workspace.hpp"

namespace kinelab::test {
namespace {

/// Each value of an enum of `count` values (0 .. count - 1) is in the table once, under a
/// distinct name that parses back to it; a name in other letters does not.
template <class Enum, std::size_t N>
void expectCompleteTable(const NameTable<Enum, N>& table, int count) {
  ASSERT_EQ(static_cast<int>(N), count);
  std::set<std::string> names;
  for (int k = 0; k < count; ++k) {
    const auto value = static_cast<Enum>(k);
    const std::string name = table.name(value);
    EXPECT_NE(name, "?") << "value " << k << " has no name";
    EXPECT_TRUE(names.insert(name).second) << name << " named twice";
    EXPECT_EQ(table.parse(name), value) << name;
    std::string upper = name;
    upper[0] = static_cast<char>(std::toupper(upper[0]));
    EXPECT_FALSE(table.parse(upper)) << upper;
  }
}

TEST(ViewVocabulary, EveryEnumHasOneCompleteNameTable) {
  expectCompleteTable(kViewKindNames, 4);
  expectCompleteTable(kProjectionNames, 2);
  expectCompleteTable(kCloudColouringNames, 3);
  expectCompleteTable(kCloudStyleNames, 3);
  expectCompleteTable(kViewItemNames, 13);
  EXPECT_EQ(viewItemProblem("grid"), "");
  EXPECT_EQ(viewItemProblem("nonsense"), "unknown view item 'nonsense' (one of " + kViewItemNames.list() + ")");
}

/// A scene with something for every item: link meshes (or procedural bodies), a path, its
/// waypoints and trace, an obstacle, a workspace cloud, the ellipsoid.
Scene sceneShowing(const ViewOptions& options) {
  const Robot robot = loadRobot("seed-scara");
  const AuthoredScene scene = loadScene("seed-obstacle");
  static const ClikResult run = runClik(scene.robot, scene.motion->path, scene.motion->initial_q, scene.motion->clik);
  WorkspaceOptions sampling;
  sampling.samples = 2000;
  static const auto cloud =
      std::make_shared<const PointCloudData>(PointCloudData{sampleWorkspace(robot, sampling).points, {}});
  SceneContent content;
  content.robot = &scene.robot;
  content.q = scene.motion->initial_q;
  content.path = &scene.motion->path;
  content.waypoints = &scene.motion->plan.waypoints;
  content.log = &run.log;
  content.time = 20.0;
  content.obstacles = &scene.motion->clik.obstacles;
  content.workspace_points = cloud;
  static const std::vector<LinkMesh> meshes = loadLinkMeshes(scene.robot);
  content.link_meshes = &meshes;
  Camera camera;
  return buildScene(content, options, camera);
}

/// What a scene holds, counted, so that two scenes can be told apart.
std::string summary(const Scene& scene) {
  std::size_t points = 0, vertices = 0;
  for (const LineSet& set : scene.lines) vertices += set.points.size();
  for (const PointSet& set : scene.points) points += set.data ? set.data->positions.size() : 0;
  return std::to_string(scene.opaque.size()) + " opaque, " + std::to_string(scene.translucent.size()) +
         " translucent, " + std::to_string(scene.lines.size()) + " line sets of " + std::to_string(vertices) +
         " vertices, " + std::to_string(scene.labels.size()) + " labels, " + std::to_string(points) + " points";
}

TEST(ViewVocabulary, EveryViewItemChangesWhatIsDrawn) {
  ViewOptions all;
  all.shown.fill(true);
  const std::string everything = summary(sceneShowing(all));
  for (const auto& [item, name] : kViewItemNames.entries) {
    ViewOptions without = all;
    without[item] = false;
    EXPECT_NE(summary(sceneShowing(without)), everything) << name << " hides nothing";
  }
}

}  // namespace
}  // namespace kinelab::test
