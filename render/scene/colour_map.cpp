// Colours for data: the scalar ramp and the category colours.
#include "colour_map.hpp"

#include <algorithm>
#include <cmath>

namespace kinelab {

Colour rampColour(float t) {
  // Five stops of viridis; linear in between.
  static const std::array<Eigen::Vector3f, 5> stops{
      Eigen::Vector3f(0.267f, 0.005f, 0.329f), Eigen::Vector3f(0.230f, 0.322f, 0.546f),
      Eigen::Vector3f(0.128f, 0.567f, 0.551f), Eigen::Vector3f(0.369f, 0.789f, 0.383f),
      Eigen::Vector3f(0.993f, 0.906f, 0.144f)};
  const float x = std::clamp(std::isfinite(t) ? t : 0.0f, 0.0f, 1.0f) * 4.0f;
  const int i = std::min(static_cast<int>(x), 3);
  const Eigen::Vector3f c = stops[i] + (x - static_cast<float>(i)) * (stops[i + 1] - stops[i]);
  return {c.x(), c.y(), c.z(), 1.0f};
}

Colour categoryColour(int index) {
  static const std::array<Colour, 8> palette{Colour(0.894f, 0.102f, 0.110f, 1), Colour(0.216f, 0.494f, 0.722f, 1),
                                             Colour(0.302f, 0.686f, 0.290f, 1), Colour(0.596f, 0.306f, 0.639f, 1),
                                             Colour(1.000f, 0.498f, 0.000f, 1), Colour(0.651f, 0.337f, 0.157f, 1),
                                             Colour(0.969f, 0.506f, 0.749f, 1), Colour(0.400f, 0.400f, 0.400f, 1)};
  return palette[static_cast<std::size_t>(std::abs(index)) % palette.size()];
}

std::array<std::uint8_t, 4> toBytes(const Colour& colour) {
  std::array<std::uint8_t, 4> bytes{};
  for (int k = 0; k < 4; ++k)
    bytes[k] = static_cast<std::uint8_t>(std::lround(std::clamp(colour[k], 0.0f, 1.0f) * 255.0f));
  return bytes;
}

}  // namespace kinelab
