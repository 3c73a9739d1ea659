// The Scene built from a robot and its run, checked without a GPU: bodies where the kinematics put
// them, frame triads and labels, the trace ending where the CLIK log says, colours for warnings.
#include <gtest/gtest.h>

#include "angles.hpp"
#include "dh_construction.hpp"
#include "forward_kinematics.hpp"
#include "jacobian.hpp"
#include "link_meshes.hpp"
#include "procedural_shapes.hpp"
#include "robot_library.hpp"
#include "scene_builder.hpp"
#include "scene_file.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

Eigen::Vector3d translationOf(const Eigen::Matrix4f& m) { return m.block<3, 1>(0, 3).cast<double>(); }

int countMeshes(const std::vector<MeshInstance>& items, const std::shared_ptr<const TriangleMesh>& mesh) {
  return static_cast<int>(
      std::count_if(items.begin(), items.end(), [&](const MeshInstance& m) { return m.mesh == mesh; }));
}

TEST(SceneBuilder, ProceduralScaraPutsTheRamAlongTheQuillWithTheStrokeAsItsLength) {
  const Robot robot = loadRobot("seed-scara");
  const Eigen::VectorXd q = (Eigen::VectorXd(4) << 0.3, -0.8, 0.62, 0.4).finished();
  SceneContent content;
  content.robot = &robot;
  content.q = q;
  ViewOptions options;
  options[ViewItem::Meshes] = false;
  const Scene scene = buildScene(content, options, Camera{});
  // Prismatic joint: a sleeve and a ram (boxes); the ram runs from the travel's start to the joint frame.
  ASSERT_EQ(countMeshes(scene.opaque, unitBox()), 2);
  const FrameSet frames = linkFrames(robot, q);
  std::vector<const MeshInstance*> boxes;
  for (const MeshInstance& m : scene.opaque)
    if (m.mesh == unitBox()) boxes.push_back(&m);
  const MeshInstance& ram = *boxes[1];
  EXPECT_NEAR(ram.world_T_mesh.col(2).head<3>().norm(), q[2], 1e-6);
  EXPECT_TRUE(matricesNear(translationOf(ram.world_T_mesh) + ram.world_T_mesh.col(2).head<3>().cast<double>(),
                           frames.joint[2].translation(), 1e-6));
  // Every revolute joint has a cylinder centred on its joint frame, along its axis.
  for (int i : {0, 1, 3}) {
    const Eigen::Vector3d origin = frames.joint[i].translation();
    const bool found = std::any_of(scene.opaque.begin(), scene.opaque.end(), [&](const MeshInstance& m) {
      if (m.mesh != unitCylinder()) return false;
      const Eigen::Vector3d start = translationOf(m.world_T_mesh);
      const Eigen::Vector3d along = m.world_T_mesh.col(2).head<3>().cast<double>();
      return (start + along / 2 - origin).norm() < 1e-6 &&
             along.normalized().cross(frames.joint[i].linear().col(2)).norm() < 1e-6;
    });
    EXPECT_TRUE(found) << "no joint cylinder at joint " << i + 1;
  }
}

TEST(SceneBuilder, JointOutsideItsLimitsIsDrawnInTheWarningColour) {
  const Robot robot = loadRobot("puma560");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[4] = 2.5;  // q5 limits are +-100 deg
  SceneContent content;
  content.robot = &robot;
  content.q = q;
  const Scene scene = buildScene(content, ViewOptions{}, Camera{});
  const int warned =
      static_cast<int>(std::count_if(scene.opaque.begin(), scene.opaque.end(),
                                     [](const MeshInstance& m) { return m.colour == scene_colours::kOutsideLimits; }));
  EXPECT_EQ(warned, 1);
}

TEST(SceneBuilder, MeshesSitOnTheirLinkFrames) {
  const Robot robot = loadRobot("seed-scara");
  const std::vector<LinkMesh> meshes = loadLinkMeshes(robot);
  ASSERT_EQ(meshes.size(), robot.visuals().size());
  const Eigen::VectorXd q = (Eigen::VectorXd(4) << 0.5, -0.3, 0.4, 1.0).finished();
  SceneContent content;
  content.robot = &robot;
  content.q = q;
  content.link_meshes = &meshes;
  const Scene scene = buildScene(content, ViewOptions{}, Camera{});
  const FrameSet frames = linkFrames(robot, q);
  for (const LinkMesh& mesh : meshes) {
    const auto it = std::find_if(scene.opaque.begin(), scene.opaque.end(),
                                 [&](const MeshInstance& m) { return m.mesh == mesh.mesh; });
    ASSERT_NE(it, scene.opaque.end());
    EXPECT_TRUE(matricesNear(it->world_T_mesh.cast<double>(),
                             frames.link[mesh.link].matrix() * mesh.link_T_mesh.cast<double>(), 1e-6));
  }
  EXPECT_EQ(countMeshes(scene.opaque, unitCylinder()), 0) << "procedural bodies drawn as well as the meshes";
  // The q2 >= 0 elbow "shown anyway" at 77 deg (limit 45 deg): link 2's mesh in the warning colour, alone.
  content.q[1] = degToRad(77.0);
  const Scene outside = buildScene(content, ViewOptions{}, Camera{});
  int warned = 0;
  for (const MeshInstance& m : outside.opaque) warned += m.colour == scene_colours::kOutsideLimits;
  const int link2 =
      static_cast<int>(std::count_if(meshes.begin(), meshes.end(), [](const LinkMesh& m) { return m.link == 2; }));
  EXPECT_EQ(warned, link2);
  EXPECT_GT(link2, 0);
}

TEST(SceneBuilder, FrameTriadsAndMergedLabels) {
  const Robot robot = loadRobot("seed-scara");
  SceneContent content;
  content.robot = &robot;
  content.q = robot.midConfiguration();
  ViewOptions options;
  options[ViewItem::LinkFrames] = true;
  options[ViewItem::Axes] = false;
  const Scene scene = buildScene(content, options, Camera{});
  const int triads = static_cast<int>(
      std::count_if(scene.lines.begin(), scene.lines.end(), [](const LineSet& l) { return l.on_top; }));
  EXPECT_EQ(triads, 1 + robot.dof() + 1);  // base, every link frame, tool
  std::vector<std::string> texts;
  for (const Label& l : scene.labels) texts.push_back(l.text);
  // Frames 3, 4 and the tool share an origin on this SCARA: one label.
  EXPECT_NE(std::find(texts.begin(), texts.end(), "3, 4, tool"), texts.end()) << ::testing::PrintToString(texts);
  options[ViewItem::LinkFrames] = false;
  options[ViewItem::Labels] = false;
  const Scene fewer = buildScene(content, options, Camera{});
  EXPECT_TRUE(fewer.labels.empty());
}

TEST(SceneBuilder, TheIkTargetIsAPaleFrameAndAClosedCirclesEndsShareALabel) {
  const Robot robot = loadRobot("puma560");
  SceneContent content;
  content.robot = &robot;
  content.q = robot.midConfiguration();
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() = Eigen::Vector3d(0.4, 0.1, 0.3);
  content.target = target;
  const std::vector<Eigen::Vector3d> waypoints{{0.5, 0, 0.3}, {0.5, 0, 0.3}, {0.4, 0.2, 0.3}};
  content.waypoints = &waypoints;
  ViewOptions options;
  const Scene scene = buildScene(content, options, Camera{});
  std::vector<std::string> texts;
  for (const Label& l : scene.labels) texts.push_back(l.text);
  EXPECT_NE(std::find(texts.begin(), texts.end(), "target"), texts.end()) << ::testing::PrintToString(texts);
  EXPECT_NE(std::find(texts.begin(), texts.end(), "P0, P1"), texts.end()) << ::testing::PrintToString(texts);
  // The target's triad: its x axis paler than the tool's (mixed toward the background).
  const auto target_triad = std::find_if(scene.lines.begin(), scene.lines.end(), [&](const LineSet& l) {
    return l.on_top && (l.points[0] - target.translation().cast<float>()).norm() < 1e-6f;
  });
  ASSERT_NE(target_triad, scene.lines.end());
  EXPECT_GT(target_triad->colours[0].y(), 0.4f) << "red mixed toward the light background";
  content.target.reset();
  EXPECT_LT(buildScene(content, options, Camera{}).lines.size(), scene.lines.size());
}

// The Derivation pane's joint under the mouse: its axis through its origin in the highlight
// colour, and the two frames its transform joins labelled even with the frames off.
TEST(SceneBuilder, AHighlightedJointShowsItsAxisAndTheFramesItsTransformJoins) {
  const Robot robot = loadRobot("puma560");
  SceneContent content;
  content.robot = &robot;
  content.q = robot.midConfiguration();
  ViewOptions options;
  options[ViewItem::LinkFrames] = false;
  options[ViewItem::Labels] = false;
  options[ViewItem::Axes] = false;  // the world axes' x, y, z labels
  const Scene plain = buildScene(content, options, Camera{});
  content.highlight = JointHighlight{2, true};
  const Scene lit = buildScene(content, options, Camera{});
  const FrameSet frames = linkFrames(robot, content.q);
  const auto axis_line = std::find_if(lit.lines.begin(), lit.lines.end(), [](const LineSet& l) {
    return !l.colours.empty() && l.colours[0] == scene_colours::kHighlight;
  });
  ASSERT_NE(axis_line, lit.lines.end());
  const Eigen::Vector3f middle = (axis_line->points[0] + axis_line->points[1]) / 2.0f;
  EXPECT_LT((middle - frames.joint[2].translation().cast<float>()).norm(), 1e-5f);
  const Eigen::Vector3f along = (axis_line->points[1] - axis_line->points[0]).normalized();
  EXPECT_GT(std::abs(along.dot(frames.joint[2].linear().col(2).cast<float>())), 1.0f - 1e-5f);  // D-H: z
  std::vector<std::string> texts;
  for (const Label& l : lit.labels) texts.push_back(l.text);
  EXPECT_EQ(texts, (std::vector<std::string>{"2", "3"})) << "frames 2 and 3, which A3 joins";
  EXPECT_EQ(lit.lines.size(), plain.lines.size() + 3) << "the axis and two triads";
  content.highlight = JointHighlight{2, false};  // another description's frames: the axis alone
  const Scene axis_only = buildScene(content, options, Camera{});
  EXPECT_EQ(axis_only.lines.size(), plain.lines.size() + 1);
  EXPECT_TRUE(axis_only.labels.empty());
  content.highlight = JointHighlight{6, true};
  EXPECT_THROW(buildScene(content, options, Camera{}), std::invalid_argument);
}

// A step of the D-H construction: both z axes named, each parameter labelled with its value at
// the shown q, and the common normal drawn from its foot on z2 to O3, as long as a3.
TEST(SceneBuilder, AConstructionStepLabelsItsAxesAndItsFourParameters) {
  const Robot robot = loadRobot("puma560");
  SceneContent content;
  content.robot = &robot;
  content.q = Eigen::VectorXd::Zero(6);
  content.q[2] = degToRad(30.0);
  ViewOptions options;
  options[ViewItem::LinkFrames] = false;
  options[ViewItem::Labels] = false;
  options[ViewItem::Axes] = false;
  const DhConstructionStep step = dhConstruction(robot, content.q)[2];
  content.construction = step;
  const Scene scene = buildScene(content, options, Camera{});
  std::vector<std::string> texts;
  for (const Label& l : scene.labels) texts.push_back(l.text);
  for (const char* text : {"z2", "z3", "a3 = 0.0203 m", "d3 = 0.15005 m", "θ3 = 30°", "α3 = -90°", "2", "3"})
    EXPECT_NE(std::find(texts.begin(), texts.end(), text), texts.end()) << text;
  const auto normal = std::find_if(scene.lines.begin(), scene.lines.end(), [](const LineSet& l) {
    return !l.colours.empty() && l.colours[0] == scene_colours::kHighlight && l.width_px == 5.0f;
  });
  ASSERT_NE(normal, scene.lines.end());
  EXPECT_NEAR((normal->points[1] - normal->points[0]).norm(), 0.0203f, 1e-6f);
  EXPECT_LT((normal->points[1] - step.after.translation().cast<float>()).norm(), 1e-6f);
}

TEST(SceneBuilder, TraceEndsAtTheLoggedPositionAtTheShownTime) {
  const AuthoredScene scene_file = loadScene("seed-inverse-ik-start");
  const ClikResult run =
      runClik(scene_file.robot, scene_file.motion->path, scene_file.motion->initial_q, scene_file.motion->clik);
  SceneContent content;
  content.robot = &scene_file.robot;
  content.log = &run.log;
  content.path = &scene_file.motion->path;
  for (double t : {0.5, 12.3456, 40.0}) {
    content.time = t;
    content.q = configurationAt(&run.log, 4, t, scene_file.motion->initial_q);
    const Scene scene = buildScene(content, ViewOptions{}, Camera{});
    const auto trace = std::find_if(scene.lines.begin(), scene.lines.end(), [](const LineSet& l) {
      return l.colours.size() == 1 && l.colours[0] == ScenePalette::light().trace;
    });
    ASSERT_NE(trace, scene.lines.end());
    const int row = static_cast<int>(std::floor(t / scene_file.motion->clik.dt + 1e-9));
    const Eigen::Vector3d logged(run.log.at(row, run.log.column("x")), run.log.at(row, run.log.column("y")),
                                 run.log.at(row, run.log.column("z")));
    EXPECT_TRUE(matricesNear(trace->points.back().cast<double>(), logged, 1e-6)) << "t = " << t;
    EXPECT_LE(trace->points.size(), 650u);  // about 600 whatever dt is (a whole-number stride)
    // The arm's tool is at the trace's end.
    EXPECT_TRUE(matricesNear(forwardKinematics(scene_file.robot, content.q).translation(), logged, 1e-9));
  }
}

TEST(SceneBuilder, InfeasibleStretchesAreDrawnInTheWarningColour) {
  const AuthoredScene scene_file = loadScene("seed-inverse");
  PathFeasibility feasibility;
  feasibility.first_infeasible_time = 10.0;
  feasibility.infeasible_stretches = {{10.0, 20.0}};
  SceneContent content;
  content.robot = &scene_file.robot;
  content.q = scene_file.motion->initial_q;
  content.path = &scene_file.motion->path;
  content.feasibility = &feasibility;
  const Scene scene = buildScene(content, ViewOptions{}, Camera{});
  const auto path = std::find_if(scene.lines.begin(), scene.lines.end(),
                                 [](const LineSet& l) { return l.colours.size() > 1 && l.strip; });
  ASSERT_NE(path, scene.lines.end());
  const double fraction =
      static_cast<double>(std::count(path->colours.begin(), path->colours.end(), ScenePalette::light().infeasible)) /
      static_cast<double>(path->colours.size());
  EXPECT_NEAR(fraction, 0.25, 0.01);  // 10 s of 40
}

TEST(SceneBuilder, ObstaclesAndTheEllipsoidAreTranslucentAndSizedByTheModel) {
  const Robot robot = loadRobot("seed-scara");
  const Eigen::VectorXd q = (Eigen::VectorXd(4) << 0.5, -1.2, 0.5, 0).finished();
  const std::vector<SphereObstacle> obstacles{{Eigen::Vector3d(0.75, 0.3, 0.75), 0.2}};
  SceneContent content;
  content.robot = &robot;
  content.q = q;
  content.obstacles = &obstacles;
  ViewOptions options;
  options[ViewItem::Ellipsoid] = true;
  const Scene scene = buildScene(content, options, Camera{});
  ASSERT_EQ(scene.translucent.size(), 2u);
  const MeshInstance& sphere = scene.translucent[0];
  EXPECT_TRUE(matricesNear(translationOf(sphere.world_T_mesh), obstacles[0].centre, 1e-6));
  EXPECT_NEAR(sphere.world_T_mesh.col(0).head<3>().norm(), 0.2, 1e-6);
  EXPECT_LT(sphere.colour[3], 1.0f);
  // The ellipsoid's axes are the singular values of J_v, in their ratio.
  const VelocityEllipsoid e = velocityEllipsoid(geometricJacobian(robot, q).topRows(3));
  const Eigen::Matrix3f axes = scene.translucent[1].world_T_mesh.topLeftCorner<3, 3>();
  EXPECT_NEAR(axes.col(0).norm() / axes.col(1).norm(), e.radii[0] / e.radii[1], 1e-4);
}

TEST(SceneBuilder, ConfigurationAtPicksTheRowAtOrBeforeTheTime) {
  ClikLog log;
  log.columns = {"t", "q1"};
  log.values = {0.0, 10.0, 0.5, 11.0, 1.0, 12.0};
  log.rows = 3;
  const Eigen::VectorXd fallback = Eigen::VectorXd::Constant(1, -1.0);
  EXPECT_EQ(configurationAt(&log, 1, 0.7, fallback)[0], 11.0);
  EXPECT_EQ(configurationAt(&log, 1, 1.0, fallback)[0], 12.0);
  EXPECT_EQ(configurationAt(&log, 1, 5.0, fallback)[0], 12.0);
  EXPECT_EQ(configurationAt(nullptr, 1, 0.7, fallback)[0], -1.0);
}

TEST(SceneBuilder, RejectsAMissingRobotAndABadConfiguration) {
  const Robot robot = loadRobot("seed-scara");
  SceneContent content;
  EXPECT_THROW(buildScene(content, ViewOptions{}, Camera{}), std::invalid_argument);
  content.robot = &robot;
  content.q = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(buildScene(content, ViewOptions{}, Camera{}), std::invalid_argument);
  content.q = Eigen::VectorXd::Constant(4, std::nan(""));
  EXPECT_THROW(buildScene(content, ViewOptions{}, Camera{}), std::invalid_argument);
}

}  // namespace
}  // namespace kinelab::test
