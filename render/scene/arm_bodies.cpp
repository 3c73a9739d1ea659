// The arm's bodies: its meshes on their link frames, or procedural joints, links, pedestal and flange.
#include "arm_bodies.hpp"

#include "procedural_shapes.hpp"
#include "scene_builder.hpp"

namespace kinelab {
namespace {

/// A unit cylinder or box (z from 0 to 1) stretched from a to b with the given cross-section.
Eigen::Matrix4f alongSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double half_width) {
  const Eigen::Vector3d d = b - a;
  Eigen::Affine3d T = Eigen::Affine3d::Identity();
  T.translate(a);
  T.rotate(Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d.normalized()));
  T.scale(Eigen::Vector3d(half_width, half_width, d.norm()));
  return T.matrix().cast<float>();
}

void addSegment(Scene& scene, const std::shared_ptr<const TriangleMesh>& shape, const Eigen::Vector3d& a,
                const Eigen::Vector3d& b, double half_width, const Colour& colour) {
  if ((b - a).norm() < 1e-6) return;
  scene.opaque.push_back({shape, alongSegment(a, b, half_width), colour});
}

}  // namespace

void addProceduralArm(const Robot& robot, const Eigen::VectorXd& q, const FrameSet& frames, double scale,
                      Scene& scene) {
  using namespace scene_colours;
  const double joint_radius = 0.035 * scale;
  const double rod_radius = 0.6 * joint_radius;
  // Pedestal under frame 0, reaching down to the floor (z = 0 of the base frame) when frame 0 is above it.
  const Eigen::Vector3d base_origin = frames.link[0].translation();
  const Eigen::Vector3d base_axis = frames.link[0].linear().col(2);
  const double pedestal = std::max(1.2 * joint_radius, base_origin.z());
  addSegment(scene, unitCylinder(), base_origin - pedestal * base_axis, base_origin, 1.8 * joint_radius,
             Colour(0.35f, 0.37f, 0.4f, 1.0f));

  Eigen::Vector3d previous = base_origin;
  for (int i = 0; i < robot.dof(); ++i) {
    const ChainLink& link = robot.links()[i];
    const Joint& joint = robot.joints()[i];
    const Eigen::Isometry3d& joint_frame = frames.joint[i];
    const Eigen::Vector3d axis = joint_frame.linear().col(static_cast<int>(link.axis));
    const Colour& joint_colour = joint.withinLimits(q[i], 1e-9) ? kJoint : kOutsideLimits;
    const Eigen::Vector3d origin = joint_frame.translation();
    if (joint.isRevolute()) {
      addSegment(scene, unitCylinder(), previous, origin, rod_radius, kLink);
      const double half_length = 1.3 * joint_radius;
      addSegment(scene, unitCylinder(), origin - half_length * axis, origin + half_length * axis, joint_radius,
                 joint_colour);
    } else {
      // Telescoping: a fixed sleeve where the travel starts, a thinner ram out to the joint frame.
      const Eigen::Vector3d start = origin - (q[i] + link.offset) * axis;
      addSegment(scene, unitCylinder(), previous, start, rod_radius, kLink);
      const double sleeve = std::max(joint.lower > 0.0 ? joint.lower : 0.0, 0.1 * scale);
      addSegment(scene, unitBox(), start, start + sleeve * axis, 2.4 * joint_radius, joint_colour);
      addSegment(scene, unitBox(), start, origin, 1.3 * joint_radius, Colour(0.8f, 0.8f, 0.82f, 1.0f));
    }
    previous = origin;
    const Eigen::Vector3d link_origin = frames.link[i + 1].translation();
    addSegment(scene, unitCylinder(), previous, link_origin, rod_radius, kLink);
    previous = link_origin;
  }
  // Tool: a flange disc and a short stub along the tool z axis.
  const Eigen::Vector3d tool_origin = frames.tool.translation();
  const Eigen::Vector3d tool_z = frames.tool.linear().col(2);
  addSegment(scene, unitCylinder(), previous, tool_origin, rod_radius, kLink);
  addSegment(scene, unitCylinder(), tool_origin - 0.3 * joint_radius * tool_z, tool_origin, 1.1 * joint_radius,
             Colour(0.3f, 0.3f, 0.32f, 1.0f));
  addSegment(scene, unitCylinder(), tool_origin, tool_origin + 1.2 * joint_radius * tool_z, 0.35 * joint_radius,
             Colour(0.3f, 0.3f, 0.32f, 1.0f));
}

void addMeshArm(const Robot& robot, const Eigen::VectorXd& q, const std::vector<LinkMesh>& meshes,
                const FrameSet& frames, Scene& scene) {
  for (const LinkMesh& mesh : meshes) {
    const Eigen::Matrix4f world_T_link = frames.link[mesh.link].matrix().cast<float>();
    const int joint = mesh.link - 1;  // link i is moved by joint i; link 0 is the base
    const bool outside = joint >= 0 && !robot.joints()[joint].withinLimits(q[joint], 1e-9);
    scene.opaque.push_back({mesh.mesh, world_T_link * mesh.link_T_mesh,
                            outside ? scene_colours::kOutsideLimits : mesh.colour.value_or(scene_colours::kLink)});
  }
}

}  // namespace kinelab
