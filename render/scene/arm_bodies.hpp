// The arm's bodies for the scene: the robot's meshes placed on their link frames, or procedural
// bodies (revolute joints as cylinders along their axes, prismatic joints as telescoping boxes,
// links as rods joining successive frame origins, a pedestal and a tool flange).
#pragma once

#include <vector>

#include "forward_kinematics.hpp"
#include "link_meshes.hpp"
#include "scene.hpp"

namespace kinelab {

/// Appends the bodies to scene.opaque. `scale` sizes procedural bodies (see armScale()); a joint
/// outside its limits is drawn in the warning colour (a mesh arm: the link that joint moves).
void addProceduralArm(const Robot& robot, const Eigen::VectorXd& q, const FrameSet& frames, double scale, Scene& scene);
void addMeshArm(const Robot& robot, const Eigen::VectorXd& q, const std::vector<LinkMesh>& meshes,
                const FrameSet& frames, Scene& scene);

}  // namespace kinelab
