// Loading a robot's link meshes (STL, OBJ, DAE through assimp) with their placement and scale.
#include "link_meshes.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <map>
#include <stdexcept>

#include "procedural_shapes.hpp"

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

/// The renderer's unit box and cylinder stand on z = 0 up to z = 1 (centred on z = 0.5); its
/// sphere has radius 1 about the origin, as a URDF sphere of radius scale.
const std::shared_ptr<const TriangleMesh>& unitShape(VisualShape shape) {
  switch (shape) {
    case VisualShape::Box: return unitBox();
    case VisualShape::Cylinder: return unitCylinder();
    default: return unitSphere();
  }
}

}  // namespace

TriangleMesh loadMeshFile(const std::string& path) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_GenSmoothNormals | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode) throw std::runtime_error("mesh file " + path + ": " + importer.GetErrorString());
  TriangleMesh mesh;
  appendNode(*scene, *scene->mRootNode, Eigen::Matrix4f::Identity(), mesh);
  if (mesh.indices.empty()) throw std::runtime_error("mesh file " + path + ": no triangles in it");
  return mesh;
}

std::vector<LinkMesh> loadLinkMeshes(const Robot& robot, const std::vector<LinkMesh>* reuse) {
  std::map<std::string, std::shared_ptr<const TriangleMesh>> loaded;
  if (reuse)
    for (const LinkMesh& mesh : *reuse) loaded[mesh.file] = mesh.mesh;
  std::vector<LinkMesh> meshes;
  for (const LinkVisual& visual : robot.visuals()) {
    LinkMesh link_mesh;
    link_mesh.link = visual.link;
    link_mesh.file = visual.mesh_file;
    Eigen::Affine3d placement = visual.origin * Eigen::Scaling(visual.scale);
    if (visual.shape == VisualShape::Mesh) {
      auto& mesh = loaded[visual.mesh_file];
      if (!mesh) mesh = std::make_shared<const TriangleMesh>(loadMeshFile(visual.mesh_file));
      link_mesh.mesh = mesh;
    } else {
      link_mesh.mesh = unitShape(visual.shape);
      if (visual.shape != VisualShape::Sphere) placement = placement * Eigen::Translation3d(0.0, 0.0, -0.5);  // centred
    }
    link_mesh.link_T_mesh = placement.matrix().cast<float>();
    if (visual.colour) link_mesh.colour = Colour(visual.colour->cast<float>().x(), visual.colour->cast<float>().y(),
                                                 visual.colour->cast<float>().z(), 1.0f);
    meshes.push_back(std::move(link_mesh));
  }
  return meshes;
}

}  // namespace kinelab
