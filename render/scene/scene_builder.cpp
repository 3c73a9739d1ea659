// Building the Scene of one frame from the robot, its configuration, its run and the view options.
#include "scene_builder.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "arm_bodies.hpp"
#include "forward_kinematics.hpp"
#include "jacobian.hpp"
#include "procedural_shapes.hpp"
#include "construction_drawing.hpp"
#include "scene_drawing.hpp"
#include "workspace.hpp"

namespace kinelab {
namespace {

void addSphere(std::vector<MeshInstance>& into, const Eigen::Vector3d& centre, double radius, const Colour& colour,
               const std::shared_ptr<const TriangleMesh>& sphere = markerSphere()) {
  Eigen::Affine3f T = Eigen::Affine3f::Identity();
  T.translate(centre.cast<float>());
  T.scale(static_cast<float>(radius));
  into.push_back({sphere, T.matrix(), colour});
}

/// Joint j lit: its axis as a long line through its origin, a translucent ball there, and the
/// frames j and j+1 that its transform A_{j+1} joins drawn thick and labelled.
void addJointHighlight(Scene& scene, const Robot& robot, const FrameSet& frames, const JointHighlight& lit,
                       double scale) {
  const int j = lit.joint;
  const Eigen::Isometry3d& joint_frame = frames.joint[static_cast<std::size_t>(j)];
  const Eigen::Vector3d axis =
      joint_frame.linear().col(static_cast<int>(robot.links()[static_cast<std::size_t>(j)].axis));
  const Eigen::Vector3d origin = joint_frame.translation();
  LineSet line;
  line.strip = false;
  line.width_px = 4.0f;
  line.on_top = true;
  line.points = {(origin - 0.35 * scale * axis).cast<float>(), (origin + 0.35 * scale * axis).cast<float>()};
  line.colours = {scene_colours::kHighlight, scene_colours::kHighlight};
  scene.lines.push_back(std::move(line));
  Colour ball = scene_colours::kHighlight;
  ball.w() = 0.35f;
  addSphere(scene.translucent, origin, 0.06 * scale, ball, unitSphere());
  if (!lit.frames) return;
  const double triad = 0.12 * scale;
  addTriad(scene, frames.link[static_cast<std::size_t>(j)], triad, 4.0f, std::to_string(j), true);
  addTriad(scene, frames.link[static_cast<std::size_t>(j) + 1], triad, 4.0f, std::to_string(j + 1), true);
}

/// Metric floor grid at z = 0: 0.1 m lines with every fifth darker (1 m lines for arms over 5 m).
void addGrid(Scene& scene, double half_extent, const ScenePalette& palette) {
  const double spacing = half_extent > 10.0 ? 1.0 : 0.1;
  const int count = static_cast<int>(std::ceil(half_extent / spacing));
  const float edge = static_cast<float>(count * spacing);
  LineSet minor, major;
  minor.strip = major.strip = false;
  minor.width_px = 1.0f;
  major.width_px = 1.5f;
  minor.colours = {palette.grid_minor};
  major.colours = {palette.grid_major};
  for (int i = -count; i <= count; ++i) {
    LineSet& set = (i % 5 == 0) ? major : minor;
    const float c = static_cast<float>(i * spacing);
    set.points.insert(set.points.end(), {Eigen::Vector3f(c, -edge, 0), Eigen::Vector3f(c, edge, 0),
                                         Eigen::Vector3f(-edge, c, 0), Eigen::Vector3f(edge, c, 0)});
  }
  scene.lines.push_back(std::move(minor));
  scene.lines.push_back(std::move(major));
}

void addPath(Scene& scene, const Path& path, const PathFeasibility* feasibility, double scale,
             const ScenePalette& palette) {
  LineSet line;
  line.width_px = 5.0f;  // a band the narrower trace runs inside, so both stay visible
  // Each drawn segment costs ~1 us on a software rasteriser: 500 keep arcs smooth at 720p.
  const int steps = std::clamp(static_cast<int>(path.duration() / 0.01), 200, 500);
  for (int k = 0; k <= steps; ++k) {
    const double t = path.duration() * k / steps;
    line.points.push_back(path.sample(t).position.cast<float>());
    bool infeasible = false;
    if (feasibility)
      for (const auto& [from, to] : feasibility->infeasible_stretches)
        infeasible = infeasible || (t >= from && t <= to);
    line.colours.push_back(infeasible ? palette.infeasible : palette.path);
  }
  scene.lines.push_back(std::move(line));
  if (feasibility && !feasibility->feasible()) {
    const Eigen::Vector3d first = path.sample(feasibility->first_infeasible_time).position;
    addSphere(scene.opaque, first, 0.012 * scale, palette.infeasible);
  }
}

/// The rows of `log` from `from` to `to` (s) as one polyline, about 600 points whatever dt is
/// (smooth at 720p, cheap to rebuild and draw each frame); nothing when fewer than two rows.
void addTraceStretch(Scene& scene, const ClikLog& log, double from, double to, const ScenePalette& palette) {
  const int x_col = log.column("x"), y_col = log.column("y"), z_col = log.column("z");
  LineSet trace;
  trace.width_px = 2.0f;
  trace.colours = {palette.trace};
  const int stride = std::max(1, log.rows / 600);
  auto point = [&](int row) {
    return Eigen::Vector3f(float(log.at(row, x_col)), float(log.at(row, y_col)), float(log.at(row, z_col)));
  };
  int first = 0;
  while (first < log.rows && log.time(first) < from - 1e-12) ++first;
  int last = -1;
  for (int row = first; row < log.rows && log.time(row) <= to + 1e-12; row += stride) {
    trace.points.push_back(point(row));
    last = row;
  }
  if (last < 0) return;
  for (int row = last + 1; row < log.rows && log.time(row) <= to + 1e-12; ++row) last = row;
  if (last != first) trace.points.push_back(point(last));  // the last row itself, between strides
  if (trace.points.size() >= 2) scene.lines.push_back(std::move(trace));
}

/// The tool's trace up to `time`, without the stretch `gap`, and the path's point at `time`.
void addTrace(Scene& scene, const ClikLog& log, double time, std::pair<double, double> gap, const Path* path,
              double scale, const ScenePalette& palette) {
  if (log.column("t") != 0 || log.column("x") < 0 || log.column("y") < 0 || log.column("z") < 0 || log.rows == 0)
    return;
  addTraceStretch(scene, log, 0.0, std::min(time, gap.first), palette);
  if (time > gap.second) addTraceStretch(scene, log, gap.second, time, palette);
  if (path) addSphere(scene.opaque, path->sample(time).position, 0.01 * scale, palette.path);
}

void addEllipsoid(Scene& scene, const Robot& robot, const Eigen::VectorXd& q) {
  scene.translucent.push_back({unitSphere(), ellipsoidTransform(robot, q).cast<float>(), scene_colours::kEllipsoid});
}

}  // namespace

Eigen::Matrix4d ellipsoidTransform(const Robot& robot, const Eigen::VectorXd& q) {
  const Eigen::MatrixXd J = geometricJacobian(robot, q);
  const VelocityEllipsoid e = velocityEllipsoid(J.topRows(3));
  // Radii in m/s per rad/s (or m/s per m/s), drawn as the reach of a unit joint rate in
  // 0.15 s per metre of arm; at least a sliver, so a singular direction shows as a flat disc.
  const double seconds = 0.15 * armScale(robot);
  Eigen::Affine3d T = Eigen::Affine3d::Identity();
  T.translate(forwardKinematics(robot, q).translation());
  Eigen::Matrix3d axes = e.axes;
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  T.rotate(axes);
  T.scale(Eigen::Vector3d(std::max(e.radii.x() * seconds, 2e-3), std::max(e.radii.y() * seconds, 2e-3),
                          std::max(e.radii.z() * seconds, 2e-3)));
  return T.matrix();
}

double armScale(const Robot& robot) {
  const FrameSet frames = linkFrames(robot, robot.midConfiguration());
  double length = 0.0;
  Eigen::Vector3d previous = frames.link[0].translation();
  for (int i = 0; i < robot.dof(); ++i) {
    length += (frames.joint[i].translation() - previous).norm() +
              (frames.link[i + 1].translation() - frames.joint[i].translation()).norm();
    previous = frames.link[i + 1].translation();
  }
  length += (frames.tool.translation() - previous).norm();
  return std::max(length, 0.2);
}

Eigen::AlignedBox3d reachBox(const Robot& robot, const WorkspaceCloud* cloud) {
  Eigen::AlignedBox3d box;
  if (cloud && !cloud->points.empty()) {
    box.extend(cloud->box_min).extend(cloud->box_max);
  } else {
    WorkspaceOptions options;
    options.samples = 4096;
    const WorkspaceCloud sampled = sampleWorkspace(robot, options);
    box.extend(sampled.box_min).extend(sampled.box_max);
  }
  box.extend(robot.base().translation());
  box.extend(Eigen::Vector3d(box.min().x(), box.min().y(), std::min(box.min().z(), 0.0)));
  return box;
}

Eigen::VectorXd configurationAt(const ClikLog* log, int dof, double t, const Eigen::VectorXd& fallback) {
  if (!log || log->rows == 0 || log->columns.size() < static_cast<std::size_t>(dof) + 1) return fallback;
  // Rows are at t = k dt from 0: find the last row at or before t.
  int lo = 0, hi = log->rows - 1;
  while (lo < hi) {
    const int mid = (lo + hi + 1) / 2;
    if (log->time(mid) <= t + 1e-12)
      lo = mid;
    else
      hi = mid - 1;
  }
  Eigen::VectorXd q(dof);
  for (int j = 0; j < dof; ++j) q[j] = log->joint(lo, j);
  return q;
}

namespace {
/// A colour given as 0..255 sRGB, and an alpha.
Colour rgb(int r, int g, int b, float alpha = 1.0f) {
  return {static_cast<float>(r) / 255.0f, static_cast<float>(g) / 255.0f, static_cast<float>(b) / 255.0f, alpha};
}
}  // namespace

// On the light background everything drawn must be dark (3:1 against the major grid as well);
// on the dark one, light. Within that, the four marks differ in hue and lightness so that each
// colour-vision deficiency still tells them apart.
ScenePalette ScenePalette::light() {
  return {.background = {0.96f, 0.96f, 0.95f, 1.0f},
          .grid_minor = {0.82f, 0.82f, 0.82f, 1.0f},
          .grid_major = {0.72f, 0.72f, 0.72f, 1.0f},
          .caption_text = {0.1f, 0.1f, 0.1f, 1.0f},
          .caption_panel = {1.0f, 1.0f, 1.0f, 0.75f},
          .path = rgb(0, 64, 160),
          .infeasible = rgb(140, 70, 0),
          .trace = rgb(160, 64, 0),
          .waypoint = rgb(0, 0, 64),
          .target = rgb(32, 0, 0, 0.85f)};
}

ScenePalette ScenePalette::dark() {
  return {.background = {0.11f, 0.11f, 0.13f, 1.0f},
          .grid_minor = {0.20f, 0.20f, 0.23f, 1.0f},
          .grid_major = {0.28f, 0.28f, 0.32f, 1.0f},
          .caption_text = {0.92f, 0.92f, 0.94f, 1.0f},
          .caption_panel = {0.05f, 0.05f, 0.06f, 0.7f},
          .path = rgb(96, 160, 255),
          .infeasible = rgb(255, 122, 26),
          .trace = rgb(255, 191, 64),
          .waypoint = rgb(240, 240, 240),
          .target = rgb(255, 140, 210, 0.85f)};
}

namespace {

/// The world's x, y, z axes at the origin, labelled.
void addWorldAxes(Scene& scene, double scale) {
  LineSet axes;
  axes.strip = false;
  axes.width_px = 3.0f;
  const float length = static_cast<float>(0.25 * scale);
  for (int k = 0; k < 3; ++k) {
    axes.points.push_back(Eigen::Vector3f::Zero());
    axes.points.push_back(length * Eigen::Vector3f::Unit(k));
    axes.colours.insert(axes.colours.end(), {kAxisColours[k], kAxisColours[k]});
    scene.labels.push_back({1.08f * length * Eigen::Vector3f::Unit(k), std::string(1, char('x' + k)), kAxisColours[k]});
  }
  scene.lines.push_back(std::move(axes));
}

/// The workspace cloud as points, or its surface (translucent below full opacity).
void addWorkspace(Scene& scene, const SceneContent& content, const ViewOptions& options) {
  const float opacity = std::clamp(options.cloud_opacity, 0.0f, 1.0f);
  if (options.cloud_style == CloudStyle::Surface && content.workspace_surface) {
    (opacity < 1.0f ? scene.translucent : scene.opaque)
        .push_back({content.workspace_surface, Eigen::Matrix4f::Identity(), Colour(1, 1, 1, opacity)});
  } else if (content.workspace_points) {
    scene.points.push_back({content.workspace_points, options.point_size, opacity});
  }
}

/// The waypoints as labelled balls (P0, P1, ...), and three-point arcs' via points as paler ones.
void addWaypoints(Scene& scene, const SceneContent& content, double scale) {
  if (content.waypoints) {
    for (std::size_t i = 0; i < content.waypoints->size(); ++i) {
      addSphere(scene.opaque, (*content.waypoints)[i], 0.014 * scale, content.palette.waypoint);
      addLabel(scene, (*content.waypoints)[i].cast<float>(), "P" + std::to_string(i), content.palette.waypoint);
    }
  }
  for (const Eigen::Vector3d& via : content.via_points) {
    Colour pale = content.palette.waypoint;
    pale.w() = 0.45f;
    addSphere(scene.translucent, via, 0.01 * scale, pale, unitSphere());
    addLabel(scene, via.cast<float>(), "via", content.palette.waypoint);
  }
}

}  // namespace

Scene buildScene(const SceneContent& content, const ViewOptions& options, const Camera& camera) {
  if (!content.robot) throw std::invalid_argument("buildScene: no robot");
  const Robot& robot = *content.robot;
  robot.checkConfiguration(content.q);
  if (content.highlight && (content.highlight->joint < 0 || content.highlight->joint >= robot.dof()))
    throw std::invalid_argument("buildScene: highlighted joint " + std::to_string(content.highlight->joint) +
                                " of a robot with " + std::to_string(robot.dof()) + " joints");
  Scene scene;
  scene.camera = camera;
  scene.caption = content.caption;
  scene.background = content.palette.background;
  scene.caption_colour = content.palette.caption_text;
  scene.caption_panel = content.palette.caption_panel;
  const double scale = armScale(robot);
  const Eigen::AlignedBox3d reach = content.reach.isEmpty() ? reachBox(robot, nullptr) : content.reach;
  const Eigen::Vector3d lo = reach.min(), hi = reach.max();
  // The depth range must hold the floor grid (a little larger than the box) seen from the target.
  double radius = 0.0;
  for (int corner = 0; corner < 8; ++corner)
    radius =
        std::max(radius, (reach.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)) - camera.target).norm());
  scene.scene_radius = static_cast<float>(1.5 * radius + 0.2 * scale);

  const FrameSet frames = linkFrames(robot, content.q);
  if (options[ViewItem::Meshes] && content.link_meshes && !content.link_meshes->empty())
    addMeshArm(robot, content.q, *content.link_meshes, frames, scene);
  else
    addProceduralArm(robot, content.q, frames, scale, scene);

  const double triad = 0.12 * scale;
  if (options[ViewItem::BaseFrame]) addTriad(scene, frames.link[0], triad, 2.5f, "0", options[ViewItem::Labels]);
  if (options[ViewItem::LinkFrames])
    for (int i = 1; i <= robot.dof(); ++i)
      addTriad(scene, frames.link[i], 0.8 * triad, 2.0f, std::to_string(i), options[ViewItem::Labels]);
  if (options[ViewItem::ToolFrame]) addTriad(scene, frames.tool, triad, 2.5f, "tool", options[ViewItem::Labels]);

  if (options[ViewItem::Grid])
    addGrid(scene, std::max({std::abs(lo.x()), std::abs(lo.y()), hi.x(), hi.y()}) + 0.1 * scale, content.palette);
  if (options[ViewItem::Axes]) addWorldAxes(scene, scale);
  if (options[ViewItem::Workspace]) addWorkspace(scene, content, options);
  if (options[ViewItem::Path] && content.path)
    addPath(scene, *content.path, content.feasibility, scale, content.palette);
  if (options[ViewItem::Waypoints]) addWaypoints(scene, content, scale);
  if (options[ViewItem::Trace] && content.log)
    addTrace(scene, *content.log, content.time, content.trace_gap, content.path, scale, content.palette);
  if (options[ViewItem::Obstacles] && content.obstacles)
    for (const SphereObstacle& o : *content.obstacles)
      addSphere(scene.translucent, o.centre, o.radius, scene_colours::kObstacle, unitSphere());
  if (options[ViewItem::Ellipsoid]) addEllipsoid(scene, robot, content.q);
  if (content.highlight) addJointHighlight(scene, robot, frames, *content.highlight, scale);
  if (content.construction) addConstructionStep(scene, *content.construction, content.construction_convention, scale);
  for (const auto& [frame, label] : content.ghost_frames)
    addTriad(scene, frame, 1.2 * triad, 3.0f, label, true, 0.5f, content.palette.background);
  for (const auto& [frame, label] : content.labelled_frames) addTriad(scene, frame, 1.2 * triad, 3.0f, label, true);
  if (content.target) {  // the IK target: a paler, longer triad than the tool's, with a translucent ball
    addTriad(scene, *content.target, 1.4 * triad, 3.0f, "target", true, 0.45f, content.palette.background);
    addSphere(scene.translucent, content.target->translation(), 0.03 * scale, content.palette.target, unitSphere());
  }
  return scene;
}

}  // namespace kinelab
