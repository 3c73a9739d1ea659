// The browser build's STL and OBJ reader against assimp (the desktop's reader) on the same files,
// and its messages for broken files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "link_meshes.hpp"
#include "plain_mesh_reader.hpp"
#include "robot_library.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

/// A triangle's corners (position and normal, 6 floats each) in a canonical order, so that two
/// readers' meshes can be compared whatever their vertex order and sharing.
using Corner = std::array<float, 6>;
using Triangle = std::array<Corner, 3>;

std::vector<Triangle> triangles(const TriangleMesh& mesh) {
  std::vector<Triangle> out;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    Triangle triangle;
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t v = mesh.indices[t + k];
      const Eigen::Vector3f& p = mesh.positions[v];
      const Eigen::Vector3f& n = mesh.normals[v];
      triangle[k] = {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()};
    }
    // Rotated to start at the smallest corner: the same winding, one representative.
    std::rotate(triangle.begin(), std::min_element(triangle.begin(), triangle.end()), triangle.end());
    out.push_back(triangle);
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// Every triangle of `a` is one of `b`'s, corner by corner within `tolerance` (positions in m,
/// normals as unit vectors).
void expectSameTriangles(const TriangleMesh& a, const TriangleMesh& b, float tolerance) {
  const std::vector<Triangle> ta = triangles(a), tb = triangles(b);
  ASSERT_EQ(ta.size(), tb.size());
  float worst = 0.0f;
  for (std::size_t t = 0; t < ta.size(); ++t)
    for (std::size_t k = 0; k < 3; ++k)
      for (std::size_t c = 0; c < 6; ++c) worst = std::max(worst, std::abs(ta[t][k][c] - tb[t][k][c]));
  EXPECT_LE(worst, tolerance);
}

std::string writeScratch(const std::string& name, const std::string& bytes) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "kinelab-plain-mesh-test";
  std::filesystem::create_directories(folder);
  const std::string path = (folder / name).string();
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

/// A binary STL of `facets` (three corners' x y z each), every facet with the normal (0, 0, normal_z).
std::string binaryStl(const std::vector<std::array<float, 9>>& facets, float normal_z = 1.0f) {
  std::string bytes(80, '\0');
  const auto put = [&bytes](const auto& value) { bytes.append(reinterpret_cast<const char*>(&value), sizeof value); };
  put(static_cast<std::uint32_t>(facets.size()));
  for (const std::array<float, 9>& corners : facets) {
    for (const float n : {0.0f, 0.0f, normal_z}) put(n);
    for (const float c : corners) put(c);
    put(std::uint16_t{0});  // the attribute byte count
  }
  return bytes;
}

TEST(PlainMeshReader, ReadsTheSeedScaraMeshesAsAssimpDoes) {
  // The files' own normals (OBJ vn, STL facet normals): both readers pass them through, so only
  // float rounding of the normalisation may differ.
  for (const char* file : {"base.obj", "link1.obj", "link2.obj", "quill.obj", "gripper.stl"}) {
    SCOPED_TRACE(file);
    const std::string path = assetDirectory() + "/meshes/seed-scara/" + file;
    expectSameTriangles(readPlainMeshFile(path), loadMeshFile(path), 1e-6f);
  }
}

TEST(PlainMeshReader, ObjWithoutNormalsQuadsAndNegativeIndicesMatchesAssimp) {
  // A unit cube of quads, the top face with negative indices and texture coordinates: assimp
  // triangulates the quads the same way and makes the same normals (averaged per position, which
  // for a cube's corners is the diagonal).
  const std::string path =
      writeScratch("cube.obj",
                   "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nvt 0 0\n"
                   "f 1 4 3 2\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\nf -4/1 -3/1 -2/1 -1/1\n");
  const TriangleMesh plain = readPlainMeshFile(path);
  EXPECT_EQ(plain.triangleCount(), 12u);
  for (std::size_t v = 0; v < plain.positions.size(); ++v)  // outward diagonal at every corner
    EXPECT_NEAR((plain.normals[v] - (plain.positions[v] - Eigen::Vector3f::Constant(0.5f)).normalized()).norm(), 0.0f,
                1e-6f);
  expectSameTriangles(plain, loadMeshFile(path), 1e-5f);
}

TEST(PlainMeshReader, AsciiStlMatchesAssimp) {
  const std::string path = writeScratch(
      "tetra.stl",
      "solid tetra\n"
      " facet normal 0 0 -1\n  outer loop\n   vertex 0 0 0\n   vertex 0 1 0\n   vertex 1 0 0\n  endloop\n endfacet\n"
      " facet normal 0 -1 0\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 0 1\n  endloop\n endfacet\n"
      " facet normal 0 0 0\n  outer loop\n   vertex 1 0 0\n   vertex 0 1 0\n   vertex 0 0 1\n  endloop\n endfacet\n"
      "endsolid tetra\n");
  const TriangleMesh plain = readPlainMeshFile(path);
  ASSERT_EQ(plain.triangleCount(), 3u);
  // A zero facet normal is made from the corners (the slanted face's (1, 1, 1) / sqrt(3)), where
  // assimp keeps the zero and the face would be drawn black: compared with assimp without it.
  EXPECT_NEAR((plain.normals[6] - Eigen::Vector3f::Constant(1.0f).normalized()).norm(), 0.0f, 1e-6f);
  TriangleMesh two_facets = plain;
  two_facets.indices.resize(6);
  TriangleMesh assimp = loadMeshFile(path);
  std::vector<std::uint32_t> kept;
  for (std::size_t t = 0; t + 2 < assimp.indices.size(); t += 3)
    if (assimp.normals[assimp.indices[t]].norm() > 0.5f)
      kept.insert(kept.end(), assimp.indices.begin() + t, assimp.indices.begin() + t + 3);
  assimp.indices = kept;
  expectSameTriangles(two_facets, assimp, 1e-5f);
}

TEST(PlainMeshReader, BrokenFilesAreRefusedWithTheFileAndLine) {
  const auto message = [](const std::string& name, const std::string& bytes) {
    try {
      readPlainMeshFile(writeScratch(name, bytes));
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_CONTAINS(message("far.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n"), "far.obj:3: index 3 outside the 2 given");
  EXPECT_CONTAINS(message("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"), "zero.obj:4: index 0 outside");
  EXPECT_CONTAINS(message("word.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n"), "word.obj:4: 'x' is not a face corner");
  EXPECT_CONTAINS(message("nan.obj", "v 0 nan 0\n"), "nan.obj:1: 'v' without three finite numbers");
  EXPECT_CONTAINS(message("two.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n"), "two.obj:3: a face needs three corners");
  EXPECT_CONTAINS(message("empty.obj", "# nothing\n"), "empty.obj: no triangles in it");
  // A binary STL whose facet count promises more than the file holds is not read past its end.
  std::string truncated(84, '\0');
  truncated[80] = '\xff', truncated[81] = '\xff', truncated[82] = '\xff', truncated[83] = '\x7f';
  EXPECT_CONTAINS(message("short.stl", truncated), "neither binary STL");
  // Two facets, the second with a NaN corner: refused, naming the triangle and the corner (a NaN
  // normal alone is recomputed from the corners, as for ASCII STL).
  EXPECT_CONTAINS(message("nan.stl", binaryStl({{0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 0, 0, 1, 0, 0, 0, NAN, 0}})),
                  "nan.stl: triangle 2 of 2: corner 3 is not three finite numbers");
  EXPECT_CONTAINS(message("inf.stl", binaryStl({{INFINITY, 0, 0, 1, 0, 0, 0, 1, 0}})), "triangle 1 of 1: corner 1");
  EXPECT_EQ(
      readPlainMeshFile(writeScratch("nan-normal.stl", binaryStl({{0, 0, 0, 1, 0, 0, 0, 1, 0}}, NAN))).positions.size(),
      3u);
  EXPECT_CONTAINS(message("arm.dae", "<COLLADA/>"), "the page reads STL and OBJ meshes only");
  EXPECT_FALSE(isPlainMeshFile("arm.dae"));
  EXPECT_TRUE(isPlainMeshFile("ARM.STL"));
}

}  // namespace
}  // namespace kinelab::test
