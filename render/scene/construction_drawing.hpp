// One step of the D-H construction drawn into the scene: the two z axes long, their common normal,
// d's run along its axis, theta's and alpha's turns as arcs, frames k-1 and k, each with its value.
#pragma once

#include "dh_construction.hpp"
#include "scene.hpp"

namespace kinelab {

/// Draws `step` of a table in `convention`; `scale` is the arm's size (m), which sets the lengths
/// of the axes and the radii of the arcs.
void addConstructionStep(Scene& scene, const DhConstructionStep& step, DhConvention convention, double scale);

}  // namespace kinelab
