// Colours for data: a perceptually ordered ramp for scalars (height, manipulability) and distinct
// colours for categories (which joint is nearest its limit), readable on a projector.
#pragma once

#include <array>
#include <cstdint>

#include "scene.hpp"

namespace kinelab {

/// t in [0, 1] (clamped; NaN as 0) to a purple - blue - teal - green - yellow ramp: five stops of
/// matplotlib's viridis, linear in between.
Colour rampColour(float t);
/// A distinct colour per category index (cycles after eight).
Colour categoryColour(int index);
std::array<std::uint8_t, 4> toBytes(const Colour& colour);

}  // namespace kinelab
