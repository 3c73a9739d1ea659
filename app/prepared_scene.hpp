// Everything the views draw for one scene (or a bare robot), computed once from its file: the
// robot and its meshes, the path and its feasibility, the CLIK run, the coloured workspace. The
// headless renderer and (later) the GUI hold one and build a Scene from it per frame.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "camera.hpp"
#include "scene_builder.hpp"
#include "scene_file.hpp"
#include "workspace_display.hpp"

namespace kinelab {

/// How to show it: the scene file's `display:` section with the command line's choices on top.
struct ViewChoice {
  ViewOptions options;
  ViewKind view = ViewKind::Orbit;
  Projection projection = Projection::Perspective;
  std::optional<double> azimuth, elevation, distance;  ///< rad, rad, m: override the framing
  std::optional<Eigen::Vector3d> target;               ///< m
  CloudColouring cloud_colouring = CloudColouring::Height;
  /// Samples for the views: each point costs ~0.45 us per frame on llvmpipe at 1280x720, so 20k
  /// keep the default scene near 20 ms a frame (100k: ~65 ms). Export takes any count.
  long workspace_samples = 20000;
  double time = 0.0;  ///< s
};

/// Switches one view item (a name from kViewItems) on or off; false for an unknown name.
bool setViewItem(ViewOptions& options, const std::string& item, bool on);

struct PreparedScene {
  PreparedScene(std::string title_, std::string description_, Robot robot_, Eigen::VectorXd pose_)
      : title(std::move(title_)), description(std::move(description_)), robot(std::move(robot_)), pose(std::move(pose_)) {}

  std::string title;
  std::string description;
  Robot robot;
  std::optional<SceneFile> scene;  ///< path, waypoints, CLIK settings, obstacles
  Eigen::VectorXd pose;            ///< the arm when no run is shown: the scene's start, or q as given
  bool pose_given = false;         ///< q given explicitly: it wins over the run's configuration
  std::vector<LinkMesh> link_meshes;
  std::optional<PathFeasibility> feasibility;
  std::optional<ClikResult> run;
  std::optional<WorkspaceCloud> workspace;
  std::shared_ptr<const PointCloudData> workspace_points;
  std::shared_ptr<const TriangleMesh> workspace_surface;
  Eigen::AlignedBox3d reach;  ///< for framing and the floor grid
};

/// Loads `name_or_path` (a built-in scene, a scene file, a preset or a robot file) and the view the
/// scene file asks for. Throws FileError / std::invalid_argument with the reason.
PreparedScene loadPreparedScene(const std::string& name_or_path, ViewChoice& view);

/// Runs what `view` needs and has not been computed: CLIK and feasibility for a scene, the
/// workspace when shown, the meshes. Throws std::runtime_error for a mesh file that cannot be read.
void prepare(PreparedScene& prepared, const ViewChoice& view);

/// The time the run covers (0 for a bare robot).
double sceneDuration(const PreparedScene& prepared);

/// Points of what the view shows at time t (the arm's frames with room for bodies, its meshes, the
/// path, obstacles, the workspace's box when shown): what cameras frame.
std::vector<Eigen::Vector3d> contentPoints(const PreparedScene& prepared, const ViewChoice& view, double t);

/// The camera `view` asks for, framed on contentPoints() at the view's time and this aspect ratio.
Camera cameraFor(const PreparedScene& prepared, const ViewChoice& view, double aspect);

/// The Scene of one frame at time t.
Scene frameScene(const PreparedScene& prepared, const ViewChoice& view, const Camera& camera, double t);

}  // namespace kinelab
