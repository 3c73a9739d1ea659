// Starting the app on a subject, in a window, a headless still or the page: the subject loaded with
// its camera framed for the frame's 3-D view, and a render request's choices (time, camera, view
// items, q) applied over it.
#pragma once

#include <string>

#include "app_frame.hpp"
#include "render_request.hpp"

namespace kinelab {

/// Loads `subject`, its camera framed for the 3-D view it will have (with a plot pane or without).
/// On failure the state has no document and its status says why.
void loadInto(const AppFrame& frame, AppState& state, const std::string& subject);

/// The request's choices over the loaded document and view; the edited document is committed
/// (and its results asked for) like any edit, without an undo step. Throws UsageError as
/// applyRequest(request, document, view) does.
void applyRequest(const RenderRequest& request, AppState& state);

}  // namespace kinelab
