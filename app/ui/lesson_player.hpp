// Presenting a lesson: opening it, going to a step (each afresh from its subject, with the step's
// view, configuration, construction, derivation step and plot tab), and stepping on and back.
#pragma once

#include <optional>

#include "app_state.hpp"

namespace kinelab {

/// Opens the lesson `name_or_path` at step `step` (0-based, held to the lesson); on failure keeps
/// what was shown and says why in the status line.
void openLesson(AppState& state, const std::string& name_or_path, std::size_t step = 0);

/// Step `k` (held to the lesson) shown afresh: what was tried in the step shown before is gone
/// ("reset step" is the same step again). Says why in the status line when its subject does not load.
void goToStep(AppState& state, std::size_t k);

/// The step `by` steps on (back when negative), within the lesson; none when that is the step shown
/// (the first or last already).
std::optional<std::size_t> stepOn(const LessonRun& run, int by);
/// Goes to stepOn's step, if any.
void stepLesson(AppState& state, int by);

}  // namespace kinelab
