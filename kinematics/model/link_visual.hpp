// What is drawn on one link of a robot, as the robot file names it: plain description (a mesh file
// or a primitive shape, a placement and a scale); loading and drawing it is the renderer's business.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "name_table.hpp"

namespace kinelab {

/// A mesh file, or one of URDF's primitives. The primitives are unit shapes centred on their
/// origin that `scale` sizes: a box with edges scale (x, y, z); a cylinder along z of radius
/// scale.x (= scale.y) and length scale.z; a sphere of radius scale.x (= y = z).
enum class VisualShape { Mesh, Box, Cylinder, Sphere };

inline constexpr NameTable<VisualShape, 4> kVisualShapeNames{
    {{{VisualShape::Mesh, "mesh"}, {VisualShape::Box, "box"}, {VisualShape::Cylinder, "cylinder"}, {VisualShape::Sphere, "sphere"}}}};
inline const char* visualShapeName(VisualShape shape) { return kVisualShapeNames.name(shape); }

struct LinkVisual {
  /// 0 = the base (frame 0), i = the body moved by joint i (its link frame, see linkFrames()).
  int link = 0;
  VisualShape shape = VisualShape::Mesh;
  std::string mesh_file;  ///< for a mesh: absolute, or relative to the working directory
  /// link_T_shape = origin * diag(scale): the shape's own coordinates (after scaling) in the link frame.
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  std::optional<Eigen::Vector3d> colour;  ///< RGB in [0, 1]; the renderer's link colour otherwise

  /// "arm.stl", or "box" for a primitive: how messages name it.
  std::string label() const { return shape == VisualShape::Mesh ? mesh_file : visualShapeName(shape); }
};

}  // namespace kinelab
