// The panels' text size.
#include "ui_font.hpp"

#include <cmath>

namespace kinelab {
namespace {
// The panels' glyph height at scale 1 (DejaVu Sans at 16 px reads like a 12 pt document font).
constexpr float kUiFontPixels = 16.0f;
}  // namespace

float uiFontPixels(float scale) { return std::round(kUiFontPixels * scale); }

}  // namespace kinelab
