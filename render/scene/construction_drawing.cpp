// The construction's picture. Standard row k: d along z_(k-1) from O_(k-1) to the normal's foot,
// theta about z_(k-1) there from x_(k-1) to x_k, a along x_k to O_k, alpha about x_k at O_k from
// z_(k-1) to z_k. Modified row k: a along x_(k-1) from O_(k-1), alpha about x_(k-1) at its end,
// theta about z_k there, d along z_k to O_k.
#include "construction_drawing.hpp"

#include <cmath>

#include "angles.hpp"
#include "scene_builder.hpp"
#include "scene_drawing.hpp"
#include "value_text.hpp"

namespace kinelab {
namespace {

const Colour kBeforeAxis{0.15f, 0.35f, 0.85f, 1.0f};  // z_(k-1): blue, as a z axis
const Colour kAfterAxis{0.0f, 0.6f, 0.6f, 1.0f};      // z_k: teal, told apart from z_(k-1)
const Colour kNormal = scene_colours::kHighlight;     // a: magenta, as a lit joint
const Colour kRun{0.9f, 0.45f, 0.0f, 1.0f};           // d: orange
const Colour kTurn{0.45f, 0.15f, 0.6f, 1.0f};         // theta and alpha: purple

void addSegment(Scene& scene, const Eigen::Vector3d& from, const Eigen::Vector3d& to, const Colour& colour,
                float width) {
  LineSet line;
  line.strip = false;
  line.width_px = width;
  line.on_top = true;
  line.points = {from.cast<float>(), to.cast<float>()};
  line.colours = {colour, colour};
  scene.lines.push_back(std::move(line));
}

/// The turn by `angle` about `axis` at `centre`, from `start` (unit, across the axis), as an arc;
/// returns where its middle is, for the label.
Eigen::Vector3d addArc(Scene& scene, const Eigen::Vector3d& centre, const Eigen::Vector3d& axis,
                       const Eigen::Vector3d& start, double angle, double radius) {
  constexpr int kSegments = 32;
  LineSet arc;
  arc.width_px = 3.0f;
  arc.on_top = true;
  arc.colours = {kTurn};
  for (int i = 0; i <= kSegments; ++i) {
    const double t = angle * i / kSegments;
    arc.points.push_back((centre + radius * (Eigen::AngleAxisd(t, axis) * start)).cast<float>());
  }
  scene.lines.push_back(std::move(arc));
  return centre + 1.25 * radius * (Eigen::AngleAxisd(0.5 * angle, axis) * start);
}

}  // namespace

void addConstructionStep(Scene& scene, const DhConstructionStep& s, DhConvention convention, double scale) {
  const bool standard = convention == DhConvention::Standard;
  const std::string k = std::to_string(s.row), link = std::to_string(standard ? s.row : s.row - 1);
  const Eigen::Vector3d z_before = s.before.linear().col(2), z_after = s.after.linear().col(2);
  const double reach = 0.5 * scale;
  addSegment(scene, s.before.translation() - reach * z_before, s.before.translation() + reach * z_before, kBeforeAxis,
             3.0f);
  addSegment(scene, s.after.translation() - reach * z_after, s.after.translation() + reach * z_after, kAfterAxis, 3.0f);
  addLabel(scene, (s.before.translation() + reach * z_before).cast<float>(), "z" + std::to_string(s.row - 1),
           kBeforeAxis);
  addLabel(scene, (s.after.translation() + reach * z_after).cast<float>(), "z" + k, kAfterAxis);
  addSegment(scene, s.normal_from, s.normal_to, kNormal, 5.0f);
  addLabel(scene, (0.5 * (s.normal_from + s.normal_to)).cast<float>(),
           "a" + link + " = " + valueText(s.values.a) + " m", kNormal);
  addSegment(scene, s.d_from, s.d_to, kRun, 5.0f);
  addLabel(scene, (0.5 * (s.d_from + s.d_to)).cast<float>(), "d" + k + " = " + valueText(s.values.d) + " m", kRun);
  const double radius = 0.08 * scale;
  const Eigen::Vector3d x_before = s.before.linear().col(0), x_after = s.after.linear().col(0);
  // theta turns x_(k-1) onto x_k about the z axis d runs along; alpha turns z_(k-1) onto z_k about the normal's x
  const Eigen::Vector3d theta_axis = standard ? z_before : z_after, alpha_axis = standard ? x_after : x_before;
  const Eigen::Vector3d theta_at = standard ? s.normal_from : s.d_from, alpha_at = s.normal_to;
  const Eigen::Vector3d theta_label = addArc(scene, theta_at, theta_axis, x_before, wrapToPi(s.values.theta), radius);
  addLabel(scene, theta_label.cast<float>(), "θ" + k + " = " + degreesText(s.values.theta), kTurn);
  const Eigen::Vector3d alpha_label = addArc(scene, alpha_at, alpha_axis, z_before, wrapToPi(s.values.alpha), radius);
  addLabel(scene, alpha_label.cast<float>(), "α" + link + " = " + degreesText(s.values.alpha), kTurn);
  const double triad = 0.15 * scale;
  addTriad(scene, s.before, triad, 4.0f, std::to_string(s.row - 1), true);
  addTriad(scene, s.after, triad, 4.0f, k, true);
}

}  // namespace kinelab
