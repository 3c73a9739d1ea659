// Scene files written by Kinelab read back as the same scene: every built-in scene, a scene with
// an edited (inline) robot, and a full circle with orientations.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "forward_kinematics.hpp"
#include "robot_library.hpp"
#include "scene_file.hpp"
#include "scene_file_writer.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

// Lengths are written with every digit and read back exactly; angles go rad -> deg -> rad, which
// costs a few ulps: 1e-12 is far below any real difference and far above that rounding.
constexpr double kRoundTrip = 1e-12;

void expectSamePlan(const PathPlan& a, const PathPlan& b) {
  ASSERT_EQ(a.waypoints.size(), b.waypoints.size());
  ASSERT_EQ(a.segments.size(), b.segments.size());
  for (std::size_t i = 0; i < a.waypoints.size(); ++i) EXPECT_EQ(a.waypoints[i], b.waypoints[i]) << "P" << i;
  for (std::size_t i = 0; i < a.segments.size(); ++i) {
    const SegmentPlan &s = a.segments[i], &t = b.segments[i];
    EXPECT_EQ(s.kind, t.kind) << i;
    EXPECT_EQ(s.duration, t.duration) << i;
    EXPECT_EQ(s.law, t.law) << i;
    EXPECT_EQ(s.accel_fraction, t.accel_fraction) << i;
    if (s.kind == SegmentKind::Line) continue;
    EXPECT_EQ(s.axis, t.axis) << i;
    if (s.kind == SegmentKind::Semicircle) {
      EXPECT_EQ(s.counterclockwise, t.counterclockwise) << i;
    }
    if (s.kind == SegmentKind::ThreePointArc) {
      EXPECT_EQ(s.via, t.via) << i;
    }
    if (s.kind == SegmentKind::CentreArc) {
      EXPECT_NEAR(s.angle, t.angle, kRoundTrip) << i;
    }
    if (s.kind == SegmentKind::Circle) {
      EXPECT_EQ(s.centre, t.centre) << i;
      EXPECT_EQ(s.turns, t.turns) << i;
    }
  }
  ASSERT_EQ(a.rotations.size(), b.rotations.size());
  for (std::size_t i = 0; i < a.rotations.size(); ++i)
    EXPECT_TRUE(matricesNear(a.rotations[i], b.rotations[i], kRoundTrip)) << i;
  ASSERT_EQ(a.tool_angles.size(), b.tool_angles.size());
  for (std::size_t i = 0; i < a.tool_angles.size(); ++i)
    EXPECT_NEAR(a.tool_angles[i], b.tool_angles[i], kRoundTrip) << i;
}

void expectSameClik(const ClikOptions& a, const ClikOptions& b) {
  EXPECT_EQ(a.method, b.method);
  EXPECT_EQ(a.dt, b.dt);
  EXPECT_EQ(a.task, b.task);
  EXPECT_EQ(a.relaxed, b.relaxed);
  EXPECT_EQ(a.gain, b.gain);
  EXPECT_EQ(a.damping, b.damping);
  EXPECT_EQ(a.secondary, b.secondary);
  EXPECT_EQ(a.k0, b.k0);
  EXPECT_EQ(a.joint_rate_limit.has_value(), b.joint_rate_limit.has_value());
  if (a.joint_rate_limit && b.joint_rate_limit) {
    EXPECT_TRUE(matricesNear(*a.joint_rate_limit, *b.joint_rate_limit, kRoundTrip));
  }
  EXPECT_EQ(a.joint_rate_override.has_value(), b.joint_rate_override.has_value());
  if (a.joint_rate_override && b.joint_rate_override) {
    EXPECT_EQ(a.joint_rate_override->first, b.joint_rate_override->first);
    EXPECT_NEAR(a.joint_rate_override->second, b.joint_rate_override->second, kRoundTrip);
  }
  EXPECT_EQ(a.divergence_bound, b.divergence_bound);
  EXPECT_EQ(a.settle_time, b.settle_time);
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    EXPECT_EQ(a.obstacles[i].centre, b.obstacles[i].centre);
    EXPECT_EQ(a.obstacles[i].radius, b.obstacles[i].radius);
  }
}

void expectSameDisplay(const DisplaySettings& a, const DisplaySettings& b) {
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.camera.view, b.camera.view);
  EXPECT_EQ(a.camera.projection, b.camera.projection);
  EXPECT_EQ(a.camera.azimuth.has_value(), b.camera.azimuth.has_value());
  if (a.camera.azimuth && b.camera.azimuth) {
    EXPECT_NEAR(*a.camera.azimuth, *b.camera.azimuth, kRoundTrip);
  }
  EXPECT_EQ(a.camera.elevation.has_value(), b.camera.elevation.has_value());
  if (a.camera.elevation && b.camera.elevation) {
    EXPECT_NEAR(*a.camera.elevation, *b.camera.elevation, kRoundTrip);
  }
  EXPECT_EQ(a.camera.distance, b.camera.distance);
  EXPECT_EQ(a.options.shown, b.options.shown);
  EXPECT_EQ(a.options.cloud_style, b.options.cloud_style);
  EXPECT_EQ(a.cloud_colouring, b.cloud_colouring);
  EXPECT_EQ(a.workspace_samples, b.workspace_samples);
}

void expectSameRobot(const Robot& a, const Robot& b) {
  ASSERT_EQ(a.dof(), b.dof());
  EXPECT_EQ(a.name(), b.name());
  EXPECT_EQ(a.primary(), b.primary());
  for (int j = 0; j < a.dof(); ++j) {
    EXPECT_EQ(a.joints()[j].name, b.joints()[j].name);
    EXPECT_NEAR(a.joints()[j].lower, b.joints()[j].lower, kRoundTrip);
    EXPECT_NEAR(a.joints()[j].upper, b.joints()[j].upper, kRoundTrip);
  }
  std::mt19937_64 rng(11);
  for (int k = 0; k < 50; ++k) {
    const Eigen::VectorXd q = randomConfiguration(a, rng);
    EXPECT_TRUE(matricesNear(forwardKinematics(a, q).matrix(), forwardKinematics(b, q).matrix(), kRoundTrip));
  }
}

/// The scene, written into `folder` and read back.
AuthoredScene writtenAndRead(const AuthoredScene& scene, const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  const std::string path = (folder / (scene.name + ".yaml")).string();
  saveSceneFile(scene, path);
  return loadSceneFile(path);
}

void expectSameScene(const AuthoredScene& scene, const AuthoredScene& back) {
  EXPECT_EQ(back.name, scene.name);
  EXPECT_EQ(back.description, scene.description);
  EXPECT_EQ(back.robot_reference, scene.robot_reference);
  EXPECT_EQ(back.robot_tip, scene.robot_tip);
  expectSameRobot(scene.robot, back.robot);
  EXPECT_TRUE(matricesNear(back.motion->initial_q, scene.motion->initial_q, kRoundTrip));
  expectSamePlan(scene.motion->plan, back.motion->plan);
  expectSameClik(scene.motion->clik, back.motion->clik);
  expectSameDisplay(scene.display, back.display);
  for (double t = 0.0; t <= scene.motion->path.duration(); t += scene.motion->path.duration() / 37) {
    EXPECT_TRUE(matricesNear(back.motion->path.sample(t).position, scene.motion->path.sample(t).position, kRoundTrip))
        << t;
    EXPECT_TRUE(matricesNear(back.motion->path.sample(t).rotation, scene.motion->path.sample(t).rotation, kRoundTrip))
        << t;
  }
}

const std::filesystem::path kFolder = std::filesystem::temp_directory_path() / "kinelab-saved-scenes";

TEST(SceneFileWriter, EveryBuiltInSceneReadsBackTheSame) {
  for (const std::string& name : sceneNames()) {
    SCOPED_TRACE(name);
    const AuthoredScene scene = loadScene(name);
    expectSameScene(scene, writtenAndRead(scene, kFolder / "elsewhere"));  // a preset stays a name
  }
}

TEST(SceneFileWriter, AnEditedRobotIsWrittenInlineAndAFileRobotRelativeToTheScene) {
  AuthoredScene scene = loadScene("seed-inverse");
  DhTable table = *scene.robot.dh();
  table.rows[1].a = 0.42;
  Robot::Info info{"seed-scara (edited)", scene.robot.source(), scene.robot.base(), scene.robot.tool(),
                   scene.robot.visuals()};
  scene.robot = Robot::fromDh(info, scene.robot.joints(), table);
  scene.robot_reference.clear();
  scene.name = "edited";
  const AuthoredScene back = writtenAndRead(scene, kFolder);
  expectSameScene(scene, back);
  EXPECT_EQ(back.robot.visuals().size(), scene.robot.visuals().size());  // meshes found from the new folder
  EXPECT_NE(sceneFileText(scene, kFolder.string()).find("seed-scara (edited)"), std::string::npos);

  AuthoredScene by_file = loadScene("seed-inverse");
  by_file.robot_reference = std::filesystem::absolute(dataFile("seed-scara-ets.yaml")).lexically_normal().string();
  by_file.robot = loadRobot(by_file.robot_reference);
  by_file.name = "by-file";
  const std::string text = sceneFileText(by_file, kFolder.string());
  const std::string relative = std::filesystem::path(by_file.robot_reference).lexically_relative(kFolder).string();
  EXPECT_NE(text.find("robot: \"" + relative + "\""), std::string::npos)
      << "the robot file is named relative to the scene:\n"
      << text;
  EXPECT_TRUE(relative.starts_with("..")) << relative;
  expectSameScene(by_file, writtenAndRead(by_file, kFolder));
}

TEST(SceneFileWriter, ACircleWithOrientationsAndEveryClikSettingReadsBackTheSame) {
  const std::string text = R"(name: circle-full
robot: puma560
units: {angle: deg, length: m}
initial: {from: path-start}
path:
  waypoints: [[0.45, 0.1, 0.3], [0.45, 0.1, 0.3], [0.5, 0.0, 0.35]]
  rpy: [[180, 0, 30], [180, 0, 30], [170, 10, 0]]
  segments:
    - {type: circle, centre: [0.45, 0.0, 0.3], axis: [0, 0, 1], turns: 2, duration: 4, timing: quintic}
    - {type: line, duration: 1.5, timing: trapezoidal, accel_fraction: 0.3}
clik: {method: damped-least-squares, dt: 0.002, gain: {x: 400, y: 400, z: 300, rx: 100, ry: 100, rz: 100}, task: [x, y, z, rx, ry, rz],
       relax: [rz], damping: 0.02, secondary: {objective: joint-limits, k0: 20}, joint_rate_limit: [90, 90, 90, 180, 180, 180],
       rate_override: {joint: q6, rate: 5}, divergence_bound: 2, settle_time: 0.25}
obstacles: [{centre: [0.3, 0.3, 0.3], radius: 0.05}]
display: {time: 2.5, camera: top, projection: perspective, azimuth: 10, elevation: 20, distance: 2, show: [link-frames], hide: [grid],
          cloud_colour: manipulability, cloud_style: boundary, workspace_samples: 1234}
)";
  const AuthoredScene scene = parseSceneFile(text, (kFolder / "circle-full.yaml").string());
  expectSameScene(scene, writtenAndRead(scene, kFolder));
}

TEST(SceneFileWriter, AUrdfRobotKeepsItsTip) {
  // A URDF with two leaves: the scene names the tip, and a written scene names it again.
  std::filesystem::create_directories(kFolder);
  const std::string urdf = (kFolder / "two-leaves.urdf").string();
  std::ofstream(urdf) << "<robot name=\"y\"><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/><link name=\"d\"/>"
                         "<joint name=\"j1\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 "
                         "1\"/><limit lower=\"-3\" upper=\"3\"/></joint>"
                         "<joint name=\"j2\" type=\"revolute\"><parent link=\"b\"/><child link=\"c\"/><origin xyz=\"1 "
                         "0 0\"/><axis xyz=\"0 0 1\"/><limit lower=\"-3\" upper=\"3\"/></joint>"
                         "<joint name=\"f\" type=\"fixed\"><parent link=\"b\"/><child link=\"d\"/><origin xyz=\"0 0 "
                         "1\"/></joint></robot>";
  const std::string text = R"(name: tipped
robot: {urdf: two-leaves.urdf, tip: c}
units: {angle: deg, length: m}
initial: {q: [0, 30]}
path:
  waypoints: [[1.5, 0, 0], [1.2, 0.5, 0]]
  segments: [{type: line, duration: 2, timing: quintic}]
clik: {task: [x, y]}
)";
  const AuthoredScene scene = parseSceneFile(text, (kFolder / "tipped.yaml").string());
  EXPECT_EQ(scene.robot.dof(), 2);
  EXPECT_EQ(scene.robot_tip, "c");
  EXPECT_NE(sceneFileText(scene, kFolder.string()).find("robot: {urdf: \"two-leaves.urdf\", tip: \"c\"}"),
            std::string::npos)
      << sceneFileText(scene, kFolder.string());
  expectSameScene(scene, writtenAndRead(scene, kFolder));
  EXPECT_CONTAINS(fileErrorOf([](const std::string& t, const std::string& f) { parseSceneFile(t, f); },
                              replacedIn(text, "robot: {urdf: two-leaves.urdf, tip: c}", "robot: two-leaves.urdf"),
                              (kFolder / "tipped.yaml").string()),
                  "several leaf links ('c', 'd')");
  EXPECT_CONTAINS(
      fileErrorOf([](const std::string& t, const std::string& f) { parseSceneFile(t, f); },
                  replacedIn(text, "urdf: two-leaves.urdf", "urdf: arm.yaml"), (kFolder / "tipped.yaml").string()),
      "tipped.yaml:2: robot.urdf: 'arm.yaml' is not a URDF file");
}

}  // namespace
}  // namespace kinelab::test
