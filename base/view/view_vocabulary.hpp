// The words of a view: camera kinds and projections, how the workspace cloud is coloured and
// drawn, and the items a view shows or hides. Each enum has one name table, the names scene files,
// the command line and the app's menus use. Header only, no GL: io reads scene files into these.
#pragma once

#include <array>
#include <cstddef>
#include <string>

#include "name_table.hpp"

namespace kinelab {

/// The seed report's fixed views (top XY, side XZ, front YZ) and an orbit camera.
enum class ViewKind { Orbit, Top, Side, Front };
inline constexpr NameTable<ViewKind, 4> kViewKindNames{
    {{{ViewKind::Orbit, "orbit"}, {ViewKind::Top, "top"}, {ViewKind::Side, "side"}, {ViewKind::Front, "front"}}}};
inline const char* viewKindName(ViewKind view) { return kViewKindNames.name(view); }

enum class Projection { Perspective, Orthographic };
inline constexpr NameTable<Projection, 2> kProjectionNames{
    {{{Projection::Perspective, "perspective"}, {Projection::Orthographic, "orthographic"}}}};
/// Fixed views are orthographic unless asked otherwise, the orbit camera perspective.
inline constexpr Projection defaultProjection(ViewKind view) {
  return view == ViewKind::Orbit ? Projection::Perspective : Projection::Orthographic;
}

enum class CloudColouring { Height, Manipulability, NearestLimit };
inline constexpr NameTable<CloudColouring, 3> kCloudColouringNames{{{{CloudColouring::Height, "height"},
                                                                     {CloudColouring::Manipulability, "manipulability"},
                                                                     {CloudColouring::NearestLimit, "nearest-limit"}}}};

enum class CloudStyle { Points, Boundary, Surface };
inline constexpr NameTable<CloudStyle, 3> kCloudStyleNames{
    {{{CloudStyle::Points, "points"}, {CloudStyle::Boundary, "boundary"}, {CloudStyle::Surface, "surface"}}}};

/// The 3-D view's caption: one line (the scene and the time), every line (with the joint values
/// and the description), or none.
enum class CaptionStyle { Compact, Full, Off };
inline constexpr NameTable<CaptionStyle, 3> kCaptionStyleNames{
    {{{CaptionStyle::Compact, "compact"}, {CaptionStyle::Full, "full"}, {CaptionStyle::Off, "off"}}}};

/// The corner of the view the caption sits in.
enum class CaptionCorner { TopLeft, TopRight, BottomLeft, BottomRight };
inline constexpr NameTable<CaptionCorner, 4> kCaptionCornerNames{{{{CaptionCorner::TopLeft, "top-left"},
                                                                   {CaptionCorner::TopRight, "top-right"},
                                                                   {CaptionCorner::BottomLeft, "bottom-left"},
                                                                   {CaptionCorner::BottomRight, "bottom-right"}}}};
inline constexpr bool isTopCorner(CaptionCorner corner) {
  return corner == CaptionCorner::TopLeft || corner == CaptionCorner::TopRight;
}

/// What a view can show or hide.
enum class ViewItem {
  LinkFrames,  ///< a triad per link frame (the D-H frames of a D-H robot)
  BaseFrame,
  ToolFrame,
  Labels,  ///< the frames' names
  Grid,
  Axes,    ///< the world axes
  Meshes,  ///< the robot's mesh files when it has them, else procedural bodies
  Workspace,
  Path,
  Waypoints,
  Trace,  ///< the tool's actual path up to the shown time
  Obstacles,
  Ellipsoid,  ///< velocity-manipulability ellipsoid of the position Jacobian at the tool
};
inline constexpr NameTable<ViewItem, 13> kViewItemNames{{{{ViewItem::LinkFrames, "link-frames"},
                                                          {ViewItem::BaseFrame, "base-frame"},
                                                          {ViewItem::ToolFrame, "tool-frame"},
                                                          {ViewItem::Labels, "labels"},
                                                          {ViewItem::Grid, "grid"},
                                                          {ViewItem::Axes, "axes"},
                                                          {ViewItem::Meshes, "meshes"},
                                                          {ViewItem::Workspace, "workspace"},
                                                          {ViewItem::Path, "path"},
                                                          {ViewItem::Waypoints, "waypoints"},
                                                          {ViewItem::Trace, "trace"},
                                                          {ViewItem::Obstacles, "obstacles"},
                                                          {ViewItem::Ellipsoid, "ellipsoid"}}}};
/// Empty for a view item's name; else "unknown view item 'x' (one of link-frames, ...)".
inline std::string viewItemProblem(const std::string& name) {
  return kViewItemNames.parse(name) ? "" : "unknown view item '" + name + "' (one of " + kViewItemNames.list() + ")";
}

/// What to show. Defaults: the arm, base and tool frames, labels, grid, axes, path, waypoints,
/// trace and obstacles.
struct ViewOptions {
  std::array<bool, kViewItemNames.size()> shown{false, true, true, true, true, true, true,
                                                false, true, true, true, true, false};
  CloudStyle cloud_style = CloudStyle::Points;
  float point_size = 2.0f;     ///< px
  float cloud_opacity = 1.0f;  ///< the workspace's points or surface: below 1 the arm shows through
  bool& operator[](ViewItem item) { return shown[static_cast<std::size_t>(item)]; }
  bool operator[](ViewItem item) const { return shown[static_cast<std::size_t>(item)]; }
  bool operator==(const ViewOptions&) const = default;
};

/// The app's plot tabs, each a set of columns (clik_figures.hpp): a lesson's step can name one.
enum class PlotTab { Error, ErrorComponents, Joints, Rates, Manipulability, Clearance };
inline constexpr NameTable<PlotTab, 6> kPlotTabNames{{{{PlotTab::Error, "error"},
                                                       {PlotTab::ErrorComponents, "error x y z"},
                                                       {PlotTab::Joints, "joints"},
                                                       {PlotTab::Rates, "joint rates"},
                                                       {PlotTab::Manipulability, "manipulability"},
                                                       {PlotTab::Clearance, "clearance"}}}};

}  // namespace kinelab
