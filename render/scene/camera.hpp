// Cameras: an orbit camera (azimuth, elevation, distance, target) and the seed report's fixed views
// — top (XY), side (XZ), front (YZ) — each orthographic or perspective. Pure math, no GL.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "view_vocabulary.hpp"

namespace kinelab {

/// Angles in rad, lengths in m, in the base frame (z up). Orbit: the eye sits at `distance` from
/// `target`, `azimuth` from +x about z, `elevation` above the x-y plane (kept within +-89 deg, where
/// "up" stays defined). Top looks down -z with +y up the screen; side looks along +y (x right, z up);
/// front looks along -x (y right, z up). Orthographic views show a height of
/// 2 distance tan(fov_y / 2), so zooming behaves the same in both projections.
struct Camera {
  ViewKind view = ViewKind::Orbit;
  Projection projection = Projection::Perspective;
  double azimuth = 0.0;
  double elevation = 0.0;
  double distance = 3.0;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double fov_y = 0.6981317007977318;  ///< 40 deg
  bool operator==(const Camera&) const = default;
};

/// The eye position and the unit vectors (forward, up) of the camera.
struct CameraPose {
  Eigen::Vector3d eye, forward, up;
};
CameraPose cameraPose(const Camera& camera);

/// World (base frame) to eye coordinates, OpenGL style (the eye looks down its -z).
Eigen::Matrix4f viewMatrix(const Camera& camera);
/// Eye to clip coordinates for a viewport of this width / height; near and far planes are chosen
/// from the distance and `scene_radius` so the whole scene fits the depth range.
Eigen::Matrix4f projectionMatrix(const Camera& camera, double aspect, double scene_radius);

/// `camera` moved `factor` times as far from its target (the wheel's zoom) about the point that
/// shows `offset` px from the view's centre (x right, y down) in a view `view_height` px high:
/// that point stays where it shows.
Camera zoomedAbout(Camera camera, const Eigen::Vector2d& offset, double view_height, double factor);

/// A camera of this kind that frames `points` (with a margin) at the viewport's aspect, looking at
/// the centre of their box, leaving the top `top_reserve` and the bottom `bottom_reserve` of the
/// screen's height free (for a caption). Orbit views look from azimuth 35 deg, elevation 25 deg.
Camera framingCamera(ViewKind view, Projection projection, const std::vector<Eigen::Vector3d>& points, double aspect,
                     double top_reserve = 0.0, double bottom_reserve = 0.0);

}  // namespace kinelab
