// SCARA closed-form IK as formulas: the elbow triangle, both signs of its sine, atan2 throughout.
#include <array>
#include <cmath>
#include <tuple>

#include "ik_formulas.hpp"
#include "polynomial_text.hpp"
#include "scara_ik.hpp"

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

/// The elbow's sign as the solver names it, for the robot's own home and axis directions: "elbow q2
/// < 0", in text and in LaTeX.
std::pair<std::string, std::string> elbowName(const ScaraGeometry& g, double sign, const std::string& q2) {
  const bool s2_named = std::abs(g.home2) >= 1e-12;  // q2 is not s2's angle: name the sine
  const bool negative = s2_named ? sign < 0.0 : g.sign[1] * sign < 0.0;
  const std::string relation = negative ? " < 0" : " > 0";
  const std::string named = s2_named ? "s2" : q2;
  return {"elbow " + named + relation, "\\text{elbow } " + (s2_named ? "s_{2}" : latexSymbol(q2)) + relation};
}

}  // namespace

namespace detail {

std::optional<IkFormulas> scaraIkFormulas(const Robot& robot, const std::vector<std::string>& names, std::string* why) {
  const std::optional<ScaraGeometry> found = ScaraGeometry::fromRobot(robot, why);
  if (!found) return std::nullopt;
  const ScaraGeometry& g = *found;
  IkFormulas out;
  out.solver = "SCARA: eq. 1.26 with atan2 and both elbows (ERRATA 5)";
  out.q_in_targets = true;
  const ScaraTerms t(g);
  out.targets = {t.px, t.py, t.pz, t.phi};
  const Formula c2 = (squared(t.x) + squared(t.y) - squared(t.a1) - squared(t.a2)) / (F::number(2.0) * t.a1 * t.a2);
  const Formula sigma = F::symbol("sigma", "\\sigma"),
                root = squareRoot(F::number(1.0) - squared(F::symbol("c2", "c_{2}")));
  out.stages.push_back({"the elbow's cosine and sine (eq. 1.26)",
                        {{"c2", "c_{2}", c2}, {"s2", "s_{2}", signTimes(sigma, root)}},
                        "sigma = -1 or +1 picks the elbow; out of reach where |c2| > 1"});
  const Formula q1 = F::symbol(names[0], latexSymbol(names[0])), q2 = F::symbol(names[1], latexSymbol(names[1]));
  const std::array<Formula, 3> named = scaraValues(g, t, F::symbol("c2", "c_{2}"), F::symbol("s2", "s_{2}"));
  IkStage joints{"the joints", {}, ""};
  for (int j = 0; j < 3; ++j) joints.definitions.push_back({names[j], latexSymbol(names[j]), named[j]});
  joints.definitions.push_back({names[3], latexSymbol(names[3]), scaraQ4(g, t, q1, q2)});
  out.stages.push_back(std::move(joints));
  for (const double sign : {-1.0, 1.0}) {
    IkBranchFormulas branch;
    std::tie(branch.name, branch.latex_name) = elbowName(g, sign, names[1]);
    branch.signs = {{"sigma", "\\sigma", F::number(sign)}};
    const std::array<Formula, 3> inlined =
        scaraValues(g, t, c2, withSign(sign, squareRoot(F::number(1.0) - squared(c2))));
    branch.q = {inlined[0], inlined[1], inlined[2], scaraQ4(g, t, inlined[0], inlined[1])};
    out.branches.push_back(std::move(branch));
  }
  return out;
}

}  // namespace detail

}  // namespace kinelab::symbolic
