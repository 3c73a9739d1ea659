// A mesh file attached to one link of a robot, as the robot file names it: plain description
// (a file name, a placement and a scale); loading and drawing it is the renderer's business.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>

namespace kinelab {

struct LinkVisual {
  /// 0 = the base (frame 0), i = the body moved by joint i (its link frame, see linkFrames()).
  int link = 0;
  std::string mesh_file;  ///< absolute, or relative to the working directory
  /// link_T_mesh = origin * diag(scale): the mesh's own coordinates (after scaling) in the link frame.
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  std::optional<Eigen::Vector3d> colour;  ///< RGB in [0, 1]; the renderer's link colour otherwise
};

}  // namespace kinelab
