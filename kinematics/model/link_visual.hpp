// What is drawn on one link of a robot, as the robot file names it: plain description (a mesh file
// or a primitive shape, a placement and a scale); loading and drawing it is the renderer's business.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "name_table.hpp"

namespace kinelab {

/// A mesh file, or one of URDF's primitives. The primitives are unit shapes centred on their
/// origin that `scale` sizes: a box with edges scale (x, y, z); a cylinder along z of radius
/// scale.x (= scale.y) and length scale.z; a sphere of radius scale.x (= y = z).
enum class VisualShape { Mesh, Box, Cylinder, Sphere };

inline constexpr NameTable<VisualShape, 4> kVisualShapeNames{{{{VisualShape::Mesh, "mesh"},
                                                               {VisualShape::Box, "box"},
                                                               {VisualShape::Cylinder, "cylinder"},
                                                               {VisualShape::Sphere, "sphere"}}}};
inline const char* visualShapeName(VisualShape shape) { return kVisualShapeNames.name(shape); }

/// How many dimensions a primitive's file entry gives: a box 3 (its edges), a cylinder 2 (radius,
/// length), a sphere 1 (radius); a mesh none (it has a scale instead).
inline std::size_t primitiveDimensionCount(VisualShape shape) {
  switch (shape) {
    case VisualShape::Box: return 3;
    case VisualShape::Cylinder: return 2;
    case VisualShape::Sphere: return 1;
    case VisualShape::Mesh: break;
  }
  return 0;
}

/// A primitive's scale (see VisualShape) from the dimensions its file gives, and back: the one
/// place that knows a cylinder's (radius, length) is scale (r, r, l).
inline Eigen::Vector3d primitiveScale(VisualShape shape, const std::vector<double>& dimensions) {
  switch (shape) {
    case VisualShape::Box: return Eigen::Vector3d(dimensions.at(0), dimensions.at(1), dimensions.at(2));
    case VisualShape::Cylinder: return Eigen::Vector3d(dimensions.at(0), dimensions.at(0), dimensions.at(1));
    default: return Eigen::Vector3d::Constant(dimensions.at(0));
  }
}
inline std::vector<double> primitiveDimensions(VisualShape shape, const Eigen::Vector3d& scale) {
  switch (shape) {
    case VisualShape::Box: return {scale.x(), scale.y(), scale.z()};
    case VisualShape::Cylinder: return {scale.x(), scale.z()};
    default: return {scale.x()};
  }
}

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
