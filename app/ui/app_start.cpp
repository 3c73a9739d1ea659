// The app's start on a subject, shared by the window, the stills and the page.
#include "app_start.hpp"

namespace kinelab {

namespace {

void noteViewport(const AppFrame& frame, AppState& state) {
  const FramebufferSize view = frame.viewportPixels(state);
  state.view_aspect = static_cast<double>(view.width) / view.height;
  state.view_height = view.height;
}

}  // namespace

void loadInto(const AppFrame& frame, AppState& state, const std::string& subject) {
  noteViewport(frame, state);
  state.view.caption = state.settings.caption;  // framed for the caption the first frame will draw
  state.view.caption_corner = state.settings.caption_corner;
  loadSubject(state, subject, state.view_aspect);
  if (state.open.document) noteViewport(frame, state);  // now that it is known whether there is a run
}

void applyRequest(const RenderRequest& request, AppState& state) {
  state.presentation = request.presentation;
  if (request.caption) state.settings.caption = *request.caption;
  if (request.caption_corner) state.settings.caption_corner = *request.caption_corner;
  SceneDocument document = *state.open.document;
  applyRequest(request, document, state.view);
  document.stamps.workspace = freshStamp();  // the density or colouring may have changed
  replaceDocument(state, std::make_shared<const SceneDocument>(std::move(document)));
}

}  // namespace kinelab
