// A still of a scene: the document loaded with the request applied, the camera framed, one frame drawn.
#include "scene_still.hpp"

#include <stdexcept>

#include "frame_scene.hpp"

namespace kinelab {

std::pair<std::shared_ptr<const SceneDocument>, ViewState> requestedScene(const RenderRequest& request) {
  SceneDocument document = loadDocument(request.subject, request.urdf);
  ViewState view = initialView(document);
  applyRequest(request, document, view);
  return {std::make_shared<const SceneDocument>(std::move(document)), view};
}

ViewState framedView(const SceneResults& results, ViewState view, int width, int height) {
  if (!results.problems.empty())
    throw std::runtime_error(results.problems.front());  // a picture without a part would mislead
  view.camera = cameraFor(results, view, results.document->display.camera, static_cast<double>(width) / height, height);
  return view;
}

Image drawFrame(const SceneResults& results, const ViewState& view, HeadlessPlatform& platform, Renderer& renderer) {
  platform.beginFrame();
  const FramebufferSize size = platform.framebufferSize();
  renderer.draw(frameScene(results, view), size.width, size.height);
  platform.endFrame();
  return platform.capture();
}

Image sceneStill(const std::shared_ptr<const SceneDocument>& document, const ViewState& view, int width, int height,
                 int msaa) {
  const SceneResults results = computeResults(document, nullptr);
  HeadlessPlatform platform(width, height, msaa);
  Renderer renderer(shaderDirectory());
  return drawFrame(results, framedView(results, view, width, height), platform, renderer);
}

}  // namespace kinelab
