// How a scene is shown: the camera chosen, the view items, the workspace cloud's colouring and
// density, the moment shown first. What a scene file's `display:` section says, typed, and what the
// app's view panels edit; a lesson's step can say it too.
#pragma once

#include <Eigen/Dense>
#include <optional>

#include "view_vocabulary.hpp"

namespace kinelab {

/// How the camera is chosen: a kind and projection, framed on the content unless an angle,
/// distance or target is given.
struct CameraChoice {
  ViewKind view = ViewKind::Orbit;
  Projection projection = Projection::Perspective;
  std::optional<double> azimuth, elevation, distance;  ///< rad, rad, m: override the framing
  std::optional<Eigen::Vector3d> target;               ///< m
};

struct DisplaySettings {
  ViewOptions options;
  CameraChoice camera;
  CloudColouring cloud_colouring = CloudColouring::Height;
  /// Samples for the views: each point costs ~0.45 us per frame on llvmpipe at 1280x720, so 20k
  /// keep the default scene near 20 ms a frame (100k: ~65 ms). Export takes any count.
  long workspace_samples = 20000;
  double time = 0.0;  ///< s, the moment shown first
};

/// View items whose results are computed only while they are shown (the workspace is sampled, the
/// meshes read): part of the document, each change an undo step and a recompute. Every other item,
/// the point size and the opacity only change the picture: they belong to the view.
inline constexpr bool isComputedItem(ViewItem item) { return item == ViewItem::Workspace || item == ViewItem::Meshes; }

/// What a view draws: `document`'s computed items and cloud style, `picture`'s other items, point
/// size and opacity.
inline ViewOptions drawnOptions(const ViewOptions& document, const ViewOptions& picture) {
  ViewOptions drawn = picture;
  for (const auto& [item, name] : kViewItemNames.entries)
    if (isComputedItem(item)) drawn[item] = document[item];
  drawn.cloud_style = document.cloud_style;
  return drawn;
}

}  // namespace kinelab
