// The golden-image harness: one headless context and renderer for the whole test program, the
// cases of tests/golden/cases.txt, and the comparison with its thresholds and failure images.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "headless_platform.hpp"
#include "image_comparison.hpp"
#include "render_options.hpp"
#include "renderer.hpp"

namespace kinelab::test {

struct GoldenCase {
  std::string name;
  std::vector<std::string> arguments;  ///< of `kinelab render`, without -o and --size
};
inline void PrintTo(const GoldenCase& c, std::ostream* out) { *out << c.name; }

/// The cases file: "NAME ARGS..." per line, '#' comments. Throws on a malformed line.
std::vector<GoldenCase> readGoldenCases(const std::string& path);

/// Thresholds (Filament's renderdiff / Magnum's CompareImage style). A pixel fails when a channel
/// differs by more than 8/255: llvmpipe is byte-identical run to run on one machine, but a CPU with
/// other vector units may round a shading sum differently by a unit or two, and MSAA edges by a few.
/// The image fails when more than 0.1 % of its pixels fail, or the mean difference exceeds 0.5/255:
/// a real change (the arm moved a degree, a frame vanished) breaks both by far.
struct GoldenThresholds {
  int pixel_bound = 8;
  double failing_fraction = 0.001;
  double mean_bound = 0.5;
};

/// The size every golden is rendered at: the default screenshot's.
inline constexpr int kGoldenWidth = 1280, kGoldenHeight = 720;

/// One context and renderer per GL flavour for every golden test (creating them costs ~0.2 s).
struct GoldenRenderer {
  explicit GoldenRenderer(GlFlavour flavour)
      : platform(kGoldenWidth, kGoldenHeight, 4, flavour), renderer(shaderDirectory(), flavour) {}
  ~GoldenRenderer() { platform.beginFrame(); }  // the renderer frees its GL objects in its own context
  HeadlessPlatform platform;
  Renderer renderer;
  Image render(const std::vector<std::string>& arguments);
};
/// Desktop OpenGL 3.3 core, or OpenGL ES 3.0: the browser's GL (WebGL2) drawn by the same Mesa.
GoldenRenderer& goldenRenderer(GlFlavour flavour = GlFlavour::DesktopCore33);

/// Compares `actual` with the approved image `golden_path`; on failure writes NAME.actual.png,
/// NAME.expected.png and NAME.diff.png into `failure_folder` and says so with the figures. A
/// missing golden fails and writes the actual image.
/// KINELAB_UPDATE_GOLDENS=1: the golden tests write their renders as the new approved images
/// instead of comparing (never in CI: look at the pictures first).
bool goldenUpdateRequested();

::testing::AssertionResult matchesGolden(const Image& actual, const std::string& golden_path, const std::string& name,
                                         const std::string& failure_folder, const GoldenThresholds& thresholds = {});

}  // namespace kinelab::test
