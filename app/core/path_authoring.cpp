// New paths at the tool pose, and waypoints added to them.
#include "path_authoring.hpp"

#include <cmath>
#include <random>

#include "angles.hpp"
#include "forward_kinematics.hpp"
#include "jacobian.hpp"
#include "path_start.hpp"
#include "random_configuration.hpp"
#include "scara_ik.hpp"

namespace kinelab {

TaskSelection trackableComponents(const Robot& robot) {
  std::mt19937_64 rng(17);
  std::vector<Matrix6Xd> jacobians;
  for (int k = 0; k < 3; ++k) {
    // The same draws on the desktop and in the page (std's distributions differ between libraries).
    jacobians.push_back(geometricJacobian(robot, randomConfiguration(robot, rng)));
  }
  TaskSelection chosen{false, false, false, false, false, false};
  int rank = 0;
  for (int c = 0; c < 6 && rank < robot.dof(); ++c) {
    chosen[c] = true;
    int best = 0;
    for (const Matrix6Xd& J : jacobians) {
      Eigen::FullPivLU<Eigen::MatrixXd> lu(taskRows(J, chosen));
      lu.setThreshold(1e-9);
      best = std::max(best, static_cast<int>(lu.rank()));
    }
    if (best > rank)
      rank = best;
    else
      chosen[c] = false;
  }
  return chosen;
}

NewPath newPathAt(const Robot& robot, const Eigen::VectorXd& q) {
  robot.checkConfiguration(q);
  NewPath out;
  SceneMotion& motion = out.motion;
  motion.clik.method = ClikMethod::PseudoInverse;
  motion.clik.task = trackableComponents(robot);
  const PathStart start = regularStart(robot, q, motion.clik.task);
  (start.moved ? out.moved : out.problem) = start.note;
  const Eigen::Isometry3d tool = forwardKinematics(robot, start.q);
  PathPlan plan;
  plan.waypoints.push_back(tool.translation());
  const TaskSelection& task = motion.clik.task;
  if (task[kTaskRx] || task[kTaskRy] || task[kTaskRz]) {
    plan.rotations.push_back(tool.linear());
    if (ScaraGeometry::fromRobot(robot)) plan.tool_angles.push_back(toolHeading(tool.linear()));
  }
  const FirstStep step = firstStep(robot, start.q, plan, motion.clik);
  if (!step.note.empty()) out.problem += (out.problem.empty() ? "" : "; ") + step.note;
  appendWaypoint(plan, step.to, std::nullopt);
  motion.initial_q = start.q;
  motion.initial_note = start.moved ? "near the configuration the new path was started from (it was singular)"
                                    : "the configuration the new path was started from";
  motion.path = buildPath(plan);
  motion.plan = std::move(plan);
  return out;
}

void appendWaypoint(PathPlan& plan, const Eigen::Vector3d& point, const std::optional<Eigen::Matrix3d>& tool,
                    double duration) {
  if (!plan.waypoints.empty()) {
    SegmentPlan line;
    line.duration = duration;
    line.law = TimingLaw::Quintic;
    plan.segments.push_back(line);
  }
  plan.waypoints.push_back(point);
  if (plan.rotations.empty()) return;
  const Eigen::Matrix3d rotation = tool.value_or(plan.rotations.back());
  if (!plan.tool_angles.empty()) {
    const double last = plan.tool_angles.back();
    plan.tool_angles.push_back(last + wrapToPi(toolHeading(rotation) - last));
    // The heading alone: the rotation is the last one turned about z (a SCARA's tool cannot tilt).
    plan.rotations.push_back(Eigen::AngleAxisd(plan.tool_angles.back() - last, Eigen::Vector3d::UnitZ()) *
                             plan.rotations.back());
    return;
  }
  plan.rotations.push_back(rotation);
}

void setWaypointOrientation(PathPlan& plan, std::size_t i, const Eigen::Matrix3d& rotation) {
  if (i >= plan.rotations.size()) throw std::out_of_range("waypoint " + std::to_string(i) + " has no orientation");
  if (!plan.tool_angles.empty()) {
    const double turn = wrapToPi(toolHeading(rotation) - plan.tool_angles[i]);
    plan.tool_angles[i] += turn;
    plan.rotations[i] = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()) * plan.rotations[i];
    return;
  }
  plan.rotations[i] = rotation;
}

void setToolAngle(PathPlan& plan, std::size_t i, double angle) {
  if (i >= plan.tool_angles.size()) throw std::out_of_range("waypoint " + std::to_string(i) + " has no tool angle");
  plan.rotations.at(i) = Eigen::AngleAxisd(angle - plan.tool_angles[i], Eigen::Vector3d::UnitZ()) * plan.rotations[i];
  plan.tool_angles[i] = angle;
}

std::optional<Eigen::Vector3d> pointInViewPlane(const Eigen::Matrix4f& view_projection, const Eigen::Vector2f& ndc,
                                                const Eigen::Vector3d& camera_forward,
                                                const Eigen::Vector3d& on_plane) {
  const Eigen::Matrix4f inverse = view_projection.inverse();
  const auto unproject = [&](float depth) {
    const Eigen::Vector4f p = inverse * Eigen::Vector4f(ndc.x(), ndc.y(), depth, 1.0f);
    return Eigen::Vector3d((p.head<3>() / p.w()).cast<double>());
  };
  const Eigen::Vector3d near = unproject(-1.0f), far = unproject(1.0f);
  const Eigen::Vector3d direction = far - near;
  const double facing = direction.dot(camera_forward);
  if (std::abs(facing) < 1e-12 || !near.allFinite() || !far.allFinite()) return std::nullopt;
  const double s = (on_plane - near).dot(camera_forward) / facing;
  return Eigen::Vector3d(near + s * direction);
}

}  // namespace kinelab
