// Drawing primitives the scene's parts share: labels that merge where they coincide, frame triads.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "scene.hpp"

namespace kinelab {

/// x red, y green, z blue.
extern const Colour kAxisColours[3];

/// A label, or its text added to one of the same colour at the same point: frames that coincide
/// (a SCARA's 3, 4 and tool) read "3, 4, tool", and a closed circle's ends "P0, P1".
void addLabel(Scene& scene, const Eigen::Vector3f& position, const std::string& text, const Colour& colour);

/// A frame's triad; `fade` in [0, 1] mixes its colours toward the background (a ghost frame).
void addTriad(Scene& scene, const Eigen::Isometry3d& frame, double length, float width, const std::string& label,
              bool with_label, float fade = 0.0f, const Colour& background = Colour(1, 1, 1, 1));

}  // namespace kinelab
