// SCARA closed-form IK as formulas: the elbow triangle, both signs of its sine, atan2 throughout.
#include "ik_formulas.hpp"

#include "scara_ik.hpp"
#include "polynomial_text.hpp"

namespace kinelab::symbolic {
namespace {

using F = Formula;

/// sign * (angle - home), written without the zero home or the unit sign.
Formula fromHome(double sign, const Formula& angle, double home) {
  return withSign(sign, std::abs(home) < 1e-12 ? angle : angle - F::number(home));
}

struct ScaraParts {
  Formula c2, s2, q1, q2, q3, q4;
};

/// The joint values in terms of `c2` and `s2` (named or inlined), for one elbow.
ScaraParts scaraValues(const ScaraGeometry& g, const Formula& c2, const Formula& s2) {
  const Formula px = F::symbol("px", "p_{x}"), py = F::symbol("py", "p_{y}");
  const Formula pz = F::symbol("pz", "p_{z}"), phi = F::symbol("phi", "\\phi");
  const Formula a1 = F::number(g.a1), a2 = F::number(g.a2);
  const Formula x = px - F::number(g.axis1.x()), y = py - F::number(g.axis1.y());
  ScaraParts out{c2, s2, {}, {}, {}, {}};
  out.q1 = fromHome(g.sign[0], atan2(y, x) - atan2(a2 * s2, a1 + a2 * c2), g.home1);
  out.q2 = fromHome(g.sign[1], atan2(s2, c2), g.home2);
  out.q3 = withSign(g.sign[2], std::abs(g.z_home) < 1e-12 ? pz : pz - F::number(g.z_home));
  return out;
}

Formula scaraQ4(const ScaraGeometry& g, const Formula& q1, const Formula& q2) {
  const Formula phi = F::symbol("phi", "\\phi");
  const Formula heading = std::abs(g.heading_home) < 1e-12 ? phi : phi - F::number(g.heading_home);
  return withSign(g.sign[3], heading - withSign(g.sign[0], q1) - withSign(g.sign[1], q2));
}

IkFormulas scaraFormulas(const ScaraGeometry& g, const std::vector<std::string>& names) {
  IkFormulas out;
  out.solver = "SCARA: eq. 1.26 with atan2 and both elbows (ERRATA 5)";
  out.targets = {F::symbol("px", "p_{x}"), F::symbol("py", "p_{y}"), F::symbol("pz", "p_{z}"),
                 F::symbol("phi", "\\phi")};
  const Formula x = out.targets[0] - F::number(g.axis1.x()), y = out.targets[1] - F::number(g.axis1.y());
  const Formula a1 = F::number(g.a1), a2 = F::number(g.a2);
  const Formula c2 = (squared(x) + squared(y) - squared(a1) - squared(a2)) / (F::number(2.0) * a1 * a2);
  out.named.push_back({"c2", c2});
  for (const double sign : {-1.0, 1.0}) {
    const Formula root = squareRoot(F::number(1.0) - squared(F::symbol("c2", "c_{2}")));
    const Formula root_inline = squareRoot(F::number(1.0) - squared(c2));
    IkBranchFormulas branch;
    // the elbow's sign as the solver names it, for the robot's own home and axis directions
    const bool q2_negative = g.sign[1] * sign < 0.0 && std::abs(g.home2) < 1e-12;
    branch.name = std::abs(g.home2) < 1e-12
                      ? (q2_negative ? "elbow " + names[1] + " < 0" : "elbow " + names[1] + " > 0")
                      : (sign < 0.0 ? "elbow s2 < 0" : "elbow s2 > 0");
    branch.sine = {"s2", withSign(sign, root)};
    const ScaraParts named = scaraValues(g, F::symbol("c2", "c_{2}"), F::symbol("s2", "s_{2}"));
    const ScaraParts inlined = scaraValues(g, c2, withSign(sign, root_inline));
    const Formula q1 = F::symbol(names[0], latexSymbol(names[0])), q2 = F::symbol(names[1], latexSymbol(names[1]));
    branch.steps = {named.q1, named.q2, named.q3, scaraQ4(g, q1, q2)};
    branch.q = {inlined.q1, inlined.q2, inlined.q3, scaraQ4(g, inlined.q1, inlined.q2)};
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
