// Builds the Scene of one frame from the robot, its configuration and its run: arm bodies (meshes
// or procedural), frame triads with labels, floor grid and world axes, the workspace, the path,
// the CLIK trace up to the shown time, obstacles and the velocity ellipsoid. No GL: testable alone.
#pragma once

#include <Eigen/Dense>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "clik.hpp"
#include "link_meshes.hpp"
#include "path.hpp"
#include "path_feasibility.hpp"
#include "dh_construction.hpp"
#include "robot.hpp"
#include "scene.hpp"
#include "workspace_display.hpp"

namespace kinelab {

/// What there is to draw; everything but the robot and q is optional (null or empty: not drawn).
/// The colours of the view's surroundings: the light theme (projectors) or the dark one.
/// A theme's colours. The path, the trace, the waypoints and the target keep a contrast of at
/// least 3:1 with the background and both grids (WCAG's rule for lines and markers), the caption's
/// text 4.5:1 with its panel, and the four stay apart (CIEDE2000 of 10 or more) for normal vision
/// and simulated protanopia, deuteranopia and tritanopia: tests/test_palette.cpp checks both.
struct ScenePalette {
  Colour background, grid_minor, grid_major, caption_text, caption_panel;
  Colour path, infeasible, trace, waypoint;
  Colour target;  ///< the IK target's ball (translucent: the arm shows through)
  static ScenePalette light();
  static ScenePalette dark();
};

/// A joint (0-based) drawn lit: its axis long and, with `frames`, the frames its transform joins
/// (i and i+1 of linkFrames) labelled, whatever the view items say. `frames` is off where the
/// derivation's frames are not the robot's own (a URDF's derived D-H table).
struct JointHighlight {
  int joint = 0;
  bool frames = true;
  bool operator==(const JointHighlight&) const = default;
};

struct SceneContent {
  const Robot* robot = nullptr;
  Eigen::VectorXd q;
  const std::vector<LinkMesh>* link_meshes = nullptr;
  const Path* path = nullptr;
  const PathFeasibility* feasibility = nullptr;  ///< infeasible stretches in the warning colour
  const std::vector<Eigen::Vector3d>* waypoints = nullptr;
  std::vector<Eigen::Vector3d> via_points;  ///< three-point arcs' middle points, drawn with the waypoints
  const ClikLog* log = nullptr;             ///< the actual tool trace is drawn up to `time`
  double time = 0.0;                        ///< s
  /// s: the trace leaves this stretch out (where the run ran away: a tangle, not a motion).
  std::pair<double, double> trace_gap{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  const std::vector<SphereObstacle>* obstacles = nullptr;
  std::shared_ptr<const PointCloudData> workspace_points;  ///< for the points and boundary styles
  std::shared_ptr<const TriangleMesh> workspace_surface;   ///< for the surface style
  std::vector<std::string> caption;
  Eigen::AlignedBox3d reach;                ///< reachBox(); computed here when empty
  std::optional<Eigen::Isometry3d> target;  ///< an IK target, drawn as a ghost frame labelled "target"
  /// A joint drawn lit, for the Derivation pane's A_i, J_i and q_i.
  std::optional<JointHighlight> highlight;
  /// A step of the D-H construction drawn over the arm, and its table's convention.
  std::optional<DhConstructionStep> construction;
  DhConvention construction_convention = DhConvention::Standard;
  /// Frames drawn pale and labelled (a student's, where they differ from the robot's).
  std::vector<std::pair<Eigen::Isometry3d, std::string>> ghost_frames;
  /// Frames drawn full and labelled, longer than the link frames (the standard table's, beside the
  /// modified table's as ghost frames).
  std::vector<std::pair<Eigen::Isometry3d, std::string>> labelled_frames;
  ScenePalette palette = ScenePalette::light();
};

/// Colours the views agree on (the GUI's legend uses them too).
namespace scene_colours {
inline const Colour kObstacle{0.9f, 0.2f, 0.15f, 0.28f};
inline const Colour kEllipsoid{0.1f, 0.7f, 0.65f, 0.4f};
inline const Colour kLink{0.55f, 0.6f, 0.68f, 1.0f};
inline const Colour kJoint{0.95f, 0.6f, 0.2f, 1.0f};
inline const Colour kOutsideLimits{0.9f, 0.1f, 0.1f, 1.0f};
inline const Colour kHighlight{0.8f, 0.1f, 0.75f,
                               1.0f};  ///< magenta: apart from the axes' red, green, blue and the joints' orange
}  // namespace scene_colours

/// The scene. Throws std::invalid_argument for a missing robot, a wrong-sized or non-finite q, or
/// a highlighted joint the robot does not have.
Scene buildScene(const SceneContent& content, const ViewOptions& options, const Camera& camera);

/// The velocity-manipulability ellipsoid of J_v at the tool, as a transform of the unit sphere.
Eigen::Matrix4d ellipsoidTransform(const Robot& robot, const Eigen::VectorXd& q);

/// A q-independent length for sizing bodies and triads: the sum of the distances between
/// successive frame origins at the mid configuration (at least 0.2 m).
double armScale(const Robot& robot);

/// A box holding everything the robot can reach (base frame), with the floor (z = 0) and the base
/// in it: for framing cameras and sizing the floor grid. From the workspace cloud when given, else
/// from 4096 seeded random configurations.
Eigen::AlignedBox3d reachBox(const Robot& robot, const WorkspaceCloud* cloud);

/// q at time t of a CLIK log (the row at or before t); `fallback` when there is no log.
Eigen::VectorXd configurationAt(const ClikLog* log, int dof, double t, const Eigen::VectorXd& fallback);

}  // namespace kinelab
