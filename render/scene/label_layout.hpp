// Where the 3-D view's labels go on screen so that none covers another, or the caption: each
// takes the first free place from a list of candidates around its anchor, nearest first, and one
// set away from its anchor gets a leader line. Plain geometry, testable without a GPU.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace kinelab {

/// An axis-aligned screen rectangle, pixels, y down.
struct ScreenBox {
  Eigen::Vector2f min, max;
  bool overlaps(const ScreenBox& other) const;
};

struct PlacedLabel {
  ScreenBox box;
  bool leader = false;  ///< set away from its anchor: draw a line from the anchor to the box
};

/// Places labels of the given `sizes` (px) at `anchors` (px) in a viewport of `viewport` px,
/// keeping `gap` px from each other and clear of `obstacles`. Earlier labels win the near places.
/// A label that finds no free place within about five line heights takes the place that overlaps
/// least (so a crowded view degrades, it never loses a label, and no leader crosses the view).
std::vector<PlacedLabel> placeLabels(const std::vector<Eigen::Vector2f>& anchors,
                                     const std::vector<Eigen::Vector2f>& sizes, const Eigen::Vector2f& viewport,
                                     float gap, const std::vector<ScreenBox>& obstacles = {});

}  // namespace kinelab
