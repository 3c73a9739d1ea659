// Labels and triads, shared by the scene builder and the D-H construction's drawing.
#include "scene_drawing.hpp"

namespace kinelab {

const Colour kAxisColours[3] = {Colour(0.85f, 0.1f, 0.1f, 1), Colour(0.1f, 0.65f, 0.1f, 1),
                                Colour(0.1f, 0.2f, 0.9f, 1)};

void addLabel(Scene& scene, const Eigen::Vector3f& position, const std::string& text, const Colour& colour) {
  for (Label& existing : scene.labels) {
    if ((existing.position - position).norm() < 1e-6f && existing.colour == colour) {
      existing.text += ", " + text;
      return;
    }
  }
  scene.labels.push_back({position, text, colour});
}

void addTriad(Scene& scene, const Eigen::Isometry3d& frame, double length, float width, const std::string& label,
              bool with_label, float fade, const Colour& background) {
  LineSet triad;
  triad.strip = false;
  triad.width_px = width;
  triad.on_top = true;
  const Eigen::Vector3f origin = frame.translation().cast<float>();
  for (int k = 0; k < 3; ++k) {
    triad.points.push_back(origin);
    triad.points.push_back((frame.translation() + length * frame.linear().col(k)).cast<float>());
    const Colour colour = (1.0f - fade) * kAxisColours[k] + fade * background;
    triad.colours.push_back(colour);
    triad.colours.push_back(colour);
  }
  scene.lines.push_back(std::move(triad));
  if (with_label) addLabel(scene, origin, label, Colour(0.1f, 0.1f, 0.1f, 1));
}

}  // namespace kinelab
