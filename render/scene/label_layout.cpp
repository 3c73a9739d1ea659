// Greedy label placement: candidates in rings around the anchor, the first free one wins.
#include "label_layout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kinelab {
namespace {

constexpr int kRings =
    5;  // rings of candidates, each a line height further out (a leader longer than that crosses the view)
constexpr int kDirections = 8;  // candidates per ring

float overlapArea(const ScreenBox& a, const ScreenBox& b) {
  const Eigen::Vector2f lo = a.min.cwiseMax(b.min), hi = a.max.cwiseMin(b.max);
  return std::max(0.0f, hi.x() - lo.x()) * std::max(0.0f, hi.y() - lo.y());
}

/// The candidate boxes for one label, nearest first: the four corners touching the anchor (up-right
/// first, where the old labels sat), then rings of eight directions further out.
std::vector<ScreenBox> candidates(const Eigen::Vector2f& anchor, const Eigen::Vector2f& size, float gap) {
  std::vector<ScreenBox> boxes;
  auto boxAt = [&](const Eigen::Vector2f& top_left) { boxes.push_back({top_left, top_left + size}); };
  boxAt(anchor + Eigen::Vector2f(gap, -gap - size.y()));
  boxAt(anchor + Eigen::Vector2f(gap, gap));
  boxAt(anchor + Eigen::Vector2f(-gap - size.x(), -gap - size.y()));
  boxAt(anchor + Eigen::Vector2f(-gap - size.x(), gap));
  for (int ring = 1; ring <= kRings; ++ring) {
    const float reach = gap + static_cast<float>(ring) * (size.y() + gap);
    for (int k = 0; k < kDirections; ++k) {
      const float angle =
          -static_cast<float>(M_PI) / 4.0f + static_cast<float>(k) * 2.0f * static_cast<float>(M_PI) / kDirections;
      const Eigen::Vector2f direction(std::cos(angle), std::sin(angle));
      // The box's corner or edge nearest the anchor sits on the ring.
      const Eigen::Vector2f centre = anchor + reach * direction + 0.5f * size.cwiseProduct(direction.cwiseSign());
      boxAt(centre - 0.5f * size);
    }
  }
  return boxes;
}

}  // namespace

bool ScreenBox::overlaps(const ScreenBox& other) const {
  return min.x() < other.max.x() && other.min.x() < max.x() && min.y() < other.max.y() && other.min.y() < max.y();
}

std::vector<PlacedLabel> placeLabels(const std::vector<Eigen::Vector2f>& anchors,
                                     const std::vector<Eigen::Vector2f>& sizes, const Eigen::Vector2f& viewport,
                                     float gap, const std::vector<ScreenBox>& obstacles) {
  std::vector<ScreenBox> taken = obstacles;
  std::vector<PlacedLabel> placed;
  const ScreenBox screen{Eigen::Vector2f::Zero(), viewport};
  for (std::size_t i = 0; i < anchors.size() && i < sizes.size(); ++i) {
    const std::vector<ScreenBox> boxes = candidates(anchors[i], sizes[i], gap);
    // Each candidate grown by the gap, so that placed labels keep apart.
    auto cost = [&](const ScreenBox& box) {
      const ScreenBox padded{box.min - Eigen::Vector2f::Constant(gap / 2),
                             box.max + Eigen::Vector2f::Constant(gap / 2)};
      float area = 0.0f;
      for (const ScreenBox& other : taken) area += overlapArea(padded, other);
      const float inside = overlapArea(box, screen);
      return area + (sizes[i].prod() - inside);  // the part off screen counts as covered
    };
    std::size_t best = 0;
    float best_cost = std::numeric_limits<float>::infinity();
    for (std::size_t k = 0; k < boxes.size() && best_cost > 0.0f; ++k) {
      const float c = cost(boxes[k]);
      if (c < best_cost) best = k, best_cost = c;
    }
    taken.push_back(
        {boxes[best].min - Eigen::Vector2f::Constant(gap / 2), boxes[best].max + Eigen::Vector2f::Constant(gap / 2)});
    placed.push_back({boxes[best], best >= 4});
  }
  return placed;
}

}  // namespace kinelab
