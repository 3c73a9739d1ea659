// Mesh files (read with assimp on the desktop, by the STL and OBJ reader in the browser) and the
// robot's per-link meshes ready to place: the loaded triangles with their placement in the link frame.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "robot.hpp"
#include "scene.hpp"

namespace kinelab {

/// Every mesh of the file's scene, with its node transforms applied, as one mesh (normals
/// generated where the file has none). Throws std::runtime_error naming the file and the reader's
/// reason when it cannot be read or holds no triangles. Defined by mesh_file_assimp.cpp (any format
/// assimp reads) or, in the browser, by mesh_file_plain.cpp (STL and OBJ: plain_mesh_reader.hpp).
TriangleMesh loadMeshFile(const std::string& path);

struct LinkMesh {
  int link = 0;  ///< 0 = base, i = the body of joint i
  std::shared_ptr<const TriangleMesh> mesh;
  Eigen::Matrix4f link_T_mesh = Eigen::Matrix4f::Identity();  ///< origin * scale
  std::optional<Colour> colour;
  std::string file;  ///< the mesh file it was read from
};

/// The robot's visuals loaded (a file named twice is read once). Empty for a robot without any.
/// The robot's visuals as meshes placed on their links. A file that one of `reuse` was read from is
/// not read again (after an edit that moved the link frames, only the placements change).
std::vector<LinkMesh> loadLinkMeshes(const Robot& robot, const std::vector<LinkMesh>* reuse = nullptr);

}  // namespace kinelab
