// What the page's URL asks for: a scene at a time in a view (`?scene=seed-inverse&t=20&view=top`,
// any of `kinelab render`'s view options as key=value), and the page's own switches for its tests
// and figures (?selftest, ?bench=N, ?report), ?exercise, and a lesson at a step (?lesson=NAME&step=K).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "command_line.hpp"

namespace kinelab {

struct PageRequest {
  /// `kinelab render`'s view options: `scene` is the positional subject, `t` and `view` are short
  /// for --time and --camera, any other key=value is --key value (a bare key, a flag).
  CommandLine view;
  bool self_check = false;          ///< run web/selftest-commands.txt first, printing each result
  long bench_frames = 0;            ///< time this many frames and print the figures (0: none)
  bool report = false;              ///< print the state dump and the items' places after every frame that changed them
  bool exercise = false;            ///< open the robot as an exercise, its D-H table hidden (kinelab gui --exercise)
  std::string lesson;               ///< ?lesson=NAME: a built-in lesson (or one uploaded, by its path), presented
  std::optional<long> lesson_step;  ///< ?step=K: its step, 1-based (none: the first)
};

/// The request in `query` (location.search, decoded: key and value pairs). Throws UsageError for a
/// bench count out of range; the view options are checked by parseViewChoices.
PageRequest parsePageRequest(const std::vector<std::pair<std::string, std::string>>& query);

}  // namespace kinelab
