// An ImGui draw list of its own, painted headless into an Image: the plot and formula exports,
// which no tooltip, window or cursor of the frame can get into.
#pragma once

#include <imgui.h>

#include <functional>

#include "image.hpp"

namespace kinelab {

/// `paint` into a list of its own on a white `width` x `height` offscreen target in the current GL
/// context, with the current ImGui context's fonts (their texture must be uploaded).
Image drawOffscreen(int width, int height, const std::function<void(ImDrawList&)>& paint);

}  // namespace kinelab
