// A lesson as slides: each step's presentation-mode picture as a PNG, with the plot or the
// derivation step it shows as SVG beside it, for a PDF or a slide deck (`kinelab lesson --slides`).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "headless_platform.hpp"

namespace kinelab {

struct SlidesRequest {
  std::string lesson;  ///< a built-in lesson's name or a lesson file
  std::string folder;  ///< where the slides go: a folder that exists
  int width = 1920;
  int height = 1080;
  float ui_scale = 1.0f;
};

/// "NN-title": the step's number (1-based, as many digits as the lesson's last, at least two) and
/// its title in lower-case letters and digits joined by '-' (at most 48 characters), so the files
/// sort in the lesson's order and name what they show. "03-ik-and-its-branches".
std::string slideStem(std::size_t step, std::size_t steps, const std::string& title);

/// Writes every step's slide (STEM.png) into the request's folder, and STEM-plot.svg or
/// STEM-formula.svg where the step shows a plot tab or a derivation step, each written atomically
/// (files of the same names are replaced, others left); gives the paths written, in order. Throws std::runtime_error
/// naming the step when one does not show (its subject does not load, its derivation step does not typeset).
std::vector<std::string> writeLessonSlides(const SlidesRequest& request, HeadlessPlatform& headless);

}  // namespace kinelab
