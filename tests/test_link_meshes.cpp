// Meshes per link: robot-file validation of `visuals`, loading through assimp (OBJ and STL), and the
// committed seed SCARA meshes being exactly what their generator makes.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "link_meshes.hpp"
#include "robot_file.hpp"
#include "robot_library.hpp"
#include "test_support.hpp"
#include "text_file.hpp"

namespace kinelab::test {
namespace {

std::string seedScaraText() { return readTextFile(assetDirectory() + "/robots/seed-scara.yaml"); }
std::string seedScaraFile() { return assetDirectory() + "/robots/seed-scara.yaml"; }

TEST(LinkMeshes, SeedScaraLoadsItsMeshesThroughAssimp) {
  const Robot robot = loadRobot("seed-scara");
  ASSERT_EQ(robot.visuals().size(), 5u);
  const std::vector<LinkMesh> meshes = loadLinkMeshes(robot);
  ASSERT_EQ(meshes.size(), 5u);
  for (const LinkMesh& m : meshes) {
    EXPECT_GT(m.mesh->triangleCount(), 10u);
    EXPECT_EQ(m.mesh->normals.size(), m.mesh->positions.size());
  }
  // Link 1 spans the first arm, x in [-a1 - r, r] in frame 1 (r = 0.075 m, the bar's half-width).
  Eigen::AlignedBox3f box;
  for (const Eigen::Vector3f& p : meshes[1].mesh->positions) box.extend(p);
  EXPECT_NEAR(box.min().x(), -0.575f, 1e-4f);
  EXPECT_NEAR(box.max().x(), 0.075f, 1e-4f);
  EXPECT_EQ(meshes[4].link, 4);
  EXPECT_TRUE(robot.visuals()[4].mesh_file.ends_with("gripper.stl"));
}

TEST(LinkMeshes, PrimitivesAreCentredUnitShapesScaledToTheirSize) {
  const Robot robot = loadRobot(dataFile("ur5-like.urdf"));
  const std::vector<LinkMesh> meshes = loadLinkMeshes(robot);
  ASSERT_EQ(meshes.size(), 7u);
  // Each placed shape's bounds: the base's cylinder (radius 0.075, length 0.04) stands on the floor, the
  // 0.425 x 0.1 x 0.1 box runs from its frame's origin to the elbow (x = -0.425), the wrist's sphere has radius 0.05.
  const auto placedBounds = [&](std::size_t k) {
    Eigen::AlignedBox3f box;
    for (const Eigen::Vector3f& p : meshes[k].mesh->positions)
      box.extend((meshes[k].link_T_mesh * p.homogeneous()).head<3>());
    return box;
  };
  EXPECT_TRUE(matricesNear(placedBounds(0).min().cast<double>(), Eigen::Vector3d(-0.075, -0.075, 0), 1e-6));
  EXPECT_TRUE(matricesNear(placedBounds(0).max().cast<double>(), Eigen::Vector3d(0.075, 0.075, 0.04), 1e-6));
  EXPECT_TRUE(matricesNear(placedBounds(2).min().cast<double>(), Eigen::Vector3d(-0.425, -0.05, -0.05), 1e-6));
  EXPECT_TRUE(matricesNear(placedBounds(2).max().cast<double>(), Eigen::Vector3d(0, 0.05, 0.05), 1e-6));
  EXPECT_TRUE(matricesNear(placedBounds(4).max().cast<double>(), Eigen::Vector3d::Constant(0.05), 1e-6));
  EXPECT_TRUE(matricesNear(placedBounds(4).min().cast<double>(), Eigen::Vector3d::Constant(-0.05), 1e-6));
}

TEST(LinkMeshes, CommittedMeshesAreWhatTheGeneratorMakes) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "kinelab-meshes";
  std::filesystem::create_directories(folder);
  ASSERT_EQ(std::system((std::string(KINELAB_MESH_TOOL) + " " + folder.string()).c_str()), 0);
  for (const char* name : {"base.obj", "link1.obj", "link2.obj", "quill.obj", "gripper.stl"}) {
    EXPECT_EQ(readTextFile((folder / name).string()), readTextFile(assetDirectory() + "/meshes/seed-scara/" + name))
        << name
        << " differs from the generator's output: run build/kinelab-make-seed-scara-meshes assets/meshes/seed-scara";
  }
}

TEST(LinkMeshes, UnreadableMeshFileNamesItAndAssimpsReason) {
  const std::filesystem::path broken = std::filesystem::temp_directory_path() / "kinelab-broken.obj";
  std::ofstream(broken) << "this is not a mesh\n";
  try {
    loadMeshFile(broken.string());
    FAIL() << "read a broken mesh";
  } catch (const std::runtime_error& e) {
    EXPECT_CONTAINS(e.what(), broken.string());
  }
}

TEST(LinkMeshes, VisualsErrorsNameTheKey) {
  const auto parse = [](const std::string& text, const std::string& file) { return parseRobotFile(text, file); };
  const std::string text = seedScaraText();
  EXPECT_CONTAINS(fileErrorOf(parse, replacedIn(text, "link1.obj", "nothing.obj"), seedScaraFile()),
                  "visuals[1].mesh: no such mesh file");
  EXPECT_CONTAINS(fileErrorOf(parse, replacedIn(text, "{link: 4,", "{link: 9,"), seedScaraFile()),
                  "visuals[4].link: expected a link number from 0 (the base) to 4");
  EXPECT_CONTAINS(
      fileErrorOf(parse, replacedIn(text, "colour: [0.25, 0.27, 0.3]", "colour: [0.25, 2, 0.3]"), seedScaraFile()),
      "visuals[4].colour[1]: must lie in [0, 1], got 2");
  EXPECT_CONTAINS(fileErrorOf(parse, replacedIn(text, "colour: [0.25, 0.27, 0.3]", "scale: -1"), seedScaraFile()),
                  "visuals[4].scale: must lie in (0, 1000], got -1");
  EXPECT_CONTAINS(fileErrorOf(parse, replacedIn(text, "colour: [0.25, 0.27, 0.3]", "size: 1"), seedScaraFile()),
                  "visuals[4]");
}

TEST(LinkMeshes, PlacementAndScaleComposeInTheLinkFrame) {
  const std::string text =
      replacedIn(seedScaraText(), "{link: 1, mesh: ../meshes/seed-scara/link1.obj,",
                 "{link: 1, mesh: ../meshes/seed-scara/link1.obj, origin: {translation: [0, 0, 0.1]}, "
                 "scale: [2, 1, 1],");
  const Robot robot = parseRobotFile(text, seedScaraFile());
  const std::vector<LinkMesh> meshes = loadLinkMeshes(robot);
  const Eigen::Vector4f p = meshes[1].link_T_mesh * Eigen::Vector4f(1, 1, 1, 1);
  EXPECT_TRUE(matricesNear(p.head<3>().cast<double>(), Eigen::Vector3d(2, 1, 1.1), 1e-6));
}

}  // namespace
}  // namespace kinelab::test
