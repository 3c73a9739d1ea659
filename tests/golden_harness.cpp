// Rendering golden cases and comparing them with the approved pictures.
#include "golden_harness.hpp"

#include <algorithm>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "command_line.hpp"
#include "gui.hpp"
#include "render_command.hpp"
#include "scene_still.hpp"

namespace kinelab::test {

std::vector<GoldenCase> readGoldenCases(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<GoldenCase> cases;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    GoldenCase c;
    words >> c.name;
    for (std::string word; words >> word;) c.arguments.push_back(word);
    if (c.arguments.empty())
      throw std::runtime_error(path + ":" + std::to_string(number) + ": a name and render arguments");
    cases.push_back(std::move(c));
  }
  return cases;
}

namespace {

/// One picture of the request at its time, as `kinelab render` draws it, with this context and renderer.
Image renderStill(const RenderRequest& request, HeadlessPlatform& platform, Renderer& renderer) {
  if (request.ui) return renderUiStill(request, platform, request.ui_scale);
  const auto [document, view] = requestedScene(request);
  const SceneResults results = computeResults(document, nullptr);
  const FramebufferSize size = platform.framebufferSize();
  return drawFrame(results, framedView(results, view, size.width, size.height), platform, renderer);
}

}  // namespace

Image GoldenRenderer::render(const std::vector<std::string>& arguments) {
  std::vector<const char*> argv{"kinelab", "render"};
  for (const std::string& a : arguments) argv.push_back(a.c_str());
  // The app's frame may name its own size (the classroom sizes); every other golden is 1280x720.
  if (std::find(arguments.begin(), arguments.end(), "--size") == arguments.end())
    for (const char* a : {"--size", "1280x720"}) argv.push_back(a);
  for (const char* a : {"-o", "golden.png"}) argv.push_back(a);
  const CommandLine line = parseCommandLine(static_cast<int>(argv.size()), argv.data(), renderValuedOptions());
  return renderStill(parseRenderRequest(line), platform, renderer);
}

GoldenRenderer& goldenRenderer(GlFlavour flavour) {
  if (flavour == GlFlavour::Es30) {
    static GoldenRenderer es(GlFlavour::Es30);
    return es;
  }
  static GoldenRenderer desktop(GlFlavour::DesktopCore33);
  return desktop;
}

bool goldenUpdateRequested() {
  const char* update = std::getenv("KINELAB_UPDATE_GOLDENS");
  return update && std::string(update) == "1";
}

::testing::AssertionResult matchesGolden(const Image& actual, const std::string& golden_path, const std::string& name,
                                         const std::string& failure_folder, const GoldenThresholds& thresholds) {
  std::filesystem::create_directories(failure_folder);
  const std::string stem = (std::filesystem::path(failure_folder) / name).string();
  if (!std::filesystem::exists(golden_path)) {
    writePng(actual, stem + ".actual.png");
    return ::testing::AssertionFailure() << "no golden image " << golden_path << "; wrote " << stem
                                         << ".actual.png (look at it, then see tests/golden/README.md)";
  }
  const Image expected = readPng(golden_path);
  const ImageDifference d = compareImages(actual, expected, thresholds.pixel_bound);
  std::ostringstream figures;
  figures << name << ": " << d.failing_pixels << " of " << d.pixels << " pixels differ by more than "
          << thresholds.pixel_bound << "/255 (" << 100.0 * d.failingFraction() << " %, budget "
          << 100.0 * thresholds.failing_fraction << " %), worst " << d.worst << "/255 at (" << d.worst_x << ", "
          << d.worst_y << "), mean " << d.mean << "/255 (bound " << thresholds.mean_bound << ")";
  if (!d.same_size) {
    writePng(actual, stem + ".actual.png");
    return ::testing::AssertionFailure() << name << ": size " << actual.width << "x" << actual.height
                                         << " but the golden is " << expected.width << "x" << expected.height
                                         << "; wrote " << stem << ".actual.png";
  }
  if (d.failingFraction() <= thresholds.failing_fraction && d.mean <= thresholds.mean_bound)
    return ::testing::AssertionSuccess() << figures.str();
  writePng(actual, stem + ".actual.png");
  writePng(expected, stem + ".expected.png");
  writePng(differenceImage(actual, expected, 16), stem + ".diff.png");
  return ::testing::AssertionFailure() << figures.str() << "\nwrote " << stem << ".{actual,expected,diff}.png";
}

}  // namespace kinelab::test
