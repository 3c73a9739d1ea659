// The app's panels: each draws into the current ImGui window and edits AppState, queueing the
// actions that recompute. None throws: problems go to the status line or next to the field.
#pragma once

#include "app_state.hpp"

namespace kinelab {

void robotPanel(AppState& state);
void jogPanel(AppState& state);
void posePanel(AppState& state);
void clikPanel(AppState& state);
void pathPanel(AppState& state);
void workspacePanel(AppState& state);
/// Play/pause, speed and the time scrubber, then the plots on the same time axis.
void transportAndPlots(AppState& state);

}  // namespace kinelab
