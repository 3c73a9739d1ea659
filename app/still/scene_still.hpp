// A still of a scene or robot, headless through EGL, without the app's panels: what `kinelab
// render`, the golden-image tests and the Python module's Scene.render draw.
#pragma once

#include <memory>
#include <utility>

#include "headless_platform.hpp"
#include "render_request.hpp"
#include "renderer.hpp"
#include "scene_results.hpp"
#include "view_state.hpp"

namespace kinelab {

/// The request's document and view, loaded and applied (checked before anything is computed).
std::pair<std::shared_ptr<const SceneDocument>, ViewState> requestedScene(const RenderRequest& request);
/// `view` with its camera framed on `results` for a picture of width x height px; throws the
/// results' first problem instead (a picture without a part would mislead).
ViewState framedView(const SceneResults& results, ViewState view, int width, int height);
/// One picture of `results` as `view` shows it, at the platform's size.
Image drawFrame(const SceneResults& results, const ViewState& view, HeadlessPlatform& platform, Renderer& renderer);

/// `document` as `view` shows it, framed, in a picture of width x height px with `msaa` samples per
/// pixel (1, 2 or 4), on a context of its own: its results (CLIK, feasibility, workspace) computed
/// first. Throws EglError when there is no usable EGL, framedView's problem for a missing part.
Image sceneStill(const std::shared_ptr<const SceneDocument>& document, const ViewState& view, int width, int height,
                 int msaa);

}  // namespace kinelab
