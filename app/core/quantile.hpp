// Quantiles of measured times: the frame-time figures of the window, `render --bench`, `render
// --ui --bench` and the page's ?bench, one rule for all of them.
#pragma once

#include <vector>

namespace kinelab {

/// The value at quantile `q` (0..1) of `values` (nearest rank: 0.5 of four values is the third
/// smallest); throws std::invalid_argument for no values or a q outside [0, 1].
double quantile(std::vector<double> values, double q);

}  // namespace kinelab
