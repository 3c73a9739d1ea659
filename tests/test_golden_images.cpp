// Golden images: every case of tests/golden/cases.txt rendered headless (EGL, llvmpipe) and
// compared with its approved PNG; and checks that the comparison catches a real change.
#include <gtest/gtest.h>

#include <filesystem>

#include "golden_harness.hpp"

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

INSTANTIATE_TEST_SUITE_P(Cases, GoldenImage, ::testing::ValuesIn(readGoldenCases(kGoldenFolder + "/cases.txt")),
                         [](const ::testing::TestParamInfo<GoldenCase>& param) {
                           std::string name = param.param.name;
                           for (char& ch : name)
                             if (ch == '-') ch = '_';
                           return name;
                         });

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
