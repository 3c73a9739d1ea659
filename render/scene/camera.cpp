// Camera poses, view and projection matrices, and framing a set of points.
#include "camera.hpp"

#include "angles.hpp"

#include <algorithm>
#include <cmath>

namespace kinelab {
namespace {

constexpr double kMaxElevation = degToRad(89.0);

}  // namespace

CameraPose cameraPose(const Camera& camera) {
  Eigen::Vector3d forward = -Eigen::Vector3d::UnitZ(), up = Eigen::Vector3d::UnitY();
  switch (camera.view) {
    case ViewKind::Top:
      forward = -Eigen::Vector3d::UnitZ();
      up = Eigen::Vector3d::UnitY();
      break;
    case ViewKind::Side:
      forward = Eigen::Vector3d::UnitY();
      up = Eigen::Vector3d::UnitZ();
      break;
    case ViewKind::Front:
      forward = -Eigen::Vector3d::UnitX();
      up = Eigen::Vector3d::UnitZ();
      break;
    case ViewKind::Orbit: {
      const double el = std::clamp(camera.elevation, -kMaxElevation, kMaxElevation);
      const Eigen::Vector3d towards_eye(std::cos(el) * std::cos(camera.azimuth),
                                        std::cos(el) * std::sin(camera.azimuth), std::sin(el));
      forward = -towards_eye;
      up = forward.cross(Eigen::Vector3d::UnitZ()).cross(forward).normalized();
      break;
    }
  }
  return {camera.target - camera.distance * forward, forward, up};
}

Eigen::Matrix4f viewMatrix(const Camera& camera) {
  const CameraPose pose = cameraPose(camera);
  const Eigen::Vector3d right = pose.forward.cross(pose.up);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = right.transpose();
  view.block<1, 3>(1, 0) = pose.up.transpose();
  view.block<1, 3>(2, 0) = -pose.forward.transpose();
  view.block<3, 1>(0, 3) = -view.block<3, 3>(0, 0) * pose.eye;
  return view.cast<float>();
}

Eigen::Matrix4f projectionMatrix(const Camera& camera, double aspect, double scene_radius) {
  const double radius = std::max(scene_radius, 1e-3);
  const double far_plane = camera.distance + 2.0 * radius;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  const double half_height_slope = std::tan(camera.fov_y / 2.0);
  if (camera.projection == Projection::Orthographic) {
    // The eye may sit inside the scene when zoomed in: the near plane may lie behind it.
    const double near_plane = camera.distance - 2.0 * radius;
    const double half_height = camera.distance * half_height_slope;
    p(0, 0) = 1.0 / (half_height * aspect);
    p(1, 1) = 1.0 / half_height;
    p(2, 2) = -2.0 / (far_plane - near_plane);
    p(2, 3) = -(far_plane + near_plane) / (far_plane - near_plane);
    p(3, 3) = 1.0;
  } else {
    const double near_plane = std::max(camera.distance - 2.0 * radius, far_plane * 1e-3);
    p(0, 0) = 1.0 / (half_height_slope * aspect);
    p(1, 1) = 1.0 / half_height_slope;
    p(2, 2) = -(far_plane + near_plane) / (far_plane - near_plane);
    p(2, 3) = -2.0 * far_plane * near_plane / (far_plane - near_plane);
    p(3, 2) = -1.0;
  }
  return p.cast<float>();
}

Camera zoomedAbout(Camera camera, const Eigen::Vector2d& offset, double view_height, double factor) {
  const CameraPose pose = cameraPose(camera);
  const double metres_per_pixel = 2.0 * camera.distance * std::tan(camera.fov_y / 2.0) / view_height;
  // The point at the target's depth under the offset: perspective and orthographic views alike
  // show the target's plane at distance x tan(fov / 2) per half height.
  const Eigen::Vector3d under =
      camera.target + metres_per_pixel * (offset.x() * pose.forward.cross(pose.up) - offset.y() * pose.up);
  camera.target = under + (camera.target - under) * factor;
  camera.distance *= factor;
  return camera;
}

Camera framingCamera(ViewKind view, Projection projection, const std::vector<Eigen::Vector3d>& points, double aspect,
                     double top_reserve, double bottom_reserve) {
  Camera camera;
  camera.view = view;
  camera.projection = projection;
  camera.azimuth = degToRad(35.0);
  camera.elevation = degToRad(25.0);
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : points) box.extend(p);
  if (box.isEmpty()) box.extend(Eigen::Vector3d::Zero());
  camera.target = box.center();
  // Each point in the camera's axes (right, up, towards the eye) about the target; the distance is
  // the smallest at which every point lies inside the view, with a 6 % margin.
  const CameraPose pose = cameraPose(camera);
  const Eigen::Vector3d right = pose.forward.cross(pose.up);
  const double tan_half = std::tan(camera.fov_y / 2.0);
  const double margin = 1.06;
  double distance = 0.05 / tan_half;
  for (const Eigen::Vector3d& point : points) {
    const Eigen::Vector3d p = point - camera.target;
    const double x = std::abs(p.dot(right)) * margin,
                 y = std::abs(p.dot(pose.up)) * margin / (1.0 - top_reserve - bottom_reserve);
    // Orthographic: half height = distance tan_half. Perspective: the point's depth counts too.
    const double depth = projection == Projection::Perspective ? -p.dot(pose.forward) : 0.0;
    distance = std::max({distance, depth + y / tan_half, depth + x / (tan_half * aspect)});
  }
  camera.distance = distance;
  // Everything fits in the height between the reserves: move it to their middle.
  camera.target += (top_reserve - bottom_reserve) * distance * tan_half * pose.up;
  return camera;
}

}  // namespace kinelab
