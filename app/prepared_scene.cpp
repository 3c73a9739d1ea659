#include "prepared_scene.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "forward_kinematics.hpp"
#include "robot_library.hpp"

namespace kinelab {

bool setViewItem(ViewOptions& o, const std::string& item, bool on) {
  bool* flags[] = {&o.link_frames, &o.base_frame, &o.tool_frame, &o.frame_labels, &o.grid,      &o.world_axes, &o.meshes,
                   &o.workspace,   &o.path,       &o.waypoints,  &o.trace,        &o.obstacles, &o.ellipsoid};
  static_assert(std::size(flags) == kViewItems.size(), "one flag per view item");
  for (std::size_t i = 0; i < kViewItems.size(); ++i) {
    if (item == kViewItems[i]) {
      *flags[i] = on;
      return true;
    }
  }
  return false;
}

namespace {

/// q = 0 where the joint's range holds it, else the nearer limit.
Eigen::VectorXd zeroWithinLimits(const Robot& robot) {
  Eigen::VectorXd q(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) q[i] = std::clamp(0.0, robot.joints()[i].lower, robot.joints()[i].upper);
  return q;
}

void applyDisplay(const SceneDisplay& display, ViewChoice& view) {
  view.time = display.time;
  view.view = *parseViewKind(display.camera);
  view.projection = display.projection.empty()
                        ? (view.view == ViewKind::Orbit ? Projection::Perspective : Projection::Orthographic)
                        : (display.projection == "orthographic" ? Projection::Orthographic : Projection::Perspective);
  view.azimuth = display.azimuth;
  view.elevation = display.elevation;
  view.distance = display.distance;
  for (const std::string& item : display.show) setViewItem(view.options, item, true);
  for (const std::string& item : display.hide) setViewItem(view.options, item, false);
  view.cloud_colouring = *parseCloudColouring(display.cloud_colour);
  view.options.cloud_style = *parseCloudStyle(display.cloud_style);
  if (display.workspace_samples > 0) view.workspace_samples = display.workspace_samples;
}

std::string formatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", std::abs(value) < 5e-13 ? 0.0 : value);
  return text;
}

}  // namespace

PreparedScene loadPreparedScene(const std::string& name_or_path, ViewChoice& view) {
  if (namesScene(name_or_path)) {
    SceneFile scene = loadScene(name_or_path);
    applyDisplay(scene.display, view);
    PreparedScene prepared(scene.name, scene.description, scene.robot, scene.initial_q);
    prepared.scene = std::move(scene);
    return prepared;
  }
  std::optional<Robot> loaded;
  try {
    loaded = loadRobot(name_or_path);
  } catch (const std::invalid_argument& e) {
    std::string scenes;
    for (const std::string& name : sceneNames()) scenes += (scenes.empty() ? "" : ", ") + name;
    throw std::invalid_argument(std::string(e.what()) + "; nor a scene (scenes: " + scenes + ")");
  }
  Robot robot = std::move(*loaded);
  view.options.path = view.options.trace = view.options.waypoints = false;
  PreparedScene prepared(robot.name(), "", robot, zeroWithinLimits(robot));
  return prepared;
}

void prepare(PreparedScene& p, const ViewChoice& view) {
  if (p.link_meshes.empty() && !p.robot.visuals().empty() && view.options.meshes) p.link_meshes = loadLinkMeshes(p.robot);
  if (p.scene && !p.run) {
    p.run = runClik(p.robot, p.scene->path, p.scene->initial_q, p.scene->clik);
    p.feasibility = checkPathFeasibility(p.robot, p.scene->path, 0.05);
  }
  if (view.options.workspace && !p.workspace) {
    WorkspaceOptions options;
    options.samples = view.workspace_samples;
    options.manipulability = view.cloud_colouring == CloudColouring::Manipulability;
    options.nearest_limit = view.cloud_colouring == CloudColouring::NearestLimit;
    p.workspace = sampleWorkspace(p.robot, options);
    // Cells sized so that a cell of the reachable volume holds ~10 samples of a 100k cloud.
    constexpr int kCells = 40;
    if (view.options.cloud_style == CloudStyle::Surface) {
      p.workspace_surface = occupancySurface(*p.workspace, kCells);
    } else {
      p.workspace_points = colourCloud(*p.workspace, view.cloud_colouring);
      if (view.options.cloud_style == CloudStyle::Boundary)
        p.workspace_points = boundaryPoints(*p.workspace, *p.workspace_points, kCells);
    }
  }
  if (p.reach.isEmpty() || p.workspace) p.reach = reachBox(p.robot, p.workspace ? &*p.workspace : nullptr);
}

double sceneDuration(const PreparedScene& prepared) { return prepared.scene ? prepared.scene->path.duration() : 0.0; }

std::vector<Eigen::Vector3d> contentPoints(const PreparedScene& p, const ViewChoice& view, double t) {
  std::vector<Eigen::Vector3d> points;
  const Eigen::VectorXd q = p.pose_given ? p.pose : configurationAt(p.run ? &p.run->log : nullptr, p.robot.dof(), t, p.pose);
  const FrameSet frames = linkFrames(p.robot, q);
  // Frame origins with room for the procedural bodies around them.
  const double pad = 0.06 * armScale(p.robot);
  for (const Eigen::Isometry3d& frame : frames.link)
    for (int corner = 0; corner < 8; ++corner)
      points.push_back(frame.translation() + pad * Eigen::Vector3d(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1));
  points.push_back(frames.tool.translation());
  for (const LinkMesh& mesh : p.link_meshes) {
    const Eigen::Matrix4d world_T_mesh = frames.link[mesh.link].matrix() * mesh.link_T_mesh.cast<double>();
    for (const Eigen::Vector3f& v : mesh.mesh->positions) points.push_back((world_T_mesh * v.cast<double>().homogeneous()).head<3>());
  }
  if (view.options.ellipsoid) {
    const Eigen::Matrix4d ellipsoid = ellipsoidTransform(p.robot, q);
    for (int axis = 0; axis < 3; ++axis)
      for (double side : {-1.0, 1.0}) points.push_back((ellipsoid * (side * Eigen::Vector3d::Unit(axis)).homogeneous()).head<3>());
  }
  if (p.scene && view.options.path)
    for (int k = 0; k <= 200; ++k) points.push_back(p.scene->path.sample(p.scene->path.duration() * k / 200).position);
  if (p.scene && view.options.obstacles) {
    for (const SphereObstacle& o : p.scene->clik.obstacles) {
      for (int axis = 0; axis < 3; ++axis) {
        points.push_back(o.centre + o.radius * Eigen::Vector3d::Unit(axis));
        points.push_back(o.centre - o.radius * Eigen::Vector3d::Unit(axis));
      }
    }
  }
  if (p.workspace && view.options.workspace) {
    const Eigen::AlignedBox3d box(p.workspace->box_min, p.workspace->box_max);
    for (int corner = 0; corner < 8; ++corner) points.push_back(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
  }
  return points;
}

Camera cameraFor(const PreparedScene& prepared, const ViewChoice& view, double aspect) {
  // The caption (two or three lines at the top) takes about a tenth of the height.
  Camera camera = framingCamera(view.view, view.projection, contentPoints(prepared, view, view.time), aspect, 0.1);
  if (view.azimuth) camera.azimuth = *view.azimuth;
  if (view.elevation) camera.elevation = *view.elevation;
  if (view.distance) camera.distance = *view.distance;
  if (view.target) camera.target = *view.target;
  return camera;
}

Scene frameScene(const PreparedScene& p, const ViewChoice& view, const Camera& camera, double t) {
  SceneContent content;
  content.robot = &p.robot;
  const ClikLog* log = p.run ? &p.run->log : nullptr;
  content.q = p.pose_given ? p.pose : configurationAt(log, p.robot.dof(), t, p.pose);
  content.link_meshes = &p.link_meshes;
  content.time = t;
  content.log = log;
  content.feasibility = p.feasibility ? &*p.feasibility : nullptr;
  if (p.scene) {
    content.path = &p.scene->path;
    content.waypoints = &p.scene->plan.waypoints;
    content.obstacles = &p.scene->clik.obstacles;
  }
  content.workspace_points = p.workspace_points;
  content.workspace_surface = p.workspace_surface;
  content.reach = p.reach;
  std::ostringstream first, second;
  first << p.title;
  if (p.scene) first << "   t = " << formatNumber(t) << " s of " << formatNumber(p.scene->path.duration()) << " s";
  std::ostringstream q_text;
  for (int i = 0; i < p.robot.dof(); ++i) {
    const Joint& joint = p.robot.joints()[i];
    q_text << (i ? "  " : "") << joint.name << " = "
           << formatNumber(joint.isRevolute() ? content.q[i] * 180.0 / M_PI : content.q[i]) << (joint.isRevolute() ? " deg" : " m");
  }
  content.caption = {first.str(), q_text.str()};
  if (!p.description.empty()) content.caption.push_back(p.description);
  return buildScene(content, view.options, camera);
}

}  // namespace kinelab
