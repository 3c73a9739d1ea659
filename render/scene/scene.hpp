// What one frame shows, as plain data (no GL handles): the scene builder fills it from the robot
// and its run, and the renderer draws any Scene. The app and the headless mode share both halves.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "camera.hpp"
#include "triangle_mesh.hpp"

namespace kinelab {

using Colour = Eigen::Vector4f;  ///< RGBA in [0, 1]

/// A mesh placed in the world: `world_T_mesh` may scale (non-uniformly too).
struct MeshInstance {
  std::shared_ptr<const TriangleMesh> mesh;
  Eigen::Matrix4f world_T_mesh = Eigen::Matrix4f::Identity();
  Colour colour{0.7f, 0.7f, 0.7f, 1.0f};
};

/// Line segments of a fixed width in pixels: a strip joins successive points, otherwise the points
/// pair up. `colours` holds one colour per point, or a single colour for all.
struct LineSet {
  std::vector<Eigen::Vector3f> points;
  std::vector<Colour> colours;
  bool strip = true;
  float width_px = 2.0f;
  bool on_top = false;  ///< drawn over everything (frame triads inside bodies stay visible)
};

/// A point cloud; its data is shared so that a large cloud is uploaded once and redrawn cheaply.
struct PointCloudData {
  std::vector<Eigen::Vector3f> positions;
  std::vector<std::array<std::uint8_t, 4>> colours;  ///< RGBA, one per position
};
struct PointSet {
  std::shared_ptr<const PointCloudData> data;
  float size_px = 2.0f;
  float opacity = 1.0f;  ///< multiplies every point's alpha; below 1 the points do not hide each other
};

/// Text anchored at a world point, drawn in screen space beside it (where no other label is).
struct Label {
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  std::string text;
  Colour colour{0.1f, 0.1f, 0.1f, 1.0f};
};

struct Scene {
  Camera camera;
  float scene_radius = 1.0f;  ///< m, about the camera target: sets the depth range
  Colour background{0.96f, 0.96f, 0.95f, 1.0f};
  std::vector<MeshInstance> opaque;
  std::vector<MeshInstance> translucent;  ///< alpha < 1: drawn after the rest, far to near
  std::vector<LineSet> lines;
  std::vector<PointSet> points;
  std::vector<Label> labels;
  std::vector<std::string> caption;  ///< lines of text in `caption_corner`, UTF-8 (caption_layout.hpp)
  CaptionCorner caption_corner = CaptionCorner::TopLeft;
  /// Device pixels per point (the screen's content scale, 2 on a HiDPI screen or a page at
  /// devicePixelRatio 2): every line width and point size is multiplied by it, so the picture looks
  /// the same on any screen, only sharper.
  float pixel_scale = 1.0f;
  float label_px = 16.0f;    ///< glyph height of the labels, px (the UI scale multiplies it)
  float caption_px = 16.0f;  ///< glyph height of the caption, px
  Colour caption_colour{0.1f, 0.1f, 0.1f, 1.0f};
  Colour caption_panel{1.0f, 1.0f, 1.0f, 0.75f};  ///< behind the caption
};

}  // namespace kinelab
