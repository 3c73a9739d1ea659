// The typesetter: what the reader reads and refuses, where the layout puts things, and that every
// fragment the derivations write (every preset, every option) is read and laid out.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "derivation_steps.hpp"
#include "math_layout.hpp"
#include "math_reader.hpp"
#include "math_svg.hpp"
#include "robot_library.hpp"

namespace kinelab::typeset {
namespace {

/// Every code point half an em wide: positions are checkable by hand.
FontMetrics halfEmFont() {
  FontMetrics font;
  font.advance = [](std::string_view s) {
    float n = 0;
    for (const char c : s) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80 ? 0.5f : 0.0f;
    return n;
  };
  return font;
}

MathPicture laidOut(const std::string& latex, float px = 20.0f) {
  return layoutMath(readMath(latex), halfEmFont(), px);
}

const GlyphRun& glyph(const MathPicture& p, const std::string& text) {
  for (const GlyphRun& g : p.glyphs)
    if (g.text == text) return g;
  throw std::runtime_error("no glyph run " + text);
}

TEST(MathReader, ReadsScriptsOperatorsAndMatrices) {
  const Node n = readMath("A_{1} = \\begin{bmatrix} \\cos q_{1} & -\\sin q_{1} \\\\ 0 & 1 \\end{bmatrix}");
  ASSERT_EQ(n.children.size(), 3u);
  EXPECT_EQ(n.children[0].kind, NodeKind::Scripts);
  EXPECT_EQ(n.children[0].children[0].text, "A");
  EXPECT_EQ(n.children[0].children[1].children[0].text, "1");
  EXPECT_EQ(n.children[1].kind, NodeKind::Operator);
  const Node& m = n.children[2];
  ASSERT_EQ(m.kind, NodeKind::Matrix);
  EXPECT_EQ(m.text, "[]");
  ASSERT_EQ(m.cells.size(), 2u);
  ASSERT_EQ(m.cells[0].size(), 2u);
  EXPECT_EQ(m.cells[0][1].children[0].text, "−");  // a real minus sign, not a hyphen
  EXPECT_EQ(m.cells[0][1].children[1].kind, NodeKind::Function);
  EXPECT_EQ(readMath("\\theta_{2} + \\alpha").children[2].text, "α");
  EXPECT_EQ(readMath("\\mathrm{shoulder\\_pan\\_joint}").children[0].text, "shoulder_pan_joint");
}

TEST(MathReader, ATrailingRowBreakStartsNoRow) {
  EXPECT_EQ(readMath("\\begin{aligned} a &= 1 \\\\ b &= 2 \\\\ \\end{aligned}").children[0].cells.size(), 2u);
}

TEST(MathReader, RefusesWhatItCannotDrawWithTheColumn) {
  const auto message = [](const std::string& latex) {
    try {
      readMath(latex);
    } catch (const MathSyntaxError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("a + \\foo b").substr(0, 32), "column 5: unknown command \\foo (");
  EXPECT_EQ(message("{a"), "column 3: expected '}'");
  EXPECT_EQ(message("a}"), "column 2: unexpected '}'");
  EXPECT_EQ(message("\\left( a"), "column 9: \\left without \\right");
  EXPECT_EQ(message("\\begin{bmatrix} a \\end{pmatrix}"), "column 19: \\begin{bmatrix} closed by another \\end");
  EXPECT_EQ(message("\\begin{cases} a \\end{cases}").substr(0, 35), "column 1: unknown environment cases");
  EXPECT_EQ(message("a_"), "column 3: _ without a subscript");
  EXPECT_EQ(message("a_1_2"), "column 4: a second subscript");
  EXPECT_EQ(message("\\frac{a}"), "column 9: expected '{'");
  EXPECT_EQ(message(std::string(100, '{') + std::string(100, '}')).substr(0, 40),
            "column 66: groups nested deeper than 64");
  EXPECT_EQ(message(std::string(kMaxMathBytes + 1, 'a')).substr(0, 22), "a formula of 200001 by");
}

TEST(MathReader, ACommandIsNotTakenForAShorterOne) {
  // \rightarrow is not \right, \endgroup-like names not \end.
  EXPECT_EQ(readMath("a \\rightarrow b").children[1].text, "→");
  EXPECT_EQ(readMath("\\left( a \\rightarrow b \\right)").children[0].children[0].children[1].text, "→");
}

TEST(MathReader, DeepOrHugeInputIsRefusedBeforeItExhaustsTheStack) {
  std::string roots;
  for (int k = 0; k < 15000; ++k) roots += "\\sqrt";
  EXPECT_THROW(readMath(roots + "x"), MathSyntaxError);
  std::string dots;
  for (int k = 0; k < 100; ++k) dots += "\\dot";
  EXPECT_THROW(readMath(dots + "x"), MathSyntaxError);
  std::string scripts = "x";
  for (int k = 0; k < 100; ++k) scripts += "^{x";
  EXPECT_THROW(readMath(scripts + std::string(100, '}')), MathSyntaxError);
  std::string wide = "\\begin{matrix}";
  for (std::size_t k = 0; k < kMaxMatrixCells; ++k) wide += "&";
  EXPECT_THROW(readMath(wide + "\\end{matrix}"), MathSyntaxError);
}

TEST(MathLayout, NegativeSpacesAndBadMetricsNeverMakeANegativePicture) {
  EXPECT_GE(laidOut("\\!\\!\\!\\!\\!").width, 0.0f);
  EXPECT_THROW(layoutMath(readMath("x"), FontMetrics{}, 16.0f), std::invalid_argument);
  EXPECT_THROW(layoutMath(readMath("x"), halfEmFont(), std::nanf("")), std::invalid_argument);
}

TEST(MathReader, RandomInputIsReadOrRefusedNeverCrashes) {
  const std::vector<std::string> tokens = {"a",
                                           "1",
                                           ".",
                                           "+",
                                           "-",
                                           "=",
                                           "_",
                                           "^",
                                           "{",
                                           "}",
                                           "(",
                                           ")",
                                           "&",
                                           "\\\\",
                                           "\\frac",
                                           "\\sqrt",
                                           "\\dot",
                                           "\\left(",
                                           "\\right)",
                                           "\\left",
                                           "\\right",
                                           "\\begin{bmatrix}",
                                           "\\end{bmatrix}",
                                           "\\begin{aligned}",
                                           "\\end{aligned}",
                                           "\\theta",
                                           "\\text{x y}",
                                           "\\",
                                           " ",
                                           "\xff",
                                           "θ"};
  std::mt19937 random(7);
  int read = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::string latex;
    const int length = static_cast<int>(random() % 12);
    for (int k = 0; k < length; ++k) latex += tokens[random() % tokens.size()];
    try {
      const MathPicture p = layoutMath(readMath(latex), halfEmFont(), 16.0f);
      ASSERT_TRUE(std::isfinite(p.width) && std::isfinite(p.height)) << latex;
      ++read;
    } catch (const MathSyntaxError&) {
    }
  }
  EXPECT_GT(read, 2000);  // the generator reaches the layout, not only the errors
}

TEST(MathLayout, SpacesBinaryOperatorsButNotSigns) {
  // 20 px: a glyph is 10 px wide and a binary operator has 4/18 em on each side.
  const MathPicture sum = laidOut("a+b"), negative = laidOut("-a");
  EXPECT_NEAR(glyph(sum, "+").top_left.x, 10.0f + 20.0f * 4 / 18, 1e-4);
  EXPECT_NEAR(glyph(sum, "b").top_left.x, 20.0f + 20.0f * 8 / 18, 1e-4);
  EXPECT_NEAR(glyph(negative, "a").top_left.x, 10.0f, 1e-4);  // unary minus: no space
  // cos q has a thin space, cos(q) none.
  EXPECT_NEAR(glyph(laidOut("\\cos q"), "q").top_left.x, 30.0f + 20.0f * 3 / 18, 1e-4);
  EXPECT_NEAR(glyph(laidOut("\\cos(q)"), "(").top_left.x, 30.0f, 1e-4);
}

TEST(MathLayout, ScriptsAreSmallerAndOffTheBaseline) {
  const MathPicture p = laidOut("T_{0}^{3}");
  const GlyphRun &base = glyph(p, "T"), &sub = glyph(p, "0"), &sup = glyph(p, "3");
  EXPECT_FLOAT_EQ(sub.size_px, 14.0f);
  EXPECT_GT(sub.baseline, base.baseline);
  EXPECT_LT(sup.baseline, base.baseline);
  EXPECT_FLOAT_EQ(sub.top_left.x, 10.0f);
  ASSERT_EQ(p.symbols.size(), 1u);
  EXPECT_EQ(p.symbols[0].symbol, "T");
  EXPECT_EQ(p.symbols[0].subscript, "0");
  EXPECT_EQ(p.symbols[0].superscript, "3");
  EXPECT_TRUE(p.symbols[0].box.contains(5.0f, p.baseline - 1.0f));
}

TEST(MathLayout, AFractionPutsItsBarBetweenNumeratorAndDenominator) {
  const MathPicture p = laidOut("x = \\frac{a}{b}");
  ASSERT_EQ(p.rules.size(), 1u);
  const Box& bar = p.rules[0];
  const GlyphRun &a = glyph(p, "a"), &b = glyph(p, "b");
  EXPECT_LT(a.baseline, bar.y0);
  EXPECT_GT(b.top_left.y, bar.y1);
  EXPECT_NEAR(a.top_left.x, b.top_left.x, 1e-4);  // centred over each other
  EXPECT_LT(bar.y1, glyph(p, "x").baseline);      // on the axis, above the baseline
}

TEST(MathLayout, AMatrixAlignsItsColumnsAndGrowsItsBrackets) {
  const MathPicture p = laidOut("\\begin{bmatrix} 1 & 22 \\\\ 333 & 4 \\\\ 5 & 6 \\end{bmatrix}");
  const GlyphRun &a = glyph(p, "1"), &ccc = glyph(p, "333"), &bb = glyph(p, "22"), &d = glyph(p, "4");
  EXPECT_NEAR(a.top_left.x + 5.0f, ccc.top_left.x + 15.0f, 1e-4);  // centred in the column
  EXPECT_NEAR(bb.top_left.x + 10.0f, d.top_left.x + 5.0f, 1e-4);
  EXPECT_GT(ccc.baseline, a.baseline);
  EXPECT_NEAR(a.baseline, bb.baseline, 1e-4);
  ASSERT_EQ(p.strokes.size(), 2u);  // [ and ], drawn to the matrix's height
  for (const Stroke& s : p.strokes) {
    EXPECT_LT(s.points.front().y, a.top_left.y);
    EXPECT_GT(s.points.back().y, glyph(p, "5").baseline);
  }
  EXPECT_LT(p.strokes[0].points[1].x, a.top_left.x);
  EXPECT_GT(p.strokes[1].points[1].x, d.top_left.x + 5.0f);
}

TEST(MathLayout, AlignedColumnsMeetAtTheirEqualsSigns) {
  const MathPicture p = laidOut("\\begin{aligned} \\text{aaa} &= 1 \\\\ b &= 22 \\end{aligned}");
  std::vector<const GlyphRun*> equals;
  for (const GlyphRun& g : p.glyphs)
    if (g.text == "=") equals.push_back(&g);
  ASSERT_EQ(equals.size(), 2u);
  EXPECT_NEAR(equals[0]->top_left.x, equals[1]->top_left.x, 1e-4);
  EXPECT_NEAR(glyph(p, "aaa").top_left.x + 30.0f, glyph(p, "b").top_left.x + 10.0f, 1e-4);  // right aligned
  // As wide as its widest line: no gap after the last column.
  EXPECT_NEAR(p.width, 30.0f + 20.0f * 5 / 18 * 2 + 10.0f + 20.0f, 1e-3);
}

TEST(MathSvg, WritesTextByItsBaselineAndEscapesIt) {
  const std::string svg = toSvg(laidOut("\\text{a<b} + \\theta_{1}"));
  EXPECT_NE(svg.find(">a&lt;b</text>"), std::string::npos) << svg;
  EXPECT_NE(svg.find(">θ</text>"), std::string::npos);
  EXPECT_NE(svg.find("font-size=\"12.0268\""), std::string::npos);  // the subscript's 14 px: 12 px em
  EXPECT_EQ(svg.rfind("</svg>\n"), svg.size() - 7);
}

// Every fragment the derivations write, for every preset and every description, is read and laid
// out: the reader covers the notation's whole LaTeX.
TEST(MathReader, ReadsEveryDerivationFragment) {
  const DerivationParts all{true, true, true, true};
  std::vector<std::string> robots = presetNames();
  for (const char* urdf : {"ur5-like.urdf", "panda.urdf", "seed-scara.urdf"})
    robots.push_back(std::string(KINELAB_TEST_DATA) + "/" + urdf);
  for (const std::string& name : robots) {
    const Robot robot = loadRobot(name);
    for (const auto& request : {symbolic::DerivationRequest{}, symbolic::DerivationRequest{}.keepingAll()}) {
      symbolic::DerivationRequest r = request;
      r.analytical = r.ik = true;
      const bool panda = name.find("panda") != std::string::npos;
      r.determinant = !panda;             // no square block anyway
      if (panda && r.keep_all) continue;  // seconds; its fragments are of the same kinds
      for (const DerivationStep& step : derivationSteps(all, symbolic::derive(robot, r))) {
        SCOPED_TRACE(name + ": " + step.title);
        const MathPicture p = layoutMath(readMath(step.latex), halfEmFont(), 16.0f);
        EXPECT_GT(p.width, 0.0f);
        EXPECT_TRUE(std::isfinite(p.width) && std::isfinite(p.height));
      }
    }
  }
}

}  // namespace
}  // namespace kinelab::typeset
