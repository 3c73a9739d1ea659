// The app's start on a subject, shared by the window, the stills and the page.
#include "app_start.hpp"

namespace kinelab {

void loadInto(const AppFrame& frame, AppState& state, const std::string& subject) {
  loadSubject(state, subject, frame.viewportAspect(state));
  if (state.open.document)
    state.view_aspect = frame.viewportAspect(state);  // now that it is known whether there is a run
}

void applyRequest(const RenderRequest& request, AppState& state) {
  state.presentation = request.presentation;
  SceneDocument document = *state.open.document;
  applyRequest(request, document, state.view);
  document.stamps.workspace = freshStamp();  // the density or colouring may have changed
  replaceDocument(state, std::make_shared<const SceneDocument>(std::move(document)));
}

}  // namespace kinelab
