// The 3-D view's colours per theme: contrast by WCAG 2's rules (lines and markers 3:1 against
// the background and both grids, the caption's text 4.5:1 against its panel) and the path,
// trace, waypoints and target apart by a CIEDE2000 of 10 or more, for normal vision and simulated
// protanopia, deuteranopia and tritanopia (Machado et al. 2009).
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "colour_science.hpp"
#include "scene_builder.hpp"

namespace kinelab::test {
namespace {

Eigen::Vector3d rgb(const Colour& c) { return c.head<3>().cast<double>(); }
/// `c` drawn over `under` with its alpha.
Eigen::Vector3d over(const Colour& c, const Eigen::Vector3d& under) {
  return c.w() * rgb(c) + (1.0 - static_cast<double>(c.w())) * under;
}

TEST(Palette, TheColourDifferenceIsSharmasCiede2000) {
  // Sharma, Wu and Dalal (2005), table 1, pairs 1, 7 and 17.
  EXPECT_NEAR(ciede2000Lab({50, 2.6772, -79.7751}, {50, 0, -82.7485}), 2.0425, 1e-4);
  EXPECT_NEAR(ciede2000Lab({50, 0, 0}, {50, -1, 2}), 2.3669, 1e-4);
  EXPECT_NEAR(ciede2000Lab({50, 2.5, 0}, {73, 25, -18}), 27.1492, 1e-4);
  EXPECT_NEAR(contrastRatio({1, 1, 1}, {0, 0, 0}), 21.0, 1e-9);
}

TEST(Palette, EachThemeKeepsItsMarksVisibleAndApartForEveryColourVision) {
  for (const auto& [theme, palette] : {std::pair{"light", ScenePalette::light()}, {"dark", ScenePalette::dark()}}) {
    SCOPED_TRACE(theme);
    const Eigen::Vector3d background = rgb(palette.background);
    const std::map<std::string, Eigen::Vector3d> marks{{"path", rgb(palette.path)},
                                                       {"trace", rgb(palette.trace)},
                                                       {"waypoint", rgb(palette.waypoint)},
                                                       {"target", over(palette.target, background)}};
    std::map<std::string, Eigen::Vector3d> lines = marks;
    lines["infeasible stretch"] = rgb(palette.infeasible);
    for (const auto& [name, colour] : lines)
      for (const auto& [under, behind] : {std::pair{"background", background},
                                          {"minor grid", rgb(palette.grid_minor)},
                                          {"major grid", rgb(palette.grid_major)}})
        EXPECT_GE(contrastRatio(colour, behind), 3.0) << name << " against the " << under;
    EXPECT_GE(contrastRatio(rgb(palette.caption_text), over(palette.caption_panel, background)), 4.5) << "caption";
    EXPECT_GE(ciede2000(rgb(palette.path), rgb(palette.infeasible)), 10.0) << "an infeasible stretch of the path";
    for (const Vision vision : {Vision::Normal, Vision::Protanopia, Vision::Deuteranopia, Vision::Tritanopia})
      for (auto a = marks.begin(); a != marks.end(); ++a)
        for (auto b = std::next(a); b != marks.end(); ++b)
          EXPECT_GE(ciede2000(simulated(a->second, vision), simulated(b->second, vision)), 10.0)
              << a->first << " and " << b->first << ", vision " << static_cast<int>(vision);
  }
}

}  // namespace
}  // namespace kinelab::test
