// Golden images: every case of tests/golden/cases.txt rendered headless (EGL, llvmpipe) and
// compared with its approved PNG; and checks that the comparison catches a real change.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "golden_harness.hpp"
#include "lesson_command.hpp"
#include "lesson_export_command.hpp"
#include "lesson_file.hpp"
#include "plot_command.hpp"

namespace kinelab::test {
namespace {

const std::string kGoldenFolder = KINELAB_GOLDEN_DIR;
const std::string kFailureFolder = KINELAB_GOLDEN_FAILURES;

class GoldenImage : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(GoldenImage, MatchesApprovedPicture) {
  const GoldenCase& c = GetParam();
  const Image actual = goldenRenderer().render(c.arguments);
  if (goldenUpdateRequested()) {
    writePng(actual, kGoldenFolder + "/" + c.name + ".png");
    GTEST_SKIP() << "updated " << kGoldenFolder << "/" << c.name << ".png: look at it before committing";
  }
  EXPECT_TRUE(matchesGolden(actual, kGoldenFolder + "/" + c.name + ".png", c.name, kFailureFolder));
}

std::string testName(const ::testing::TestParamInfo<GoldenCase>& param) {
  std::string name = param.param.name;
  for (char& ch : name)
    if (ch == '-') ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Cases, GoldenImage, ::testing::ValuesIn(readGoldenCases(kGoldenFolder + "/cases.txt")),
                         testName);

/// The same 3-D scenes drawn through OpenGL ES 3.0, the GL that WebGL2 is, by the same Mesa: the
/// browser build's renderer path must draw the approved pictures too. (The app's frames go through
/// ImGui's desktop OpenGL backend here; the browser's own is tested there.)
class GoldenImageOpenGlEs : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(GoldenImageOpenGlEs, MatchesTheDesktopsApprovedPicture) {
  const GoldenCase& c = GetParam();
  const Image actual = goldenRenderer(GlFlavour::Es30).render(c.arguments);
  EXPECT_TRUE(matchesGolden(actual, kGoldenFolder + "/" + c.name + ".png", c.name + "-es", kFailureFolder));
}

std::vector<GoldenCase> sceneCases() {
  std::vector<GoldenCase> scenes;
  for (const GoldenCase& c : readGoldenCases(kGoldenFolder + "/cases.txt"))
    if (std::find(c.arguments.begin(), c.arguments.end(), "--ui") == c.arguments.end()) scenes.push_back(c);
  return scenes;
}

INSTANTIATE_TEST_SUITE_P(Cases, GoldenImageOpenGlEs, ::testing::ValuesIn(sceneCases()), testName);

/// Every printable ASCII character and the signs the panels and captions print, in the 3-D view's
/// font at two sizes (the caption at UI scale 1.5, the labels at scale 2), one label merged.
Image glyphSheet() {
  Scene scene;
  scene.caption = {
      "Glyph sheet: DejaVu Sans from fonts-dejavu-core, caption at 30 px",
      " !\"#$%&'()*+,-./0123456789:;<=>?@ABCDEFGHIJKLMNOPQRSTUVWXYZ", "[\\]^_`abcdefghijklmnopqrstuvwxyz{|}~",
      "\u00B0 \u03B8 \u03C6 \u03C8 \u00B1 \u00B7 \u00B2 \u00B3   q1 = 30\u00B0  \u03C9 = 2\u00B7\u03C0 rad/s  "
      "x\u00B2 + y\u00B3 \u2264 0.5 \u00B1 1e\u22129  puma560"};
  scene.caption_px = 30.0f;
  scene.label_px = 36.0f;
  scene.camera.distance = 2.0;
  for (const char* text : {"P2, tool", "0, 1", "x", "0Oo \u03B8\u03C6\u03C8"})
    scene.labels.push_back({Eigen::Vector3f(0.0f, 0.0f, -0.2f), text, Colour(0.1f, 0.1f, 0.6f, 1.0f)});
  HeadlessPlatform& platform = goldenRenderer().platform;
  platform.beginFrame();
  goldenRenderer().renderer.draw(scene, kGoldenWidth, kGoldenHeight);
  platform.endFrame();
  return platform.capture();
}

TEST(GoldenImage, GlyphSheet) {
  const Image actual = glyphSheet();
  if (goldenUpdateRequested()) {
    writePng(actual, kGoldenFolder + "/glyph-sheet.png");
    GTEST_SKIP() << "updated " << kGoldenFolder << "/glyph-sheet.png: look at it before committing";
  }
  EXPECT_TRUE(matchesGolden(actual, kGoldenFolder + "/glyph-sheet.png", "glyph-sheet", kFailureFolder));
}

/// `kinelab plot ARGS -o FILE` run in-process, its PNG read back.
Image plotStill(const std::string& name, std::vector<std::string> arguments) {
  const std::string path = kFailureFolder + "/" + name + ".plot.png";
  std::filesystem::create_directories(kFailureFolder);
  std::vector<const char*> argv{"kinelab", "plot"};
  for (const std::string& a : arguments) argv.push_back(a.c_str());
  for (const char* a : {"-o", path.c_str()}) argv.push_back(a);
  const CommandLine line = parseCommandLine(static_cast<int>(argv.size()), argv.data(), plotValuedOptions());
  std::ostringstream said;
  runPlot(line, said);
  return readPng(path);
}

/// The plot alone: the error of the seed's singular start on a log axis (decades, the spike, the
/// note that joints left their limits), and the joints on two axes with their limit bands.
TEST(GoldenImage, PlotsAloneLinearAndLog) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> plots{
      {"plot-error-log", {"seed-inverse", "--log"}},
      {"plot-joints", {"seed-inverse-ik-start", "--series", "q1,q2,d3,q4", "--size", "1280x600"}}};
  for (const auto& [name, arguments] : plots) {
    const Image actual = plotStill(name, arguments);
    if (goldenUpdateRequested()) {
      writePng(actual, kGoldenFolder + "/" + name + ".png");
      continue;
    }
    EXPECT_TRUE(matchesGolden(actual, kGoldenFolder + "/" + name + ".png", name, kFailureFolder));
  }
  if (goldenUpdateRequested()) GTEST_SKIP() << "updated the plot goldens: look at them before committing";
}

/// `kinelab lesson LESSON --slides FOLDER ARGS` run in-process (the folder emptied first); the
/// paths it wrote, in order, file names only.
std::vector<std::string> writeSlides(const std::string& lesson, const std::string& folder,
                                     std::vector<std::string> arguments) {
  std::filesystem::remove_all(folder);
  std::vector<const char*> argv{"kinelab", "lesson", lesson.c_str(), "--slides", folder.c_str()};
  for (const std::string& a : arguments) argv.push_back(a.c_str());
  const CommandLine line = parseCommandLine(static_cast<int>(argv.size()), argv.data(), lessonValuedOptions());
  std::ostringstream said;
  runLessonExport(line, said);
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

/// The Puma wrist lesson as slides: a PNG a step (the presentation-mode picture with its caption),
/// named in the lesson's order, each the approved one; an SVG beside the steps that show a
/// derivation step or a plot.
TEST(GoldenImage, LessonSlides) {
  const std::string folder = kFailureFolder + "/slides-puma560-wrist";
  const std::vector<std::string> names = writeSlides("puma560-wrist", folder, {"--size", "960x540"});
  const std::vector<std::string> expected{"01-the-puma-560.png",
                                          "02-the-wrists-axes-meet.png",
                                          "03-row-5-the-wrist-centre.png",
                                          "04-the-wrist-centre-from-the-target-formula.svg",
                                          "04-the-wrist-centre-from-the-target.png",
                                          "05-eight-branches-formula.svg",
                                          "05-eight-branches.png",
                                          "06-the-wrist-singularity.png",
                                          "07-a-line-with-the-tool-held-down-plot.svg",
                                          "07-a-line-with-the-tool-held-down.png"};
  ASSERT_EQ(names, expected);
  for (const std::string& name : names) {
    if (name.ends_with(".svg")) {
      std::ifstream file(folder + "/" + name);
      const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
      EXPECT_TRUE(text.starts_with("<?xml") && text.find("<text") != std::string::npos && text.ends_with("</svg>\n"))
          << name << " is not a complete SVG with text";
      continue;
    }
    const std::string stem = "slide-" + name.substr(0, name.size() - 4);
    const std::string golden = kGoldenFolder + "/slides/" + stem + ".png";
    if (goldenUpdateRequested()) {
      std::filesystem::create_directories(kGoldenFolder + "/slides");
      writePng(readPng(folder + "/" + name), golden);
      continue;
    }
    EXPECT_TRUE(matchesGolden(readPng(folder + "/" + name), golden, stem, kFailureFolder));
  }
  if (goldenUpdateRequested()) GTEST_SKIP() << "updated the slide goldens: look at them before committing";
}

/// Every step of the seed report makes a slide, small: one PNG per step, in order.
TEST(GoldenImage, SeedReportSlidesOnePerStep) {
  const std::string folder = kFailureFolder + "/slides-seed-report";
  const std::vector<std::string> names = writeSlides("seed-report", folder, {"--size", "480x270"});
  const Lesson lesson = loadLesson("seed-report");
  std::vector<std::string> pngs;
  std::copy_if(names.begin(), names.end(), std::back_inserter(pngs),
               [](const std::string& n) { return n.ends_with(".png"); });
  ASSERT_EQ(pngs.size(), lesson.steps.size());
  for (std::size_t k = 0; k < pngs.size(); ++k) {
    EXPECT_EQ(pngs[k].substr(0, 3), (k < 9 ? "0" : "") + std::to_string(k + 1) + "-") << pngs[k];
    const Image slide = readPng(folder + "/" + pngs[k]);
    EXPECT_EQ(slide.width, 480);
    EXPECT_EQ(slide.height, 270);
  }
}

TEST(GoldenHarness, IdenticalRenderPassesAndOneDegreeFails) {
  const std::vector<std::string> pose{"seed-scara", "--q", "35,-70,0.8,60", "--deg", "--show", "link-frames"};
  const std::vector<std::string> moved{"seed-scara", "--q", "36,-70,0.8,60", "--deg", "--show", "link-frames"};
  const Image first = goldenRenderer().render(pose);
  const Image again = goldenRenderer().render(pose);
  const ImageDifference same = compareImages(again, first, 0);
  EXPECT_EQ(same.worst, 0) << "two renders of one scene differ: the software rasteriser is not deterministic here";
  const Image shifted = goldenRenderer().render(moved);
  const ImageDifference d = compareImages(shifted, first, GoldenThresholds{}.pixel_bound);
  EXPECT_GT(d.failingFraction(), GoldenThresholds{}.failing_fraction)
      << "a one-degree change of q1 moved only " << d.failing_pixels << " pixels: the budget would hide it";
  // The harness itself must report it as a failure and write the three images.
  const std::string folder = kFailureFolder + "/self-test";
  const std::string golden = folder + "/first.png";
  std::filesystem::create_directories(folder);
  writePng(first, golden);
  EXPECT_TRUE(matchesGolden(again, golden, "identical", folder));
  const ::testing::AssertionResult result = matchesGolden(shifted, golden, "one-degree", folder);
  EXPECT_FALSE(result);
  EXPECT_TRUE(std::filesystem::exists(folder + "/one-degree.diff.png"));
  EXPECT_TRUE(std::filesystem::exists(folder + "/one-degree.actual.png"));
}

TEST(GoldenHarness, MissingGoldenFailsAndWritesTheActualImage) {
  const std::string folder = kFailureFolder + "/self-test";
  Image tiny;
  tiny.width = tiny.height = 2;
  tiny.rgba.assign(16, 200);
  EXPECT_FALSE(matchesGolden(tiny, folder + "/no-such-golden.png", "missing", folder));
  EXPECT_TRUE(std::filesystem::exists(folder + "/missing.actual.png"));
}

}  // namespace
}  // namespace kinelab::test
