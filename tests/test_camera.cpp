// Cameras: the fixed views put the base axes where the seed's figures do, the orbit eye sits where
// its angles say, and framing keeps every point on screen without wasting it.
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "camera.hpp"
#include "test_support.hpp"

namespace kinelab::test {
namespace {

/// Normalised device coordinates of a world point.
Eigen::Vector3d ndc(const Camera& camera, const Eigen::Vector3d& p, double aspect, double radius = 10.0) {
  const Eigen::Vector4f clip =
      projectionMatrix(camera, aspect, radius) * viewMatrix(camera) * p.cast<float>().homogeneous();
  return (clip.head<3>() / clip.w()).cast<double>();
}

TEST(Camera, FixedViewsShowTheSeedsAxes) {
  struct Expect {
    ViewKind view;
    Eigen::Vector3d screen_right, screen_up;
  };
  for (const Expect& e : {Expect{ViewKind::Top, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()},
                          Expect{ViewKind::Side, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()},
                          Expect{ViewKind::Front, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()}}) {
    for (Projection projection : {Projection::Orthographic, Projection::Perspective}) {
      Camera camera;
      camera.view = e.view;
      camera.projection = projection;
      camera.distance = 4.0;
      const Eigen::Vector3d centre = ndc(camera, Eigen::Vector3d::Zero(), 1.0);
      const Eigen::Vector3d right = ndc(camera, 0.5 * e.screen_right, 1.0) - centre;
      const Eigen::Vector3d up = ndc(camera, 0.5 * e.screen_up, 1.0) - centre;
      EXPECT_GT(right.x(), 0.05) << viewKindName(e.view);
      EXPECT_NEAR(right.y(), 0.0, 1e-6) << viewKindName(e.view);
      EXPECT_GT(up.y(), 0.05) << viewKindName(e.view);
      EXPECT_NEAR(up.x(), 0.0, 1e-6) << viewKindName(e.view);
    }
  }
}

TEST(Camera, OrbitEyeSitsAtItsAnglesAndDistance) {
  Camera camera;
  camera.azimuth = 0.6;
  camera.elevation = 0.4;
  camera.distance = 2.5;
  camera.target = Eigen::Vector3d(0.1, 0.2, 0.3);
  const CameraPose pose = cameraPose(camera);
  const Eigen::Vector3d expected = camera.target + 2.5 * Eigen::Vector3d(std::cos(0.4) * std::cos(0.6),
                                                                         std::cos(0.4) * std::sin(0.6), std::sin(0.4));
  EXPECT_TRUE(matricesNear(pose.eye, expected, 1e-12));
  EXPECT_NEAR(pose.up.dot(pose.forward), 0.0, 1e-12);
  EXPECT_GT(pose.up.z(), 0.0);
  // Straight overhead stays defined (elevation is held below 90 deg).
  camera.elevation = std::numbers::pi / 2;
  EXPECT_TRUE(cameraPose(camera).up.allFinite());
}

TEST(Camera, FramingKeepsEveryPointOnScreenAndFillsIt) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 200; ++i) points.emplace_back(0.3 + 0.8 * u(rng), -0.2 + 0.5 * u(rng), 0.5 + 0.4 * u(rng));
  for (ViewKind view : {ViewKind::Orbit, ViewKind::Top, ViewKind::Side, ViewKind::Front}) {
    for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
      for (double aspect : {16.0 / 9.0, 1.0, 0.6}) {
        const Camera camera = framingCamera(view, projection, points, aspect);
        double largest = 0.0;
        for (const Eigen::Vector3d& p : points) {
          const Eigen::Vector3d d = ndc(camera, p, aspect);
          largest = std::max({largest, std::abs(d.x()), std::abs(d.y())});
          ASSERT_LT(std::abs(d.z()), 1.0) << "point clipped by the depth range";
        }
        EXPECT_LE(largest, 1.0) << viewKindName(view) << " aspect " << aspect;
        EXPECT_GE(largest, 0.9) << viewKindName(view) << " aspect " << aspect << ": framing wastes the screen";
      }
    }
  }
}

TEST(Camera, FramingCanLeaveTheTopOrTheBottomFreeForACaption) {
  const std::vector<Eigen::Vector3d> points{Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(1, 1, 0.5)};
  for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
    for (const auto& [top_reserve, bottom_reserve] : {std::pair{0.1, 0.0}, {0.0, 0.2}, {0.15, 0.05}}) {
      const Camera camera = framingCamera(ViewKind::Top, projection, points, 1.5, top_reserve, bottom_reserve);
      double top = -1.0, bottom = 1.0;
      for (const Eigen::Vector3d& p : points) {
        top = std::max(top, ndc(camera, p, 1.5).y());
        bottom = std::min(bottom, ndc(camera, p, 1.5).y());
      }
      // A share of the screen's height is twice that share of NDC's [-1, 1].
      EXPECT_LE(top, 1.0 - 2 * top_reserve + 1e-9);
      EXPECT_GE(bottom, -1.0 + 2 * bottom_reserve - 1e-9);
      EXPECT_GE(top - bottom, 0.85 * 2 * (1.0 - top_reserve - bottom_reserve)) << "and fills what is left";
    }
  }
}

TEST(Camera, TheWheelZoomsAboutThePointUnderTheCursor) {
  const std::vector<Eigen::Vector3d> points{Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(1, 1, 0.5)};
  const double aspect = 1.6, height = 500.0;
  for (ViewKind view : {ViewKind::Orbit, ViewKind::Top}) {
    for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
      const Camera camera = framingCamera(view, projection, points, aspect);
      const Eigen::Vector2d offset(120.0, -80.0);  // right of and above the centre
      // The point at the target's depth under the cursor, before and after.
      const Eigen::Vector2d ndc_offset(2.0 * offset.x() / (aspect * height), -2.0 * offset.y() / height);
      const Camera zoomed = zoomedAbout(camera, offset, height, 0.5);
      EXPECT_NEAR(zoomed.distance, camera.distance * 0.5, 1e-12);
      const CameraPose pose = cameraPose(camera);
      const double half = camera.distance * std::tan(camera.fov_y / 2.0);
      const Eigen::Vector3d under =
          camera.target + half * (ndc_offset.x() * aspect * pose.forward.cross(pose.up) + ndc_offset.y() * pose.up);
      const Eigen::Vector3d before = ndc(camera, under, aspect), after = ndc(zoomed, under, aspect);
      // The view and projection matrices are single precision.
      EXPECT_NEAR(before.x(), ndc_offset.x(), 1e-6);
      EXPECT_NEAR(after.x(), before.x(), 1e-6) << viewKindName(view);
      EXPECT_NEAR(after.y(), before.y(), 1e-6) << viewKindName(view);
      EXPECT_GT((zoomed.target - camera.target).norm(), 0.01) << "the target moved towards the cursor";
    }
  }
}

}  // namespace
}  // namespace kinelab::test
