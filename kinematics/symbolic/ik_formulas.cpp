// SCARA closed-form IK as formulas: the elbow triangle, both signs of its sine, atan2 throughout.
#include "ik_formulas.hpp"

#include <array>

#include "scara_ik.hpp"
#include "polynomial_text.hpp"

namespace kinelab::symbolic {
namespace {

using F = Formula;

/// sign * (angle - home), written without the zero home or the unit sign.
Formula fromHome(double sign, const Formula& angle, double home) {
  return withSign(sign, std::abs(home) < 1e-12 ? angle : angle - F::number(home));
}

/// The target's symbols and the arm's numbers every formula is written in.
struct ScaraTerms {
  explicit ScaraTerms(const ScaraGeometry& g)
      : px(F::symbol("px", "p_{x}")),
        py(F::symbol("py", "p_{y}")),
        pz(F::symbol("pz", "p_{z}")),
        phi(F::symbol("phi", "\\phi")),
        x(px - F::number(g.axis1.x())),
        y(py - F::number(g.axis1.y())),
        a1(F::number(g.a1)),
        a2(F::number(g.a2)) {}
  Formula px, py, pz, phi;
  Formula x, y;  ///< the target from joint 1's axis, in the base plane
  Formula a1, a2;
};

/// Joints 1 to 3 in terms of `c2` and `s2` (named or inlined), for one elbow.
std::array<Formula, 3> scaraValues(const ScaraGeometry& g, const ScaraTerms& t, const Formula& c2, const Formula& s2) {
  return {fromHome(g.sign[0], atan2(t.y, t.x) - atan2(t.a2 * s2, t.a1 + t.a2 * c2), g.home1),
          fromHome(g.sign[1], atan2(s2, c2), g.home2), fromHome(g.sign[2], t.pz, g.z_home)};
}

/// Joint 4 from the tool angle and joints 1 and 2.
Formula scaraQ4(const ScaraGeometry& g, const ScaraTerms& t, const Formula& q1, const Formula& q2) {
  return withSign(g.sign[3], fromHome(1.0, t.phi, g.heading_home) - withSign(g.sign[0], q1) - withSign(g.sign[1], q2));
}

IkFormulas scaraFormulas(const ScaraGeometry& g, const std::vector<std::string>& names) {
  IkFormulas out;
  out.solver = "SCARA: eq. 1.26 with atan2 and both elbows (ERRATA 5)";
  const ScaraTerms t(g);
  out.targets = {t.px, t.py, t.pz, t.phi};
  const Formula c2 = (squared(t.x) + squared(t.y) - squared(t.a1) - squared(t.a2)) / (F::number(2.0) * t.a1 * t.a2);
  out.named.push_back({"c2", c2});
  const Formula c2_named = F::symbol("c2", "c_{2}"), s2_named = F::symbol("s2", "s_{2}");
  const Formula q1 = F::symbol(names[0], latexSymbol(names[0])), q2 = F::symbol(names[1], latexSymbol(names[1]));
  const std::array<Formula, 3> named = scaraValues(g, t, c2_named, s2_named);
  for (const double sign : {-1.0, 1.0}) {
    IkBranchFormulas branch;
    // the elbow's sign as the solver names it, for the robot's own home and axis directions
    const bool q2_negative = g.sign[1] * sign < 0.0 && std::abs(g.home2) < 1e-12;
    branch.name = std::abs(g.home2) < 1e-12
                      ? (q2_negative ? "elbow " + names[1] + " < 0" : "elbow " + names[1] + " > 0")
                      : (sign < 0.0 ? "elbow s2 < 0" : "elbow s2 > 0");
    branch.sine = {"s2", withSign(sign, squareRoot(F::number(1.0) - squared(c2_named)))};
    const std::array<Formula, 3> inlined =
        scaraValues(g, t, c2, withSign(sign, squareRoot(F::number(1.0) - squared(c2))));
    branch.steps = {named[0], named[1], named[2], scaraQ4(g, t, q1, q2)};
    branch.q = {inlined[0], inlined[1], inlined[2], scaraQ4(g, t, inlined[0], inlined[1])};
    out.branches.push_back(std::move(branch));
  }
  return out;
}

}  // namespace

IkFormulas ikFormulas(const Robot& robot, const std::vector<std::string>& joint_names) {
  std::string why;
  if (const std::optional<ScaraGeometry> g = ScaraGeometry::fromRobot(robot, &why))
    return scaraFormulas(*g, joint_names);
  IkFormulas none;
  none.why_none = "no closed-form IK formulas for " + robot.name() + ": " + why +
                  " (formulas are written for SCARA-shaped arms only; kinelab ik solves spherical-wrist arms in"
                  " closed form, and the others numerically)";
  return none;
}

}  // namespace kinelab::symbolic
