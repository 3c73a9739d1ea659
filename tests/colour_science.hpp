// Colour measures for the palette tests, from their published definitions: WCAG 2's relative
// luminance and contrast ratio, Machado, Oliveira and Fernandes (2009)'s simulation of
// protanopia, deuteranopia and tritanopia (severity 1), and the CIEDE2000 colour difference
// (Sharma, Wu and Dalal 2005) in CIELAB under D65.
#pragma once

#include <Eigen/Core>

namespace kinelab::test {

enum class Vision { Normal, Protanopia, Deuteranopia, Tritanopia };

/// sRGB in [0, 1]; alpha ignored.
double relativeLuminance(const Eigen::Vector3d& srgb);
/// (L1 + 0.05) / (L2 + 0.05), the lighter over the darker: 1 to 21.
double contrastRatio(const Eigen::Vector3d& a, const Eigen::Vector3d& b);
/// The colour as seen with `vision` (sRGB in, sRGB out, clamped).
Eigen::Vector3d simulated(const Eigen::Vector3d& srgb, Vision vision);
/// CIEDE2000 between two CIELAB colours, and between two sRGB colours.
double ciede2000Lab(const Eigen::Vector3d& lab1, const Eigen::Vector3d& lab2);
double ciede2000(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace kinelab::test
