// Making a lesson in the app: the view as it is becomes a step of the lesson being made (its
// subject, configuration, camera, view items, time, caption, derivation step, construction and
// plot tab); its steps are moved and deleted; it is saved as a lesson file, checked by reading it
// back, and presented from there. The lesson being made is kept across loads: each step may show
// another subject.
#pragma once

#include "app_state.hpp"

namespace kinelab {

/// The step the view shows now, titled `title`, with `caption` (text with $...$ maths). Its camera
/// keeps the view's kind, projection and angles; the distance is left to the framing, so that the
/// step frames on any screen. Throws std::invalid_argument naming why the view cannot be a step:
/// an empty or multi-line title, a caption whose maths does not read, a document edited since it
/// was loaded (a step shows its subject's file as it is), a URDF read with --tip or package
/// folders (a lesson names the file alone), a configuration outside the joint limits.
LessonStep stepOfView(const AppState& state, const std::string& title, const std::string& caption);

/// The view added as the last step of the lesson being made; says what it did, or why not, in the
/// status line.
void addStepHere(AppState& state);
/// Step `k` of the lesson being made moved `by` places (held within the lesson).
void moveDraftStep(AppState& state, std::size_t k, int by);
/// Step `k` of the lesson being made deleted.
void deleteDraftStep(AppState& state, std::size_t k);
/// The lesson being made written to its file (the export folder's when none is given) all or
/// nothing, once it reads back; says where, or why not, in the status line. True when written.
bool saveDraftLesson(AppState& state);
/// The lesson presented copied into the lesson being made, to edit and save as another file.
void editPresentedLesson(AppState& state);

}  // namespace kinelab
