// The steps of a derivation as LaTeX (amsmath bmatrix and aligned), and the seed report's own
// printouts of its Jacobian and IK beside them.
#include "derivation_steps.hpp"

namespace kinelab {
namespace {

using symbolic::Notation;

/// "z3" as z_{3}.
std::string subscripted(const std::string& label) { return label.substr(0, 1) + "_{" + label.substr(1) + "}"; }

std::string latexMatrix(const std::vector<std::vector<std::string>>& rows) {
  std::string out = "\\begin{bmatrix}";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < rows[r].size(); ++c) out += (c ? " & " : " ") + rows[r][c];
    out += r + 1 < rows.size() ? " \\\\\n" : " ";
  }
  return out + "\\end{bmatrix}";
}

class Steps {
 public:
  explicit Steps(const symbolic::Derivation& d) : d_(d), w_{d.fk.names, Notation::Latex} {}

  std::vector<DerivationStep> take() { return std::move(steps_); }

  void add(StepKind kind, int joint, std::string title, std::string latex, std::string note = {}) {
    steps_.push_back({kind, joint, std::move(title), std::move(latex), std::move(note)});
  }

  /// "T = [matrix]", and when an entry would run past 60 characters the sums its entries repeat
  /// named u_1, u_2, ... in the matrix and defined in a step of their own.
  void matrix(StepKind kind, int joint, std::string title, const std::string& symbol, const Polynomials& matrix) {
    std::vector<symbolic::Polynomial> entries;
    bool long_entry = false;
    for (const auto& row : matrix)
      for (const symbolic::Polynomial& p : row) {
        entries.push_back(p);
        long_entry = long_entry || symbolic::text(p, d_.fk.names).size() > 60;
      }
    const symbolic::NamedText named = symbolic::textWithNamedSums(entries, d_.fk.names, Notation::Latex,
                                                                  long_entry ? 24 : static_cast<std::size_t>(-1));
    Strings rows;
    for (std::size_t k = 0; k < entries.size(); ++k) {
      if (k % matrix.front().size() == 0) rows.emplace_back();
      rows.back().push_back(named.entries[k]);
    }
    add(kind, joint, title, symbol + " = " + latexMatrix(rows));
    if (named.definitions.empty()) return;
    std::string where = "\\begin{aligned}";
    for (std::size_t k = 0; k < named.definitions.size(); ++k)
      where += (k ? " \\\\\n" : " ") + symbolic::latexSymbol(named.definitions[k].first) +
               " &= " + named.definitions[k].second;
    add(StepKind::Definitions, joint, "where", where + " \\end{aligned}");
  }

  void frames() {
    for (std::size_t j = 0; j < d_.fk.joint.size(); ++j) {
      const std::string i = std::to_string(j + 1);
      const int joint = static_cast<int>(j);
      matrix(StepKind::JointTransform, joint, "A" + i + ": joint " + i + "'s transform", "A_{" + i + "}",
             shown(d_.fk.joint[j]));
      matrix(StepKind::Cumulative, joint, "A1 ... A" + i + ": frame " + i + " in frame 0", "T_{0}^{" + i + "}",
             shown(d_.fk.cumulative[j]));
    }
  }

  void jacobian() {
    for (std::size_t j = 0; j < d_.jacobian.columns.size(); ++j) {
      const symbolic::JacobianColumn& c = d_.jacobian.columns[j];
      const auto [z, o] = axisLabels(d_, static_cast<int>(j));
      const bool revolute = d_.robot.joints()[j].isRevolute();
      const std::string i = std::to_string(j + 1);
      const std::string linear = revolute ? subscripted(z) + " \\times (p - " + subscripted(o) + ")" : subscripted(z);
      add(StepKind::JacobianColumn, static_cast<int>(j),
          "J" + i + ": joint " + i + "'s column (" + (revolute ? "revolute" : "prismatic") + ")",
          "J_{" + i + "} = \\begin{bmatrix} " + linear + " \\\\ " + (revolute ? subscripted(z) : "0") +
              " \\end{bmatrix} = " +
              latexMatrix({{w_(c.linear[0])},
                           {w_(c.linear[1])},
                           {w_(c.linear[2])},
                           {w_(c.angular[0])},
                           {w_(c.angular[1])},
                           {w_(c.angular[2])}}));
    }
    matrix(StepKind::Jacobian, -1, "J: the geometric Jacobian in the base frame (rows vx vy vz wx wy wz)", "J",
           shown(d_.jacobian));
    if (!d_.determinant.rows.empty())
      add(StepKind::Determinant, -1, "det J[" + determinantRows(d_.determinant) + "]",
          "\\det J = " + w_(d_.determinant.value),
          "singular where " + symbolic::singularSetText(d_.determinant, d_.fk.names));
  }

  void analytical() {
    for (const auto* A : {&*d_.zyz, &*d_.rpy}) {
      const char* name = A->convention == EulerConvention::Zyz ? "ZYZ" : "RPY";
      if (A->undefined_everywhere) {  // said, not dropped: the seed SCARA's ZYZ (ERRATA 8)
        add(StepKind::Analytical, -1, std::string("J_A (") + name + "): undefined everywhere",
            std::string("J_{A,\\mathrm{") + name + "}}: \\text{" + A->singular + "}", A->singular);
        continue;
      }
      std::string rates;
      for (const char* angle : symbolic::eulerAngleNames(A->convention))
        rates += (rates.empty() ? "" : " \\\\ ") + std::string("\\dot{") + symbolic::latexSymbol(angle) + "}";
      add(StepKind::Analytical, -1, std::string("J_A (") + name + "): the angle rates",
          "\\begin{bmatrix} " + rates + " \\end{bmatrix} = " + latexMatrix(analyticalRates(*A, Notation::Latex)) +
              " \\dot{q}",
          A->singular);
    }
  }

  void ik() {
    const symbolic::IkFormulas& ik = *d_.ik;
    if (ik.solver.empty()) {
      add(StepKind::Ik, -1, "IK: no closed form", "\\text{no closed-form IK formulas}", ik.why_none);
      return;
    }
    for (const symbolic::IkStage& stage : ik.stages) {
      std::string lines;
      for (const symbolic::IkDefinition& d : stage.definitions)
        lines += (lines.empty() ? "" : " \\\\\n") + d.latex + " &= " + d.value.latex;
      add(StepKind::Ik, -1, "IK: " + stage.title, "\\begin{aligned} " + lines + " \\end{aligned}", stage.note);
    }
    std::string rows;
    for (const symbolic::IkBranchFormulas& b : ik.branches) {
      std::string signs;
      for (const symbolic::IkDefinition& d : b.signs)
        signs += (signs.empty() ? "" : ",\\ ") + d.latex + " = " + d.value.latex;
      rows += (rows.empty() ? "" : " \\\\\n") + b.latex_name + " &: " + signs;
    }
    add(StepKind::Ik, -1, "IK: the branches", "\\begin{aligned} " + rows + " \\end{aligned}",
        "each branch is a choice of the signs above, the roots the subproblems give, not the solver's "
        "names; kinelab ik lists the same solutions, named by the arm's geometry and each moved by whole "
        "turns into the joint limits where it can be");
  }

 private:
  const symbolic::Derivation& d_;
  Writer w_;
  std::vector<DerivationStep> steps_;
};

/// The seed report's SCARA (the preset, and its chapter-1 transforms as a robot file).
bool isReportScara(const Robot& robot) { return robot.name() == "seed-scara" || robot.name() == "report-htm-scara"; }

void reportJacobianNote(Steps& steps) {
  steps.add(StepKind::ReportNote, -1, "The report's eq. 3.22, as printed",
            "J(q) = \\begin{bmatrix} -(a_{1} \\cos \\theta_{1} + a_{2} \\cos(\\theta_{1} + \\theta_{2})) & "
            "-a_{2} \\cos(\\theta_{1} + \\theta_{2}) & 0 & 0 \\\\\n"
            "-(a_{1} \\sin \\theta_{1} + a_{2} \\sin(\\theta_{1} + \\theta_{2})) & -a_{2} \\sin(\\theta_{1} + "
            "\\theta_{2}) & 0 & 0 \\\\\n0 & 0 & 1 & 0 \\\\\n0 & 0 & 0 & 0 \\\\\n0 & 0 & 0 & 1 \\end{bmatrix}",
            "A slip: eq. 3.22 has five rows, not six, and its last row is [0 0 0 1], while eq. 3.21's "
            "wz row is [1 1 0 1] (joints 1, 2 and 4 all turn about z). J above has all six rows, wz = [1 1 0 1].");
}

void reportIkNote(Steps& steps) {
  steps.add(StepKind::ReportNote, -1, "Fig. 1.16, the toolbox's printout",
            "\\begin{aligned} \\theta_{1} &= \\operatorname{atan2}(p_{y}, p_{x}) \\\\\n"
            "\\theta_{2} &= \\pi - \\arccos\\left(\\frac{a_{1}^{2} + a_{2}^{2} - p_{x}^{2} - p_{y}^{2}}{2 a_{1} "
            "a_{2}}\\right) \\\\\nd_{3} &= 1 - p_{z} \\\\\n"
            "\\theta_{4} &= \\phi - \\pi - \\operatorname{atan2}(p_{y}, p_{x}) + \\arccos\\left(\\frac{a_{1}^{2} + "
            "a_{2}^{2} - p_{x}^{2} - p_{y}^{2}}{2 a_{1} a_{2}}\\right) \\end{aligned}",
            "Where it differs from eq. 1.26 above: its d3 = 1 - pz is another robot (z = 1 - d3, the base "
            "1 m up and the tool moving down; ERRATA 3), and its theta1 lacks the "
            "- atan2(a2 s2, a1 + a2 c2) term, so it holds only where that term is zero (ERRATA 5).");
}

}  // namespace

std::vector<DerivationStep> derivationSteps(const DerivationParts& parts, const symbolic::Derivation& d) {
  Steps steps(d);
  if (parts.frames) steps.frames();
  steps.matrix(StepKind::Tool, -1, "T: the tool pose", "T", shown(d.fk.tool));
  if (parts.jacobian) {
    steps.jacobian();
    if (isReportScara(d.robot)) reportJacobianNote(steps);
  }
  if (parts.analytical) steps.analytical();
  if (parts.ik && d.ik) {
    steps.ik();
    if (isReportScara(d.robot) && !d.ik->branches.empty()) reportIkNote(steps);
  }
  return steps.take();
}

}  // namespace kinelab
