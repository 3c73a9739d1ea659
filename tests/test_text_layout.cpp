// The 3-D view's text without a GPU: UTF-8 decoding, the glyph atlas baked from the Debian font
// (and the built-in fallback), and label placement that never lets two labels overlap.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <cmath>
#include <random>

#include "font_file.hpp"
#include "glyph_atlas.hpp"
#include "label_layout.hpp"

namespace kinelab {
namespace {

std::string fontOrFail() {
  const std::optional<std::string> font = findFontFile();
  // setup.sh installs fonts-dejavu-core: a machine without it is not set up, and should not pass.
  if (!font) ADD_FAILURE() << fontFallbackNotice();
  return font.value_or("");
}

/// The coverage inside one laid-out glyph's atlas rectangle.
long inkOf(const GlyphAtlas& atlas, const std::string& text, std::vector<std::uint8_t>* bitmap = nullptr) {
  std::vector<GlyphQuad> quads;
  atlas.layout(text, Eigen::Vector2f::Zero(), quads);
  long ink = 0;
  for (const GlyphQuad& q : quads) {
    const auto w = static_cast<float>(atlas.width()), h = static_cast<float>(atlas.height());
    const int x0 = static_cast<int>(std::lround(q.uv_min.x() * w)),
              x1 = static_cast<int>(std::lround(q.uv_max.x() * w));
    const int y0 = static_cast<int>(std::lround(q.uv_min.y() * h)),
              y1 = static_cast<int>(std::lround(q.uv_max.y() * h));
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        const std::uint8_t c = atlas.coverage()[static_cast<std::size_t>(y) * atlas.width() + x];
        ink += c;
        if (bitmap) bitmap->push_back(c);
      }
  }
  return ink;
}

TEST(Utf8, DecodesTheSignsThePanelsPrintAndReplacesMalformedBytes) {
  EXPECT_EQ(decodeUtf8("q1 = 30\xC2\xB0"), U"q1 = 30\u00B0");
  EXPECT_EQ(decodeUtf8("\xCE\xB8\xCF\x86\xCF\x88"), U"\u03B8\u03C6\u03C8");  // θ φ ψ
  EXPECT_EQ(decodeUtf8("\xE2\x88\x92"), U"\u2212");                          // minus sign
  EXPECT_EQ(decodeUtf8("a\xFF"
                       "b"),
            U"a\uFFFDb");                    // not a lead byte
  EXPECT_EQ(decodeUtf8("\xCE"), U"\uFFFD");  // cut short
  EXPECT_EQ(decodeUtf8("\xCE"
                       "A"),
            U"\uFFFD"
            "A");  // a bad continuation is not swallowed
}

TEST(GlyphAtlas, BakesEveryPrintableCharacterOfTheDebianFontWithInk) {
  const GlyphAtlas atlas = GlyphAtlas::fromFontFile(fontOrFail(), 16.0f);
  EXPECT_GE(atlas.lineHeight(), 16.0f);
  EXPECT_LE(atlas.lineHeight(), 22.0f);
  for (char32_t c : atlasCodePoints()) {
    if (c == U' ' || c == U'\u00A0' || c == U'\u00AD') continue;  // space, no-break space, soft hyphen
    EXPECT_GT(inkOf(atlas, encodeUtf8(c)), 0) << "U+" << std::hex << static_cast<unsigned>(c) << " has no ink";
  }
}

// The status line names the first character of a text that would be drawn as '?'.
TEST(GlyphAtlas, TheFirstCharacterItLacksIsFound) {
  EXPECT_EQ(firstMissingGlyph("θ₁ ≤ π/2 → ∂x ‖e‖ …"), std::nullopt);
  EXPECT_EQ(firstMissingGlyph("arm \xD0\x96 \xE4\xB8\xAD"), std::optional<char32_t>(0x0416));  // Ж before 中
  EXPECT_EQ(firstMissingGlyph("a\xFF"
                              "b"),
            std::optional<char32_t>(0xFFFD));  // a malformed byte
  EXPECT_EQ(encodeUtf8(0x0416), "\xD0\x96");
  EXPECT_EQ(encodeUtf8(0x1F600), "\xF0\x9F\x98\x80");
  for (const char32_t c : {U'\u2202', U'\u2248', U'\u2081', U'\u21D2'}) EXPECT_TRUE(atlasHolds(c));
  EXPECT_FALSE(atlasHolds(U'\u4E2D'));
  EXPECT_EQ(decodeUtf8(encodeUtf8(0x1F600)), U"\U0001F600");
  // An overlong '/', a surrogate and a value past U+10FFFF are malformed: one U+FFFD per byte.
  EXPECT_EQ(decodeUtf8("\xC0\xAF"), U"\uFFFD\uFFFD");
  EXPECT_EQ(decodeUtf8("\xED\xA0\x80"), U"\uFFFD\uFFFD\uFFFD");
  EXPECT_EQ(decodeUtf8("\xF4\x90\x80\x80"), U"\uFFFD\uFFFD\uFFFD\uFFFD");
  EXPECT_EQ(firstMissingGlyph("two\nlines\tand a tab"), std::nullopt) << "laid out, not drawn";
}

TEST(GlyphAtlas, ZeroAndThetaAreDifferentGlyphsAndWidthsAddUp) {
  // The bitmap font drew a slashed zero that read as θ ("puma56θ").
  const GlyphAtlas atlas = GlyphAtlas::fromFontFile(fontOrFail(), 16.0f);
  std::vector<std::uint8_t> zero, theta;
  inkOf(atlas, "0", &zero);
  inkOf(atlas, "\xCE\xB8", &theta);
  EXPECT_NE(zero, theta);
  EXPECT_FLOAT_EQ(atlas.textWidth("WWW"), 3.0f * atlas.textWidth("W"));
  EXPECT_GT(atlas.textWidth("W"), atlas.textWidth("i"));  // proportional, not a grid
  // Rasterised at twice the size, text is about twice as wide (hinting moves it by a pixel or so).
  const GlyphAtlas big = GlyphAtlas::fromFontFile(fontOrFail(), 32.0f);
  EXPECT_NEAR(big.textWidth("puma560"), 2.0f * atlas.textWidth("puma560"), 4.0f);
}

TEST(GlyphAtlas, WrapsACaptionAtSpacesToTheWidthGiven) {
  const GlyphAtlas atlas = GlyphAtlas::fromFontFile(fontOrFail(), 16.0f);
  const std::string text = "q1 = 66.02 deg  q2 = -72.54 deg  d3 = 0.7 m  q4 = 0 deg";
  const float limit = atlas.textWidth("q1 = 66.02 deg  q2 = -72.54 deg");
  const std::vector<std::string> lines = atlas.wrap(text, limit);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "q1 = 66.02 deg  q2 = -72.54 deg");  // double spaces inside a line are kept
  EXPECT_EQ(lines[1], "d3 = 0.7 m  q4 = 0 deg");
  EXPECT_EQ(atlas.wrap(text, 1e4f), std::vector<std::string>{text});
  EXPECT_EQ(atlas.wrap("unbreakable", 5.0f), std::vector<std::string>{"unbreakable"});
}

TEST(GlyphAtlas, UnknownCodePointsDrawAsQuestionMarks) {
  const GlyphAtlas atlas = GlyphAtlas::fromFontFile(fontOrFail(), 16.0f);
  EXPECT_FLOAT_EQ(atlas.textWidth("\xE4\xB8\xAD"), atlas.textWidth("?"));  // a CJK character
}

TEST(GlyphAtlas, RefusesAFileThatIsNotAFontAndSizesOutOfRange) {
  const std::string path = (std::filesystem::temp_directory_path() / "kinelab-not-a-font.ttf").string();
  std::ofstream(path) << "this is text, not a font";
  try {
    GlyphAtlas::fromFontFile(path, 16.0f);
    ADD_FAILURE() << "a text file was taken for a font";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_THROW(GlyphAtlas::fromFontFile("/no/such/font.ttf", 16.0f), std::runtime_error);
  EXPECT_THROW(GlyphAtlas::builtIn(0.0f), std::invalid_argument);
  EXPECT_THROW(GlyphAtlas::builtIn(std::nanf("")), std::invalid_argument);
  EXPECT_THROW(GlyphAtlas::fromFontFile(fontOrFail(), 1000.0f), std::invalid_argument);
}

TEST(GlyphAtlas, TheBuiltInFallbackScalesByWholeFactors) {
  const GlyphAtlas small = GlyphAtlas::builtIn(12.0f), large = GlyphAtlas::builtIn(24.0f);
  EXPECT_FLOAT_EQ(large.lineHeight(), 2.0f * small.lineHeight());
  EXPECT_FLOAT_EQ(large.textWidth("tool"), 2.0f * small.textWidth("tool"));
  EXPECT_GT(inkOf(small, "A"), 0);
  EXPECT_FLOAT_EQ(small.textWidth("\xCE\xB8"), small.textWidth("?"));  // ASCII only
}

TEST(FontFile, KinelabFontOverridesAndAnEmptyValueAsksForTheBuiltInFont) {
  const std::string font = fontOrFail();
  setenv("KINELAB_FONT", "", 1);
  EXPECT_FALSE(findFontFile());
  EXPECT_NE(fontFallbackNotice().find("built-in"), std::string::npos);
  setenv("KINELAB_FONT", "/no/such.ttf", 1);
  EXPECT_FALSE(findFontFile());
  EXPECT_NE(fontFallbackNotice().find("/no/such.ttf"), std::string::npos);
  setenv("KINELAB_FONT", font.c_str(), 1);
  EXPECT_EQ(findFontFile(), font);
  EXPECT_EQ(fontFallbackNotice(), "");
  unsetenv("KINELAB_FONT");
}

void expectApartAndOnScreen(const std::vector<PlacedLabel>& placed, const Eigen::Vector2f& viewport,
                            const std::vector<ScreenBox>& obstacles) {
  for (std::size_t i = 0; i < placed.size(); ++i) {
    const ScreenBox& box = placed[i].box;
    EXPECT_TRUE(box.min.x() >= 0 && box.min.y() >= 0 && box.max.x() <= viewport.x() && box.max.y() <= viewport.y())
        << "label " << i;
    for (std::size_t j = 0; j < i; ++j) EXPECT_FALSE(box.overlaps(placed[j].box)) << "labels " << j << " and " << i;
    for (const ScreenBox& obstacle : obstacles)
      EXPECT_FALSE(box.overlaps(obstacle)) << "label " << i << " on an obstacle";
  }
}

TEST(LabelLayout, TheFirstLabelSitsUpAndRightOfItsAnchorWithoutALeader) {
  const auto placed = placeLabels({{100, 100}}, {{40, 18}}, {800, 600}, 4.0f);
  ASSERT_EQ(placed.size(), 1u);
  EXPECT_EQ(placed[0].box.min, Eigen::Vector2f(104, 78));
  EXPECT_FALSE(placed[0].leader);
}

TEST(LabelLayout, LabelsOnOnePointSpreadOutWithLeaders) {
  // "P2" and "tool" printed over each other as "P&ol": now each finds its own place.
  const std::vector<Eigen::Vector2f> anchors(10, Eigen::Vector2f(400, 300));
  const std::vector<Eigen::Vector2f> sizes(10, Eigen::Vector2f(50, 18));
  const auto placed = placeLabels(anchors, sizes, {800, 600}, 4.0f);
  expectApartAndOnScreen(placed, {800, 600}, {});
  int leaders = 0;
  for (const PlacedLabel& p : placed) leaders += p.leader;
  EXPECT_EQ(leaders, 6);  // four fit around the point itself
}

TEST(LabelLayout, AvoidsTheCaptionAndTheViewportEdges) {
  const std::vector<ScreenBox> caption = {{{0, 0}, {300, 80}}};
  const auto placed =
      placeLabels({{150, 60}, {795, 5}, {5, 595}}, {{40, 18}, {40, 18}, {40, 18}}, {800, 600}, 4.0f, caption);
  expectApartAndOnScreen(placed, {800, 600}, caption);
}

TEST(LabelLayout, SeededClustersOfFrameLabelsNeverOverlap) {
  std::mt19937 random(17);
  std::uniform_real_distribution<float> spread(-30.0f, 30.0f), width(16.0f, 70.0f);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Eigen::Vector2f> anchors, sizes;
    const Eigen::Vector2f centre(300.0f + 10.0f * static_cast<float>(trial), 250.0f);
    for (int k = 0; k < 12; ++k) {
      anchors.push_back(centre + Eigen::Vector2f(spread(random), spread(random)));
      sizes.emplace_back(width(random), 18.0f);
    }
    expectApartAndOnScreen(placeLabels(anchors, sizes, {800, 600}, 4.0f), {800, 600}, {});
  }
}

}  // namespace
}  // namespace kinelab
