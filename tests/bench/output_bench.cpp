// Writing a lesson's frames: H.264 into one MP4 against a PNG per frame, on the same frames of the
// seed run (1280x720, rendered once through EGL beforehand), in one run. Release builds only:
// build/kinelab-output-bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <filesystem>

#include "frame_scene.hpp"
#include "headless_platform.hpp"
#include "renderer.hpp"
#include "scene_document.hpp"
#include "scene_results.hpp"
#include "video_writer.hpp"

namespace kinelab {
namespace {

constexpr int kWidth = 1280, kHeight = 720, kFrames = 60;

/// 60 frames spread over the default scene's 40 s run, as `render --video` draws them.
const std::vector<Image>& lessonFrames() {
  static const std::vector<Image> frames = [] {
    auto document = std::make_shared<const SceneDocument>(loadDocument(kDefaultScene));
    const SceneResults results = computeResults(document, nullptr);
    HeadlessPlatform platform(kWidth, kHeight, 4);
    Renderer renderer(shaderDirectory());
    ViewState view = initialView(*document);
    view.camera = cameraFor(results, view, document->display.camera, static_cast<double>(kWidth) / kHeight, kHeight);
    std::vector<Image> images;
    for (int k = 0; k < kFrames; ++k) {
      view.time = documentDuration(*document) * k / (kFrames - 1);
      platform.beginFrame();
      renderer.draw(frameScene(results, view), kWidth, kHeight);
      platform.endFrame();
      images.push_back(platform.capture());
    }
    return images;
  }();
  return frames;
}

void BM_WritePngPerFrame(benchmark::State& state) {
  const std::vector<Image>& frames = lessonFrames();
  const std::string path = (std::filesystem::temp_directory_path() / "kinelab-bench-frame.png").string();
  std::size_t k = 0;
  for (auto _ : state) writePng(frames[k++ % frames.size()], path);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_WritePngPerFrame)->Unit(benchmark::kMillisecond);

void BM_EncodeH264PerFrame(benchmark::State& state) {
  const std::vector<Image>& frames = lessonFrames();
  const std::string path = (std::filesystem::temp_directory_path() / "kinelab-bench.mp4").string();
  VideoWriter video(path, kWidth, kHeight, 30);
  std::size_t k = 0;
  for (auto _ : state) video.write(frames[k++ % frames.size()]);
  video.finish();  // the flush and index: outside the timing, a few frames' worth once per video
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EncodeH264PerFrame)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace kinelab

BENCHMARK_MAIN();
