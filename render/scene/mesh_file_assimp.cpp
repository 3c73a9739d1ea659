// loadMeshFile on the desktop: any format assimp reads (STL, OBJ, COLLADA, glTF, ...).
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <stdexcept>

#include "link_meshes.hpp"

namespace kinelab {
namespace {

Eigen::Matrix4f toEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4f out;
  for (unsigned r = 0; r < 4; ++r)
    for (unsigned c = 0; c < 4; ++c) out(r, c) = m[r][c];
  return out;
}

void appendNode(const aiScene& scene, const aiNode& node, const Eigen::Matrix4f& parent, TriangleMesh& out) {
  const Eigen::Matrix4f world = parent * toEigen(node.mTransformation);
  const Eigen::Affine3f transform(world);
  const Eigen::Matrix3f normal_map = transform.linear().inverse().transpose();
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    const auto first = static_cast<std::uint32_t>(out.positions.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      out.positions.push_back(transform * Eigen::Vector3f(p.x, p.y, p.z));
      const aiVector3D& n = mesh.mNormals[v];
      out.normals.push_back((normal_map * Eigen::Vector3f(n.x, n.y, n.z)).normalized());
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
      for (unsigned k = 0; k < 3; ++k) out.indices.push_back(first + face.mIndices[k]);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) appendNode(scene, *node.mChildren[c], world, out);
}

}  // namespace

TriangleMesh loadMeshFile(const std::string& path) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_GenSmoothNormals |
                                                     aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode) throw std::runtime_error("mesh file " + path + ": " + importer.GetErrorString());
  TriangleMesh mesh;
  appendNode(*scene, *scene->mRootNode, Eigen::Matrix4f::Identity(), mesh);
  if (mesh.indices.empty()) throw std::runtime_error("mesh file " + path + ": no triangles in it");
  requireFiniteCorners(mesh, path);
  return mesh;
}

}  // namespace kinelab
