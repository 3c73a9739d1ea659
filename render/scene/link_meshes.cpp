// A robot's link meshes (files through loadMeshFile, primitives as unit shapes) with their placement and scale.
#include "link_meshes.hpp"

#include <map>
#include <stdexcept>

#include "procedural_shapes.hpp"

namespace kinelab {
namespace {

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
    if (visual.colour)
      link_mesh.colour = Colour(visual.colour->cast<float>().x(), visual.colour->cast<float>().y(),
                                visual.colour->cast<float>().z(), 1.0f);
    meshes.push_back(std::move(link_mesh));
  }
  return meshes;
}

}  // namespace kinelab
