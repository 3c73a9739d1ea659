// How the scene is being looked at: the camera, the shown moment and playback, the jog pose, and
// the picture's own view items. Never part of a document (no undo, nothing recomputed when it
// changes); a saved scene's display section takes the picture items from here.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <optional>

#include "description_conversion.hpp"
#include "scene_results.hpp"
#include "camera.hpp"

namespace kinelab {

struct ViewState {
  Camera camera;
  double time = 0.0;  ///< s, the shown moment of the run
  bool playing = false;
  double speed = 1.0;    ///< run seconds per wall second
  bool jogging = false;  ///< the arm shows `pose`, not the run (always so without a run)
  Eigen::VectorXd pose;  ///< the jog pose, in the joints' units (rad, m)
  /// The Cartesian jog's target, drawn as a ghost frame while jogging (none after a joint slider moves).
  std::optional<Eigen::Isometry3d> target;
  /// The picture's own items (frames, labels, grid, path, trace, ...), point size and opacity:
  /// toggled here, no undo step and no recompute. Its computed items (isComputedItem) and cloud
  /// style are the document's and are not read from here (drawnOptions).
  ViewOptions picture;
  float text_scale = 1.0f;   ///< the 3-D view's text size over its size at UI scale 1 (the app's UI scale)
  float pixel_scale = 1.0f;  ///< device pixels per point: the screen's content scale (Scene::pixel_scale)
  bool dark = false;         ///< the dark theme's surroundings (background, grid, caption)
  CaptionStyle caption = CaptionStyle::Full;  ///< stills say everything; the app starts compact (its settings)
  CaptionCorner caption_corner = CaptionCorner::TopLeft;
  /// The joint the Derivation pane's mouse is on, drawn lit (its axis, and the frames its
  /// transform joins where they are the robot's own).
  std::optional<JointHighlight> highlight;
  /// The D-H construction's step drawn over the arm (the Robot panel's), in a convention.
  struct Construction {
    int step = 1;  ///< the row, 1..n
    DhConvention convention = DhConvention::Standard;
    DhSignRule rule = DhSignRule::PositiveA;  ///< for a table derived by common normals: the Robot panel's
    bool both = false;                        ///< both conventions' frames side by side instead of one row
    bool operator==(const Construction&) const = default;
  };
  std::optional<Construction> construction;
  /// A student's table, checked and wrong: its frames drawn as ghosts over the arm from the first
  /// one that differs (0: the base).
  struct Ghost {
    std::shared_ptr<const Robot> table;
    int from = 0;
    bool operator==(const Ghost&) const = default;
  };
  std::optional<Ghost> ghost;
  /// An exercise hides the answer: a D-H robot's link frames (its table drawn) are not drawn,
  /// whatever the picture's items say.
  bool answer_hidden = false;
  /// The share of the view's height a panel keeps at its bottom (a lesson's bar): framing leaves
  /// the content above it.
  double reserved_bottom = 0.0;
};

/// The view a newly loaded document opens with: its display time and view items, its rest
/// configuration, jogging when it has no path. The camera is framed once its results are in (cameraFor).
ViewState initialView(const SceneDocument& document);

/// The arm's configuration shown: the run's row at the view's time, or the jog pose.
Eigen::VectorXd shownConfiguration(const SceneResults& results, const ViewState& view);

}  // namespace kinelab
