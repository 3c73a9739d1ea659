// Spherical-wrist closed-form IK as formulas: the wrist centre, then the Paden-Kahan subproblems
// the solver in spherical_wrist_ik.cpp solves numerically, written with the arm's axes at q = 0.
// Each formula mirrors a step of that solver, so that the two give the same eight branches.
#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "formula_vector.hpp"
#include "ik_formulas.hpp"
#include "polynomial_text.hpp"
#include "spherical_wrist_ik.hpp"

namespace kinelab::symbolic {
namespace {

using F = Formula;

/// The target, the branch's signs and the joints, as the formulas name them.
struct WristTerms {
  WristTerms(const SphericalWristGeometry& geometry, const std::vector<std::string>& names) : g(geometry) {
    p = {F::symbol("px", "p_{x}"), F::symbol("py", "p_{y}"), F::symbol("pz", "p_{z}")};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const std::string index = std::to_string(i + 1) + std::to_string(j + 1);
        R[i][j] = F::symbol("r" + index, "r_{" + index + "}");
      }
    for (int j = 0; j < 6; ++j) q[j] = F::symbol(names[j], latexSymbol(names[j]));
  }
  /// R n for a vector of numbers n: the target's rotation applied to it.
  FormulaVector turned(const Eigen::Vector3d& n) const { return {dot(n, R[0]), dot(n, R[1]), dot(n, R[2])}; }
  /// p + R n: a point fixed in the tool, at n in the tool frame, as the target places it.
  FormulaVector placed(const Eigen::Vector3d& n) const {
    FormulaVector out;
    for (int i = 0; i < 3; ++i)
      out[i] = combination({{1.0, p[i]}, {n.x(), R[i][0]}, {n.y(), R[i][1]}, {n.z(), R[i][2]}});
    return out;
  }
  const Eigen::Vector3d& axis(int joint) const { return g.axes[joint].direction; }

  const SphericalWristGeometry& g;
  FormulaVector p;
  std::array<FormulaVector, 3> R;  ///< rows
  std::array<Formula, 6> q;
  F sigma_e = F::symbol("sigma_e", "\\sigma_{e}"), sigma_s = F::symbol("sigma_s", "\\sigma_{s}"),
    sigma_w = F::symbol("sigma_w", "\\sigma_{w}");
  F delta_sq = F::symbol("delta_sq", "\\delta^{2}");
};

/// name_x, name_y, name_z = value: the definitions of a named vector.
void defineVector(IkStage& stage, const FormulaVector& names, const FormulaVector& value) {
  for (int i = 0; i < 3; ++i) stage.definitions.push_back({names[i].python, names[i].latex, value[i]});
}

void defineVector(IkStage& stage, const std::string& stem, const FormulaVector& value) {
  defineVector(stage, vectorSymbols(stem), value);
}

/// The wrist centre p_w = p + R w_t, and its squared distance from the shoulder.
IkStage wristCentreStage(const WristTerms& t) {
  IkStage stage{"the wrist centre p_w = p + R w_t, and its squared distance from the shoulder", {}, ""};
  defineVector(stage, "w", t.placed(t.g.wrist_in_tool));
  const FormulaVector from_shoulder = plus(vectorSymbols("w"), -t.g.shoulder);
  stage.definitions.push_back(
      {t.delta_sq.python, t.delta_sq.latex,
       combination(
           {{1.0, squared(from_shoulder[0])}, {1.0, squared(from_shoulder[1])}, {1.0, squared(from_shoulder[2])}})});
  return stage;
}

/// A sliding joint 3 from that distance: |w0 + d3 w - s|^2 = delta^2 is a quadratic in d3,
/// d3 = -b +- sqrt(delta^2 + b^2 - |w0 - s|^2) with b = w . (w0 - s).
IkStage slidingElbowStage(const WristTerms& t) {
  const SphericalWristGeometry& g = t.g;
  const Eigen::Vector3d from = g.wrist_home - g.shoulder;
  const double b = g.axes[2].direction.dot(from);
  const F one = F::number(1.0);
  const F root = squareRoot(combination({{1.0, t.delta_sq}, {b * b - from.squaredNorm(), one}}));
  return IkStage{"joint 3 slides the wrist centre to that distance from the shoulder",
                 {{t.q[2].python, t.q[2].latex, combination({{-b, one}, {1.0, signTimes(t.sigma_e, root)}})}},
                 "sigma_e = +1 extends, -1 takes the other root (through the shoulder); out of reach where "
                 "the square root's argument is negative"};
}

/// A turning joint 3 from that distance: subproblem 3, q3 = theta0 +- acos(kappa), with theta0 the
/// angle from the wrist centre at home to the shoulder about axis 3, or nothing (`why` set) when the
/// shoulder lies on axis 3, where every q3 or none keeps the distance.
std::optional<IkStage> turningElbowStage(const WristTerms& t, std::string* why) {
  const SphericalWristGeometry& g = t.g;
  const Eigen::Vector3d& w = g.axes[2].direction;
  const Eigen::Vector3d p = g.wrist_home - g.axes[2].point, s = g.shoulder - g.axes[2].point;
  const Eigen::Vector3d p_across = p - w * w.dot(p), s_across = s - w * w.dot(s);
  if (s_across.norm() < 1e-9) {
    if (why) *why = "a spherical wrist, but the shoulder lies on joint 3's axis: no formula gives joint 3";
    return std::nullopt;
  }
  const double along = w.dot(p - s), ru = p_across.norm(), rv = s_across.norm();
  const double theta0 = std::atan2(w.dot(p_across.cross(s_across)), p_across.dot(s_across));
  const F kappa = (F::number(ru * ru + rv * rv + along * along) - t.delta_sq) / F::number(2.0 * ru * rv);
  const F acos_kappa = arccos(F::symbol("kappa", "\\kappa"));
  return IkStage{
      "joint 3: subproblem 3, turning the wrist centre to that distance from the shoulder",
      {{"kappa", "\\kappa", kappa},
       {t.q[2].python, t.q[2].latex, combination({{theta0, F::number(1.0)}, {1.0, signTimes(t.sigma_e, acos_kappa)}})}},
      "sigma_e = -1 or +1 picks the elbow; out of reach where |kappa| > 1"};
}

/// Subproblem 2's intermediate point m = alpha w1 + beta w2 + gamma (w1 x w2), the two axes
/// through one point turning `from` (its squared length `length_sq`) onto `onto`: defines
/// alpha_stem, beta_stem, gamma_stem and the vector `point`.
void subproblem2(IkStage& stage, const Eigen::Vector3d& w1, const Eigen::Vector3d& w2, const F& w2_from,
                 const F& w1_onto, const F& length_sq, const F& sign, const std::string& stem,
                 const std::string& point) {
  const double c = w1.dot(w2), den = c * c - 1.0, nn = 1.0 - c * c;
  // suffixed, since SymPy reads a bare beta or gamma as its functions
  const F alpha = F::symbol("alpha_" + stem, "\\alpha_{" + stem + "}"),
          beta = F::symbol("beta_" + stem, "\\beta_{" + stem + "}"),
          gamma = F::symbol("gamma_" + stem, "\\gamma_{" + stem + "}");
  stage.definitions.push_back({alpha.python, alpha.latex, combination({{c / den, w2_from}, {-1.0 / den, w1_onto}})});
  stage.definitions.push_back({beta.python, beta.latex, combination({{c / den, w1_onto}, {-1.0 / den, w2_from}})});
  const F under = combination({{1.0 / nn, length_sq},
                               {-1.0 / nn, squared(alpha)},
                               {-1.0 / nn, squared(beta)},
                               {-2.0 * c / nn, times(alpha, beta)}});
  stage.definitions.push_back({gamma.python, gamma.latex, signTimes(sign, squareRoot(under))});
  defineVector(stage, point, combination({{w1, alpha}, {w2, beta}, {w1.cross(w2), gamma}}));
}

/// Joints 1 and 2: subproblem 2, turning the wrist centre (joint 3 set) onto the target's.
IkStage armStage(const WristTerms& t) {
  const SphericalWristGeometry& g = t.g;
  IkStage stage{"joints 1 and 2: subproblem 2, turning the wrist centre u (joint 3 set) onto p_w",
                {},
                "sigma_s = -1 or +1 picks the shoulder; undefined where the wrist centre lies on joint 1's axis"};
  const F one = F::number(1.0);
  const Eigen::Vector3d& w3 = g.axes[2].direction;
  if (g.prismatic_elbow) {
    defineVector(stage, "u", combination({{Eigen::Vector3d(g.wrist_home - g.shoulder), one}, {w3, t.q[2]}}));
  } else {  // Rodrigues about axis 3, from the shoulder: the part along w3 stays, the rest turns
    const Eigen::Vector3d x = g.wrist_home - g.axes[2].point, along = w3 * w3.dot(x);
    defineVector(stage, "u",
                 combination({{Eigen::Vector3d(g.axes[2].point + along - g.shoulder), one},
                              {Eigen::Vector3d(x - along), cosine(t.q[2])},
                              {w3.cross(x), sine(t.q[2])}}));
  }
  const FormulaVector u = vectorSymbols("u"), v = plus(vectorSymbols("w"), -g.shoulder);
  subproblem2(stage, t.axis(0), t.axis(1), dot(t.axis(1), u), dot(t.axis(0), v), t.delta_sq, t.sigma_s, "s", "z");
  const FormulaVector z = vectorSymbols("z");
  stage.definitions.push_back({t.q[0].python, t.q[0].latex, angleOnto(t.axis(0), z, v)});
  stage.definitions.push_back({t.q[1].python, t.q[1].latex, angleOnto(t.axis(1), u, z)});
  return stage;
}

/// R R_home^T n (a direction of the tool at home, as the target turns it) turned back by joints 1,
/// 2 and 3 in turn, (R1 R2 R3)^T R R_home^T n: `stem`1 after joint 1, `stem`2 after joint 2, then
/// `stem` itself.
IkStage turnedBackStage(const WristTerms& t, const std::string& title, const std::string& stem,
                        const Eigen::Vector3d& n) {
  IkStage stage{title, {}, ""};
  FormulaVector v = t.turned(t.g.home.linear().transpose() * n);
  const int last = t.g.prismatic_elbow ? 1 : 2;  // a sliding joint 3 turns nothing
  for (int j = 0; j <= last; ++j) {
    const std::string index = std::to_string(j + 1);
    const FormulaVector name =
        j == last ? vectorSymbols(stem) : vectorSymbols(stem + index, stem + "^{(" + index + ")}");
    defineVector(stage, name, turnedBack(t.axis(j), t.q[j], v));
    v = name;
  }
  return stage;
}

/// Joints 4 and 5: subproblem 2, turning axis 6 onto t.
IkStage wristStage(const WristTerms& t) {
  IkStage stage{"joints 4 and 5: subproblem 2, turning axis 6 onto t",
                {},
                "sigma_w = -1 or +1 picks the wrist; undefined at the wrist singularity (axes 4 and 6 in "
                "line), where only the sum of joints 4 and 6 counts"};
  const FormulaVector target_axis = vectorSymbols("t");
  const F one = F::number(1.0);
  subproblem2(stage, t.axis(3), t.axis(4), combination({{t.axis(4).dot(t.axis(5)), one}}), dot(t.axis(3), target_axis),
              one, t.sigma_w, "w", "m");
  const FormulaVector m = vectorSymbols("m");
  stage.definitions.push_back({t.q[3].python, t.q[3].latex, angleOnto(t.axis(3), m, target_axis)});
  stage.definitions.push_back({t.q[4].python, t.q[4].latex, angleOnto(t.axis(4), t.axis(5), m)});
  return stage;
}

/// Joint 6: subproblem 1, turning a line across axis 6 onto e once joints 4 and 5 are undone.
IkStage lastJointStage(const WristTerms& t, const Eigen::Vector3d& across6) {
  IkStage stage{"joint 6: subproblem 1, turning the line across axis 6 onto e, joints 4 and 5 undone", {}, ""};
  defineVector(stage, "y", turnedBack(t.axis(4), t.q[4], turnedBack(t.axis(3), t.q[3], vectorSymbols("e"))));
  stage.definitions.push_back({t.q[5].python, t.q[5].latex, angleOnto(t.axis(5), across6, vectorSymbols("y"))});
  return stage;
}

/// "elbow -, shoulder +, wrist +" for the signs of sigma_e, sigma_s and sigma_w; a sliding joint 3's
/// sign is the solver's own "extended" (+1) or "reversed".
IkBranchFormulas branch(const WristTerms& t, const std::array<double, 3>& signs) {
  IkBranchFormulas out;
  const F* symbols[] = {&t.sigma_e, &t.sigma_s, &t.sigma_w};
  const char* roles[] = {"elbow", "shoulder", "wrist"};
  for (int k = 0; k < 3; ++k) {
    const std::string sign = signs[k] < 0.0 ? " -" : " +";
    if (k == 0 && t.g.prismatic_elbow)
      out.name = signs[k] < 0.0 ? "reversed" : "extended";
    else
      out.name += (k ? ", " : "") + std::string(roles[k]) + sign;
    out.latex_name = "\\text{" + out.name + "}";  // letters, commas and signs only
    out.signs.push_back({symbols[k]->python, symbols[k]->latex, F::number(signs[k])});
  }
  return out;
}

/// The formula a stage gives `name`.
const Formula& definitionOf(const std::vector<IkStage>& stages, const std::string& name) {
  for (const IkStage& stage : stages)
    for (const IkDefinition& d : stage.definitions)
      if (d.name == name) return d.value;
  throw std::logic_error("no IK stage defines " + name);
}

}  // namespace

namespace detail {

std::optional<IkFormulas> wristIkFormulas(const Robot& robot, const std::vector<std::string>& names, std::string* why) {
  std::string reason;
  const std::optional<SphericalWristGeometry> g = SphericalWristGeometry::fromRobot(robot, &reason);
  if (!g) {
    if (why) *why = "not a spherical-wrist arm: " + reason + " (kinelab ik solves it numerically)";
    return std::nullopt;
  }
  const WristTerms t(*g, names);
  std::optional<IkStage> elbow = g->prismatic_elbow ? slidingElbowStage(t) : turningElbowStage(t, why);
  if (!elbow) return std::nullopt;
  IkFormulas out;
  out.solver = g->prismatic_elbow
                   ? "spherical wrist (Pieper's case): the wrist centre, joint 3's quadratic, then Paden-Kahan "
                     "subproblems 2, 2 and 1"
                   : "spherical wrist (Pieper's case): the wrist centre, then Paden-Kahan subproblems 3, 2, 2 and 1";
  out.targets = {t.p[0], t.p[1], t.p[2]};
  for (const FormulaVector& row : t.R) out.targets.insert(out.targets.end(), row.begin(), row.end());
  const Eigen::Vector3d across6 = t.axis(5).unitOrthogonal();  // the solver's line across axis 6
  out.stages = {
      wristCentreStage(t),
      std::move(*elbow),
      armStage(t),
      turnedBackStage(t, "the target's axis 6 turned back by joints 1 to 3 (t)", "t", t.axis(5)),
      wristStage(t),
      turnedBackStage(t, "a line across axis 6, the target's, turned back by joints 1 to 3 (e)", "e", across6),
      lastJointStage(t, across6)};
  for (const double e : {-1.0, 1.0})
    for (const double s : {1.0, -1.0})
      for (const double w : {1.0, -1.0}) out.branches.push_back(branch(t, {e, s, w}));
  for (IkBranchFormulas& b : out.branches)  // each joint as its stage writes it, in the names before it
    for (int j = 0; j < 6; ++j) b.q.push_back(definitionOf(out.stages, names[j]));
  return out;
}

}  // namespace detail
}  // namespace kinelab::symbolic
